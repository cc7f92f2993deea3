// A tracked hand that paints and grasps without a WiiMote, on a real editor window (issue 23,
// items 1-3 and 8): a stroke started and ended by a held key, by the stroke on/off toggle, by a
// dwell of the hand and by a scripted button streamed over loopback NatNet paints a hoop that
// follows the hand's path; the key grasps with Tongs; bodies 7 and 8 named by Motive are listed
// in the Devices panel and drive the two hands once assigned by name; an absent body says so;
// a Motive server gets metres and Y-up; "set origin here" and the three-point alignment; the
// cursors are drawn as labelled markers with drop lines; overlays are coalesced per frame.
#include "Builders.h"
#include "NatNetTestSetup.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/DevicesDock.h"
#include "input/CursorCalibration.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "input/NatNetClient.h"
#include "input/NatNetSimScript.h"
#include "input/NatNetSimulator.h"
#include "model/Document.h"
#include "src/DeviceServices.h"
#include "src/Docks.h"
#include "tools/CursorToolDriver.h"
#include "tools/PaintTool.h"
#include "tools/TongsTool.h"
#include "tools/ToolManager.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {
const QString kRight = QStringLiteral("right hand");
const QString kLeft = QStringLiteral("left hand");
const Eigen::Vector3d kCentre(100, 50, 400);
constexpr double kRadius = 150.0;

Eigen::Vector3d onCircle(double t) {
    return kCentre + Eigen::Vector3d(kRadius * std::cos(t), kRadius * std::sin(t), 0.0);
}
} // namespace

class TestTrackedHand : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void heldKeyPaintsAHoop();
    void toggleStartsAndEndsAStroke();
    void keyGraspsWithTongs();
    void dwellStartsAndEndsAStroke();
    void pinchOfTheHandsDraws();
    void scriptedButtonOverNatNetPaintsAHoop();
    void devicesPanelListsBodiesAndAssignsThemByName();
    void calibrationForMotive();
    void markersAreLabelledAndCoalesced();
    void markerIsPaintedOverTheViewWithoutRendering();

private:
    app::DeviceServices& devices() const { return window_->session().devices(); }
    void activate(const QString& name) {
        app::ToolManager& tools = window_->tools();
        tools.setActiveTool(tools.tool(name));
        QCOMPARE(tools.activeTool()->name(), name);
    }
    /// The manual hand leaves (untracked first): the stream's hand takes the cursor.
    void dropHand() {
        hand_->setValid(false);
        window_->cursors().removeSource(hand_);
        hand_ = nullptr;
    }
    /// The hand goes round the circle, `steps` updates, as a tracker (pose only).
    void drawCircle(int steps = 60) {
        for (int i = 1; i <= steps; ++i)
            hand_->setPose(onCircle(2 * std::numbers::pi * i / steps * 0.98));
    }
    /// The document's one hoop lies on the circle (within `tolerance` mm) and is closed.
    void verifyHoopOnCircle(double tolerance = 15.0) {
        model::Document& d = window_->document();
        QCOMPARE(int(d.hoops().size()), 1);
        const model::Hoop& hoop = d.hoops().front();
        QVERIFY(hoop.fromFreehand);
        QVERIFY(hoop.shape.curve.closed);
        const Eigen::Isometry3d pose = d.hoopTransform(hoop.id);
        for (const Eigen::Vector3d& local : d.solid(hoop.id).centreline()) {
            const Eigen::Vector3d p = pose * local;
            QVERIFY2(std::abs((p - kCentre).head<2>().norm() - kRadius) < tolerance &&
                         std::abs(p.z() - kCentre.z()) < 5.0,
                     qPrintable(QStringLiteral("%1 %2 %3").arg(p.x()).arg(p.y()).arg(p.z())));
        }
    }

    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
    input::ManualCursorSource* hand_ = nullptr;
};

void TestTrackedHand::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
}

void TestTrackedHand::init() {
    QSettings().clear();
    window_ = new app::MainWindow;
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    activate(QStringLiteral("Paint"));
    hand_ = new input::ManualCursorSource(kRight);
    hand_->setFields(input::CursorState::Pose); // a tracker: no buttons of its own
    window_->cursors().addSource(hand_);
    hand_->setPose(onCircle(0.0));
    hand_->setValid(true);
}

void TestTrackedHand::cleanup() {
    devices().disconnectNatNet();
    window_->document().undoStack().setClean(); // no unsaved-changes prompt
    delete window_;
    window_ = nullptr;
}

void TestTrackedHand::heldKeyPaintsAHoop() {
    QCOMPARE(devices().triggerKey(), int(Qt::Key_F9)); // the default; Space is the views'
    QTest::keyPress(window_, Qt::Key_F9);
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    drawCircle();
    QTest::keyRelease(window_, Qt::Key_F9);
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    verifyHoopOnCircle();

    // Any key: a foot switch sending Page Down. F9 no longer draws.
    devices().setTriggerKey(Qt::Key_PageDown);
    QTest::keyPress(window_, Qt::Key_F9);
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    QTest::keyRelease(window_, Qt::Key_F9);
    QTest::keyPress(window_->viewport(), Qt::Key_PageDown);
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    // A lost hand ends the stroke; the key does not hang.
    hand_->setValid(false);
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    QTest::keyRelease(window_->viewport(), Qt::Key_PageDown);
    hand_->setValid(true);
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    // Remembered with the settings.
    QCOMPARE(QSettings().value(QStringLiteral("input/trigger/key")).toInt(), int(Qt::Key_PageDown));
}

void TestTrackedHand::toggleStartsAndEndsAStroke() {
    auto* toggle =
        window_->docks().devices()->findChild<QPushButton*>(QStringLiteral("StrokeToggle"));
    QVERIFY(toggle);
    toggle->click();
    QVERIFY(devices().strokeToggle());
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    drawCircle();
    toggle->click();
    QVERIFY(!devices().strokeToggle());
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    verifyHoopOnCircle();
    // F8 (Tools → Hand Stroke On/Off) is the same toggle from the keyboard; panel and menu agree.
    auto* action = window_->findChild<QAction*>(QStringLiteral("StrokeToggleAction"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::Key_F8));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_)); // the shortcut needs it
    QTest::keyClick(window_, Qt::Key_F8);
    QVERIFY(devices().strokeToggle());
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    QVERIFY(action->isChecked());
    QVERIFY(toggle->isChecked());
    toggle->click();
    QVERIFY(!action->isChecked());
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
}

void TestTrackedHand::keyGraspsWithTongs() {
    // A hoop from a stroke, then Tongs: the key grasps it and the hand moves it.
    devices().setStrokeToggle(true);
    drawCircle();
    devices().setStrokeToggle(false);
    model::Document& d = window_->document();
    QCOMPARE(int(d.hoops().size()), 1);
    const model::Hoop hoop = d.hoops().front();
    activate(QStringLiteral("Tongs"));
    QCOMPARE(window_->cursorTools().triggerAction(), QStringLiteral("grasp"));
    hand_->setPose(onCircle(0.0));
    QTest::keyPress(window_, Qt::Key_F9);
    QVERIFY(window_->cursorTools().isGrasping(kRight));
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    for (int i = 1; i <= 50; ++i)
        hand_->setPose(onCircle(0.0) + Eigen::Vector3d(i, 0, 0)); // coalesced per frame
    QTest::keyRelease(window_, Qt::Key_F9);
    QVERIFY(!window_->cursorTools().isGrasping(kRight));
    QVERIFY(
        (d.hoop(hoop.id)->pose.position - (hoop.pose.position + Eigen::Vector3d(50, 0, 0))).norm() <
        1e-6);
    d.undoStack().undo(); // one undo step for the whole grasp
    QVERIFY((d.hoop(hoop.id)->pose.position - hoop.pose.position).norm() < 1e-6);
}

void TestTrackedHand::dwellStartsAndEndsAStroke() {
    app::DeviceServices::GestureSettings g = devices().gestures();
    g.dwell = true;
    g.dwellSettings = {10.0, 0.3};
    QVERIFY(devices().setGestures(g));
    QVERIFY(!devices().setGestures({true, {0.0, 0.3}, false, kLeft, {40, 60}})); // refused
    QCOMPARE(devices().gestures().dwellSettings.radiusMm, 10.0);
    // Hold still at the start (the tracker keeps streaming the same pose).
    QElapsedTimer clock;
    clock.start();
    while (!window_->cursorTools().isDrawing(kRight) && clock.elapsed() < 3000) {
        hand_->setPose(onCircle(0.0) + Eigen::Vector3d(0, 0, 1.0 * (clock.elapsed() % 3)));
        QTest::qWait(10);
    }
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    QVERIFY2(clock.elapsed() >= 280, qPrintable(QString::number(clock.elapsed())));
    // Draw (no pause long enough to dwell), then hold still at the end.
    for (int i = 1; i <= 60; ++i) {
        hand_->setPose(onCircle(2 * std::numbers::pi * i / 60 * 0.98));
        QTest::qWait(2);
    }
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    clock.restart();
    while (window_->cursorTools().isDrawing(kRight) && clock.elapsed() < 3000) {
        hand_->setPose(onCircle(2 * std::numbers::pi * 0.98));
        QTest::qWait(10);
    }
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    verifyHoopOnCircle();
    // Saved with the settings.
    QCOMPARE(QSettings().value(QStringLiteral("input/trigger/dwell")).toBool(), true);
}

void TestTrackedHand::pinchOfTheHandsDraws() {
    auto* left = new input::ManualCursorSource(kLeft);
    left->setFields(input::CursorState::Pose);
    window_->cursors().addSource(left);
    left->setPose(onCircle(0.0) + Eigen::Vector3d(0, 0, 200));
    left->setValid(true);
    app::DeviceServices::GestureSettings g = devices().gestures();
    g.pinch = true;
    g.pinchWith = kLeft;
    g.pinchSettings = {40.0, 60.0};
    QVERIFY(devices().setGestures(g));
    hand_->setPose(onCircle(0.0));
    QTest::qWait(20);
    QVERIFY(!window_->cursorTools().isDrawing(kRight));
    left->setPose(onCircle(0.0) + Eigen::Vector3d(0, 0, 30)); // fingers together
    QTRY_VERIFY_WITH_TIMEOUT(window_->cursorTools().isDrawing(kRight), 1000);
    for (int i = 1; i <= 60; ++i) {
        const Eigen::Vector3d p = onCircle(2 * std::numbers::pi * i / 60 * 0.98);
        left->setPose(p + Eigen::Vector3d(0, 0, 30));
        hand_->setPose(p);
        QTest::qWait(1);
    }
    QVERIFY(window_->cursorTools().isDrawing(kRight));
    left->setPose(onCircle(0.0) + Eigen::Vector3d(0, 0, 200)); // apart
    QTRY_VERIFY_WITH_TIMEOUT(!window_->cursorTools().isDrawing(kRight), 1000);
    verifyHoopOnCircle();
}

void TestTrackedHand::scriptedButtonOverNatNetPaintsAHoop() {
    dropHand(); // the hand comes from the stream
    // Motive's body 7 "Hand_R" goes round 0.15 m in 2 s around (0.1, 0.4, -0.05) m (metres, Y
    // up: the scene circle above); its A button is down from 1.5 s for a little over a turn.
    QString error;
    const auto script = input::NatNetSimScript::fromJson(
        R"({"rigidBodies": [{"id": 7, "name": "Hand_R",
              "circle": {"center": [0.1, 0.4, -0.05], "radius": 0.15, "periodS": 2.0,
                         "plane": "xz"}}],
            "events": [{"t": 1.5, "body": "Hand_R", "button": "A", "state": "down"},
                       {"t": 3.56, "body": "Hand_R", "button": "A", "state": "up"}]})",
        &error);
    QVERIFY2(script, qPrintable(error));
    input::NatNetSimulator sim;
    input::NatNetSimulator::Options options = natnettest::simOptions({4, 1, 0, 0});
    options.rateHz = 240;
    options.script = *script;
    options.appName = QStringLiteral("Motive");
    QVERIFY2(sim.start(options, &error), qPrintable(error));
    QVERIFY2(devices().connectNatNet(QStringLiteral("127.0.0.1"), sim.commandPort(), &error),
             qPrintable(error));
    devices().assignBody(kRight, {QStringLiteral("Hand_R"), 7});
    // Motive: metres and Y-up without being told.
    QTRY_VERIFY_WITH_TIMEOUT(devices().serverIsMotive(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(window_->document().hoops().size() == 1, 15000);
    // The stroke followed the scripted circle: radius 150 mm around (100, 50, 400) in the
    // scene (the stream's pace on a busy machine sets the point spacing: 20 mm tolerance).
    verifyHoopOnCircle(20.0);
}

void TestTrackedHand::devicesPanelListsBodiesAndAssignsThemByName() {
    dropHand();
    QString error;
    const auto script = input::NatNetSimScript::fromJson(
        R"({"rigidBodies": [
              {"id": 7, "name": "Hand_R", "circle": {"center": [0.3, 1.0, 0], "radius": 0.1}},
              {"id": 8, "name": "Hand_L", "circle": {"center": [-0.3, 1.0, 0], "radius": 0.1}}]})",
        &error);
    QVERIFY2(script, qPrintable(error));
    input::NatNetSimulator sim;
    input::NatNetSimulator::Options options = natnettest::simOptions({4, 2, 0, 0});
    options.script = *script;
    QVERIFY2(sim.start(options, &error), qPrintable(error));
    QVERIFY2(devices().connectNatNet(QStringLiteral("127.0.0.1"), sim.commandPort(), &error),
             qPrintable(error));
    input::CursorHub& hub = window_->cursors();
    for (const QString& hand : {kRight, kLeft})
        hub.setCalibration(hand, input::CursorCalibration::optiTrackYUpMetres());
    app::DevicesDock* dock = window_->docks().devices();
    QTableWidget* table = dock->bodyTable();
    // Both bodies listed, with name, id, tracked and a rate; no cursor yet (ids 1 and 2 are the
    // defaults, and neither streams).
    QTRY_VERIFY_WITH_TIMEOUT(table->rowCount() == 2 && table->item(0, 4) &&
                                 table->item(0, 4)->text().toDouble() > 50,
                             8000);
    QCOMPARE(table->item(0, 0)->text(), QStringLiteral("Hand_R"));
    QCOMPARE(table->item(0, 1)->text(), QStringLiteral("7"));
    QCOMPARE(table->item(0, 2)->text(), QStringLiteral("yes"));
    QCOMPARE(table->item(1, 0)->text(), QStringLiteral("Hand_L"));
    QCOMPARE(table->item(1, 1)->text(), QStringLiteral("8"));
    QVERIFY(table->item(0, 5)->text().isEmpty());
    QTRY_VERIFY2_WITH_TIMEOUT(dock->bodyProblemLabel()->text().contains(
                                  QStringLiteral("right hand: body 1 not in the stream")),
                              qPrintable(dock->bodyProblemLabel()->text()), 3000);
    QVERIFY(!hub.state(kRight) || !hub.state(kRight)->valid);
    // Assign by name in the drop-downs: 7 drives the right hand, 8 the left.
    for (const auto& [cursor, body] : {std::pair{kRight, QStringLiteral("Hand_R (7)")},
                                       std::pair{kLeft, QStringLiteral("Hand_L (8)")}}) {
        QComboBox* chooser = dock->bodyChooser(cursor);
        QVERIFY(chooser);
        const int index = chooser->findText(body);
        QVERIFY2(index >= 0, qPrintable(body));
        chooser->setCurrentIndex(index);
        emit chooser->activated(index);
    }
    QTRY_VERIFY_WITH_TIMEOUT(hub.state(kRight) && hub.state(kRight)->valid && hub.state(kLeft) &&
                                 hub.state(kLeft)->valid,
                             5000);
    QVERIFY(std::abs(std::hypot(hub.state(kRight)->position.x() - 300.0,
                                hub.state(kRight)->position.y()) -
                     100.0) < 0.01);
    QVERIFY(std::abs(
                std::hypot(hub.state(kLeft)->position.x() + 300.0, hub.state(kLeft)->position.y()) -
                100.0) < 0.01);
    QTRY_VERIFY_WITH_TIMEOUT(table->item(0, 5)->text() == kRight, 3000);
    QCOMPARE(table->item(1, 5)->text(), kLeft);
    QTRY_VERIFY_WITH_TIMEOUT(!dock->bodyProblemLabel()->text().contains(kRight), 3000);
    // Remembered per server: reconnecting to the same server assigns them again.
    devices().disconnectNatNet();
    QVERIFY(devices().connectNatNet(QStringLiteral("127.0.0.1"), sim.commandPort(), &error));
    QCOMPARE(devices().assignedBody(kRight).name, QStringLiteral("Hand_R"));
    QCOMPARE(devices().assignedBody(kLeft).name, QStringLiteral("Hand_L"));
    // A body that is not streamed says so, by name.
    devices().assignBody(kRight, {QStringLiteral("Hand_X"), -1});
    QTRY_VERIFY_WITH_TIMEOUT(dock->bodyProblemLabel()->text().contains(
                                 QStringLiteral("right hand: body 'Hand_X' not in the stream")),
                             5000);
    QTRY_VERIFY_WITH_TIMEOUT(!hub.state(kRight)->valid, 3000);
    QVERIFY(dock->bodyChooser(kRight)->currentText().contains(QStringLiteral("not in the stream")));
    QVERIFY(!devices().serverIsMotive()); // natnet-sim by name: no Motive defaults
}

void TestTrackedHand::calibrationForMotive() {
    dropHand();
    QString error;
    const auto script = input::NatNetSimScript::fromJson(
        R"({"rigidBodies": [{"id": 1, "name": "Hand_R", "loop": false,
              "keyframes": [{"t": 0, "position": [0.2, 0.9, -0.1]}]}]})",
        &error);
    QVERIFY2(script, qPrintable(error));
    input::NatNetSimulator sim;
    input::NatNetSimulator::Options options = natnettest::simOptions({4, 1, 0, 0});
    options.script = *script;
    options.appName = QStringLiteral("Motive");
    QVERIFY2(sim.start(options, &error), qPrintable(error));
    QVERIFY(devices().connectNatNet(QStringLiteral("127.0.0.1"), sim.commandPort(), &error));
    input::CursorHub& hub = window_->cursors();
    // Motive's default: metres, Y up -> mm, Z up.
    QTRY_VERIFY_WITH_TIMEOUT(devices().serverIsMotive(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(
        hub.state(kRight) && hub.state(kRight)->valid &&
            (hub.state(kRight)->position - Eigen::Vector3d(200, 100, 900)).norm() < 0.01,
        5000);
    // Set origin here: the hand is at the scene origin now (and saved).
    QVERIFY2(devices().setOriginHere(kRight, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(hub.state(kRight)->position.norm() < 0.01, 3000);
    QVERIFY(QSettings()
                .value(QStringLiteral("input/calibrations"))
                .toByteArray()
                .contains("right hand"));
    // An untracked cursor captures nothing, with a reason.
    QVERIFY(!devices().setOriginHere(kLeft, &error));
    QVERIFY(error.contains(QStringLiteral("not tracked")));
    QVERIFY(!devices().captureAlignmentPoint(kRight, 3, &error));
}

void TestTrackedHand::markersAreLabelledAndCoalesced() {
    views::SceneView* view = window_->viewport();
    QTest::qWait(50);
    QCOMPARE(view->cursorMarkerCount(), 1);
    QCOMPARE(view->cursorMarkerLabels(), QStringList{kRight});
    QTest::keyPress(window_, Qt::Key_F9);
    QTRY_VERIFY_WITH_TIMEOUT(
        view->cursorMarkerLabels().value(0).contains(QStringLiteral("drawing")), 1000);
    // 500 updates at once: the overlays are rebuilt a handful of times, not 500.
    const quint64 before = window_->cursorTools().overlayUpdates();
    for (int i = 0; i < 500; ++i)
        hand_->setPose(onCircle(2 * std::numbers::pi * i / 500 * 0.98));
    QTest::qWait(60);
    const quint64 rebuilt = window_->cursorTools().overlayUpdates() - before;
    QVERIFY2(rebuilt >= 1 && rebuilt <= 10, qPrintable(QString::number(rebuilt)));
    QTest::keyRelease(window_, Qt::Key_F9);
    QCOMPARE(int(window_->document().hoops().size()), 1);
}

void TestTrackedHand::markerIsPaintedOverTheViewWithoutRendering() {
    // The cursor is painted over the rendered view (a transparent overlay), so a moving hand
    // repaints that overlay and never renders the scene again (issue #23, item 8).
    views::SceneView* view = window_->viewport();
    // A part in the scene, so the start panel of the empty scene is not over the views.
    testbuild::addRing(window_->document(), 200, {-400, 0, 0});
    window_->viewLayout().setSingleView(true);
    QTest::qWait(600); // the layout change and the rest-quality render are done
    QTRY_COMPARE(view->cursorMarkerCount(), 1);
    const quint64 frames = view->frameCount();
    const Eigen::Vector3d point(-400, 0, 50); // above the ring, which the view framed
    hand_->setPose(point);
    QTest::qWait(120);
    QCOMPARE(view->frameCount(), frames);
    QVERIFY(view->rect().contains(view->project(point).toPoint()));
    const QPoint at = view->mapTo(window_, view->project(point).toPoint());
    const QPoint away = at + QPoint(60, 60);
    const QImage shown = window_->grab().toImage();
    // Untracked: the marker goes, the scene behind it is what was there.
    const quint64 grabbed = view->frameCount(); // grabbing a view may render it
    hand_->setValid(false);
    QTRY_COMPARE(view->cursorMarkerCount(), 0);
    QTest::qWait(60);
    QCOMPARE(view->frameCount(), grabbed); // hiding the marker did not render the scene
    const QImage gone = window_->grab().toImage();
    const qreal dpr = shown.devicePixelRatio();
    auto pixel = [dpr](const QImage& image, const QPoint& p) {
        return image.pixelColor((QPointF(p) * dpr).toPoint());
    };
    const QColor a = pixel(shown, at), b = pixel(gone, at);
    const int difference = std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
                           std::abs(a.blue() - b.blue());
    QVERIFY2(difference > 60,
             qPrintable(QStringLiteral("marker %1, scene %2").arg(a.name(), b.name())));
    QCOMPARE(pixel(shown, away), pixel(gone, away));
    window_->viewLayout().setSingleView(false);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestTrackedHand test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_tracked_hand.moc"
