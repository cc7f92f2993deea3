// InterchangeCli: argument handling and output of `export` and `meshinfo` (see InterchangeCli.h).
#include "InterchangeCli.h"

#include "CliArguments.h"

#include <interchange/Export.h>
#include <interchange/MeshReader.h>
#include <model/Document.h>

#include <Eigen/Geometry>
#include <cmath>

namespace {

constexpr int kExitFailed = 1;
constexpr int kExitInvalid = 2;

const char* kExportUsage = "stringsculpt-cli export FILE --out PATH [--format "
                           "obj|stl|ply|ply-ascii|glb|3ds|x3d] [--strings tubes|lines|none] "
                           "[--scale S]";
const char* kMeshInfoUsage = "stringsculpt-cli meshinfo FILE [--units mm|cm|m|in]";

} // namespace

int runExportCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments parsed;
    if (!app::cli::parseFileArguments(args, {}, {"--out", "--format", "--strings", "--scale"},
                                      kExportUsage, &parsed, err))
        return kExitInvalid;
    const QString& file = parsed.file;
    const QMap<QString, QString>& values = parsed.values;
    if (!values.contains("--out")) {
        err << "usage: " << kExportUsage << "\n";
        return kExitInvalid;
    }
    const QString outPath = values.value("--out");
    interchange::ExportOptions options;
    if (values.contains("--format")) {
        options.format = interchange::formatFromName(values.value("--format"));
        if (!options.format) {
            err << "stringsculpt-cli export: unknown format '" << values.value("--format")
                << "' (one of " << interchange::formatNameList() << ")\n";
            return kExitInvalid;
        }
    }
    if (values.contains("--strings")) {
        const QString s = values.value("--strings").toLower();
        if (s == "tubes")
            options.strings = interchange::StringsAs::Tubes;
        else if (s == "lines")
            options.strings = interchange::StringsAs::Lines;
        else if (s == "none")
            options.strings = interchange::StringsAs::None;
        else {
            err << "stringsculpt-cli export: --strings takes tubes, lines or none, not '"
                << values.value("--strings") << "'\n";
            return kExitInvalid;
        }
    }
    if (values.contains("--scale")) {
        bool ok = false;
        options.scale = values.value("--scale").toDouble(&ok);
        if (!ok || !std::isfinite(options.scale) || options.scale <= 0.0) {
            err << "stringsculpt-cli export: --scale takes a positive number, not '"
                << values.value("--scale") << "'\n";
            return kExitInvalid;
        }
    }
    QString error;
    if (!interchange::resolveExport(options, outPath, &error)) {
        err << "stringsculpt-cli export: " << error << "\n";
        return kExitInvalid;
    }
    model::Document document;
    if (!document.load(file, &error)) {
        err << file << ": " << error.section('\n', 0, 0) << "\n";
        return kExitInvalid;
    }
    if (!interchange::exportDocument(document, options, outPath, &error)) {
        err << "stringsculpt-cli export: " << error << "\n";
        return kExitFailed;
    }
    out << "wrote " << outPath << "\n";
    out.flush();
    return 0;
}

int runMeshInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments parsed;
    if (!app::cli::parseFileArguments(args, {}, {"--units"}, kMeshInfoUsage, &parsed, err))
        return kExitInvalid;
    const QString& file = parsed.file;
    const QMap<QString, QString>& values = parsed.values;
    interchange::ReadMeshOptions options;
    options.allowOpen = true; // report, do not refuse
    if (values.contains("--units")) {
        const auto unit = interchange::lengthUnitFromName(values.value("--units"));
        if (!unit) {
            err << "stringsculpt-cli meshinfo: --units takes mm, cm, m or in, not '"
                << values.value("--units") << "'\n";
            return kExitInvalid;
        }
        options.units = *unit;
    }
    QString error;
    const std::optional<interchange::MeshReadResult> result =
        interchange::readMesh(file, options, &error);
    if (!result) {
        err << error << "\n";
        return kExitInvalid;
    }
    Eigen::AlignedBox3d box;
    const sweep::TriangleMesh& mesh = result->mesh;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        box.extend(Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                   mesh.positions[3 * v + 2]));
    const interchange::MeshTopology& t = result->topology;
    out << "file: " << file << "\n";
    out << "format: " << result->format << "\n";
    out << "meshes: " << result->sourceMeshCount << "\n";
    out << "triangles: " << result->triangleCount << "\n";
    out << "vertices: " << t.weldedVertexCount << " (welded)\n";
    out << "closed: " << (result->closed ? "yes" : "no");
    if (!result->closed)
        out << " (" << t.openEdges << " open edges, " << t.nonManifoldEdges
            << " non-manifold edges)";
    out << "\n";
    out << "consistently oriented: " << (result->consistentlyOriented ? "yes" : "no") << "\n";
    auto vec = [](const Eigen::Vector3d& v) {
        return QStringLiteral("%1 %2 %3")
            .arg(v.x(), 0, 'f', 3)
            .arg(v.y(), 0, 'f', 3)
            .arg(v.z(), 0, 'f', 3);
    };
    out << "bounds min (mm): " << vec(box.min()) << "\n";
    out << "bounds max (mm): " << vec(box.max()) << "\n";
    if (result->closed && result->consistentlyOriented)
        out << "volume (mm^3): " << QString::number(result->volumeMm3, 'f', 3) << "\n";
    else
        out << "volume (mm^3): n/a (not a closed, oriented mesh)\n";
    for (const QString& warning : result->warnings)
        out << "warning: " << warning << "\n";
    out.flush();
    return 0;
}
