// ExportTarget: what every writer of interchange/ does around its file (Assimp's formats in
// Export.cpp, STEP, 3MF): check the target path, stage the file in a temporary folder beside
// it, and rename it into place at the end — so a failed or cancelled export never leaves half a
// file under the target's name. Private to interchange/.
#pragma once

#include <QString>

namespace interchange::detail {

/// "" when `path` can be written (its folder exists and it is not a folder itself); else the
/// one-line reason, naming the path.
QString targetProblem(const QString& path);

/// Renames `staged` to `target` (same file system: the staging folder is beside it); "" or the
/// one-line reason, naming `target`.
QString moveIntoPlace(const QString& staged, const QString& target);

} // namespace interchange::detail
