// BuildSheetCli: `stringsculpt-cli buildsheet FILE --out DIR [--knot-allowance MM] [--with-physics]
// [--no-views] [--dxf] [--hole-diameter MM]` — writes the build sheet (CSV lists, 1:1 drilling
// templates as SVG and PDF, and DXF with --dxf, summary.pdf) into DIR (see docs/BUILD_SHEETS.md).
// Exit 0 written, 1 the work failed, 2 bad input or usage (also an out folder that cannot be
// written); every error one line on stderr. Needs a QGuiApplication (needsGuiApplication: the
// dispatcher makes one); the summary's views need an X display. It lives in the CLI's views library
// (stringsculpt_cli_views), beside BuildSheetWriter.
#pragma once

#include "Command.h"

namespace app::cli {

class BuildSheetCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli
