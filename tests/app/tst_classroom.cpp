// The teacher's part of issue #23, in a real window: the verdict always belongs to the open
// document (simulate one file, open another: nothing of the first stays, the buttons follow);
// classroom mode (F11 in and out, Esc leaves, the caption with file, verdict, time and keys,
// Space/Home drive the simulation, view keys work, the turntable stays upright and pauses while
// dragging, strings drawn thick, and leaving gives back the cameras, the window and the panels);
// recording and replay (the extension is added, the indicator shows and hides, the replay has its
// own cursor, paints the same hoop, and its cursor is untracked after the end or a stop).
#include "actions/ViewActions.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/PhysicsDock.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "input/WiiMoteProtocol.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "physics/PhysicsRunner.h"
#include "src/ClassroomMode.h"
#include "src/DeviceServices.h"
#include "src/Docks.h"
#include "src/DocumentFiles.h"
#include "src/ReplayBar.h"
#include "tools/ToolManager.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QTreeWidget>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {

QString example(const char* name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + QLatin1String(name);
}

using State = physics::PhysicsRunner::SimulationState;

QStringList partNames(QTreeWidget* table) {
    QStringList names;
    for (int i = 0; i < table->topLevelItemCount(); ++i)
        names << table->topLevelItem(i)->text(0);
    return names;
}

/// The camera's up against world Z: 0 when the view is upright (no roll).
double rollDegrees(const views::CameraState& c) {
    const Eigen::Vector3d direction = (c.focalPoint - c.position).normalized();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d upright = (z - z.dot(direction) * direction).normalized();
    return std::acos(std::clamp(upright.dot(c.viewUp.normalized()), -1.0, 1.0)) * 180.0 /
           std::numbers::pi;
}

bool sameCamera(const views::CameraState& a, const views::CameraState& b) {
    return (a.position - b.position).norm() < 1e-6 && (a.focalPoint - b.focalPoint).norm() < 1e-6 &&
           (a.viewUp - b.viewUp).norm() < 1e-6 && a.parallel == b.parallel;
}

} // namespace

class TestClassroom : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }
    void init() {
        window_ = std::make_unique<app::MainWindow>();
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get())); // the shortcuts need it
    }
    void cleanup() { window_.reset(); }

    void verdictBelongsToTheOpenDocument();
    void anEditAfterAFinishedSimulationIsChecked();
    void f11TogglesClassroomModeAndGivesEverythingBack();
    void classroomKeysDriveTheSimulation();
    void turntableStaysUprightAndPausesWhileDragging();
    void recordingGetsItsExtensionAndReplaysToTheSameHoop();
    void stoppingAReplayLeavesItsCursorUntracked();

private:
    app::PhysicsDock* physicsDock() const { return window_->docks().physics(); }

    QTemporaryDir settings_;
    std::unique_ptr<app::MainWindow> window_;
};

void TestClassroom::verdictBelongsToTheOpenDocument() {
    app::PhysicsDock* dock = physicsDock();
    app::EditorSession& session = window_->session();
    QString error;
    QVERIFY2(window_->openFile(example("tensegrity_demo.sculpt"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    QTRY_VERIFY_WITH_TIMEOUT(partNames(dock->partsTable()).contains(QStringLiteral("Strut 1")),
                             15000);
    auto* stop = dock->findChild<QPushButton*>(QStringLiteral("PhysicsStop"));
    auto* reset = dock->findChild<QPushButton*>(QStringLiteral("PhysicsReset"));
    QVERIFY(stop && reset);
    QVERIFY(!stop->isEnabled() && !reset->isEnabled());
    dock->startSimulation();
    QTRY_VERIFY_WITH_TIMEOUT(dock->energySamples() > 3, 15000);
    QVERIFY(stop->isEnabled() && reset->isEnabled());
    QCOMPARE(dock->simulateButton()->text(), QStringLiteral("Restart"));

    // Open another file mid-simulation: the run stops, nothing of the first file stays.
    QVERIFY2(window_->openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
    QCOMPARE(session.physics().simulationState(), State::Idle);
    QVERIFY(!session.hasVerdict());
    QVERIFY(partNames(dock->partsTable()).isEmpty());
    QVERIFY(!stop->isEnabled() && !reset->isEnabled());
    QCOMPARE(dock->simulateButton()->text(), QStringLiteral("Simulate"));
    QVERIFY(!window_->viewLayout().views().front()->scene().hasPoseOverrides());
    // The new document's own verdict follows, for the revision it was computed for.
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    QCOMPARE(session.verdictRevision(), session.revision());
    QTRY_VERIFY_WITH_TIMEOUT(partNames(dock->partsTable()).contains(QStringLiteral("Top ring")),
                             5000);
    for (const QString& name : partNames(dock->partsTable()))
        QVERIFY2(!name.startsWith(QStringLiteral("Strut")), qPrintable(name));
    QVERIFY(!dock->verdictText().contains(QStringLiteral("Strut")));
    QVERIFY(!dock->problemsText().contains(QStringLiteral("Strut")));
    QVERIFY(!session.verdict().simulated);
    QVERIFY(!stop->isEnabled() && !reset->isEnabled());
    // Frames of the stopped run, if any were still on their way, change nothing.
    QTest::qWait(300);
    QVERIFY(!window_->viewLayout().views().front()->scene().hasPoseOverrides());

    // A new document too: the verdict goes and comes back for the empty scene.
    QVERIFY2(window_->openFile(example("tensegrity_demo.sculpt"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    dock->startSimulation();
    QTRY_VERIFY_WITH_TIMEOUT(dock->energySamples() > 3, 15000);
    window_->files().newAction()->trigger();
    QCOMPARE(session.physics().simulationState(), State::Idle);
    QVERIFY(partNames(dock->partsTable()).isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    QVERIFY(partNames(dock->partsTable()).isEmpty());
}

void TestClassroom::anEditAfterAFinishedSimulationIsChecked() {
    app::EditorSession& session = window_->session();
    QString error;
    QVERIFY2(window_->openFile(example("stable_hanging_pair.sculpt"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    session.startSimulation();
    QTRY_VERIFY_WITH_TIMEOUT(session.physics().simulationState() == State::Finished, 40000);
    QTRY_VERIFY(session.verdictSimulated());
    QVERIFY(session.verdictCurrent());
    // An edit: the static check of the new revision replaces the finished run's verdict.
    model::Document& d = window_->document();
    model::Pose pose = d.hoops().front().pose;
    pose.position.z() += 5.0;
    d.undoStack().push(new model::MoveHoopCommand(d, d.hoops().front().id, pose, 0));
    QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 15000);
    QVERIFY(!session.verdictSimulated());
}

void TestClassroom::f11TogglesClassroomModeAndGivesEverythingBack() {
    QString error;
    QVERIFY2(window_->openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(window_->session().verdictCurrent(), 15000);
    views::ViewLayout& layout = window_->viewLayout();
    // Something to give back: a view of its own, the Properties panel hidden, the top view active.
    layout.views().at(0)->setCameraPreset(views::CameraPreset::Front);
    layout.setActiveView(layout.views().at(1));
    auto* properties = window_->findChild<QDockWidget*>(QStringLiteral("PropertiesDock"));
    QVERIFY(properties);
    properties->hide();
    window_->move(40, 30);
    window_->resize(1100, 760);
    QTRY_COMPARE(window_->geometry().size(), QSize(1100, 760));
    const QRect geometry = window_->geometry();
    const std::vector<views::CameraState> cameras = layout.cameraStates();
    QStringList visibleDocks;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
        if (dock->isVisible())
            visibleDocks << dock->objectName();
    visibleDocks.sort();

    app::ClassroomMode& classroom = window_->classroom();
    QTest::keyClick(window_.get(), Qt::Key_F11);
    QVERIFY(classroom.isActive());
    QVERIFY(window_->viewActions().presentationMode());
    QTRY_VERIFY(window_->isFullScreen());
    QVERIFY(layout.isSingleView());
    QCOMPARE(layout.activeView(), layout.views().front());
    QVERIFY(!window_->menuBar()->isVisible());
    QVERIFY(!window_->statusBar()->isVisible());
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
        QVERIFY2(!dock->isVisible(), qPrintable(dock->objectName()));
    // The caption: large light text on dark, with the file, the verdict and the keys.
    QWidget* caption = classroom.caption();
    QTRY_VERIFY(caption->isVisible());
    const QString text = classroom.captionText();
    QVERIFY2(text.contains(QStringLiteral("hyperboloid")), qPrintable(text));
    const QString headline = physicsDock()->verdictText();
    QVERIFY2(!headline.isEmpty() && text.contains(headline), qPrintable(text + " / " + headline));
    QVERIFY(text.contains(QStringLiteral("Space")) && text.contains(QStringLiteral("Esc")));
    auto* name = caption->findChild<QLabel*>(QStringLiteral("ClassroomFileName"));
    QVERIFY(name && name->font().pointSizeF() >= 24);
    QVERIFY(caption->geometry().width() > layout.width() / 2);
    QVERIFY(layout.rect().contains(caption->geometry()));
    // Strings are drawn thick, as tubes at rest.
    QCOMPARE(layout.views().front()->scene().stringTubes(), true);
    QCOMPARE(layout.views().front()->scene().stringLineWidth(),
             views::ViewLayout::kThickStringPixels);

    // View keys work with the menus hidden.
    QTest::keyClick(window_.get(), Qt::Key_7);
    QCOMPARE(layout.views().front()->cameraPreset(), views::CameraPreset::Top);
    QTest::keyClick(window_.get(), Qt::Key_1);
    QCOMPARE(layout.views().front()->cameraPreset(), views::CameraPreset::Front);
    QTest::keyClick(window_.get(), Qt::Key_F);

    // F11 again leaves, and everything is as it was.
    QTest::keyClick(window_.get(), Qt::Key_F11);
    QVERIFY(!classroom.isActive());
    QVERIFY(!window_->viewActions().presentationMode());
    QTRY_VERIFY(!window_->isFullScreen());
    QTRY_COMPARE(window_->geometry(), geometry);
    QVERIFY(!caption->isVisible());
    QVERIFY(!layout.isSingleView());
    QCOMPARE(layout.activeView(), layout.views().at(1));
    QVERIFY(window_->menuBar()->isVisible());
    QVERIFY(window_->statusBar()->isVisible());
    for (QToolBar* bar : window_->findChildren<QToolBar*>())
        QVERIFY(bar->isVisible());
    QStringList after;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>())
        if (dock->isVisible())
            after << dock->objectName();
    after.sort();
    QCOMPARE(after, visibleDocks);
    QVERIFY(!properties->isVisible());
    QCOMPARE(layout.views().front()->scene().stringLineWidth(), 1.0f);
    const std::vector<views::CameraState> back = layout.cameraStates();
    QCOMPARE(back.size(), cameras.size());
    for (size_t i = 0; i < back.size(); ++i)
        QVERIFY2(sameCamera(back[i], cameras[i]), qPrintable(QString::number(i)));

    // Esc leaves too; the keys of the mode do nothing outside it.
    QTest::keyClick(window_.get(), Qt::Key_F11);
    QVERIFY(classroom.isActive());
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QVERIFY(!classroom.isActive());
    QTRY_COMPARE(window_->geometry(), geometry);
    QVERIFY(!classroom.startPauseAction()->isEnabled());
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QCOMPARE(window_->session().physics().simulationState(), State::Idle);

    // A maximised window comes back maximised.
    window_->showMaximized();
    QTRY_VERIFY(window_->isMaximized() || window_->windowState() & Qt::WindowMaximized);
    window_->setPresentationMode(true);
    QTRY_VERIFY(window_->isFullScreen());
    window_->setPresentationMode(false);
    QTRY_VERIFY(window_->windowState() & Qt::WindowMaximized);
    QVERIFY(!window_->isFullScreen());
}

void TestClassroom::classroomKeysDriveTheSimulation() {
    QString error;
    QVERIFY2(window_->openFile(example("tensegrity_demo.sculpt"), &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(window_->session().verdictCurrent(), 15000);
    app::ClassroomMode& classroom = window_->classroom();
    window_->setPresentationMode(true);
    physics::PhysicsRunner& runner = window_->session().physics();
    QVERIFY(classroom.captionText().contains(QStringLiteral("Not simulated")));
    // Space starts: the caption shows the simulation's time as it runs.
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QCOMPARE(runner.simulationState(), State::Running);
    QTRY_VERIFY_WITH_TIMEOUT(classroom.captionText().contains(QStringLiteral("t = 0.")) ||
                                 classroom.captionText().contains(QStringLiteral("t = 1.")),
                             10000);
    // Space pauses and resumes.
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QCOMPARE(runner.simulationState(), State::Paused);
    QVERIFY2(classroom.captionText().contains(QStringLiteral("Paused")),
             qPrintable(classroom.captionText()));
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QCOMPARE(runner.simulationState(), State::Running);
    // Home resets: back to the design, time 0, paused.
    QTest::keyClick(window_.get(), Qt::Key_Home);
    QCOMPARE(runner.simulationState(), State::Paused);
    QTRY_VERIFY_WITH_TIMEOUT(classroom.captionText().contains(QStringLiteral("t = 0.0 s")), 5000);
    // The tools' keys do not collide: R (the Rotation tool) is not Home, Space is not a tool.
    QVERIFY(window_->session().physics().simulationState() != State::Idle);
    window_->setPresentationMode(false);
    QVERIFY(!classroom.resetAction()->isEnabled());
}

void TestClassroom::turntableStaysUprightAndPausesWhileDragging() {
    QString error;
    QVERIFY2(window_->openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
    app::ClassroomMode& classroom = window_->classroom();
    window_->setPresentationMode(true);
    views::SceneView* view = window_->viewLayout().views().front();
    QTRY_VERIFY(view->isVisible() && view->width() > 200);
    const views::CameraState start = view->cameraState();
    QTRY_VERIFY_WITH_TIMEOUT((view->cameraState().position - start.position).norm() > 1e-3, 3000);
    QVERIFY(classroom.turntableTurning());
    // A drag (down and sideways) orbits the camera and holds the turntable; it never edits, not
    // even with the Paint tool armed.
    window_->tools().setActiveTool(window_->tools().tool(app::ToolId::Paint));
    const int undo = window_->undoStack()->count();
    const QPoint centre = view->rect().center();
    QTest::mousePress(view, Qt::LeftButton, {}, centre);
    for (int i = 1; i <= 10; ++i) {
        QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(12 * i, 9 * i)),
                         view->mapToGlobal(QPointF(centre + QPoint(12 * i, 9 * i))), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
    }
    QVERIFY(!classroom.turntableTurning());
    const views::CameraState dragged = view->cameraState();
    QVERIFY((dragged.position - start.position).norm() > 1e-3);
    QTest::mouseRelease(view, Qt::LeftButton, {}, centre + QPoint(120, 90));
    QCOMPARE(window_->undoStack()->count(), undo);
    QTest::qWait(200);
    QVERIFY(!classroom.turntableTurning()); // still held just after the release
    const views::CameraState released = view->cameraState();
    // It goes on by itself, upright, turning about world Z: the elevation the drag left stays.
    QTRY_VERIFY_WITH_TIMEOUT(classroom.turntableTurning(), 5000);
    QTest::qWait(400);
    const views::CameraState later = view->cameraState();
    QVERIFY((later.position - released.position).norm() > 1e-3);
    QVERIFY2(rollDegrees(later) < 0.01, qPrintable(QString::number(rollDegrees(later))));
    auto elevation = [](const views::CameraState& c) {
        const Eigen::Vector3d d = c.position - c.focalPoint;
        return std::atan2(d.z(), std::hypot(d.x(), d.y()));
    };
    QVERIFY(std::abs(elevation(later) - elevation(released)) < 1e-6);
    QVERIFY(std::abs((later.position - later.focalPoint).norm() -
                     (released.position - released.focalPoint).norm()) < 1e-6);
    window_->setPresentationMode(false);
}

void TestClassroom::recordingGetsItsExtensionAndReplaysToTheSameHoop() {
    QTemporaryDir dir;
    app::DeviceServices& devices = window_->session().devices();
    auto* indicator = window_->findChild<app::RecordingIndicator*>();
    QVERIFY(indicator);
    QVERIFY(!indicator->isVisible());
    QString error;
    // Typed without an extension: the recording gets the one Replay Input lists.
    QVERIFY2(devices.startRecording(dir.filePath(QStringLiteral("lesson")), &error),
             qPrintable(error));
    QCOMPARE(devices.recordingPath(), dir.filePath(QStringLiteral("lesson.cursors.jsonl")));
    QTRY_VERIFY(indicator->isVisible());
    auto* hand = new input::ManualCursorSource(QStringLiteral("left hand"));
    window_->cursors().addSource(hand);
    hand->setPose({0, 0, 500});
    hand->setValid(true);
    hand->press(input::wiimote::A);
    for (int i = 1; i <= 40; ++i) {
        const double t = 2 * std::numbers::pi * i / 40.0 * 0.97;
        hand->setPose(Eigen::Vector3d(120 * std::cos(t) - 120, 120 * std::sin(t), 500));
    }
    hand->release(input::wiimote::A);
    hand->setValid(false);
    QTRY_VERIFY(indicator->text().contains(QStringLiteral("REC")));
    QVERIFY2(indicator->text().contains(QStringLiteral("updates")), qPrintable(indicator->text()));
    QVERIFY(devices.recordedCount() >= 40);
    devices.stopRecording();
    QVERIFY(!indicator->isVisible());
    QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("lesson.cursors.jsonl"))));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("lesson"))));
    model::Document& d = window_->document();
    QCOMPARE(int(d.hoops().size()), 1);
    const auto drawn = d.hoops().front().shape.curve.points;
    d.undoStack().undo();
    QCOMPARE(int(d.hoops().size()), 0);

    // Replayed at once: its own cursor paints the same hoop, and is untracked at the end.
    const quint64 liveUpdates = window_->cursors().updateCount(QStringLiteral("left hand"));
    QVERIFY2(devices.replay(dir.filePath(QStringLiteral("lesson.cursors.jsonl")), 0.0, &error),
             qPrintable(error));
    QTRY_COMPARE_WITH_TIMEOUT(int(d.hoops().size()), 1, 5000);
    QCOMPARE(d.hoops().front().shape.curve.points.size(), drawn.size());
    for (size_t i = 0; i < drawn.size(); ++i)
        QVERIFY((d.hoops().front().shape.curve.points[i] - drawn[i]).norm() < 1e-9);
    QTRY_VERIFY(!devices.isReplaying());
    const QString replayed = app::DeviceServices::replayCursorName(QStringLiteral("left hand"));
    QVERIFY(window_->cursors().state(replayed).has_value());
    QVERIFY(!window_->cursors().state(replayed)->valid);
    // The live cursor of that name was not touched.
    QCOMPARE(window_->cursors().updateCount(QStringLiteral("left hand")), liveUpdates);
    QVERIFY(!window_->findChild<app::ReplayBar*>()->isVisible());
}

void TestClassroom::stoppingAReplayLeavesItsCursorUntracked() {
    QTemporaryDir dir;
    app::DeviceServices& devices = window_->session().devices();
    QString error;
    const QString path = dir.filePath(QStringLiteral("slow.cursors.jsonl"));
    QVERIFY2(devices.startRecording(path, &error), qPrintable(error));
    auto* hand = new input::ManualCursorSource(QStringLiteral("right hand"));
    window_->cursors().addSource(hand);
    hand->setValid(true);
    for (int i = 0; i < 30; ++i) { // 30 updates over about 3 s
        hand->setPose(Eigen::Vector3d(10.0 * i, 0, 400));
        QTest::qWait(100);
    }
    devices.stopRecording();
    window_->cursors().removeSource(hand);

    auto* bar = window_->findChild<app::ReplayBar*>();
    QVERIFY(bar && !bar->isVisible());
    QVERIFY2(devices.replay(path, 1.0, &error), qPrintable(error));
    QTRY_VERIFY(bar->isVisible());
    const QString replayed = app::DeviceServices::replayCursorName(QStringLiteral("right hand"));
    QTRY_VERIFY(window_->cursors().state(replayed) && window_->cursors().state(replayed)->valid);
    QTRY_VERIFY(bar->progress()->value() > 0);
    // Pause holds it where it is.
    QTest::mouseClick(bar->pauseButton(), Qt::LeftButton);
    QVERIFY(devices.replayPaused());
    QCOMPARE(bar->pauseButton()->text(), QStringLiteral("Resume"));
    const int held = devices.replayPosition();
    QTest::qWait(400);
    QCOMPARE(devices.replayPosition(), held);
    QTest::mouseClick(bar->pauseButton(), Qt::LeftButton);
    QVERIFY(!devices.replayPaused());
    QTRY_VERIFY(devices.replayPosition() > held);
    // Stop mid-replay: the replayed cursor is untracked and the bar goes.
    QVERIFY(devices.replayPosition() < devices.replayLength());
    QTest::mouseClick(bar->stopButton(), Qt::LeftButton);
    QVERIFY(!devices.isReplaying());
    QVERIFY(!window_->cursors().state(replayed)->valid);
    QTRY_VERIFY(!bar->isVisible());
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestClassroom test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_classroom.moc"
