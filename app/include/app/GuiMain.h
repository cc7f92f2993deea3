// Entry of the editor: `stringsculpt [FILE] [--screenshot PNG]`.
#pragma once

namespace app {

/// Creates the QApplication, the main window, handles the command line; returns the exit code.
int runGui(int argc, char** argv);

} // namespace app
