// BuildSheetCli: argument handling of `stringsculpt-cli buildsheet` (see BuildSheetCli.h).
#include "BuildSheetCli.h"

#include "BuildSheetWriter.h"

#include <model/Document.h>

#include <QFileInfo>

#include <cmath>

namespace app::cli {

const CommandSpec& BuildSheetCommand::spec() const {
    static const CommandSpec spec{
        .name = "buildsheet",
        .summary = "the build sheet for fabrication: holes, cut lengths, threading order (CSV), "
                   "1:1 drilling templates (SVG, PDF, DXF), summary.pdf",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "DIR",
                 .help = "the folder to write (created if missing)",
                 .required = true},
                {.names = {"knot-allowance"},
                 .valueName = "MM",
                 .help = "added to every cut length for the knots, 0..10000"},
                {.names = {"with-physics"},
                 .help = "stretch-correct the cut lengths by the strings' static tensions"},
                {.names = {"no-views"}, .help = "summary.pdf without the rendered views"},
                {.names = {"dxf"},
                 .help = "also each drilling template as DXF (AutoCAD 2000, mm; layers OUTLINE, "
                         "HOLES, CENTRELINE, MARKINGS, LABELS) for laser cutters and CNC"},
                {.names = {"hole-diameter"},
                 .valueName = "MM",
                 .help = "drill every hole this size, 0.1..100 (default: per sector, the thickest "
                         "string through it + 0.5 mm)"},
            },
        .details = {"See docs/BUILD_SHEETS.md. The summary's views need an X display; without one "
                    "the rest is",
                    "written and a warning printed."},
        .exitStatus = "0 written, 1 the work failed, 2 bad input or usage (also an --out that "
                      "cannot be written)",
        .needsGuiApplication = true,
    };
    return spec;
}

ExitCode BuildSheetCommand::run(const Invocation& in) const {
    const QString& file = in.positional();
    const QString folder = in.value("out");
    BuildSheetWriteOptions options;
    options.withPhysics = in.isSet("with-physics");
    options.renderViews = !in.isSet("no-views");
    if (!in.quantity(QStringLiteral("knot-allowance"), 0.0, 10000.0,
                     QStringLiteral("a length in mm"), &options.knotAllowanceMm))
        return ExitCode::Usage;
    options.dxf = in.isSet("dxf");
    if (!in.quantity(QStringLiteral("hole-diameter"), 0.1, 100.0,
                     QStringLiteral("a diameter in mm"), &options.holeDiameterMm))
        return ExitCode::Usage;
    model::Document document;
    if (!loadOrReport(document, file, in.err()))
        return ExitCode::BadInput;
    const QFileInfo info(file);
    options.sourceName = info.fileName();
    BuildSheetWriteResult result;
    if (!writeBuildSheet(document, folder, options, &result))
        return in.fail(result.inputError ? ExitCode::BadInput : ExitCode::Failed, result.error);
    for (const QString& w : result.warnings)
        in.warn(w);
    in.out() << "wrote " << result.files.size() << " files to " << folder << " ("
             << result.sheet.hoops.size() << " hoops, " << result.holes << " holes, "
             << result.strings << " strings, knot allowance "
             << QString::number(result.sheet.knotAllowanceMm, 'f', 1) << " mm"
             << (result.sheet.withTensions ? ", stretch-corrected" : "") << ")\n";
    return ExitCode::Ok;
}

} // namespace app::cli
