// `stringsculpt-cli import` (see ImportCli.h).
#include "ImportCli.h"

#include "MeshImport.h"
#include "model/Document.h"

#include <QColor>
#include <QFileInfo>

#include <cmath>

namespace app::cli {

const CommandSpec& ImportCommand::spec() const {
    static const CommandSpec spec{
        .name = "import",
        .summary = "a closed mesh file as a rigid part of a sculpture (mass from its volume)",
        .positional = {.name = "MESH",
                       .help = "the mesh file (obj, stl, ply, glb, 3ds, x3d…; step, iges)"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "FILE.sculpt",
                 .help = "the sculpture to write",
                 .required = true},
                {.names = {"into"},
                 .valueName = "FILE.sculpt",
                 .help = "add the part to this sculpture (default: a new one)"},
                {.names = {"units"},
                 .valueName = "mm|cm|m|in",
                 .help = "the mesh file's length unit; default mm, glb/gltf m, dae and x3d the "
                         "unit they state (else m); step and iges carry theirs"},
                {.names = {"up"},
                 .valueName = "y|z",
                 .help = "the mesh file's up axis; default y for obj, glb, x3d, z for stl, ply, "
                         "off, 3ds, step, iges, and a dae file's own <up_axis>"},
                {.names = {"scale"},
                 .valueName = "S",
                 .help = "millimetres per file unit, above 0 (instead of --units)"},
                {.names = {"chord"},
                 .valueName = "MM",
                 .help = "step/iges: largest distance of the triangles from the exact surfaces, "
                         "0.001..10 (default 0.02 % of the part's size, at most 0.2)"},
                {.names = {"name"}, .valueName = "N", .help = "the part's name"},
                {.names = {"colour", "color"}, .valueName = "#RRGGBB", .help = "the part's colour"},
                {.names = {"density"},
                 .valueName = "G/CM3",
                 .help = "material density above 0, at most 100"},
                {.names = {"at"}, .valueName = "X,Y,Z", .help = "where its centre goes, in mm"},
                {.names = {"keep-position"},
                 .help = "keep the file's coordinates (do not centre the part)"},
            },
        .exitStatus = "0 written, 1 the save failed, 2 bad input or usage",
    };
    return spec;
}

ExitCode ImportCommand::run(const Invocation& in) const {
    auto positiveNumber = [&in](const char* name, double high, double* target) {
        bool ok = false;
        const double v = in.value(name).toDouble(&ok);
        if (!ok || !std::isfinite(v) || v <= 0.0 || v > high)
            return false;
        *target = v;
        return true;
    };
    MeshImportRequest request;
    request.path = in.positional();
    const QString into = in.value("into");
    const QString output = in.value("out");
    if (in.isSet("units")) {
        const QString value = in.value("units");
        const auto unit = interchange::lengthUnitFromName(value);
        if (!unit)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--units takes mm, cm, m or in, not '%1'").arg(value));
        request.read.units = *unit;
        request.part.sourceUnits = value;
    }
    if (in.isSet("up")) {
        request.read.up = interchange::upAxisFromName(in.value("up"));
        if (!request.read.up)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--up takes y or z, not '%1'").arg(in.value("up")));
    }
    if (in.isSet("scale") && !positiveNumber("scale", 1e6, &request.read.scale))
        return in.fail(
            ExitCode::Usage,
            QStringLiteral("--scale needs a positive factor (millimetres per file unit)"));
    if (in.isSet("chord") && !positiveNumber("chord", 10.0, &request.read.chordToleranceMm))
        return in.fail(ExitCode::Usage,
                       QStringLiteral("--chord needs a tolerance in mm above 0, at most 10"));
    if (in.isSet("chord") && request.read.chordToleranceMm < 0.001)
        return in.fail(ExitCode::Usage, QStringLiteral("--chord needs at least 0.001 mm"));
    if (in.isSet("name")) {
        if (in.value("name").trimmed().isEmpty())
            return in.fail(ExitCode::Usage, QStringLiteral("--name needs a name"));
        request.part.name = in.value("name").trimmed();
    }
    if (in.isSet("colour")) {
        if (!QColor::isValidColorName(in.value("colour")))
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--colour needs a colour such as #8a9bb0, not '%1'")
                               .arg(in.value("colour")));
        request.part.colour = QColor::fromString(in.value("colour"));
    }
    if (in.isSet("density") && !positiveNumber("density", 100.0, &request.part.densityGPerCm3))
        return in.fail(ExitCode::Usage,
                       QStringLiteral("--density needs g/cm³ above 0 and at most 100"));
    if (in.isSet("at")) {
        const QStringList parts = in.value("at").split(QLatin1Char(','));
        model::Vec3 p;
        bool ok = parts.size() == 3;
        for (int k = 0; ok && k < 3; ++k) {
            p[k] = parts[k].trimmed().toDouble(&ok);
            ok = ok && std::isfinite(p[k]) && std::abs(p[k]) < 1e7;
        }
        if (!ok)
            return in.fail(ExitCode::Usage, QStringLiteral("--at needs X,Y,Z in mm, e.g. 0,0,500"));
        request.part.position = p;
    }
    if (in.isSet("keep-position"))
        request.part.centre = false;
    if (!output.endsWith(QLatin1String(".sculpt"), Qt::CaseInsensitive))
        return in.fail(ExitCode::Usage,
                       QStringLiteral("--out '%1' must end in .sculpt").arg(output));

    model::Document document;
    QString error;
    if (!into.isEmpty() && !loadOrReport(document, into, in.err()))
        return ExitCode::BadInput;
    MeshImportOutcome outcome;
    if (!importMeshPart(document, request, &outcome, &error))
        return in.fail(ExitCode::BadInput, error);
    if (!document.save(output, &error))
        return in.fail(ExitCode::Failed, QStringLiteral("cannot save '%1': %2")
                                             .arg(output, error.section(QLatin1Char('\n'), 0, 0)));
    for (const QString& warning : outcome.warnings)
        in.warn(warning);
    const model::Hoop* hoop = document.hoop(outcome.hoop);
    in.out() << "imported " << QFileInfo(request.path).fileName() << " as '"
             << (hoop ? hoop->name : QString()) << "': " << outcome.triangles << " triangles, "
             << QString::number(outcome.volumeMm3 / 1000.0, 'f', 2) << " cm³, "
             << QString::number(outcome.massG, 'f', 1) << " g; wrote " << output << " ("
             << document.hoops().size() << " parts)\n";
    return ExitCode::Ok;
}

} // namespace app::cli
