// InterchangeCli: the tables, the work and the output of `export` and `meshinfo` (see
// InterchangeCli.h).
#include "InterchangeCli.h"

#include <interchange/Export.h>
#include <interchange/MeshReader.h>
#include <model/Document.h>

#include <Eigen/Geometry>
#include <cmath>

namespace app::cli {

const CommandSpec& ExportCommand::spec() const {
    static const CommandSpec spec{
        .name = "export",
        .summary = "mesh or STEP file of the sculpture (millimetres; glb and x3d in metres)",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "PATH",
                 .help = "the mesh file to write",
                 .required = true},
                {.names = {"format"},
                 .valueName = interchange::formatNameList().replace(QLatin1String(", "), "|"),
                 .help = "file format; default: from --out's extension"},
                {.names = {"strings"},
                 .valueName = "tubes|lines|none",
                 .help = "strings as thin tubes (default; step: lines, as wires), lines or left "
                         "out"},
                {.names = {"scale"},
                 .valueName = "S",
                 .help = "file units per millimetre (default 1, glb and x3d 0.001: metres)"},
                {.names = {"up"},
                 .valueName = "y|z",
                 .help = "the file's up axis, OBJ/STL/PLY only (default: obj y, stl and ply z; "
                         "glb and x3d are y-up)"},
                {.names = {"holes"},
                 .help = "step only: drill every anchor hole through the hoop's solid"},
                {.names = {"hole-diameter"},
                 .valueName = "MM",
                 .help = "step --holes: drill this size, 0.1..100 (default: per sector, the "
                         "thickest string through it + 0.5 mm)"},
            },
        .details = {"Each hoop is a mesh in its colour; in step an exact solid in mm with its name "
                    "and colour (docs/INTERCHANGE.md)."},
        .exitStatus = "0 written, 1 writing failed, 2 bad input or usage",
    };
    return spec;
}

ExitCode ExportCommand::run(const Invocation& in) const {
    const QString& file = in.positional();
    const QString outPath = in.value("out");
    interchange::ExportOptions options;
    if (in.isSet("format")) {
        options.format = interchange::formatFromName(in.value("format"));
        if (!options.format)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("unknown format '%1' (one of %2)")
                               .arg(in.value("format"), interchange::formatNameList()));
    }
    const bool step = options.format
                          ? *options.format == interchange::ExportFormat::Step
                          : interchange::formatFromPath(outPath) == interchange::ExportFormat::Step;
    if (step)
        options.strings = interchange::StringsAs::Lines; // wires, what CAD takes
    if (in.isSet("strings")) {
        const QString s = in.value("strings").toLower();
        if (s == "tubes")
            options.strings = interchange::StringsAs::Tubes;
        else if (s == "lines")
            options.strings = interchange::StringsAs::Lines;
        else if (s == "none")
            options.strings = interchange::StringsAs::None;
        else
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--strings takes tubes, lines or none, not '%1'")
                               .arg(in.value("strings")));
    }
    if (in.isSet("scale")) {
        bool ok = false;
        options.scale = in.value("scale").toDouble(&ok);
        if (!ok || !std::isfinite(options.scale) || options.scale <= 0.0)
            return in.fail(
                ExitCode::Usage,
                QStringLiteral("--scale takes a positive number, not '%1'").arg(in.value("scale")));
    }
    if (in.isSet("up")) {
        options.up = interchange::upAxisFromName(in.value("up"));
        if (!options.up)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--up takes y or z, not '%1'").arg(in.value("up")));
    }
    options.holes = in.isSet("holes");
    if (!in.quantity(QStringLiteral("hole-diameter"), 0.1, 100.0,
                     QStringLiteral("a diameter in mm"), &options.holeDiameterMm))
        return ExitCode::Usage;
    if (in.isSet("hole-diameter") && !options.holes)
        return in.fail(ExitCode::Usage, QStringLiteral("--hole-diameter needs --holes"));
    QString error;
    if (!interchange::resolveExport(options, outPath, &error))
        return in.fail(ExitCode::Usage, error);
    model::Document document;
    if (!loadOrReport(document, file, in.err()))
        return ExitCode::BadInput;
    if (!interchange::exportDocument(document, options, outPath, &error))
        return in.fail(ExitCode::Failed, error);
    in.out() << "wrote " << outPath << "\n";
    return ExitCode::Ok;
}

const CommandSpec& MeshInfoCommand::spec() const {
    static const CommandSpec spec{
        .name = "meshinfo",
        .summary = "triangles, closed yes/no, bounds, volume of a mesh file",
        .positional = {.name = "FILE", .help = "the mesh file (obj, stl, ply, glb, 3ds, x3d…)"},
        .options = {{.names = {"units"},
                     .valueName = "mm|cm|m|in",
                     .help = "the file's length unit; default mm, glb/gltf m, dae and x3d the unit "
                             "they state (else m)"},
                    {.names = {"up"},
                     .valueName = "y|z",
                     .help =
                         "the file's up axis; default y for obj, glb, x3d, z for stl, ply, off, "
                         "3ds, and a dae file's own <up_axis>"}},
        .exitStatus = "0 done (an open mesh is reported, not refused), 2 unreadable or bad usage",
    };
    return spec;
}

ExitCode MeshInfoCommand::run(const Invocation& in) const {
    QTextStream& out = in.out();
    const QString& file = in.positional();
    interchange::ReadMeshOptions options;
    options.allowOpen = true; // report, do not refuse
    if (in.isSet("units")) {
        const auto unit = interchange::lengthUnitFromName(in.value("units"));
        if (!unit)
            return in.fail(
                ExitCode::Usage,
                QStringLiteral("--units takes mm, cm, m or in, not '%1'").arg(in.value("units")));
        options.units = *unit;
    }
    if (in.isSet("up")) {
        options.up = interchange::upAxisFromName(in.value("up"));
        if (!options.up)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--up takes y or z, not '%1'").arg(in.value("up")));
    }
    QString error;
    const std::optional<interchange::MeshReadResult> result =
        interchange::readMesh(file, options, &error);
    if (!result) {
        in.err() << error << "\n";
        return ExitCode::BadInput;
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
    return ExitCode::Ok;
}

} // namespace app::cli

int runExportCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::ExportCommand(), args, out, err);
}

int runMeshInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::MeshInfoCommand(), args, out, err);
}
