// BuildSheetCli: argument handling of `stringsculpt-cli buildsheet` (see BuildSheetCli.h).
#include "BuildSheetCli.h"

#include "ViewsCommandSpecs.h"

#include "BuildSheetWriter.h"

#include <model/Document.h>

#include <QFileInfo>

#include <cmath>

namespace app::cli {

const CommandSpec& BuildSheetCommand::spec() const {
    return buildSheetCommandSpec();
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
