// The target checks and the final rename every writer shares (see ExportTarget.h).
#include "ExportTarget.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <filesystem>
#include <system_error>

namespace interchange::detail {

QString targetProblem(const QString& path) {
    const QFileInfo target(path);
    const QDir folder = target.absoluteDir();
    if (!folder.exists())
        return QStringLiteral("cannot write '%1': folder '%2' does not exist")
            .arg(path, folder.path());
    if (target.exists() && target.isDir())
        return QStringLiteral("cannot write '%1': it is a folder").arg(path);
    return {};
}

QString moveIntoPlace(const QString& staged, const QString& target) {
    std::error_code ec;
    std::filesystem::rename(QFile::encodeName(staged).toStdString(),
                            QFile::encodeName(target).toStdString(), ec);
    if (ec)
        return QStringLiteral("cannot write '%1': %2")
            .arg(target, QString::fromLocal8Bit(ec.message().c_str()));
    return {};
}

} // namespace interchange::detail
