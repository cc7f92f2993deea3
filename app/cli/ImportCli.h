// ImportCli: `stringsculpt-cli import MESH --out FILE.sculpt [--into FILE.sculpt] …` adds a mesh
// file to a sculpture (or to a new one) as a rigid mesh part and saves it (app/src/MeshImport.h
// does the work, shared with File → Import Mesh…). Options: the table in ImportCli.cpp, or
// `stringsculpt-cli help import`. Exit 0 done, 1 the save failed, 2 bad input (unreadable or open
// mesh, bad options).
#pragma once

#include "Command.h"

namespace app::cli {

class ImportCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli
