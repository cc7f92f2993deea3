// The working plane of the Paint and Tongs tools on a real editor window: drawn while either is
// active (at the Paint tool's working height, at the grabbed hoop's height for Tongs), in the views
// that do not see it edge-on; a Tongs drag in the Perspective view keeps the hoop in that plane,
// an Alt+drag changes only its height.
#include "Builders.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "tools/PaintTool.h"
#include "tools/ToolManager.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

namespace {

model::HoopId addRing(model::Document& d, double diameter, const Eigen::Vector3d& position) {
    model::Hoop hoop = testbuild::circle(diameter, position);
    hoop.name = QStringLiteral("Ring");
    hoop.shape.profile.width = hoop.shape.profile.height = 12.0;
    return testbuild::addHoop(d, hoop);
}

} // namespace

class TestWorkingPlane : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void paintAndTongsShowThePlane();
    void tongsDragInPerspectiveKeepsHeightAltChangesIt();

private:
    void activate(const QString& name);
    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
};

void TestWorkingPlane::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
}

void TestWorkingPlane::init() {
    window_ = new app::MainWindow;
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
}

void TestWorkingPlane::cleanup() {
    window_->document().undoStack().setClean(); // no unsaved-changes prompt
    delete window_;
    window_ = nullptr;
}

void TestWorkingPlane::activate(const QString& name) {
    app::ToolManager& tools = window_->tools();
    tools.setActiveTool(tools.tool(name));
    QCOMPARE(tools.activeTool()->name(), name);
}

void TestWorkingPlane::paintAndTongsShowThePlane() {
    model::Document& d = window_->document();
    const QList<views::SceneView*> views = window_->viewLayout().views();
    for (views::SceneView* view : views) {
        view->setCameraPreset(view->cameraPreset());
        (void)view->grabFramebuffer();
    }
    activate(QStringLiteral("Selector"));
    for (views::SceneView* view : views)
        QVERIFY(!view->workingPlaneShown());

    activate(QStringLiteral("Paint"));
    auto* paint = static_cast<app::PaintTool*>(window_->tools().activeTool());
    const double ground = d.scene().groundHeightMm;
    for (views::SceneView* view : views) {
        QVERIFY(view->workingPlaneShown());
        QCOMPARE(view->workingPlaneHeight(), ground + paint->workingHeight());
    }
    QVERIFY(views[0]->workingPlaneDrawn());  // perspective
    QVERIFY(views[1]->workingPlaneDrawn());  // top
    QVERIFY(!views[2]->workingPlaneDrawn()); // front: edge-on
    QVERIFY(!views[3]->workingPlaneDrawn()); // side: edge-on
    paint->setWorkingHeight(450.0);
    QCOMPARE(views[0]->workingPlaneHeight(), ground + 450.0);

    const model::HoopId hoop = addRing(d, 300, {0, 0, 260});
    window_->selection().select(views::SelectionItem::hoop(hoop));
    activate(QStringLiteral("Tongs"));
    QCOMPARE(views[0]->workingPlaneHeight(), 260.0); // the selected hoop's height
    activate(QStringLiteral("Selector"));
    for (views::SceneView* view : views)
        QVERIFY(!view->workingPlaneShown());
}

void TestWorkingPlane::tongsDragInPerspectiveKeepsHeightAltChangesIt() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::ViewLayout& layout = window_->viewLayout();
    views::SceneView* perspective = layout.views()[0];
    layout.setActiveView(perspective);
    layout.setSingleView(true);
    QApplication::processEvents();
    perspective->setCameraPreset(views::CameraPreset::Iso);
    (void)perspective->grabFramebuffer();
    activate(QStringLiteral("Tongs"));

    // Grab the front of the ring (the point nearest the camera on its centreline).
    const sweep::HoopSolid& solid = d.solid(hoop);
    QPoint grab;
    bool found = false;
    for (int i = 0; i < 16 && !found; ++i) {
        const Eigen::Vector3d p =
            d.hoopTransform(hoop) * solid.frameAt(i / 16.0 * solid.length()).origin;
        grab = perspective->project(p).toPoint();
        const views::PickResult hit = perspective->pickAt(grab);
        found = hit.hit && hit.item == views::SelectionItem::hoop(hoop);
    }
    QVERIFY(found);

    const Eigen::Vector3d start = d.hoop(hoop)->pose.position;
    QTest::mousePress(perspective, Qt::LeftButton, Qt::NoModifier, grab);
    for (int i = 1; i <= 8; ++i)
        QTest::mouseMove(perspective, grab + QPoint(8 * i, -4 * i));
    QTest::mouseRelease(perspective, Qt::LeftButton, Qt::NoModifier, grab + QPoint(64, -32));
    const Eigen::Vector3d moved = d.hoop(hoop)->pose.position;
    QVERIFY2((moved - start).head<2>().norm() > 20.0, "the hoop did not follow the drag");
    QVERIFY2(std::abs(moved.z() - start.z()) < 1e-6,
             qPrintable(QString::number(moved.z() - start.z())));
    QVERIFY(perspective->workingPlaneShown());

    // Alt+drag upwards: the same hoop goes up, nothing else changes.
    QPoint grab2;
    found = false;
    for (int i = 0; i < 16 && !found; ++i) {
        const Eigen::Vector3d p =
            d.hoopTransform(hoop) * solid.frameAt(i / 16.0 * solid.length()).origin;
        grab2 = perspective->project(p).toPoint();
        const views::PickResult hit = perspective->pickAt(grab2);
        found = hit.hit && hit.item == views::SelectionItem::hoop(hoop);
    }
    QVERIFY(found);
    QTest::mousePress(perspective, Qt::LeftButton, Qt::AltModifier, grab2);
    for (int i = 1; i <= 8; ++i)
        QTest::mouseMove(perspective, grab2 + QPoint(0, -6 * i));
    QTest::mouseRelease(perspective, Qt::LeftButton, Qt::AltModifier, grab2 + QPoint(0, -48));
    const Eigen::Vector3d lifted = d.hoop(hoop)->pose.position;
    QVERIFY2(lifted.z() - moved.z() > 10.0, qPrintable(QString::number(lifted.z() - moved.z())));
    QVERIFY((lifted - moved).head<2>().norm() < 1e-6);
    // The plane followed the hoop up while dragging, and is at its height after.
    QVERIFY(std::abs(perspective->workingPlaneHeight() - lifted.z()) < 1e-6);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestWorkingPlane test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_working_plane.moc"
