// ViewsCommandSpecs: the option tables of `render` and `buildsheet`, the two commands that need
// VTK to run (stringsculpt_cli_views), kept here in the VTK-free stringsculpt_cli so that the
// libFuzzer build (no VTK) parses their command lines too (tests/fuzz/fuzz_cli.cpp). Their run()
// stays in RenderCommand.cpp and BuildSheetCli.cpp.
#pragma once

#include "Command.h"

namespace app::cli {

/// The largest image side `render` accepts (views::kMaxOffscreenSide; RenderCommand.cpp checks
/// that they agree).
constexpr int kRenderMaxSide = 8192;

const CommandSpec& renderCommandSpec();
const CommandSpec& buildSheetCommandSpec();

} // namespace app::cli
