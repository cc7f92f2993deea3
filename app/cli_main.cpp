// stringsculpt-cli, the headless tool. Its commands live in the CLI libraries (app/cli/); see
// app/cli/CliMain.cpp.
#include "app/CliMain.h"

int main(int argc, char** argv) {
    return app::runCli(argc, argv);
}
