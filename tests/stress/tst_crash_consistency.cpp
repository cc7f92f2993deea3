// Crash consistency (issue #20): a child process (crash_saver) saves and autosaves a large
// document in a loop through the editor's own File code while this test kills it with SIGKILL at
// random moments — 20 times, 200 with STRINGSCULPT_STRESS=1 (./scripts/stress). After every kill:
// - work.sculpt is, byte for byte, either the last version saved or the one being saved (or, when
//   no save had finished yet, absent or that one), and reads back; work.sculpt.bak reads back;
// - the recovery file is likewise the last autosaved version or the one being autosaved (absent
//   once a save has made the document clean), and the next start offers it
//   (DocumentFiles::leftoverRecoveryFiles) and restores it as unsaved changes to work.sculpt.
// STRINGSCULPT_CRASH_SEED=N repeats a run's kill moments (the seed is printed).
#include "CrashSaverNames.h"

#include "src/DocumentFiles.h"

#include <model/Document.h>
#include <model/SculptFile.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QThread>
#include <QUndoStack>
#include <QWidget>
#include <QtTest>

#include <map>
#include <set>

namespace {

constexpr int kAbsent = 0; // "version 0": the file does not exist

QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// What may be on disk for one file, from the child's log: the version it holds for sure, and
/// the one being written when the child was killed (-1: none).
struct Expectation {
    int settled = kAbsent;
    int writing = -1;
    std::set<int> allowed() const {
        std::set<int> s{settled};
        if (writing >= 0)
            s.insert(writing);
        return s;
    }
};

/// The child's log, read back into what each file may hold.
struct Log {
    qint64 pid = 0;
    int lastRef = 0;
    Expectation work, recovery;
    std::map<int, QString> originOf; ///< recovery version -> the file it belongs to
    QString phase = QStringLiteral("starting");
    QString error;
};

Log parseLog(const QByteArray& output, const QString& workPath) {
    Log log;
    bool saved = false;
    for (const QByteArray& raw : output.split('\n')) {
        const QList<QByteArray> parts = raw.trimmed().split(' ');
        if (parts.size() < 2)
            continue;
        const QByteArray what = parts[0];
        const int n = parts[1].toInt();
        if (what == "error") {
            log.error = QString::fromUtf8(raw);
        } else if (what == "pid") {
            log.pid = parts[1].toLongLong();
            log.phase = QStringLiteral("editing");
        } else if (what == "ref") {
            log.lastRef = n;
            log.phase = QStringLiteral("editing");
        } else if (what == "autosave") {
            log.recovery.writing = n;
            log.originOf[n] = saved ? workPath : QString();
            log.phase = QStringLiteral("autosaving");
        } else if (what == "autosaved") {
            log.recovery = {n, -1};
            log.phase = QStringLiteral("editing");
        } else if (what == "save") {
            log.work.writing = n;
            log.recovery.writing = kAbsent; // a clean document removes the recovery file
            log.phase = QStringLiteral("saving");
        } else if (what == "saved") {
            log.work = {n, -1};
            log.recovery = {kAbsent, -1};
            saved = true;
            log.phase = QStringLiteral("editing");
        }
    }
    return log;
}

} // namespace

class TestCrashConsistency : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        // This process is "the next start": it looks for recovery files where the child leaves
        // them, in a data folder of its own (no other test's recovery files, nor the user's).
        qputenv("XDG_DATA_HOME", dir_.filePath(QStringLiteral("data")).toLocal8Bit());
        qputenv("XDG_CONFIG_HOME", dir_.filePath(QStringLiteral("config")).toLocal8Bit());
        QCoreApplication::setOrganizationName(crashsaver::kApplicationName);
        QCoreApplication::setApplicationName(crashsaver::kApplicationName);
        child_ = QCoreApplication::applicationDirPath() + QStringLiteral("/crash_saver");
        runtimeDir_ = dir_.filePath(QStringLiteral("runtime"));
        QVERIFY(QDir().mkpath(runtimeDir_));
        QFile::setPermissions(runtimeDir_, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                               QFileDevice::ExeOwner);
        QVERIFY2(QFileInfo::exists(child_), qPrintable(child_));
    }

    void killedAtRandomMomentsLosesNothing_data() {
        stress_ = qEnvironmentVariableIntValue("STRINGSCULPT_STRESS") != 0;
        const int kills = stress_ ? 200 : 20;
        seed_ = qEnvironmentVariableIsSet("STRINGSCULPT_CRASH_SEED")
                    ? quint32(qEnvironmentVariableIntValue("STRINGSCULPT_CRASH_SEED"))
                    : QRandomGenerator::global()->generate();
        random_.seed(seed_);
        qInfo("crash_seed=%u kills=%d", seed_, kills);
        QTest::addColumn<int>("round");
        for (int round = 0; round < kills; ++round)
            QTest::addRow("kill %d", round + 1) << round;
    }

    void killedAtRandomMomentsLosesNothing() {
        QFETCH(int, round);
        const QString folder = dir_.filePath(QStringLiteral("round-%1").arg(round));
        QVERIFY(QDir().mkpath(folder));
        const QString workPath =
            QFileInfo(folder + QStringLiteral("/work.sculpt")).absoluteFilePath();

        QProcess child;
        child.setProcessEnvironment(childEnvironment());
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(child_, {folder});
        QVERIFY2(child.waitForStarted(10000), qPrintable(child.errorString()));
        // Ready once the first version exists; then let it run 0 to ~6 of its save cycles.
        QByteArray output;
        QElapsedTimer ready;
        ready.start();
        while (!output.contains("ref 1\n") && ready.elapsed() < 60000 &&
               child.state() == QProcess::Running)
            if (child.waitForReadyRead(100))
                output += child.readAllStandardOutput();
        QVERIFY2(output.contains("ref 1\n"), output.constData());
        QThread::msleep(random_.bounded(1, 1500));
        child.kill(); // SIGKILL
        QVERIFY(child.waitForFinished(10000));
        output += child.readAllStandardOutput();
        const Log log = parseLog(output, workPath);
        QVERIFY2(log.error.isEmpty(), qPrintable(log.error));
        QVERIFY(log.pid > 0);
        ++phases_[log.phase];
        maxVersion_ = std::max(maxVersion_, log.lastRef);

        const QString context =
            QStringLiteral("kill %1 (seed %2), while %3").arg(round + 1).arg(seed_).arg(log.phase);
        // The saved file: old or new, whole, and it reads back.
        if (checkFile(workPath, log.work, folder, context + QStringLiteral(": work.sculpt")) < 0)
            return;
        if (QFileInfo::exists(workPath + QStringLiteral(".bak"))) {
            model::Document bak;
            QString problems;
            QVERIFY2(bak.load(workPath + QStringLiteral(".bak"), &problems),
                     qPrintable(context + QStringLiteral(": .bak: ") + problems));
        }
        bytes_ = std::max<qint64>(bytes_, QFileInfo(workPath).size());

        // The recovery file: old or new, whole; the next start offers it and restores it.
        const QString recovery =
            QFileInfo(recoveryFolder() + QStringLiteral("/session-%1.sculpt").arg(log.pid))
                .absoluteFilePath();
        const int version =
            checkFile(recovery, log.recovery, folder, context + QStringLiteral(": recovery file"));
        if (version < 0)
            return; // checkFile failed
        QCOMPARE(app::DocumentFiles::leftoverRecoveryFiles().contains(recovery),
                 version != kAbsent);
        if (version != kAbsent) {
            model::Document next;
            QWidget window;
            app::DocumentFiles files(next, &window);
            QString error;
            QVERIFY2(files.restoreRecovery(recovery, &error),
                     qPrintable(context + QStringLiteral(": ") + error));
            QCOMPARE(model::SculptFile::write(next.data()),
                     contents(crashsaver::refPath(folder, version)));
            QVERIFY(!next.undoStack().isClean()); // unsaved changes
            QVERIFY2(files.currentPath() == log.originOf.at(version),
                     qPrintable(context + QStringLiteral(": restored as changes to '%1', not '%2'")
                                              .arg(files.currentPath(), log.originOf.at(version))));
            ++restored_;
        }
        for (const QString& f : app::DocumentFiles::leftoverRecoveryFiles()) {
            QFile::remove(f);
            QFile::remove(f + QStringLiteral(".origin"));
        }
        QDir(folder).removeRecursively();
    }

    /// Where the kills landed. With STRINGSCULPT_STRESS=1 (200 random moments) some must have hit
    /// a save and some an autosave, or the test proved little.
    void killsLandedDuringWrites() {
        qInfo("killed_while_saving=%d killed_while_autosaving=%d killed_while_editing=%d "
              "recoveries_restored=%d versions_max=%d file_bytes=%lld",
              phases_[QStringLiteral("saving")], phases_[QStringLiteral("autosaving")],
              phases_[QStringLiteral("editing")], restored_, maxVersion_, bytes_);
        if (stress_) {
            QVERIFY(phases_[QStringLiteral("saving")] > 0);
            QVERIFY(phases_[QStringLiteral("autosaving")] > 0);
        }
    }

private:
    QProcessEnvironment childEnvironment() const {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_DATA_HOME"), dir_.filePath(QStringLiteral("data")));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir_.filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtimeDir_);
        return env;
    }

    QString recoveryFolder() const {
        return dir_.filePath(
            QStringLiteral("data/%1/%1/recovery").arg(crashsaver::kApplicationName));
    }

    /// Checks that `path` holds one of the allowed versions byte for byte (absent counts as
    /// version 0) and reads back; returns that version, -1 after a failed check.
    int checkFile(const QString& path, const Expectation& expected, const QString& folder,
                  const QString& context) {
        const std::set<int> allowed = expected.allowed();
        if (!QFileInfo::exists(path)) {
            if (!allowed.count(kAbsent))
                QTest::qFail(qPrintable(context + QStringLiteral(" is missing")), __FILE__,
                             __LINE__);
            return allowed.count(kAbsent) ? kAbsent : -1;
        }
        const QByteArray bytes = contents(path);
        for (int v : allowed)
            if (v != kAbsent && bytes == contents(crashsaver::refPath(folder, v))) {
                model::Document d;
                QString problems;
                if (!d.load(path, &problems)) {
                    QTest::qFail(
                        qPrintable(context + QStringLiteral(" does not read back: ") + problems),
                        __FILE__, __LINE__);
                    return -1;
                }
                return v;
            }
        QStringList names;
        for (int v : allowed)
            names << QString::number(v);
        QTest::qFail(qPrintable(context + QStringLiteral(" (%1 bytes) is none of the versions %2")
                                              .arg(bytes.size())
                                              .arg(names.join(QStringLiteral(", ")))),
                     __FILE__, __LINE__);
        return -1;
    }

    QTemporaryDir dir_;
    QString child_;
    bool stress_ = false;
    quint32 seed_ = 0;
    QRandomGenerator random_;
    std::map<QString, int> phases_; // where the kills landed
    int restored_ = 0, maxVersion_ = 0;
    qint64 bytes_ = 0;
    QString runtimeDir_; // the child's XDG_RUNTIME_DIR (0700, as Qt wants it)
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    TestCrashConsistency test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_crash_consistency.moc"
