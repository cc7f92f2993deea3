// ImportCli: `stringsculpt-cli import MESH --out FILE.sculpt [--into FILE.sculpt] [--units
// mm|cm|m|in]
// [--scale S] [--name NAME] [--colour #RRGGBB] [--density G/CM3] [--at X,Y,Z] [--keep-position]`
// adds a mesh file to a sculpture (or to a new one) as a rigid mesh part and saves it.
// Exit 0 done, 1 the save failed, 2 bad input (unreadable or open mesh, bad options).
#pragma once

#include <QStringList>
#include <QTextStream>

namespace app::cli {
int runImportCommand(const QStringList& args, QTextStream& out, QTextStream& err);
}
