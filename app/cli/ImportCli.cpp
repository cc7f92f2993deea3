// `stringsculpt-cli import` (see ImportCli.h).
#include "ImportCli.h"

#include "MeshImport.h"
#include "model/Document.h"

#include <QColor>
#include <QFileInfo>

#include <cmath>

namespace app::cli {

int runImportCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    auto usage = [&err](const QString& message) {
        err << "stringsculpt-cli import: " << message << "\n";
        return 2;
    };
    MeshImportRequest request;
    QString into;
    QString output;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        QString value;
        auto take = [&](const char*) {
            if (i + 1 >= args.size())
                return false;
            value = args[++i];
            return true;
        };
        auto number = [&](double* target, double low, double high) {
            bool ok = false;
            const double v = value.toDouble(&ok);
            if (!ok || !std::isfinite(v) || v <= low || v > high)
                return false;
            *target = v;
            return true;
        };
        if (arg == QLatin1String("--out")) {
            if (!take("file"))
                return usage(QStringLiteral("--out needs a .sculpt path"));
            output = value;
        } else if (arg == QLatin1String("--into")) {
            if (!take("file"))
                return usage(QStringLiteral("--into needs the .sculpt file to add the part to"));
            into = value;
        } else if (arg == QLatin1String("--units")) {
            if (!take("unit"))
                return usage(QStringLiteral("--units takes mm, cm, m or in"));
            const auto unit = interchange::lengthUnitFromName(value);
            if (!unit)
                return usage(QStringLiteral("--units takes mm, cm, m or in, not '%1'").arg(value));
            request.read.units = *unit;
            request.part.sourceUnits = value;
        } else if (arg == QLatin1String("--scale")) {
            if (!take("factor") || !number(&request.read.scale, 0.0, 1e6))
                return usage(
                    QStringLiteral("--scale needs a positive factor (millimetres per file unit)"));
        } else if (arg == QLatin1String("--name")) {
            if (!take("name") || value.trimmed().isEmpty())
                return usage(QStringLiteral("--name needs a name"));
            request.part.name = value.trimmed();
        } else if (arg == QLatin1String("--colour") || arg == QLatin1String("--color")) {
            if (!take("colour") || !QColor::isValidColorName(value))
                return usage(QStringLiteral("%1 needs a colour such as #8a9bb0").arg(arg));
            request.part.colour = QColor::fromString(value);
        } else if (arg == QLatin1String("--density")) {
            if (!take("density") || !number(&request.part.densityGPerCm3, 0.0, 100.0))
                return usage(QStringLiteral("--density needs g/cm³ above 0 and at most 100"));
        } else if (arg == QLatin1String("--at")) {
            if (!take("point"))
                return usage(QStringLiteral("--at needs X,Y,Z in mm"));
            const QStringList parts = value.split(QLatin1Char(','));
            model::Vec3 p;
            bool ok = parts.size() == 3;
            for (int k = 0; ok && k < 3; ++k) {
                p[k] = parts[k].trimmed().toDouble(&ok);
                ok = ok && std::isfinite(p[k]) && std::abs(p[k]) < 1e7;
            }
            if (!ok)
                return usage(QStringLiteral("--at needs X,Y,Z in mm, e.g. 0,0,500"));
            request.part.position = p;
        } else if (arg == QLatin1String("--keep-position")) {
            request.part.centre = false;
        } else if (arg.startsWith(QLatin1String("--"))) {
            return usage(QStringLiteral("unknown option '%1'").arg(arg));
        } else if (request.path.isEmpty()) {
            request.path = arg;
        } else {
            return usage(QStringLiteral("only one mesh file can be imported at a time"));
        }
    }
    if (request.path.isEmpty())
        return usage(QStringLiteral("give the mesh file to import"));
    if (output.isEmpty())
        return usage(QStringLiteral("--out FILE.sculpt is required"));
    if (!output.endsWith(QLatin1String(".sculpt"), Qt::CaseInsensitive))
        return usage(QStringLiteral("--out '%1' must end in .sculpt").arg(output));

    model::Document document;
    QString error;
    if (!into.isEmpty() && !document.load(into, &error))
        return usage(QStringLiteral("cannot open '%1': %2")
                         .arg(into, error.section(QLatin1Char('\n'), 0, 0)));
    MeshImportOutcome outcome;
    if (!importMeshPart(document, request, &outcome, &error))
        return usage(error);
    if (!document.save(output, &error)) {
        err << "stringsculpt-cli import: cannot save '" << output
            << "': " << error.section(QLatin1Char('\n'), 0, 0) << "\n";
        return 1;
    }
    for (const QString& warning : outcome.warnings)
        err << "stringsculpt-cli import: warning: " << warning << "\n";
    const model::Hoop* hoop = document.hoop(outcome.hoop);
    out << "imported " << QFileInfo(request.path).fileName() << " as '"
        << (hoop ? hoop->name : QString()) << "': " << outcome.triangles << " triangles, "
        << QString::number(outcome.volumeMm3 / 1000.0, 'f', 2) << " cm³, "
        << QString::number(outcome.massG, 'f', 1) << " g; wrote " << output << " ("
        << document.hoops().size() << " parts)\n";
    return 0;
}

} // namespace app::cli
