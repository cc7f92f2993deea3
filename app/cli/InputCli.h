// InputCli: the `natnet-sim` and `natnet-listen` subcommands of stringsculpt-cli. A thin layer over
// input::NatNetSimulator and input::NatNetClient (the work lives in input/); each command declares
// its options once in its table (spec(), see Command.h): add an option there and read it in run().
//   natnet-sim [--port P] [--rate HZ] [--version X.Y] [--script FILE] [--duration S]
//              [--multicast] [--group GROUP[:PORT]]
//   natnet-listen --server ADDR [--port P] [--frames N] [--timeout S] [--json]
//                 [--mode auto|multicast|unicast] [--interface ADDR] [--group GROUP[:PORT]]
// Exit status: 0 ok, 1 the work failed (cannot bind, no server answered, too few frames), 2 usage.
#pragma once

#include "Command.h"

namespace app::cli {

class NatnetSimCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

class NatnetListenCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The commands run as the dispatcher runs them (parse, --help, run); the input tests call these.
int runNatnetSimCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runNatnetListenCommand(const QStringList& args, QTextStream& out, QTextStream& err);
