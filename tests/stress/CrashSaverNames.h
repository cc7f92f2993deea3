// CrashSaverNames: what crash_saver and tst_stress_crash_consistency agree on — the application
// name (which names the recovery folder), the size of the document and the reference files.
#pragma once

#include <QString>

namespace crashsaver {

inline const QString kApplicationName = QStringLiteral("StringSculptCrashTest");
/// The large document: this many freehand loops of this many points each (about 3 MB).
inline constexpr int kLoops = 12;
inline constexpr int kLoopPoints = 1500;

inline QString refPath(const QString& folder, int version) {
    return QStringLiteral("%1/ref-%2.sculpt").arg(folder).arg(version);
}

} // namespace crashsaver
