// File → Build Sheet…: the main window's action opens the dialog, whose defaults (folder next to
// the file, 30 mm knot allowance) and writeNow() write the whole build sheet (views included under
// X).
#include "app/MainWindow.h"
#include "model/Document.h"
#include "src/BuildSheetDialog.h"
#include "views/SurfaceFormat.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

class TestBuildSheetDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void fileMenuHasTheAction() {
        app::MainWindow window;
        auto* action = window.findChild<QAction*>(QStringLiteral("BuildSheetAction"));
        QVERIFY(action);
        QVERIFY(action->text().contains(QStringLiteral("Build Sheet")));
        // Triggering it shows the dialog (closed again here as soon as it is up).
        bool seen = false;
        QTimer::singleShot(0, this, [&seen] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<app::BuildSheetDialog*>(w)) {
                    seen = true;
                    d->reject();
                }
        });
        action->trigger();
        QVERIFY(seen);
    }

    void writesTheBuildSheet() {
        const QString file =
            qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/gabo_s.sculpt";
        model::Document doc;
        QVERIFY(doc.load(file));
        app::BuildSheetDialog dialog(doc, file);
        auto* folder = dialog.findChild<QLineEdit*>(QStringLiteral("BuildSheetFolder"));
        auto* allowance = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("KnotAllowance"));
        auto* physics = dialog.findChild<QCheckBox*>(QStringLiteral("WithPhysics"));
        QVERIFY(folder && allowance && physics);
        QVERIFY(dialog.folder().endsWith(QStringLiteral("gabo_s-buildsheet")));
        QCOMPARE(dialog.knotAllowanceMm(), 30.0);
        folder->setText(dir_.filePath(QStringLiteral("out")));
        allowance->setValue(40.0);
        physics->setChecked(true);
        QString error;
        QVERIFY2(dialog.writeNow(&error), qPrintable(error));
        for (const char* name : {"holes.csv", "strings.csv", "threading.csv", "totals.csv",
                                 "summary.pdf", "template-Left_ring.svg", "template-Left_ring.pdf"})
            QVERIFY2(QFileInfo::exists(QDir(dir_.filePath(QStringLiteral("out"))).filePath(name)),
                     name);
        QFile strings(
            QDir(dir_.filePath(QStringLiteral("out"))).filePath(QStringLiteral("strings.csv")));
        QVERIFY(strings.open(QIODevice::ReadOnly));
        strings.readLine();
        QVERIFY(
            strings.readLine().trimmed().split(',').contains("80.0")); // 2 x 40 mm knot allowance

        // A folder that cannot be made: a clear error, nothing thrown.
        QFile plain(dir_.filePath(QStringLiteral("plain")));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        plain.close();
        folder->setText(plain.fileName() + QStringLiteral("/sub"));
        QVERIFY(!dialog.writeNow(&error));
        QVERIFY(error.contains(QStringLiteral("cannot create")));
    }

private:
    QTemporaryDir settings_;
    QTemporaryDir dir_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestBuildSheetDialog test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_buildsheet_dialog.moc"
