// The Physics panel on a real window: the static check arrives in the background after loading
// and after an edit, strings are coloured by tension in the views, and the simulation runs in a
// worker thread, animates the views and can be stopped.
#include "app/MainWindow.h"
#include "docks/PhysicsDock.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/StringingCommands.h"
#include "src/Docks.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

class TestPhysicsDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void staticCheckColoursStringsAndFollowsEdits();
    void simulationAnimatesAndStops();

private:
    QTemporaryDir settings_;
};

void TestPhysicsDock::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
}

void TestPhysicsDock::staticCheckColoursStringsAndFollowsEdits() {
    app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                 QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                             &error),
             qPrintable(error));
    app::PhysicsDock* dock = window.docks().physics();
    views::SceneView* front = window.viewLayout().views()[2];
    front->setTubesAtRest(false);
    // The check of the loaded sculpture (an earlier one may describe the empty start document).
    QTRY_VERIFY_WITH_TIMEOUT(dock->hasVerdict() && dock->verdict().hoops.size() == 2, 10000);
    QVERIFY(dock->verdict().valid);
    QVERIFY(!dock->verdictText().isEmpty());
    const QImage coloured = front->grabFramebuffer();
    // Without tension colours the strings are the stringing's own colour again.
    window.viewLayout().clearStringTensions();
    const QImage plain = front->grabFramebuffer();
    QVERIFY(coloured != plain);

    // The hyperboloid's two rulings cancel their twist: it hangs as drawn.
    QVERIFY2(dock->verdict().stable, qPrintable(dock->verdictText()));
    // An edit leads to a new check: without its strings the bottom ring falls.
    model::Document& d = window.document();
    d.undoStack().push(new model::RemoveStringingCommand(d, d.stringings().front().id));
    QTRY_VERIFY_WITH_TIMEOUT(!dock->verdict().stable, 10000);
    QVERIFY(dock->verdictText().contains(QStringLiteral("Bottom ring")));
    d.undoStack().undo();
    QTRY_VERIFY_WITH_TIMEOUT(dock->verdict().stable, 10000);
    d.undoStack().setClean();
}

void TestPhysicsDock::simulationAnimatesAndStops() {
    app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                            &error));
    app::PhysicsDock* dock = window.docks().physics();
    dock->startSimulation();
    QTRY_VERIFY_WITH_TIMEOUT(dock->energySamples() > 3, 10000);
    QVERIFY(window.viewLayout().views().front()->scene().hasPoseOverrides());
    // The GUI thread stays responsive while the worker runs.
    QElapsedTimer t;
    t.start();
    QApplication::processEvents();
    QVERIFY2(t.elapsed() < 1500, qPrintable(QStringLiteral("%1 ms").arg(
                                     t.elapsed()))); // generous: CI machines are busy
    dock->runner().cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!window.viewLayout().views().front()->scene().hasPoseOverrides(),
                             5000);
    QCOMPARE(dock->runner().simulationState(), physics::PhysicsRunner::SimulationState::Idle);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestPhysicsDock test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_physics_dock.moc"
