// RenderCommand: `stringsculpt-cli render [FILE] --out PNG …`, offscreen images of a sculpture (or
// of the empty scene) through views::renderToPng. Needs VTK and an X display: it lives in the CLI's
// views library (stringsculpt_cli_views), not the headless one. Options: the table in
// RenderCommand.cpp, or `stringsculpt-cli help render`.
#pragma once

#include "Command.h"

namespace app::cli {

class RenderCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli
