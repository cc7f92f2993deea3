// SuggestCli: the `suggest` subcommand of stringsculpt-cli — "make it hang" by changing hooks only.
//   suggest FILE --out FIXED.sculpt [--json] [--max-new-hooks K]
// Moves, re-ties and re-lengthens hooks and adds up to K new ones (default 3;
// physics/SuggestHooks.h) so that every part hangs exactly as drawn and the static verdict is
// stable; parts and strings are never changed. Exit 0: FIXED.sculpt written (also when the design
// already held: an unchanged copy); 1: hooks cannot do it — the cause and the change that would are
// printed and nothing is written; 2: usage, or a missing or invalid file (one line on stderr).
#pragma once

#include "Command.h"

namespace app::cli {

class SuggestCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The command run as the dispatcher runs it (parse, --help, run); the physics tests call this.
int runSuggestCommand(const QStringList& args, QTextStream& out, QTextStream& err);
