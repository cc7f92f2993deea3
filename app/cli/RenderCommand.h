// `stringsculpt-cli render [FILE] --out PNG [--size WxH] [--view iso|front|top|side]`.
#pragma once

#include <QStringList>
#include <QTextStream>

namespace app::cli {

int runRenderCommand(const QStringList& args, QTextStream& out, QTextStream& err);

} // namespace app::cli
