// BuildSheetCli: argument handling of `stringsculpt-cli buildsheet` (see BuildSheetCli.h).
#include "BuildSheetCli.h"

#include "BuildSheetWriter.h"

#include <model/Document.h>

#include <QFileInfo>

#include <cmath>

namespace app::cli {

int runBuildSheetCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    auto usage = [&err](const QString& message) {
        err << "stringsculpt-cli buildsheet: " << message << "\n";
        return 2;
    };
    QString file;
    QString folder;
    BuildSheetWriteOptions options;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (arg == QLatin1String("--out")) {
            if (i + 1 >= args.size())
                return usage(QStringLiteral("--out needs a folder"));
            folder = args[++i];
        } else if (arg == QLatin1String("--knot-allowance")) {
            if (i + 1 >= args.size())
                return usage(QStringLiteral("--knot-allowance needs a length in mm"));
            bool ok = false;
            const double v = args[++i].toDouble(&ok);
            if (!ok || !std::isfinite(v) || v < 0.0 || v > 10000.0)
                return usage(
                    QStringLiteral("--knot-allowance '%1' is not a length in mm (0..10000)")
                        .arg(args[i]));
            options.knotAllowanceMm = v;
        } else if (arg == QLatin1String("--with-physics")) {
            options.withPhysics = true;
        } else if (arg == QLatin1String("--no-views")) {
            options.renderViews = false;
        } else if (arg.startsWith(QLatin1String("--"))) {
            return usage(QStringLiteral("unknown option '%1'").arg(arg));
        } else if (file.isEmpty()) {
            file = arg;
        } else {
            return usage(QStringLiteral("only one FILE at a time"));
        }
    }
    if (file.isEmpty())
        return usage(
            QStringLiteral("a FILE is required: buildsheet FILE --out DIR [--knot-allowance MM] "
                           "[--with-physics] [--no-views]"));
    if (folder.isEmpty())
        return usage(QStringLiteral("--out DIR is required"));
    const QFileInfo info(file);
    if (!info.exists())
        return usage(QStringLiteral("cannot open '%1': no such file").arg(file));
    if (!info.isReadable() || info.isDir())
        return usage(QStringLiteral("cannot open '%1': not a readable file").arg(file));
    model::Document document;
    QString problems;
    if (!document.load(file, &problems)) {
        const QStringList lines = problems.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        return usage(QStringLiteral("cannot open '%1': %2%3")
                         .arg(file, lines.value(0),
                              lines.size() > 1
                                  ? QStringLiteral(" (and %1 more; see stringsculpt-cli validate)")
                                        .arg(lines.size() - 1)
                                  : QString()));
    }
    options.sourceName = info.fileName();
    BuildSheetWriteResult result;
    if (!writeBuildSheet(document, folder, options, &result)) {
        err << "stringsculpt-cli buildsheet: " << result.error << "\n";
        return result.inputError ? 2 : 1;
    }
    for (const QString& w : result.warnings)
        err << "stringsculpt-cli buildsheet: warning: " << w << "\n";
    out << "wrote " << result.files.size() << " files to " << folder << " ("
        << result.sheet.hoops.size() << " hoops, " << result.holes << " holes, " << result.strings
        << " strings, knot allowance " << QString::number(result.sheet.knotAllowanceMm, 'f', 1)
        << " mm" << (result.sheet.withTensions ? ", stretch-corrected" : "") << ")\n";
    return 0;
}

} // namespace app::cli
