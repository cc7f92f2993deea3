// A save that fails leaves the previous file as it was, says why in one line, and keeps the
// document modified: the folder vanished, the disk is full (a 64 KiB tmpfs) and the file system is
// read-only (a tmpfs remounted read-only). The tests run as root, so permissions (chmod) would not
// make a save fail; mounting needs root too, and those cases are skipped, saying so, without it.
#include "Builders.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/SculptFile.h"
#include "model/commands/HoopCommands.h"
#include "src/DocumentFiles.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QDir>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

namespace {

QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Runs mount/umount; false with its output when it fails (not root, no tmpfs in a container).
bool run(const QStringList& args, QString* output = nullptr) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(args.front(), args.mid(1));
    const bool finished = p.waitForFinished(10000);
    if (output)
        *output = QString::fromLocal8Bit(p.readAll()).trimmed();
    return finished && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

/// A tiny tmpfs at `dir` for the life of the object.
class TinyTmpfs {
public:
    TinyTmpfs(const QString& dir, const QString& size) : dir_(dir) {
        QDir().mkpath(dir);
        mounted_ = run({QStringLiteral("mount"), QStringLiteral("-t"), QStringLiteral("tmpfs"),
                        QStringLiteral("-o"), QStringLiteral("size=") + size,
                        QStringLiteral("tmpfs"), dir},
                       &why_);
    }
    ~TinyTmpfs() {
        if (mounted_)
            run({QStringLiteral("umount"), QStringLiteral("-l"), dir_});
    }
    bool mounted() const { return mounted_; }
    QString why() const { return why_; }
    bool remountReadOnly(QString* why) {
        return run(
            {QStringLiteral("mount"), QStringLiteral("-o"), QStringLiteral("remount,ro"), dir_},
            why);
    }

private:
    QString dir_;
    bool mounted_ = false;
    QString why_;
};

} // namespace

class TestFailedSave : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void folderThatVanishedFailsAndKeepsTheDocumentModified() {
        app::MainWindow window;
        model::Document& d = window.document();
        const QString folder = dir_.filePath(QStringLiteral("project"));
        QVERIFY(QDir().mkpath(folder));
        const QString path = folder + QStringLiteral("/work.sculpt");
        testbuild::addRing(d, 200, {0, 0, 300});
        QString error;
        QVERIFY2(window.files().saveTo(path, &error), qPrintable(error));
        QVERIFY(d.undoStack().isClean());
        testbuild::addRing(d, 200, {400, 0, 300});
        QVERIFY(QDir(folder).removeRecursively()); // another program, a USB stick pulled out
        QVERIFY(!window.files().saveTo(path, &error));
        QVERIFY2(error.startsWith(QStringLiteral("cannot save '%1': ").arg(path)),
                 qPrintable(error));
        QVERIFY2(!error.contains(QLatin1Char('\n')), qPrintable(error));
        QVERIFY2(error.count(path) == 1, qPrintable(error)); // the path once, then the reason
        QVERIFY2(error.contains(QStringLiteral("No such file or directory"), Qt::CaseInsensitive),
                 qPrintable(error));
        QVERIFY(!d.undoStack().isClean());
        QCOMPARE(window.files().currentPath(), QFileInfo(path).absoluteFilePath());
        QCOMPARE(d.hoops().size(), size_t(2));
        QVERIFY(!QFileInfo::exists(folder)); // nothing was written anywhere
        // Once the folder is back, the same save works.
        QVERIFY(QDir().mkpath(folder));
        QVERIFY2(window.files().saveTo(path, &error), qPrintable(error));
        QVERIFY(d.undoStack().isClean());
    }

    void fullDiskLeavesThePreviousFileIntact() {
        const QString mountPoint = dir_.filePath(QStringLiteral("full"));
        TinyTmpfs disk(mountPoint, QStringLiteral("64k"));
        if (!disk.mounted())
            QSKIP(qPrintable(
                QStringLiteral("cannot mount a 64 KiB tmpfs (needs root): %1").arg(disk.why())));
        app::MainWindow window;
        model::Document& d = window.document();
        const QString path = mountPoint + QStringLiteral("/work.sculpt");
        testbuild::addRing(d, 200, {0, 0, 300});
        QString error;
        QVERIFY2(window.files().saveTo(path, &error), qPrintable(error));
        const QByteArray before = contents(path);
        QVERIFY(!before.isEmpty());
        testbuild::addRing(d, 200, {400, 0, 300});
        QVERIFY2(window.files().saveTo(path, &error),
                 qPrintable(error)); // a .bak of the first version too
        const QByteArray second = contents(path);
        QCOMPARE(contents(path + QStringLiteral(".bak")), before);
        // Now far more than 64 KiB.
        for (int i = 0; i < 8; ++i)
            testbuild::addHoop(d, testbuild::freehandLoop(400, {800.0 + 400 * i, 0, 300}));
        QVERIFY(model::SculptFile::write(d.data()).size() > 100 * 1024);
        QVERIFY(!window.files().saveTo(path, &error));
        QVERIFY2(error.startsWith(QStringLiteral("cannot save '%1': ").arg(path)),
                 qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("No space left on device"), Qt::CaseInsensitive),
                 qPrintable(error));
        QVERIFY2(!error.contains(QLatin1Char('\n')), qPrintable(error));
        QCOMPARE(contents(path), second); // the previous file, untouched
        QCOMPARE(contents(path + QStringLiteral(".bak")).isEmpty(),
                 false); // a backup is still there
        QVERIFY(!d.undoStack().isClean());
        QCOMPARE(d.hoops().size(), size_t(10));
        // No temporary file left behind to fill the disk further.
        const QStringList left = QDir(mountPoint).entryList(QDir::Files | QDir::Hidden);
        for (const QString& name : left)
            QVERIFY2(name == QStringLiteral("work.sculpt") ||
                         name == QStringLiteral("work.sculpt.bak"),
                     qPrintable(name));
        d.undoStack().setClean();
    }

    void readOnlyFileSystemLeavesThePreviousFileIntact() {
        const QString mountPoint = dir_.filePath(QStringLiteral("ro"));
        TinyTmpfs disk(mountPoint, QStringLiteral("1m"));
        if (!disk.mounted())
            QSKIP(qPrintable(
                QStringLiteral("cannot mount a tmpfs (needs root): %1").arg(disk.why())));
        app::MainWindow window;
        model::Document& d = window.document();
        const QString path = mountPoint + QStringLiteral("/work.sculpt");
        testbuild::addRing(d, 200, {0, 0, 300});
        QString error;
        QVERIFY2(window.files().saveTo(path, &error), qPrintable(error));
        const QByteArray before = contents(path);
        QString why;
        if (!disk.remountReadOnly(&why))
            QSKIP(qPrintable(QStringLiteral("cannot remount the tmpfs read-only: %1").arg(why)));
        testbuild::addRing(d, 200, {400, 0, 300});
        QVERIFY(!window.files().saveTo(path, &error));
        QVERIFY2(error.startsWith(QStringLiteral("cannot save '%1': ").arg(path)),
                 qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("Read-only file system"), Qt::CaseInsensitive),
                 qPrintable(error));
        QCOMPARE(contents(path), before);
        QVERIFY(!d.undoStack().isClean());
        QCOMPARE(d.hoops().size(), size_t(2));
        // Saving elsewhere still works, and then the document is clean.
        const QString elsewhere = dir_.filePath(QStringLiteral("elsewhere.sculpt"));
        QVERIFY2(window.files().saveTo(elsewhere, &error), qPrintable(error));
        QVERIFY(d.undoStack().isClean());
        QCOMPARE(window.files().currentPath(), QFileInfo(elsewhere).absoluteFilePath());
    }

private:
    QTemporaryDir settings_;
    QTemporaryDir dir_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestFailedSave test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_failed_save.moc"
