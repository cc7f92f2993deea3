// PatternCli: `stringsculpt-cli pattern` (options: the table in PatternCli.cpp, or
// `stringsculpt-cli help pattern`; docs/CLI.md, docs/PATTERNS.md).
//   pattern FILE --stringing ID --formula TEXT | --pairs LIST | --name NAME [--param K=V,…]
//       --out OUT: sets one stringing's pattern (a formula, drawn pairs, a built-in or a library
//       pattern) and writes the document to OUT; a bad formula is shown with a caret under the
//       place, exit 2, nothing written.
//   pattern --list: the built-in patterns with their parameters and formulas, then the library.
//   --save-as NAME saves the given pattern in the library (with or without FILE).
#pragma once

#include "Command.h"

namespace app::cli {

class PatternCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The command run as the dispatcher runs it (parse, --help, run).
int runPatternCommand(const QStringList& args, QTextStream& out, QTextStream& err);
