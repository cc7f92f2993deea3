// stringsculpt-cli, the headless tool. All of it lives in the app library; see app/cli/CliMain.cpp.
#include "app/CliMain.h"

int main(int argc, char** argv) {
    return app::runCli(argc, argv);
}
