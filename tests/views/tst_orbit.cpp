// Orbiting a perspective SceneView with synthesised mouse drags: turntable by default (world Z
// stays vertical on screen, no roll, never over the pole), trackball as an option (it rolls), and
// the pivot: the selection's centre, else the point under the cursor, else the focal point.
#include "Builders.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QtTest>

#include <numbers>

namespace {

model::HoopId addRing(model::Document& d, double diameter, const Eigen::Vector3d& position) {
    return testbuild::addRing(d, diameter, position, 12.0);
}

void drag(QWidget* widget, QPoint from, QPoint delta, int steps = 10) {
    QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= steps; ++i)
        QTest::mouseMove(widget, from + delta * i / steps);
    QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, from + delta);
}

// How far world Z leans on screen: the component of Z along the camera's right axis (0: Z is
// vertical on screen), and the same from two projected points (pixels sideways per pixel up).
double zLean(const views::CameraState& camera) {
    const Eigen::Vector3d forward = (camera.focalPoint - camera.position).normalized();
    const Eigen::Vector3d right = forward.cross(camera.viewUp).normalized();
    return std::abs(right.dot(Eigen::Vector3d::UnitZ()));
}

double projectedZLean(const views::SceneView& view, const Eigen::Vector3d& at) {
    const QPointF a = view.project(at);
    const QPointF b = view.project(at + Eigen::Vector3d(0, 0, 100));
    return std::abs(b.x() - a.x()) / std::max(1e-9, std::abs(b.y() - a.y()));
}

} // namespace

class TestOrbit : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void turntableKeepsWorldZVertical();
    void turntableNeverFlipsOverThePole();
    void trackballOptionRolls();
    void pivotIsSelectionElsePointUnderCursor();
    void layoutSetsTheStyleOfEveryView();

private:
    std::unique_ptr<model::Document> document_;
    std::unique_ptr<views::SelectionModel> selection_;
    std::unique_ptr<views::SceneView> view_;
    model::HoopId hoop_;
};

void TestOrbit::init() {
    document_ = std::make_unique<model::Document>();
    hoop_ = addRing(*document_, 300, {0, 0, 300});
    selection_ = std::make_unique<views::SelectionModel>();
    view_ = std::make_unique<views::SceneView>(*document_, selection_.get(),
                                               QStringLiteral("Perspective"),
                                               views::CameraPreset::Iso, false);
    view_->resize(400, 300);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->zoomToFit();
    (void)view_->grabFramebuffer();
}

void TestOrbit::cleanup() {
    view_.reset();
    selection_.reset();
    document_.reset();
}

void TestOrbit::turntableKeepsWorldZVertical() {
    QCOMPARE(view_->orbitStyle(), views::OrbitStyle::Turntable);
    const views::CameraState before = view_->cameraState();
    QVERIFY(zLean(before) < 1e-6); // the Iso preset has no roll
    // A sideways drag from a corner (empty space: the pivot is the focal point).
    drag(view_.get(), QPoint(20, 20), QPoint(120, 0));
    const views::CameraState after = view_->cameraState();
    QVERIFY2((after.position - before.position).norm() > 10.0, "the drag did not orbit");
    // Turned about world Z: the height of the camera above the focal point is unchanged.
    QVERIFY(std::abs((after.position - after.focalPoint).z() -
                     (before.position - before.focalPoint).z()) < 1e-6);
    QVERIFY2(zLean(after) < 1e-6, qPrintable(QString::number(zLean(after))));
    QVERIFY(after.viewUp.z() > 0.0);
    QVERIFY(projectedZLean(*view_, after.focalPoint) < 1e-6);

    // A diagonal drag tilts too, still without roll.
    drag(view_.get(), QPoint(20, 20), QPoint(-60, 50));
    const views::CameraState tilted = view_->cameraState();
    QVERIFY(std::abs((tilted.position - tilted.focalPoint).normalized().z() -
                     (after.position - after.focalPoint).normalized().z()) > 1e-3);
    QVERIFY(zLean(tilted) < 1e-6);
    QVERIFY(projectedZLean(*view_, tilted.focalPoint) < 1e-6);
}

void TestOrbit::turntableNeverFlipsOverThePole() {
    for (int direction : {1, -1}) {
        // Far more than 90° of tilt, up and then down.
        for (int i = 0; i < 4; ++i)
            drag(view_.get(), QPoint(20, 150), QPoint(0, direction * 130));
        const views::CameraState c = view_->cameraState();
        const Eigen::Vector3d forward = (c.focalPoint - c.position).normalized();
        QVERIFY2(std::abs(forward.z()) < std::sin((90.0 - 1.0) * std::numbers::pi / 180.0),
                 qPrintable(QString::number(forward.z())));
        QVERIFY(std::abs(forward.z()) > 0.9); // it did go near the pole
        QVERIFY(c.viewUp.z() > 0.0);          // not upside down
        QVERIFY(zLean(c) < 1e-6);
    }
}

void TestOrbit::trackballOptionRolls() {
    view_->setOrbitStyle(views::OrbitStyle::Trackball);
    QCOMPARE(view_->orbitStyle(), views::OrbitStyle::Trackball);
    drag(view_.get(), QPoint(20, 20), QPoint(120, 0));
    const views::CameraState after = view_->cameraState();
    // The Iso camera looks down, so turning about its own up axis tips world Z on screen.
    QVERIFY2(zLean(after) > 1e-3, qPrintable(QString::number(zLean(after))));
    QVERIFY(projectedZLean(*view_, after.focalPoint) > 1e-3);
}

void TestOrbit::pivotIsSelectionElsePointUnderCursor() {
    // Nothing selected, the press on the hoop: the pivot is the point hit, and it stays put on
    // screen while the camera turns about it.
    const sweep::HoopSolid& solid = document_->solid(hoop_);
    const Eigen::Vector3d onHoop =
        document_->hoopTransform(hoop_) * solid.evaluate(0.75 * solid.length(), 0.0).position;
    const QPoint press = view_->project(onHoop).toPoint();
    const views::PickResult hit = view_->pickAt(press);
    QVERIFY(hit.hit);
    drag(view_.get(), press, QPoint(40, 10));
    QVERIFY(view_->orbitPivot().has_value());
    QVERIFY((*view_->orbitPivot() - hit.world).norm() < 1e-6);
    const QPointF stays = view_->project(hit.world);
    QVERIFY2(std::hypot(stays.x() - press.x(), stays.y() - press.y()) < 1.5,
             "the point under the cursor moved on screen");

    // Empty space: the focal point.
    const views::CameraState camera = view_->cameraState();
    QVERIFY(!view_->pickAt(QPoint(5, 5)).hit);
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    QVERIFY((*view_->orbitPivot() - camera.focalPoint).norm() < 1e-6);

    // A selection: its centre, wherever the press is.
    selection_->select(views::SelectionItem::hoop(hoop_));
    QVERIFY(view_->selectionCentre().has_value());
    QVERIFY((*view_->selectionCentre() - Eigen::Vector3d(0, 0, 300)).norm() < 1.0);
    drag(view_.get(), QPoint(5, 5), QPoint(30, 0));
    QVERIFY((*view_->orbitPivot() - Eigen::Vector3d(0, 0, 300)).norm() < 1.0);
}

void TestOrbit::layoutSetsTheStyleOfEveryView() {
    views::SelectionModel selection;
    views::ViewLayout layout(*document_, &selection);
    QCOMPARE(layout.orbitStyle(), views::OrbitStyle::Turntable);
    layout.setOrbitStyle(views::OrbitStyle::Trackball);
    for (views::SceneView* view : layout.views())
        QCOMPARE(view->orbitStyle(), views::OrbitStyle::Trackball);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestOrbit test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_orbit.moc"
