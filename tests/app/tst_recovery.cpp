// Nothing lost: unsaved changes go to a recovery file, a clean save removes it, the previous
// version of a saved file is kept as a backup, and a recovery file left by a crashed session is
// restored as unsaved changes to the file it came from.
#include "Builders.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/SculptFile.h"
#include "model/commands/HoopCommands.h"
#include "src/DocumentFiles.h"
#include "src/PreferencesDialog.h"
#include "views/SurfaceFormat.h"

#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

class TestRecovery : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void autosaveThenCleanSaveRemovesRecoveryAndKeepsABackup() {
        app::MainWindow window;
        model::Document& d = window.document();
        app::DocumentFiles& files = window.files();
        testbuild::addRing(d, 200, {0, 0, 300});
        QString error;
        QVERIFY2(files.autosaveNow(&error), qPrintable(error));
        const QString recovery = files.recoveryFile();
        QVERIFY(QFileInfo::exists(recovery));
        model::Document copy;
        QVERIFY(copy.load(recovery));
        QCOMPARE(copy.hoops().size(), size_t(1));

        const QString path = dir_.filePath(QStringLiteral("work.sculpt"));
        QVERIFY2(files.saveTo(path, &error), qPrintable(error));
        QVERIFY(!QFileInfo::exists(recovery)); // saved: nothing to recover
        const QByteArray first = [&] {
            QFile f(path);
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        testbuild::addRing(d, 200, {400, 0, 300});
        QVERIFY(files.saveTo(path, &error));
        QFile backup(path + QStringLiteral(".bak"));
        QVERIFY(backup.open(QIODevice::ReadOnly));
        QCOMPARE(backup.readAll(), first);
    }

    void recoveryFromACrashedSessionIsRestoredAsUnsavedChanges() {
        // A file a crashed session (pid that does not run) left behind.
        const QString folder =
            QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
            QStringLiteral("/recovery");
        QVERIFY(QDir().mkpath(folder));
        const QString left = folder + QStringLiteral("/session-999999999.sculpt");
        model::Document crashed;
        testbuild::addRing(crashed, 200, {0, 0, 300});
        testbuild::addRing(crashed, 200, {300, 0, 300});
        QVERIFY(crashed.save(left));
        QFile origin(left + QStringLiteral(".origin"));
        QVERIFY(origin.open(QIODevice::WriteOnly));
        origin.write(dir_.filePath(QStringLiteral("original.sculpt")).toUtf8());
        origin.close();

        app::MainWindow window;
        QVERIFY(app::DocumentFiles::leftoverRecoveryFiles().contains(left));
        QString error;
        QVERIFY2(window.files().restoreRecovery(left, &error), qPrintable(error));
        QCOMPARE(window.document().hoops().size(), size_t(2));
        QVERIFY(!window.document().undoStack().isClean()); // unsaved until the user saves
        QCOMPARE(window.files().currentPath(), dir_.filePath(QStringLiteral("original.sculpt")));
        QVERIFY(!QFileInfo::exists(left));
        // A broken recovery file is refused with a reason, the open document untouched.
        QFile broken(folder + QStringLiteral("/session-999999998.sculpt"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{ not json");
        broken.close();
        QVERIFY(!window.files().restoreRecovery(broken.fileName(), &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(window.document().hoops().size(), size_t(2));
        QFile::remove(broken.fileName());
        window.document().undoStack().setClean();
    }

    void preferencesSetTheAutosaveIntervalLive() {
        QSettings().remove(QLatin1String(app::PreferencesDialog::autosaveKey));
        app::MainWindow window;
        app::DocumentFiles& files = window.files();
        QCOMPARE(files.autosaveInterval(), 60); // the default
        QVERIFY(window.preferencesAction());
        testbuild::addRing(window.document(), 200, {0, 0, 300});
        QVERIFY(files.autosavePending());
        QVERIFY(files.autosaveRemainingMs() > 2000);
        QVERIFY(!QFileInfo::exists(files.recoveryFile()));

        // Edit → Preferences…: type 1 s and press OK (the dialog is modal, so from a timer).
        bool sawDialog = false;
        QTimer::singleShot(0, this, [&] {
            auto* dialog = qobject_cast<app::PreferencesDialog*>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            sawDialog = true;
            QSpinBox* seconds = dialog->findChild<QSpinBox*>(QStringLiteral("AutosaveSeconds"));
            QCOMPARE(seconds->value(), 60);
            QCOMPARE(seconds->specialValueText(), QStringLiteral("off"));
            seconds->setValue(1);
            dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        });
        window.preferencesAction()->trigger();
        QVERIFY(sawDialog);
        QCOMPARE(QSettings().value(QLatin1String(app::PreferencesDialog::autosaveKey)).toInt(), 1);
        QCOMPARE(files.autosaveInterval(), 1);
        // Live: the pending autosave is re-timed to the new interval and happens within it.
        QVERIFY(files.autosavePending());
        QVERIFY2(files.autosaveRemainingMs() <= 1100,
                 qPrintable(QString::number(files.autosaveRemainingMs()))); // coarse timer: +5 %
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(files.recoveryFile()), 3000);
        files.discardRecovery();

        // 0 = off: nothing pending, and later changes are not autosaved.
        app::PreferencesDialog dialog(files, &window.viewLayout(), &window);
        QCOMPARE(dialog.autosaveSeconds()->value(), 1);
        dialog.autosaveSeconds()->setValue(0);
        QCOMPARE(dialog.autosaveSeconds()->text(), QStringLiteral("off"));
        dialog.apply();
        QCOMPARE(QSettings().value(QLatin1String(app::PreferencesDialog::autosaveKey)).toInt(), 0);
        QVERIFY(!files.autosavePending());
        testbuild::addRing(window.document(), 200, {400, 0, 300});
        QVERIFY(!files.autosavePending());
        QTest::qWait(1300);
        QVERIFY(!QFileInfo::exists(files.recoveryFile()));
        // Cancel changes nothing.
        app::PreferencesDialog cancelled(files, &window.viewLayout(), &window);
        cancelled.autosaveSeconds()->setValue(30);
        cancelled.reject();
        QCOMPARE(files.autosaveInterval(), 0);
        // A new session starts with the stored interval.
        QSettings().setValue(QLatin1String(app::PreferencesDialog::autosaveKey), 45);
        app::MainWindow next;
        QCOMPARE(next.files().autosaveInterval(), 45);
        window.document().undoStack().setClean();
        QSettings().remove(QLatin1String(app::PreferencesDialog::autosaveKey));
    }

private:
    QTemporaryDir settings_;
    QTemporaryDir dir_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestRecovery test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_recovery.moc"
