// Entry of the headless tool `stringsculpt-cli`: subcommands for rendering, inspecting and
// checking sculpture files. Exit codes: 0 success, 1 failure of the work, 2 bad input or usage.
#pragma once

namespace app {

int runCli(int argc, char** argv);

} // namespace app
