// AllCommands: every subcommand of the stringsculpt-cli executable, in the order its --help lists
// them. Part of the CLI's views library (render and buildsheet need VTK and Qt Widgets through
// views/); the other commands come from the headless stringsculpt_cli.
#pragma once

#include "Command.h"

#include <vector>

namespace app::cli {

const std::vector<const Command*>& allCommands();

} // namespace app::cli
