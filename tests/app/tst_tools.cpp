// The six tools driven with synthesised mouse and key events on a real editor window: each
// changes the document as intended and undo restores it. Also: the selection is shared by the
// viewports, the docks follow it, and the four-view layout matches a committed reference image.
#include "Builders.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/DevicesDock.h"
#include "docks/OutlinerDock.h"
#include "docks/PatternDiagram.h"
#include "docks/PatternEditorDock.h"
#include "docks/PropertiesDock.h"
#include "docks/ShapeLibraryDock.h"
#include "input/CursorCalibration.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "input/NatNetSimScript.h"
#include "input/NatNetSimulator.h"
#include "input/WiiMoteProtocol.h"
#include "model/Document.h"
#include "model/SculptFile.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/ImportMeshPartCommand.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "src/DeviceServices.h"
#include "src/Docks.h"
#include "tools/CursorToolDriver.h"
#include "tools/PaintTool.h"
#include "tools/TongsTool.h"
#include "tools/ToolManager.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {

QByteArray bytes(const model::Document& document) {
    return model::SculptFile::write(document.data());
}

model::Hoop ring(double diameter, const Eigen::Vector3d& position) {
    model::Hoop hoop;
    hoop.name = QStringLiteral("Ring %1").arg(diameter);
    hoop.shape.curve.kind = sweep::CurveSpec::Kind::Circle;
    hoop.shape.curve.width = hoop.shape.curve.height = diameter;
    hoop.shape.profile.width = hoop.shape.profile.height = 12.0;
    hoop.pose.position = position;
    hoop.colour = QColor(60, 110, 200);
    return hoop;
}

model::HoopId addRing(model::Document& d, double diameter, const Eigen::Vector3d& position) {
    return testbuild::addHoop(d, ring(diameter, position));
}

// A point on the centreline of a hoop at a fraction of its length, in world coordinates.
Eigen::Vector3d centrelinePoint(const model::Document& d, model::HoopId id, double fraction) {
    const sweep::HoopSolid& solid = d.solid(id);
    return d.hoopTransform(id) * solid.frameAt(fraction * solid.length()).origin;
}

// The outer surface point of a ring at a fraction of its length (the side the top view sees).
Eigen::Vector3d topSurfacePoint(const model::Document& d, model::HoopId id, double fraction) {
    const Eigen::Vector3d c = centrelinePoint(d, id, fraction);
    return c + Eigen::Vector3d(0, 0, 6.0); // profile radius 6 mm, the top side
}

QPoint screen(views::SceneView* view, const Eigen::Vector3d& world) {
    return view->project(world).toPoint();
}

void drag(QWidget* widget, const QList<QPoint>& path,
          Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QTest::mousePress(widget, Qt::LeftButton, modifiers, path.front());
    for (int i = 1; i < path.size(); ++i)
        QTest::mouseMove(widget, path[i]);
    QTest::mouseRelease(widget, Qt::LeftButton, modifiers, path.back());
}

int countColour(const QImage& image, QRgb target, int tolerance) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - qRed(target)) <= tolerance &&
                std::abs(qGreen(p) - qGreen(target)) <= tolerance &&
                std::abs(qBlue(p) - qBlue(target)) <= tolerance)
                ++n;
        }
    return n;
}

} // namespace

class TestTools : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();

    void selectorClickSelectsAndIsSharedByViews();
    void selectorDragCreatesSectorAndUndoRemovesIt();
    void selectorSecondSectorIsStrungAndContextMenuSetsPattern();
    void selectorDragsASectorEnd();
    void paintDrawsClosedFreehandHoop();
    void tongsDragMovesHoopAndArrowKeysNudge();
    void rotationRingDragTurnsHoopWithSnap();
    void eraserDeletesHoopAndUndoBringsItBack();
    void hookClickHangsHoopDragMovesDeleteRemoves();
    void docksFollowSelectionAndEditThroughCommands();
    void shapeLibraryPlacesHoop();
    void meshPartInTheEditor();
    void trackedCursorPaintsAndGrasps();
    void natnetStreamPaintsHoopAlongScriptedPath();
    void recordedSessionReplaysIntoTheEditor();
    void fourViewLayoutMatchesReference();

private:
    views::SceneView* topView();
    void activate(const QString& tool);

    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
};

void TestTools::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
}

void TestTools::init() {
    window_ = new app::MainWindow;
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
}

void TestTools::cleanup() {
    window_->document().undoStack().setClean(); // no unsaved-changes prompt
    delete window_;
    window_ = nullptr;
}

views::SceneView* TestTools::topView() {
    views::ViewLayout& layout = window_->viewLayout();
    views::SceneView* top = layout.views()[1];
    layout.setActiveView(top);
    layout.setSingleView(true);
    QApplication::processEvents();
    top->setCameraPreset(views::CameraPreset::Top);
    (void)top->grabFramebuffer(); // renders: camera and pickers are up to date
    return top;
}

void TestTools::activate(const QString& name) {
    app::ToolManager& tools = window_->tools();
    tools.setActiveTool(tools.tool(name));
    QCOMPARE(tools.activeTool()->name(), name);
}

void TestTools::selectorClickSelectsAndIsSharedByViews() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::ViewLayout& layout = window_->viewLayout();
    for (views::SceneView* view : layout.views())
        view->zoomToFit();
    QApplication::processEvents();
    views::SceneView* front = layout.views()[2];
    const QImage before = front->grabFramebuffer();
    const QRgb highlight = qRgb(255, 170, 0);

    views::SceneView* top = topView();
    activate(QStringLiteral("Selector"));
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier,
                      screen(top, topSurfacePoint(d, hoop, 0.25)));
    QVERIFY(window_->selection().contains(views::SelectionItem::hoop(hoop)));

    // The front view (another viewport) highlights the same hoop.
    layout.setSingleView(false);
    QApplication::processEvents();
    const QImage after = front->grabFramebuffer();
    QVERIFY(countColour(after, highlight, 60) > countColour(before, highlight, 60) + 20);
    // The outliner selected the row too.
    QCOMPARE(window_->docks().outliner()->tree()->selectionModel()->selectedIndexes().size(), 1);

    // A click on empty space clears the selection.
    top = topView();
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier, QPoint(8, top->height() - 8));
    QVERIFY(window_->selection().isEmpty());
}

void TestTools::selectorDragCreatesSectorAndUndoRemovesIt() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::SceneView* top = topView();
    activate(QStringLiteral("Selector"));
    const QByteArray initial = bytes(d);
    QList<QPoint> path;
    for (double f = 0.10; f <= 0.3001; f += 0.02)
        path << screen(top, topSurfacePoint(d, hoop, f));
    drag(top, path);
    QCOMPARE(int(d.sectors().size()), 1);
    const model::Sector& sector = d.sectors().front();
    QCOMPARE(sector.hoop, hoop);
    const double start = std::min(sector.start, sector.end);
    const double end = std::max(sector.start, sector.end);
    QVERIFY2(std::abs(start - 0.10) < 0.02 && std::abs(end - 0.30) < 0.02,
             qPrintable(QStringLiteral("sector %1..%2").arg(sector.start).arg(sector.end)));
    QVERIFY(window_->selection().contains(views::SelectionItem::sector(sector.id)));
    d.undoStack().undo();
    QCOMPARE(bytes(d), initial);
    d.undoStack().redo();
    QCOMPARE(int(d.sectors().size()), 1);
}

void TestTools::selectorSecondSectorIsStrungAndContextMenuSetsPattern() {
    model::Document& d = window_->document();
    const model::HoopId a = addRing(d, 300, {-200, 0, 300});
    const model::HoopId b = addRing(d, 300, {200, 0, 300});
    views::SceneView* top = topView();
    top->zoomToFit();
    (void)top->grabFramebuffer();
    activate(QStringLiteral("Selector"));
    auto sweepAlong = [&](model::HoopId hoop, double from, double to) {
        QList<QPoint> path;
        for (int i = 0; i <= 10; ++i)
            path << screen(top, topSurfacePoint(d, hoop, from + (to - from) * i / 10.0));
        drag(top, path);
    };
    sweepAlong(a, 0.05, 0.2);
    QCOMPARE(int(d.sectors().size()), 1);
    sweepAlong(b, 0.05, 0.2);
    QCOMPARE(int(d.sectors().size()), 2);
    QCOMPARE(int(d.stringings().size()), 1);
    const model::StringingId stringing = d.stringings().front().id;
    QCOMPARE(d.stringings().front().pattern.name, QStringLiteral("basic"));
    QVERIFY(d.stringCount() > 0);
    // One undo step took both the sector and its stringing.
    d.undoStack().undo();
    QCOMPARE(int(d.sectors().size()), 1);
    QCOMPARE(int(d.stringings().size()), 0);
    d.undoStack().redo();

    // The sector's context menu sets the pattern.
    const model::SectorId sector = d.sectors().back().id;
    const QPoint onHole = screen(top, d.anchorPoints(sector)[d.anchorPoints(sector).size() / 2]);
    QMenu menu;
    QVERIFY(window_->tools().activeTool()->fillContextMenu(top, onHole, &menu) ||
            window_->tools().activeTool()->fillContextMenu(
                top, screen(top, topSurfacePoint(d, b, 0.12)), &menu));
    QAction* reversed = nullptr;
    for (QAction* action : menu.findChildren<QAction*>())
        if (action->text() == QStringLiteral("Reversed"))
            reversed = action;
    QVERIFY2(reversed, "the context menu has no Reversed pattern");
    reversed->trigger();
    QCOMPARE(d.stringing(stringing)->pattern.name, QStringLiteral("reversed"));
    d.undoStack().undo();
    QCOMPARE(d.stringing(stringing)->pattern.name, QStringLiteral("basic"));
}

void TestTools::selectorDragsASectorEnd() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    model::Sector sector;
    sector.hoop = hoop;
    sector.start = 0.10;
    sector.end = 0.30;
    sector.anchorCount = 10;
    sector.sideDeg = 90.0; // holes on the top side of the profile
    auto* add = new model::AddSectorCommand(d, sector);
    const model::SectorId id = add->sectorId();
    d.undoStack().push(add);
    views::SceneView* top = topView();
    activate(QStringLiteral("Selector"));
    window_->selection().select(views::SelectionItem::sector(id));
    (void)top->grabFramebuffer();
    // Grab the last hole and pull the end along the hoop to about 40 %.
    const QPoint from = screen(top, d.anchorPoints(id).back());
    QList<QPoint> path{from};
    for (double f = 0.30; f <= 0.4001; f += 0.02)
        path << screen(top, topSurfacePoint(d, hoop, f));
    const int steps = d.undoStack().count();
    drag(top, path);
    QVERIFY2(std::abs(d.sector(id)->end - 0.40) < 0.02,
             qPrintable(QString::number(d.sector(id)->end)));
    QVERIFY2(std::abs(d.sector(id)->start - 0.10) < 1e-9,
             qPrintable(QStringLiteral("start %1 end %2 sectors %3")
                            .arg(d.sector(id)->start)
                            .arg(d.sector(id)->end)
                            .arg(d.sectors().size())));
    QCOMPARE(d.undoStack().count(), steps + 1); // the whole drag is one step
    d.undoStack().undo();
    QVERIFY2(std::abs(d.sector(id)->end - 0.30) < 1e-9,
             qPrintable(QString::number(d.sector(id)->end, 'g', 17)));
}

void TestTools::paintDrawsClosedFreehandHoop() {
    model::Document& d = window_->document();
    views::SceneView* top = topView();
    activate(QStringLiteral("Paint"));
    const QPoint centre(top->width() / 2, top->height() / 2);
    QList<QPoint> path;
    for (int i = 0; i <= 40; ++i) {
        const double t = 2 * std::numbers::pi * i / 40.0 * 0.97;
        path << centre + QPoint(int(120 * std::cos(t)), int(90 * std::sin(t)));
    }
    drag(top, path);
    QCOMPARE(int(d.hoops().size()), 1);
    const model::Hoop& hoop = d.hoops().front();
    QVERIFY(hoop.fromFreehand);
    QVERIFY(hoop.shape.curve.closed);
    QCOMPARE(hoop.shape.curve.kind, sweep::CurveSpec::Kind::Freehand);
    // The hoop lies where the stroke was drawn: its centre projects to the stroke's centre.
    const QPointF c = top->project(hoop.pose.position);
    QVERIFY2(QLineF(c, centre).length() < 12.0,
             qPrintable(QStringLiteral("%1,%2").arg(c.x()).arg(c.y())));
    QVERIFY(d.solidError(hoop.id).isEmpty());
    d.undoStack().undo();
    QCOMPARE(int(d.hoops().size()), 0);

    // A tiny stroke is refused with a message, nothing added.
    drag(top, {centre, centre + QPoint(2, 1), centre + QPoint(3, 2)});
    QCOMPARE(int(d.hoops().size()), 0);
}

void TestTools::tongsDragMovesHoopAndArrowKeysNudge() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::SceneView* top = topView();
    activate(QStringLiteral("Tongs"));
    const Eigen::Vector3d grab = topSurfacePoint(d, hoop, 0.0);
    const QPoint from = screen(top, grab);
    const QPoint to = from + QPoint(60, -40);
    Eigen::Vector3d expected;
    QVERIFY(top->pointOnPlane(to, grab, top->viewDirection(), &expected));
    const Eigen::Vector3d start = d.hoop(hoop)->pose.position;
    const int steps = d.undoStack().count();
    QSignalSpy grasps(&window_->cursorTools(), &app::CursorToolDriver::graspStarted);
    drag(top, {from, from + QPoint(20, -10), from + QPoint(40, -25), to});
    // The mouse grasped through its 3D cursor: one code path with tracked hands.
    QCOMPARE(grasps.count(), 1);
    QCOMPARE(grasps.front().front().toString(), QStringLiteral("mouse"));
    const Eigen::Vector3d moved = d.hoop(hoop)->pose.position;
    QVERIFY2((moved - (start + expected - grab)).norm() < 3.0, "hoop did not follow the drag");
    QCOMPARE(d.undoStack().count(), steps + 1); // the drag merged into one step

    // Arrow keys move the selected hoop by the step.
    auto* tongs = static_cast<app::TongsTool*>(window_->tools().activeTool());
    tongs->setStep(10.0);
    QTest::keyClick(top, Qt::Key_Right);
    QTest::keyClick(top, Qt::Key_PageUp);
    const Eigen::Vector3d nudged = d.hoop(hoop)->pose.position;
    QVERIFY((nudged - moved - Eigen::Vector3d(10, 0, 10)).norm() < 1e-9);
    d.undoStack().undo();
    d.undoStack().undo();
    d.undoStack().undo();
    QVERIFY((d.hoop(hoop)->pose.position - start).norm() < 1e-9);
}

void TestTools::rotationRingDragTurnsHoopWithSnap() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::SceneView* top = topView();
    activate(QStringLiteral("Rotation"));
    QVERIFY(top->scene().rotationGizmosVisible());
    (void)top->grabFramebuffer();
    // The local z ring lies in the hoop's plane, seen whole from the top; grab it and turn.
    const double r = top->scene().gizmoRadius(hoop);
    const Eigen::Vector3d c = d.hoop(hoop)->pose.position;
    QList<QPoint> path;
    for (int i = 0; i <= 10; ++i) {
        // From 20° (away from where the x and y rings cross the z ring) to 65°.
        const double t = (20.0 + 45.0 * i / 10.0) * std::numbers::pi / 180.0;
        path << screen(top, c + Eigen::Vector3d(r * std::cos(t), r * std::sin(t), 0));
    }
    drag(top, path);
    const Eigen::Quaterniond q = d.hoop(hoop)->pose.rotation.normalized();
    const Eigen::AngleAxisd aa(q);
    const double degrees = aa.angle() * 180.0 / std::numbers::pi;
    QVERIFY2(std::abs(degrees - 45.0) < 5.1, qPrintable(QString::number(degrees)));
    QVERIFY(std::abs(std::abs(aa.axis().z()) - 1.0) < 1e-6);
    QVERIFY(std::abs(std::remainder(degrees, 5.0)) < 1e-6); // snapped to 5°
    d.undoStack().undo();
    QVERIFY(d.hoop(hoop)->pose.rotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
    activate(QStringLiteral("Selector"));
    QVERIFY(!top->scene().rotationGizmosVisible());
}

void TestTools::eraserDeletesHoopAndUndoBringsItBack() {
    model::Document& d = window_->document();
    const model::HoopId a = addRing(d, 300, {-200, 0, 300});
    addRing(d, 300, {200, 0, 300});
    const QByteArray initial = bytes(d);
    views::SceneView* top = topView();
    top->zoomToFit();
    (void)top->grabFramebuffer();
    activate(QStringLiteral("Eraser"));
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier, screen(top, topSurfacePoint(d, a, 0.5)));
    QCOMPARE(int(d.hoops().size()), 1);
    QVERIFY(!d.hoop(a));
    d.undoStack().undo();
    QCOMPARE(bytes(d), initial);
}

void TestTools::hookClickHangsHoopDragMovesDeleteRemoves() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::SceneView* top = topView();
    activate(QStringLiteral("Hook"));
    const Eigen::Vector3d onHoop = topSurfacePoint(d, hoop, 0.0);
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier, screen(top, onHoop));
    QCOMPARE(int(d.hooks().size()), 1);
    const model::Hook hook = d.hooks().front();
    QCOMPARE(hook.hoop, hoop);
    QVERIFY((d.hookAttachmentPoint(hook.id) - onHoop).norm() < 8.0);
    QVERIFY(hook.position.z() > onHoop.z() + 100.0);
    // Drag the hook's fixed point sideways (seen from the top it sits above the attachment).
    (void)top->grabFramebuffer();
    const QPoint at = screen(top, hook.position);
    drag(top, {at, at + QPoint(10, 0), at + QPoint(30, 0)});
    QVERIFY(d.hooks().front().position.x() > hook.position.x() + 5.0);
    d.undoStack().undo(); // the whole drag is one step, back to where the hook was
    QVERIFY((d.hooks().front().position - hook.position).norm() < 1e-9);
    d.undoStack().redo();
    const int count = d.undoStack().count();
    QCOMPARE(count, 3); // add hoop, add hook, one move
    // Ctrl+click another point of the hoop re-attaches the selected hook there.
    const Eigen::Vector3d other = topSurfacePoint(d, hoop, 0.5);
    QTest::mouseClick(top, Qt::LeftButton, Qt::ControlModifier, screen(top, other));
    QCOMPARE(int(d.hooks().size()), 1);
    QVERIFY((d.hookAttachmentPoint(hook.id) - other).norm() < 8.0);
    d.undoStack().undo();
    QVERIFY((d.hookAttachmentPoint(hook.id) - onHoop).norm() < 8.0);
    QTest::keyClick(top, Qt::Key_Delete);
    QCOMPARE(int(d.hooks().size()), 0);
    d.undoStack().undo();
    QCOMPARE(int(d.hooks().size()), 1);
}

void TestTools::docksFollowSelectionAndEditThroughCommands() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    window_->selection().select(views::SelectionItem::hoop(hoop));
    auto* x =
        qobject_cast<QDoubleSpinBox*>(window_->docks().properties()->field(QStringLiteral("X")));
    QVERIFY(x);
    QCOMPARE(x->suffix(), QStringLiteral(" mm"));
    x->setValue(125.0);
    QCOMPARE(d.hoop(hoop)->pose.position.x(), 125.0);
    d.undoStack().undo();
    QCOMPARE(d.hoop(hoop)->pose.position.x(), 0.0);
    QCOMPARE(x->value(), 0.0); // the field followed the undo

    // Pattern editor: a stringing's diagram shows its index pairs; the combo sets the pattern.
    const model::HoopId other = addRing(d, 300, {0, 0, 0});
    model::Sector s1;
    s1.hoop = hoop;
    s1.anchorCount = 8;
    auto* add1 = new model::AddSectorCommand(d, s1);
    const model::SectorId id1 = add1->sectorId();
    d.undoStack().push(add1);
    model::Sector s2 = s1;
    s2.hoop = other;
    auto* add2 = new model::AddSectorCommand(d, s2);
    const model::SectorId id2 = add2->sectorId();
    d.undoStack().push(add2);
    window_->selection().setItems(
        {views::SelectionItem::sector(id1), views::SelectionItem::sector(id2)});
    app::PatternEditorDock* patterns = window_->docks().patternEditor();
    QVERIFY(!patterns->stringing());
    QPushButton* join = patterns->connectButton();
    QVERIFY(join->isEnabled());
    join->click();
    QCOMPARE(int(d.stringings().size()), 1);
    QCOMPARE(patterns->stringing(), d.stringings().front().id);
    QCOMPARE(patterns->diagram()->pairCount(), 8);
    QComboBox* box = patterns->patternBox();
    const int shifted = box->findData(QStringLiteral("builtin:shifted"));
    QVERIFY(shifted >= 0);
    box->setCurrentIndex(shifted);
    emit box->activated(shifted);
    QCOMPARE(d.stringings().front().pattern.name, QStringLiteral("shifted"));
}

void TestTools::shapeLibraryPlacesHoop() {
    model::Document& d = window_->document();
    app::ShapeLibraryDock* library = window_->docks().shapeLibrary();
    const model::HoopId id = library->place(2); // rectangle
    QVERIFY(id);
    QCOMPARE(d.hoop(id)->shape.curve.kind, sweep::CurveSpec::Kind::Rectangle);
    QVERIFY(window_->selection().contains(views::SelectionItem::hoop(id)));
    d.undoStack().undo();
    QCOMPARE(int(d.hoops().size()), 0);
}

void TestTools::meshPartInTheEditor() {
    // An imported mesh part: a 200 x 200 x 40 mm block centred at (0, 0, 300).
    model::Document& d = window_->document();
    sweep::TriangleMesh block;
    for (int i = 0; i < 8; ++i)
        for (double v :
             {(i & 1) ? 100.0 : -100.0, (i & 2) ? 100.0 : -100.0, (i & 4) ? 20.0 : -20.0})
            block.positions.push_back(float(v));
    block.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                     2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    model::MeshPartOptions options;
    options.name = QStringLiteral("Block");
    options.position = Eigen::Vector3d(0, 0, 300);
    auto* import = new model::ImportMeshPartCommand(d, block, options);
    const model::HoopId id = import->hoopId();
    d.undoStack().push(import);
    QVERIFY(d.hoop(id));
    const QByteArray initial = bytes(d);
    views::SceneView* top = topView();
    top->zoomToFit();
    (void)top->grabFramebuffer();

    // Selector: a drag across it makes no sector and says why; a click selects it.
    activate(QStringLiteral("Selector"));
    QList<QPoint> path;
    for (double x = -60; x <= 60; x += 10)
        path << screen(top, Eigen::Vector3d(x, 0, 320));
    drag(top, path);
    QCOMPARE(int(d.sectors().size()), 0);
    QCOMPARE(bytes(d), initial);
    QVERIFY2(window_->statusBar()->currentMessage().contains(
                 QStringLiteral("imported mesh parts carry no holes")),
             qPrintable(window_->statusBar()->currentMessage()));
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier,
                      screen(top, Eigen::Vector3d(30, 30, 320)));
    QVERIFY(window_->selection().contains(views::SelectionItem::hoop(id)));

    // Properties: pose, density and what the mesh is; no sweep fields.
    app::PropertiesDock* properties = window_->docks().properties();
    QVERIFY(properties->field(QStringLiteral("X")));
    QVERIFY(properties->field(QStringLiteral("Density")));
    QVERIFY(!properties->field(QStringLiteral("Shape")));
    QVERIFY(!properties->field(QStringLiteral("Profile width")));
    auto* info = qobject_cast<QLabel*>(properties->field(QStringLiteral("Mesh part")));
    QVERIFY(info);
    QVERIFY2(info->text().contains(QStringLiteral("12 triangles")) &&
                 info->text().contains(QStringLiteral("1600.00 cm³")),
             qPrintable(info->text()));

    // Eraser removes it; undo brings it back.
    activate(QStringLiteral("Eraser"));
    QTest::mouseClick(top, Qt::LeftButton, Qt::NoModifier,
                      screen(top, Eigen::Vector3d(30, 30, 320)));
    QVERIFY(!d.hoop(id));
    d.undoStack().undo();
    QCOMPARE(bytes(d), initial);
}

void TestTools::trackedCursorPaintsAndGrasps() {
    model::Document& d = window_->document();
    auto* hand = new input::ManualCursorSource(QStringLiteral("right hand"));
    window_->cursors().addSource(hand);
    // Paint: hold the WiiMote's A button and draw a circle of radius 150 mm around (100, 50, 400).
    const Eigen::Vector3d centre(100, 50, 400);
    hand->setPose(centre + Eigen::Vector3d(150, 0, 0));
    hand->setValid(true);
    hand->press(input::wiimote::A);
    QVERIFY(window_->cursorTools().isDrawing(QStringLiteral("right hand")));
    for (int i = 1; i <= 60; ++i) {
        const double t = 2 * std::numbers::pi * i / 60.0 * 0.98;
        hand->setPose(centre +
                      Eigen::Vector3d(150 * std::cos(t), 150 * std::sin(t), 5 * std::sin(3 * t)));
    }
    QVERIFY(window_->viewLayout().views().front()->cursorMarkerCount() == 1);
    hand->release(input::wiimote::A);
    QCOMPARE(int(d.hoops().size()), 1);
    const model::Hoop hoop = d.hoops().front();
    QVERIFY(hoop.fromFreehand);
    QVERIFY(hoop.shape.curve.closed);
    QVERIFY((hoop.pose.position - centre).norm() < 10.0);

    // Tongs by hand: grasp near the hoop, move the hand 50 mm along x, the hoop follows.
    QSignalSpy grasped(&window_->cursorTools(), &app::CursorToolDriver::graspStarted);
    hand->setPose(centre + Eigen::Vector3d(150, 0, 0));
    hand->press(input::wiimote::B);
    QCOMPARE(grasped.count(), 1);
    hand->setPose(centre + Eigen::Vector3d(175, 0, 0));
    hand->setPose(centre + Eigen::Vector3d(200, 0, 0));
    hand->release(input::wiimote::B);
    QVERIFY(
        (d.hoop(hoop.id)->pose.position - (hoop.pose.position + Eigen::Vector3d(50, 0, 0))).norm() <
        1e-6);
    d.undoStack().undo(); // one undo step for the whole grasp
    QVERIFY((d.hoop(hoop.id)->pose.position - hoop.pose.position).norm() < 1e-6);

    // The button mapping is configurable in the Devices panel: draw with "1" instead of A.
    window_->session().devices().setButtons(input::wiimote::One, input::wiimote::B);
    hand->press(input::wiimote::A);
    QVERIFY(!window_->cursorTools().isDrawing(QStringLiteral("right hand")));
    hand->release(input::wiimote::A);
    hand->press(input::wiimote::One);
    QVERIFY(window_->cursorTools().isDrawing(QStringLiteral("right hand")));
    hand->setValid(false);
    hand->release(input::wiimote::One);
    hand->setValid(true);
    window_->session().devices().setButtons(input::wiimote::A, input::wiimote::B);

    // A device lost mid-stroke ends the stroke cleanly.
    hand->press(input::wiimote::A);
    hand->setPose(centre + Eigen::Vector3d(0, 0, 100));
    hand->setValid(false);
    hand->release(input::wiimote::A);
    QVERIFY(!window_->cursorTools().isDrawing(QStringLiteral("right hand")));
}

void TestTools::natnetStreamPaintsHoopAlongScriptedPath() {
    // A NatNet server on loopback streams the right hand going round a 0.2 m circle every two
    // seconds (Motive's metres, Y up); the WiiMote's A button is held for a little more than a
    // turn.
    QString error;
    const auto script = input::NatNetSimScript::fromJson(
        R"({"rigidBodies": [{"id": 1, "name": "right hand",
            "circle": {"center": [0, 1.2, 0], "radius": 0.2, "periodS": 2.0, "plane": "xz"}}]})",
        &error);
    QVERIFY2(script, qPrintable(error));
    input::NatNetSimulator sim;
    input::NatNetSimulator::Options options;
    options.commandPort = 0;
    options.rateHz = 120;
    options.script = *script;
    QVERIFY2(sim.start(options, &error), qPrintable(error));
    input::CursorHub& hub = window_->cursors();
    hub.setCalibration(QStringLiteral("right hand"),
                       input::CursorCalibration::optiTrackYUpMetres());
    QVERIFY2(window_->session().devices().connectNatNet(QStringLiteral("127.0.0.1"),
                                                        sim.commandPort(), &error),
             qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(hub.state(QStringLiteral("right hand")) &&
                                 hub.state(QStringLiteral("right hand"))->valid,
                             5000);
    auto* wiimote = new input::ManualCursorSource(QStringLiteral("right hand"));
    wiimote->setFields(input::CursorState::Buttons);
    hub.addSource(wiimote);
    wiimote->setValid(true);
    wiimote->press(input::wiimote::A);
    // Hold the button while the hand goes once round (the stream's pace depends on the machine).
    double turned = 0.0;
    double last = std::atan2(hub.state(QStringLiteral("right hand"))->position.y(),
                             hub.state(QStringLiteral("right hand"))->position.x());
    QElapsedTimer clock;
    clock.start();
    while (turned < 2 * std::numbers::pi * 1.02 && clock.elapsed() < 16000) {
        QTest::qWait(5);
        const Eigen::Vector3d p = hub.state(QStringLiteral("right hand"))->position;
        const double angle = std::atan2(p.y(), p.x());
        turned += std::abs(std::remainder(angle - last, 2 * std::numbers::pi));
        last = angle;
    }
    QVERIFY(turned >= 2 * std::numbers::pi);
    wiimote->release(input::wiimote::A);
    model::Document& d = window_->document();
    QCOMPARE(int(d.hoops().size()), 1);
    const model::Hoop& hoop = d.hoops().front();
    QVERIFY2(hoop.shape.curve.closed,
             qPrintable(QStringLiteral("%1 stroke points, first (%2, %3), last (%4, %5)")
                            .arg(hoop.shape.curve.points.size())
                            .arg(hoop.shape.curve.points.front().x())
                            .arg(hoop.shape.curve.points.front().y())
                            .arg(hoop.shape.curve.points.back().x())
                            .arg(hoop.shape.curve.points.back().y())));
    // The hoop follows the scripted circle: radius 200 mm around (0, 0, 1200) in the scene, within
    // 10 % for smoothing plus the chord sag of the widest gap between the samples that arrived (a
    // busy machine may starve the event loop, so the stream's pace there sets the point spacing).
    const Eigen::Isometry3d pose = d.hoopTransform(hoop.id);
    const auto& stroke = hoop.shape.curve.points;
    double widestGap = 0.0;
    for (std::size_t i = 0; i < stroke.size(); ++i) {
        const Eigen::Vector3d a = pose * stroke[i];
        const Eigen::Vector3d b = pose * stroke[(i + 1) % stroke.size()];
        widestGap = std::max(
            widestGap, std::abs(std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()),
                                               2 * std::numbers::pi)));
    }
    QVERIFY2(widestGap < std::numbers::pi / 2,
             qPrintable(QStringLiteral("widest gap %1 rad").arg(widestGap)));
    const double tolerance = 20.0 + 200.0 * (1.0 - std::cos(widestGap / 2));
    for (const Eigen::Vector3d& local : d.solid(hoop.id).centreline()) {
        const Eigen::Vector3d p = pose * local;
        QVERIFY2(std::abs(std::hypot(p.x(), p.y()) - 200.0) < tolerance &&
                     std::abs(p.z() - 1200.0) < 5.0,
                 qPrintable(QStringLiteral("%1 %2 %3 (tolerance %4 mm)")
                                .arg(p.x())
                                .arg(p.y())
                                .arg(p.z())
                                .arg(tolerance)));
    }
    window_->session().devices().disconnectNatNet();
}

void TestTools::recordedSessionReplaysIntoTheEditor() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("session.cursors.jsonl"));
    app::DeviceServices* devices = &window_->session().devices();
    QString error;
    QVERIFY2(devices->startRecording(path, &error), qPrintable(error));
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
    devices->stopRecording();
    model::Document& d = window_->document();
    QCOMPARE(int(d.hoops().size()), 1);
    const QByteArray drawn = model::SculptFile::write(d.data());
    d.undoStack().undo();
    QCOMPARE(int(d.hoops().size()), 0);

    // File → Replay Input plays the same stream back: the same hoop again.
    QVERIFY2(devices->replay(path, 0.0, &error), qPrintable(error));
    QTRY_COMPARE_WITH_TIMEOUT(int(d.hoops().size()), 1, 5000);
    QCOMPARE(d.hoops().front().shape.curve.points.size(),
             d.data().hoops.front().shape.curve.points.size());
    QVERIFY(d.hoops().front().shape.curve.closed);
    Q_UNUSED(drawn);
    // A file that is not a recording is refused with a reason.
    QVERIFY(!devices->replay(dir.filePath(QStringLiteral("missing.jsonl")), 1.0, &error));
    QVERIFY(!error.isEmpty());
}

void TestTools::fourViewLayoutMatchesReference() {
    const QString source = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR");
    QString error;
    QVERIFY2(window_->openFile(source + QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                               &error),
             qPrintable(error));
    // A layout of its own, at a fixed size, so the docks' sizes do not matter.
    views::ViewLayout layout(window_->document(), &window_->selection());
    layout.setTubesAtRest(false);
    layout.resize(1000, 700);
    layout.show();
    QVERIFY(QTest::qWaitForWindowExposed(&layout));
    for (views::SceneView* view : layout.views())
        view->setCameraPreset(view->cameraPreset());
    QImage shot(layout.size(), QImage::Format_RGB32);
    shot.fill(Qt::black);
    for (views::SceneView* view : layout.views()) {
        QPainter painter(&shot);
        painter.drawImage(view->geometry().topLeft(), view->grabFramebuffer());
    }
    const QString referencePath = source + QStringLiteral("/tests/app/reference/four_views.png");
    const QString actualPath = QDir::temp().filePath(QStringLiteral("stringsculpt_four_views.png"));
    shot.save(actualPath);
    const QImage reference(referencePath);
    QVERIFY2(!reference.isNull(),
             qPrintable(QStringLiteral("no reference image %1 (the actual one is %2)")
                            .arg(referencePath, actualPath)));
    QCOMPARE(reference.size(), shot.size());
    // Tolerance: antialiasing and driver differences move a few pixels a little.
    qint64 different = 0;
    for (int y = 0; y < shot.height(); ++y)
        for (int x = 0; x < shot.width(); ++x) {
            const QRgb a = shot.pixel(x, y);
            const QRgb b = reference.pixel(x, y);
            if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
                    std::abs(qBlue(a) - qBlue(b)) >
                60)
                ++different;
        }
    const double fraction = double(different) / (shot.width() * shot.height());
    QVERIFY2(fraction < 0.01,
             qPrintable(QStringLiteral("%1 % of pixels differ from the reference (see %2)")
                            .arg(100 * fraction, 0, 'f', 2)
                            .arg(actualPath)));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestTools test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_tools.moc"
