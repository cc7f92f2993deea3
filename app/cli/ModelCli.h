// ModelCli: the `info` and `validate` subcommands of stringsculpt-cli, as functions the CLI's
// dispatcher calls with the arguments that follow the subcommand name. QtCore only; the figures
// come from model::SculptSummary and the checks from model::SculptFile.
//   info FILE [--json]  -> counts, strings, total string length, bounds; exit 0, or 2 on error
//   validate FILE       -> exit 0 when valid, 2 with one error per line when not
#pragma once

#include <QStringList>
#include <QTextStream>

int runInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runValidateCommand(const QStringList& args, QTextStream& out, QTextStream& err);
