// CheckCli: the `check` subcommand of stringsculpt-cli — does the sculpture hold its shape?
//   check FILE [--json] [--simulate SECONDS]
// Without --simulate the verdict is the static analysis (can it hang as drawn, elastic sag,
// stability, breaking loads); with it, the static analysis and a Bullet simulation settled for up
// to SECONDS must both pass. Exit 0 stable, 1 unstable, 2 error (usage, missing or invalid file:
// one line on stderr). The first line is "STABLE: <headline>" or "UNSTABLE: <headline>", then the
// three most important problems with their cause and suggested fix and the parts sorted by how far
// each is from holding (physics/Diagnosis.h), then the figures. An empty scene prints "Nothing to
// check: the scene is empty" and exits 0. QtCore only; the figures come from
// physics/DocumentPhysics.h.
#pragma once

#include "Command.h"

namespace app::cli {

class CheckCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The command run as the dispatcher runs it (parse, --help, run); the physics tests call this.
int runCheckCommand(const QStringList& args, QTextStream& out, QTextStream& err);
