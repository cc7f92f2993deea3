// TensegrityCli: the prestress subcommands of stringsculpt-cli (options: the tables in
// TensegrityCli.cpp, or `stringsculpt-cli help formfind` / `help tensegrity`).
//   formfind FILE --out OUT.sculpt: moves the parts to the nearest pose where the strings'
//       prestress is in equilibrium with every string taut (physics/FormFinding.h); exit 0 found,
//       1 no such form nearby (nothing written), 2 bad input.
//   tensegrity … --out FILE: a Kenner/Snelson prism, form-found (TensegrityTemplate.h) unless
//       --no-form-find leaves it at --twist (teaching).
#pragma once

#include "Command.h"

namespace app::cli {

class FormFindCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

class TensegrityCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The commands run as the dispatcher runs them (parse, --help, run).
int runFormFindCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runTensegrityCommand(const QStringList& args, QTextStream& out, QTextStream& err);
