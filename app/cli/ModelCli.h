// ModelCli: the `info` and `validate` subcommands of stringsculpt-cli. QtCore only; the figures
// come from model::SculptSummary and the checks from model::SculptFile.
//   info FILE [--json]  -> counts, strings, total string length, bounds; exit 0, or 2 on error
//   validate FILE       -> exit 0 when valid, 2 with one error per line when not
#pragma once

#include "Command.h"

namespace app::cli {

class InfoCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

class ValidateCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The commands run as the dispatcher runs them (parse, --help, run); the model tests call these.
int runInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runValidateCommand(const QStringList& args, QTextStream& out, QTextStream& err);
