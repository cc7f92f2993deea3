// BuildSheetCli: `stringsculpt-cli buildsheet FILE --out DIR [--knot-allowance MM] [--with-physics]
// [--no-views]` — writes the build sheet (CSV lists, 1:1 drilling templates as SVG and PDF,
// summary.pdf) into DIR (see docs/BUILD_SHEETS.md). Exit 0 written, 1 the work failed, 2 bad input
// or usage (also an out folder that cannot be written); every error one line on stderr. Needs a
// QGuiApplication (runCli makes one for this command); the summary's views need an X display.
#pragma once

#include <QStringList>
#include <QTextStream>

namespace app::cli {

int runBuildSheetCommand(const QStringList& args, QTextStream& out, QTextStream& err);

} // namespace app::cli
