// The StringSculpt editor. All of it lives in the app library; see app/src/GuiMain.cpp.
#include "app/GuiMain.h"

int main(int argc, char** argv) {
    return app::runGui(argc, argv);
}
