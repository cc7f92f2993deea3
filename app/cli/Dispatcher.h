// Dispatcher: `stringsculpt-cli <command> [arguments]` over a list of Command objects: the overall
// help (generated from each command's table), `help NAME`, --version, and the application object
// (a QCoreApplication, or a QGuiApplication for a command that paints). Headless: the list decides
// which commands exist (app/cli/AllCommands.h gives the executable's).
#pragma once

#include "Command.h"

#include <vector>

namespace app::cli {

/// `stringsculpt-cli --help`: usage, every command's synopsis and summary, the exit status.
QString overallHelp(const std::vector<const Command*>& commands);

/// Runs the command line: makes the application object, dispatches, returns the exit status.
int dispatch(int argc, char** argv, const std::vector<const Command*>& commands);

} // namespace app::cli
