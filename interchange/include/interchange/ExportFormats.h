// ExportFormats: the mesh formats StringSculpt writes, their names, file extensions and what each
// can hold (colours, line primitives, default unit). No Assimp here: interchange/src maps each
// format to its Assimp exporter.
#pragma once

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace interchange {

enum class ExportFormat { Obj, Stl, Ply, PlyAscii, Glb, ThreeDs, X3d };

struct ExportFormatInfo {
    ExportFormat format;
    const char* name;      // what --format takes: "obj", "stl", ...
    const char* extension; // without the dot (.ply means binary PLY)
    const char* title;     // for file dialogs: "Wavefront OBJ + MTL"
    bool holdsLines;       // can store line primitives (StringsAs::Lines)
    bool holdsColours;     // keeps hoop and string colours
    double defaultScale;   // mm -> file units: 1 (mm) except glTF, 0.001 (metres)
    bool yUp;              // the format's convention is +Y up (glTF, X3D): z-up is turned to y-up
};

const std::vector<ExportFormatInfo>& exportFormats();
const ExportFormatInfo& formatInfo(ExportFormat format);
/// "obj", "STL", "glb" (also "gltf") ... -> the format; nullopt when unknown.
std::optional<ExportFormat> formatFromName(const QString& name);
/// From the path's suffix (case-insensitive); nullopt when unknown.
std::optional<ExportFormat> formatFromPath(const QString& path);
/// "obj, stl, ply, ply-ascii, glb, 3ds, x3d"
QString formatNameList();

} // namespace interchange
