// stringsculpt-cli: the table of subcommands (AllCommands.h), each an object in its own file with
// its own option table; the dispatcher (Dispatcher.h) does the rest.
#include "app/CliMain.h"

#include "AllCommands.h"
#include "BuildSheetCli.h"
#include "CheckCli.h"
#include "Dispatcher.h"
#include "ImportCli.h"
#include "InputCli.h"
#include "InterchangeCli.h"
#include "ModelCli.h"
#include "PatternCli.h"
#include "RenderCommand.h"
#include "SuggestCli.h"
#include "TensegrityCli.h"

namespace app {

namespace cli {

const std::vector<const Command*>& allCommands() {
    static const RenderCommand render;
    static const InfoCommand info;
    static const ValidateCommand validate;
    static const CheckCommand check;
    static const SuggestCommand suggest;
    static const FormFindCommand formfind;
    static const TensegrityCommand tensegrity;
    static const PatternCommand pattern;
    static const BuildSheetCommand buildsheet;
    static const ExportCommand exportCommand;
    static const ImportCommand import;
    static const MeshInfoCommand meshinfo;
    static const NatnetSimCommand natnetSim;
    static const NatnetListenCommand natnetListen;
    static const std::vector<const Command*> table = {
        &render,  &info,       &validate,      &check,  &suggest,  &formfind,  &tensegrity,
        &pattern, &buildsheet, &exportCommand, &import, &meshinfo, &natnetSim, &natnetListen,
    };
    return table;
}

} // namespace cli

int runCli(int argc, char** argv) {
    return cli::dispatch(argc, argv, cli::allCommands());
}

} // namespace app
