// InputCli: the `natnet-sim` and `natnet-listen` subcommands of stringsculpt-cli, as functions the
// CLI's dispatcher calls with the arguments that follow the subcommand name. A thin parser and
// formatter over input::NatNetSimulator and input::NatNetClient (the work lives in input/).
//   natnet-sim [--port P] [--rate HZ] [--version X.Y] [--script FILE] [--duration S]
//   natnet-listen --server ADDR [--port P] [--frames N] [--timeout S] [--json]
// Exit status: 0 ok, 1 the work failed (cannot bind, no server answered, too few frames), 2 usage.
#pragma once

#include <QStringList>
#include <QTextStream>

int runNatnetSimCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runNatnetListenCommand(const QStringList& args, QTextStream& out, QTextStream& err);
