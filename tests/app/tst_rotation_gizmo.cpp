// The Rotation tool's rings on a real editor window: the ring nearest the cursor in screen space
// is highlighted before the press (in the Front view the top of the green ring is the green ring,
// not the red one seen edge-on there), a drag turns the hoop about that axis with a history text
// naming hoop, angle and axis, and the exact-angles dialog edits the absolute orientation.
#include "Builders.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "tools/RotationTool.h"
#include "tools/ToolManager.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <functional>

#include <cmath>
#include <numbers>

namespace {

model::HoopId addRing(model::Document& d, const QString& name, double diameter,
                      const Eigen::Vector3d& position) {
    model::Hoop hoop = testbuild::circle(diameter, position);
    hoop.name = name;
    hoop.shape.profile.width = hoop.shape.profile.height = 12.0;
    return testbuild::addHoop(d, hoop);
}

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

class TestRotationGizmo : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void hoverInFrontViewPicksTheGreenRingAndADragTurnsAboutIt();
    void exactAnglesDialogEditsTheAbsoluteOrientation();
    void eulerAnglesRoundTrip();

private:
    views::SceneView* frontView();
    app::RotationTool* activateRotation();

    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
};

void TestRotationGizmo::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
}

void TestRotationGizmo::init() {
    window_ = new app::MainWindow;
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
}

void TestRotationGizmo::cleanup() {
    window_->document().undoStack().setClean(); // no unsaved-changes prompt
    delete window_;
    window_ = nullptr;
}

namespace {
/// A move of the mouse without a button, delivered now. QTest::mouseMove without a button only
/// moves the X pointer (QCursor::setPos) and relies on the X server's motion event, which under
/// load can come after the test's next line, or not at all before it.
void hoverTo(QWidget* widget, const QPoint& pos) {
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), QPointF(widget->mapToGlobal(pos)),
                     Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}
} // namespace

views::SceneView* TestRotationGizmo::frontView() {
    views::ViewLayout& layout = window_->viewLayout();
    views::SceneView* front = layout.views()[2];
    layout.setActiveView(front);
    layout.setSingleView(true);
    // The single view takes the whole layout (under load the resize can come a while later).
    (void)QTest::qWaitFor([&] { return front->width() >= layout.width() - 16; }, 3000);
    QTest::qWait(50);
    front->setCameraPreset(views::CameraPreset::Front);
    (void)front->grabFramebuffer();
    return front;
}

app::RotationTool* TestRotationGizmo::activateRotation() {
    app::ToolManager& tools = window_->tools();
    tools.setActiveTool(tools.tool(QStringLiteral("Rotation")));
    return qobject_cast<app::RotationTool*>(tools.activeTool());
}

void TestRotationGizmo::hoverInFrontViewPicksTheGreenRingAndADragTurnsAboutIt() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, QStringLiteral("Ring 2"), 300, {0, 0, 300});
    app::RotationTool* tool = activateRotation();
    QVERIFY(tool);
    tool->setSnapDegrees(5.0);
    views::SceneView* front = frontView();
    views::DocumentScene& scene = front->scene();
    QVERIFY(scene.rotationGizmosVisible());
    QCOMPARE(scene.gizmoHoverAxis(), -1);
    const double r = scene.gizmoRadius(hoop);
    const Eigen::Vector3d c(0, 0, 300);
    auto ringPoint = [&](double degrees) { // on the green (local y) ring: the x-z plane
        return front
            ->project(c +
                      r * Eigen::Vector3d(std::cos(degrees * kDeg), 0, std::sin(degrees * kDeg)))
            .toPoint();
    };
    // Hover over the top of the rings: the red ring (edge-on, a vertical line) ends there too.
    hoverTo(front, ringPoint(90.0) + QPoint(2, 1));
    QCOMPARE(scene.gizmoHoverHoop(), hoop);
    QCOMPARE(scene.gizmoHoverAxis(), 1);
    // Every view highlights the same ring.
    for (views::SceneView* view : window_->viewLayout().views())
        QCOMPARE(view->scene().gizmoHoverAxis(), 1);
    // Away from the rings: no highlight.
    hoverTo(front, front->project(c + Eigen::Vector3d(0.6 * r, 0, 0.3 * r)).toPoint());
    QCOMPARE(scene.gizmoHoverAxis(), -1);

    // Drag the green ring from its top 40° clockwise on screen: +40° about local y.
    const int steps = d.undoStack().count();
    hoverTo(front, ringPoint(90.0));
    QCOMPARE(scene.gizmoHoverAxis(), 1);
    QTest::mousePress(front, Qt::LeftButton, Qt::NoModifier, ringPoint(90.0));
    for (int i = 1; i <= 8; ++i)
        QTest::mouseMove(front, ringPoint(90.0 - 5.0 * i));
    QCOMPARE(scene.gizmoHoverAxis(), 1); // the dragged ring stays highlighted
    QTest::mouseRelease(front, Qt::LeftButton, Qt::NoModifier, ringPoint(50.0));
    const Eigen::AngleAxisd turn(d.hoop(hoop)->pose.rotation.normalized());
    QVERIFY2(std::abs(turn.angle() / kDeg - 40.0) < 1e-6,
             qPrintable(QString::number(turn.angle() / kDeg)));
    QVERIFY((turn.axis() - Eigen::Vector3d::UnitY()).norm() < 1e-6);
    // One undo step, named after the hoop, the angle and the axis.
    QCOMPARE(d.undoStack().count(), steps + 1);
    QCOMPARE(d.undoStack().text(d.undoStack().count() - 1),
             QStringLiteral("Rotate 'Ring 2' 40° about local y"));
    d.undoStack().undo();
    QVERIFY(d.hoop(hoop)->pose.rotation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);

    // Leaving the tool hides the rings and the highlight.
    window_->tools().setActiveTool(window_->tools().tool(QStringLiteral("Selector")));
    QVERIFY(!scene.rotationGizmosVisible());
    QCOMPARE(scene.gizmoHoverAxis(), -1);
}

void TestRotationGizmo::exactAnglesDialogEditsTheAbsoluteOrientation() {
    model::Document& d = window_->document();
    const model::HoopId hoop = addRing(d, QStringLiteral("Ring 2"), 300, {0, 0, 300});
    model::Pose pose = d.hoop(hoop)->pose;
    pose.rotation = app::RotationTool::fromEulerDegrees({10.0, 20.0, 30.0});
    d.undoStack().push(new model::MoveHoopCommand(d, hoop, pose, 0));
    app::RotationTool* tool = activateRotation();
    QVERIFY(tool);

    double shown[3] = {0, 0, 0};
    QString suffix;
    bool found = false;
    // Fill the dialog once it is up (retrying: under load the first timer can come before it).
    std::function<void()> fill;
    fill = [&] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        if (!dialog || dialog->objectName() != QStringLiteral("ExactAnglesDialog")) {
            QTimer::singleShot(20, this, fill);
            return;
        }
        found = true;
        const char* names[3] = {"AngleX", "AngleY", "AngleZ"};
        for (int i = 0; i < 3; ++i) {
            auto* box = dialog->findChild<QDoubleSpinBox*>(QLatin1String(names[i]));
            if (!box)
                return dialog->reject();
            shown[i] = box->value();
            suffix = box->suffix();
        }
        dialog->findChild<QDoubleSpinBox*>(QStringLiteral("AngleZ"))->setValue(-45.0);
        dialog->accept();
    };
    QTimer::singleShot(0, this, fill);
    const int steps = d.undoStack().count();
    tool->editOrientation(window_, hoop);
    QVERIFY(found);
    // It showed the current orientation, not a delta from zero, in degrees.
    QVERIFY(std::abs(shown[0] - 10.0) < 0.01);
    QVERIFY(std::abs(shown[1] - 20.0) < 0.01);
    QVERIFY(std::abs(shown[2] - 30.0) < 0.01);
    QVERIFY(suffix.contains(QStringLiteral("°")));
    // And set the absolute orientation, one undo step.
    QCOMPARE(d.undoStack().count(), steps + 1);
    const Eigen::Quaterniond expected = app::RotationTool::fromEulerDegrees({10.0, 20.0, -45.0});
    QVERIFY(d.hoop(hoop)->pose.rotation.angularDistance(expected) < 1e-4);
    QVERIFY(d.undoStack().text(d.undoStack().count() - 1).contains(QStringLiteral("Ring 2")));
    d.undoStack().undo();
    QVERIFY(d.hoop(hoop)->pose.rotation.angularDistance(pose.rotation) < 1e-9);
}

void TestRotationGizmo::eulerAnglesRoundTrip() {
    for (const Eigen::Vector3d& angles :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-170, 45, 120), Eigen::Vector3d(5, -80, -5),
          Eigen::Vector3d(90, 0, 0), Eigen::Vector3d(0, 0, -90)}) {
        const Eigen::Vector3d back =
            app::RotationTool::eulerDegrees(app::RotationTool::fromEulerDegrees(angles));
        QVERIFY2((back - angles).norm() < 1e-9,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(back.x()).arg(back.y()).arg(back.z())));
    }
    // Gimbal lock (y = 90°): still the same rotation.
    const Eigen::Quaterniond locked = app::RotationTool::fromEulerDegrees({30, 90, 10});
    QVERIFY(app::RotationTool::fromEulerDegrees(app::RotationTool::eulerDegrees(locked))
                .angularDistance(locked) < 1e-6);
    QCOMPARE(app::RotationTool::rotationText(QStringLiteral("Ring 2"), 40.0, 1),
             QStringLiteral("Rotate 'Ring 2' 40° about local y"));
    QCOMPARE(app::RotationTool::rotationText(QStringLiteral("A"), -37.46, 2),
             QStringLiteral("Rotate 'A' -37.5° about local z"));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestRotationGizmo test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_rotation_gizmo.moc"
