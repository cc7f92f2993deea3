// TensegrityCli: the prestress subcommands of stringsculpt-cli.
//   formfind FILE --out OUT.sculpt [--json]   moves the parts to the nearest pose where the
//   strings'
//       prestress is in equilibrium with every string taut (physics/FormFinding.h); exit 0 found,
//       1 no such form nearby (nothing written), 2 bad input.
//   tensegrity --struts N [--radius MM] [--height MM] [--strut-diameter MM] [--pretension N]
//       [--standing|--hanging] [--twist DEG] [--no-form-find] --out FILE   a Kenner/Snelson prism,
//       form-found (TensegrityTemplate.h) unless --no-form-find leaves it at --twist (teaching).
#pragma once

#include <QStringList>
#include <QTextStream>

int runFormFindCommand(const QStringList& args, QTextStream& out, QTextStream& err);
int runTensegrityCommand(const QStringList& args, QTextStream& out, QTextStream& err);
