// The program's name and version, shared by the GUI, the CLI and the About box.
#pragma once

#include <QString>

namespace app {

inline QString applicationName() {
    return QStringLiteral("StringSculpt");
}
inline QString applicationVersion() {
    return QStringLiteral(STRINGSCULPT_VERSION);
}

} // namespace app
