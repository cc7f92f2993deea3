// InterchangeCli: the `export` and `meshinfo` subcommands of stringsculpt-cli (interchange
// library).
//   export FILE --out PATH [--format F] [--strings tubes|lines|none] [--scale S]
//       -> writes the sculpture as a mesh file; exit 0, 1 when writing fails, 2 on bad input
//   meshinfo FILE [--units mm|cm|m|in]
//       -> triangles, closed yes/no, bounds and volume of a mesh file; exit 0, or 2 when unreadable
#pragma once

#include "Command.h"

namespace app::cli {

class ExportCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

class MeshInfoCommand final : public Command {
public:
    const CommandSpec& spec() const override;
    ExitCode run(const Invocation& in) const override;
};

} // namespace app::cli

/// The commands run as the dispatcher runs them (parse, --help, run).
int runExportCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runMeshInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err);
