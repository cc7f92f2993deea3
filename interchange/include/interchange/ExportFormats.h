// ExportFormats: the mesh formats StringSculpt writes, their names, file extensions and what each
// can hold (colours, line primitives, default unit). No Assimp here: interchange/src maps each
// format to its Assimp exporter.
#pragma once

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace interchange {

enum class ExportFormat { Obj, Stl, Ply, PlyAscii, Glb, ThreeDs, X3d, Step, ThreeMf };

/// Which axis is up in a mesh file. StringSculpt is z-up; Blender and most DCC tools read and
/// write OBJ y-up, STL and PLY (3D printing, scanning) are z-up; glTF and X3D are y-up by spec.
enum class UpAxis { Y, Z };
/// "y", "z" (either case) -> the axis; nullopt otherwise.
std::optional<UpAxis> upAxisFromName(const QString& name);

struct ExportFormatInfo {
    ExportFormat format;
    const char* name;      // what --format takes: "obj", "stl", ...
    const char* extension; // without the dot (.ply means binary PLY)
    const char* title;     // for file dialogs: "Wavefront OBJ + MTL"
    bool holdsLines;       // can store line primitives (StringsAs::Lines)
    bool holdsColours;     // keeps hoop and string colours
    double defaultScale;   // mm -> file units: 1 (mm) except glTF and X3D, 0.001 (metres)
    bool yUp;              // written +Y up by default (OBJ, glTF, X3D): z-up is turned to y-up
    bool upChoosable;      // ExportOptions::up may change it (OBJ, STL, PLY); else fixed by spec
};

const std::vector<ExportFormatInfo>& exportFormats();
const ExportFormatInfo& formatInfo(ExportFormat format);
/// "obj", "STL", "glb" (also "gltf"), "step" (also "stp") ... -> the format; nullopt when unknown.
std::optional<ExportFormat> formatFromName(const QString& name);
/// From the path's suffix (case-insensitive; .stp is STEP too); nullopt when unknown.
std::optional<ExportFormat> formatFromPath(const QString& path);
/// "obj, stl, ply, ply-ascii, glb, 3ds, x3d"
QString formatNameList();

} // namespace interchange
