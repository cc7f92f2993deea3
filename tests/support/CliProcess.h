// CliProcess: runs the built stringsculpt-cli (STRINGSCULPT_BIN_DIR, set by ctest) as a user
// would, for the tests of its subcommands.
#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>

namespace clitest {

struct Result {
    int exitCode = -1; // -1: did not finish in time; -2: crashed
    QString out;
    QString err;
};

inline Result runCli(const QStringList& args, int timeoutMs = 240000) {
    QProcess process;
    process.start(
        qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt-cli"), args);
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        return {};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2,
            QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

} // namespace clitest
