// ExportFormats: the table of export formats (see ExportFormats.h).
#include "interchange/ExportFormats.h"

#include <QFileInfo>

namespace interchange {

const std::vector<ExportFormatInfo>& exportFormats() {
    static const std::vector<ExportFormatInfo> table = {
        {ExportFormat::Obj, "obj", "obj", "Wavefront OBJ + MTL", true, true, 1.0, true, true},
        {ExportFormat::Stl, "stl", "stl", "STL (binary)", false, false, 1.0, false, true},
        // Assimp 5.2's binary PLY writer declares uchar colours but writes floats: binary PLY goes
        // without colours, the ASCII variant keeps them as vertex colours.
        {ExportFormat::Ply, "ply", "ply", "PLY (binary, no colours)", false, false, 1.0, false,
         true},
        {ExportFormat::PlyAscii, "ply-ascii", "ply", "PLY (ASCII, vertex colours)", false, true,
         1.0, false, true},
        {ExportFormat::Glb, "glb", "glb", "glTF 2.0 binary (metres, y-up)", true, true, 0.001, true,
         false},
        {ExportFormat::ThreeDs, "3ds", "3ds", "3D Studio", false, true, 1.0, false, false},
        {ExportFormat::X3d, "x3d", "x3d", "X3D (metres, y-up)", false, true, 0.001, true, false},
        // STEP: exact solids in mm (OpenCASCADE, StepWriter.cpp); "lines" are wires, z-up like CAD.
        {ExportFormat::Step, "step", "step", "STEP AP214 (exact solids, mm)", true, true, 1.0,
         false, false},
        // 3MF: one coloured mesh object per hoop for 3D printing (lib3mf, ThreeMfWriter.cpp); mm,
        // z-up by the spec; no lines.
        {ExportFormat::ThreeMf, "3mf", "3mf", "3MF (3D printing, mm)", false, true, 1.0, false,
         false},
    };
    return table;
}

const ExportFormatInfo& formatInfo(ExportFormat format) {
    for (const ExportFormatInfo& info : exportFormats())
        if (info.format == format)
            return info;
    return exportFormats().front();
}

std::optional<UpAxis> upAxisFromName(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("y"))
        return UpAxis::Y;
    if (n == QLatin1String("z"))
        return UpAxis::Z;
    return std::nullopt;
}

std::optional<ExportFormat> formatFromName(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("gltf") || n == QLatin1String("gltf2"))
        return ExportFormat::Glb;
    if (n == QLatin1String("stp"))
        return ExportFormat::Step;
    for (const ExportFormatInfo& info : exportFormats())
        if (n == QLatin1String(info.name))
            return info.format;
    return std::nullopt;
}

std::optional<ExportFormat> formatFromPath(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("stp"))
        return ExportFormat::Step;
    for (const ExportFormatInfo& info : exportFormats())
        if (suffix == QLatin1String(info.extension))
            return info.format;
    return std::nullopt;
}

QString formatNameList() {
    QStringList names;
    for (const ExportFormatInfo& info : exportFormats())
        names << QLatin1String(info.name);
    return names.join(QStringLiteral(", "));
}

} // namespace interchange
