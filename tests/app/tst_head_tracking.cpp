// Head-tracked viewing (issue #17) on a real editor window: a ManualCursorSource named "head"
// stands in for the tracked rigid body; for synthetic head positions the active view's camera
// matrices equal Kooima's off-axis frustum (input::headtracking::offAxisView) to 1e-9, each stereo
// eye gets stereoView's frustum, moving the head along the screen's normal changes the projection
// but a world point on the screen's plane stays on the same pixel (the scene stays put in the
// room), presentation mode keeps it, bad input is refused, and turning it off gives the normal
// camera back.
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/DevicesDock.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "input/HeadTracking.h"
#include "model/Document.h"
#include "src/DeviceServices.h"
#include "src/HeadTrackedView.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

namespace ht = input::headtracking;

namespace {

const QString kHead = QStringLiteral("head");

// A 600 × 340 mm screen standing upright in the plane y = -300, facing the viewer at y < -300.
ht::PhysicalScreen testScreen() {
    ht::PhysicalScreen s;
    s.lowerLeft = Eigen::Vector3d(-300, -300, 0);
    s.lowerRight = Eigen::Vector3d(300, -300, 0);
    s.upperLeft = Eigen::Vector3d(-300, -300, 340);
    return s;
}

double maxDiff(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

QString describe(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return QStringLiteral("max |difference| %1").arg(maxDiff(a, b), 0, 'g', 3);
}

} // namespace

class TestHeadTracking : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void cameraIsTheOffAxisFrustum();
    void movingAlongTheNormalKeepsTheScreenPlanePut();
    void stereoEyesGetTheirOwnFrusta();
    void presentationModeKeepsIt();
    void badInputIsRefused();
    void turningItOffGivesTheCameraBack();
    void devicesPanelTurnsItOnOrSaysWhy();

private:
    app::HeadTrackedView& tracking() const { return window_->session().devices().headTracking(); }
    void moveHead(const Eigen::Vector3d& p,
                  const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
        head_->setPose(p, q);
    }
    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
    input::ManualCursorSource* head_ = nullptr;
};

void TestHeadTracking::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
}

void TestHeadTracking::init() {
    QSettings().clear();
    window_ = new app::MainWindow;
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    head_ = new input::ManualCursorSource(kHead);
    window_->cursors().addSource(head_);
    head_->setValid(true);
    moveHead(Eigen::Vector3d(0, -900, 170));
    tracking().setHeadCursor(kHead);
    QString error;
    QVERIFY2(tracking().setScreen(testScreen(), &error), qPrintable(error));
}

void TestHeadTracking::cleanup() {
    tracking().setEnabled(false);
    window_->document().undoStack().setClean(); // no unsaved-changes prompt
    delete window_;
    window_ = nullptr;
}

void TestHeadTracking::cameraIsTheOffAxisFrustum() {
    QString error;
    QVERIFY2(tracking().setEnabled(true, &error), qPrintable(error));
    views::SceneView* view = window_->viewport();
    QVERIFY(view->headTracked());
    const Eigen::Vector3d heads[] = {
        {0, -900, 170}, {250, -700, 400}, {-400, -500, -50}, {10, -310, 100}, {120, -1500, 900}};
    for (const Eigen::Vector3d& p : heads) {
        moveHead(p, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
        const auto expected = ht::offAxisView(testScreen(), p, app::HeadTrackedView::kNearPlaneMm,
                                              app::HeadTrackedView::kFarPlaneMm);
        QVERIFY(expected);
        QVERIFY2(maxDiff(view->viewMatrix(), expected->view) < 1e-9,
                 qPrintable(describe(view->viewMatrix(), expected->view)));
        QVERIFY2(maxDiff(view->projectionMatrix(), expected->projection) < 1e-9,
                 qPrintable(describe(view->projectionMatrix(), expected->projection)));
        // And as VTK renders a frame with it (the frustum is re-applied before each pass).
        view->renderNow();
        QVERIFY2(maxDiff(view->viewMatrix(), expected->view) < 1e-9,
                 qPrintable(describe(view->viewMatrix(), expected->view)));
        QVERIFY2(maxDiff(view->projectionMatrix(), expected->projection) < 1e-9,
                 qPrintable(describe(view->projectionMatrix(), expected->projection)));
    }
    // The screen's corners land on the viewport's corners (project() flips VTK's display y,
    // whose pixel rows run 0..height from the bottom, as height - 1 - y).
    const QSize size = view->size();
    const ht::PhysicalScreen s = testScreen();
    const QPointF ll = view->project(s.lowerLeft);
    const QPointF ur = view->project(s.lowerRight + s.upperLeft - s.lowerLeft);
    QVERIFY2(std::abs(ll.x()) < 1e-6 && std::abs(ll.y() - (size.height() - 1)) < 1e-6,
             qPrintable(QStringLiteral("%1, %2").arg(ll.x()).arg(ll.y())));
    QVERIFY2(std::abs(ur.x() - size.width()) < 1e-6 && std::abs(ur.y() + 1) < 1e-6,
             qPrintable(QStringLiteral("%1, %2").arg(ur.x()).arg(ur.y())));
    QVERIFY(tracking().updatesApplied() >= 5);
}

void TestHeadTracking::movingAlongTheNormalKeepsTheScreenPlanePut() {
    QVERIFY(tracking().setEnabled(true));
    views::SceneView* view = window_->viewport();
    const ht::PhysicalScreen s = testScreen();
    const Eigen::Vector3d onPlane[] = {s.center(), s.lowerLeft + Eigen::Vector3d(100, 0, 50),
                                       s.upperLeft + Eigen::Vector3d(450, 0, -20)};
    const Eigen::Vector3d behind(150, 100, 250); // 400 mm behind the screen, off its axis
    const Eigen::Vector3d start(120, -800, 210);
    moveHead(start);
    view->renderNow();
    const Eigen::Matrix4d projection0 = view->projectionMatrix();
    QPointF pixels0[3];
    for (int i = 0; i < 3; ++i)
        pixels0[i] = view->project(onPlane[i]);
    const QPointF behind0 = view->project(behind);
    for (double step : {-300.0, 250.0, 900.0}) {
        moveHead(start + step * s.normal());
        view->renderNow();
        QVERIFY2(maxDiff(view->projectionMatrix(), projection0) > 1e-3,
                 "the frustum changes with the head's distance");
        for (int i = 0; i < 3; ++i) {
            const QPointF p = view->project(onPlane[i]);
            QVERIFY2(QLineF(p, pixels0[i]).length() < 1e-6,
                     qPrintable(QStringLiteral("point %1 moved %2 px at step %3")
                                    .arg(i)
                                    .arg(QLineF(p, pixels0[i]).length())
                                    .arg(step)));
        }
        // What is not on the screen's plane shows parallax (the test can tell them apart).
        QVERIFY(QLineF(view->project(behind), behind0).length() > 1.0);
    }
}

void TestHeadTracking::stereoEyesGetTheirOwnFrusta() {
    views::SceneView* view = window_->viewport();
    QVERIFY(view->setStereoMode(views::StereoMode::Anaglyph));
    tracking().setEyeDistance(64.0);
    QVERIFY(tracking().setEnabled(true));
    Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
    head.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    head.translation() = Eigen::Vector3d(-80, -750, 260);
    moveHead(head.translation(), Eigen::Quaterniond(head.linear()));
    view->renderNow();
    const auto eyes = ht::stereoView(testScreen(), head, 64.0, app::HeadTrackedView::kNearPlaneMm,
                                     app::HeadTrackedView::kFarPlaneMm);
    QVERIFY(eyes);
    const auto [leftView, leftProjection] = view->renderedEyeMatrices(true);
    const auto [rightView, rightProjection] = view->renderedEyeMatrices(false);
    QVERIFY2(maxDiff(leftView, eyes->left.view) < 1e-9,
             qPrintable(describe(leftView, eyes->left.view)));
    QVERIFY2(maxDiff(leftProjection, eyes->left.projection) < 1e-9,
             qPrintable(describe(leftProjection, eyes->left.projection)));
    QVERIFY2(maxDiff(rightView, eyes->right.view) < 1e-9,
             qPrintable(describe(rightView, eyes->right.view)));
    QVERIFY2(maxDiff(rightProjection, eyes->right.projection) < 1e-9,
             qPrintable(describe(rightProjection, eyes->right.projection)));
    QVERIFY(maxDiff(leftProjection, rightProjection) > 1e-3); // two different frusta
    QVERIFY(view->setStereoMode(views::StereoMode::Off));
}

void TestHeadTracking::presentationModeKeepsIt() {
    QVERIFY(tracking().setEnabled(true));
    window_->setPresentationMode(true);
    views::SceneView* main = window_->viewLayout().views().front();
    QCOMPARE(window_->viewport(), main);
    QVERIFY(main->headTracked());
    const Eigen::Vector3d p(60, -650, 300);
    moveHead(p);
    QTest::qWait(100); // the presentation turntable turns the camera meanwhile
    main->renderNow();
    const auto expected = ht::offAxisView(testScreen(), p, app::HeadTrackedView::kNearPlaneMm,
                                          app::HeadTrackedView::kFarPlaneMm);
    QVERIFY(expected);
    QVERIFY2(maxDiff(main->projectionMatrix() * main->viewMatrix(),
                     expected->projection * expected->view) < 1e-9,
             qPrintable(describe(main->projectionMatrix() * main->viewMatrix(),
                                 expected->projection * expected->view)));
    window_->setPresentationMode(false);
    QVERIFY(window_->viewport()->headTracked());
}

void TestHeadTracking::badInputIsRefused() {
    QString error;
    ht::PhysicalScreen skew = testScreen();
    skew.upperLeft.x() += 100; // not a right angle
    QVERIFY(!tracking().setScreen(skew, &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(tracking().screen().upperLeft, testScreen().upperLeft);
    tracking().setEyeDistance(std::nan(""));
    QCOMPARE(tracking().eyeDistance(), app::HeadTrackedView::kDefaultEyeDistanceMm);
    // Capturing from an untracked pointer is refused, the corner kept.
    error.clear();
    QVERIFY(!tracking().captureCorner(app::HeadTrackedView::LowerLeft, QStringLiteral("nobody"),
                                      &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(tracking().screen().lowerLeft, testScreen().lowerLeft);
    // Captured from the tracked pointer: the corner is where the pointer is.
    auto* pointer = new input::ManualCursorSource(QStringLiteral("pointer"));
    window_->cursors().addSource(pointer);
    pointer->setValid(true);
    pointer->setPose(Eigen::Vector3d(-300, -300, 0));
    QVERIFY(tracking().captureCorner(app::HeadTrackedView::LowerLeft, QStringLiteral("pointer"),
                                     &error));
    QCOMPARE(tracking().screen().lowerLeft, Eigen::Vector3d(-300, -300, 0));

    // A head behind the screen keeps the last frustum; no head cursor cannot be turned on.
    QVERIFY(tracking().setEnabled(true));
    views::SceneView* view = window_->viewport();
    const Eigen::Matrix4d before = view->projectionMatrix();
    moveHead(Eigen::Vector3d(0, 200, 100));
    QCOMPARE(view->projectionMatrix(), before);
    QVERIFY(view->headTracked());
    tracking().setHeadCursor(QString());
    QVERIFY(!tracking().isEnabled());
    QVERIFY(!view->headTracked());
    error.clear();
    QVERIFY(!tracking().setEnabled(true, &error));
    QVERIFY(!error.isEmpty());
}

void TestHeadTracking::turningItOffGivesTheCameraBack() {
    views::SceneView* view = window_->viewport();
    view->renderNow();
    const views::CameraState before = view->cameraState();
    const Eigen::Matrix4d projectionBefore = view->projectionMatrix();
    const Eigen::Matrix4d viewBefore = view->viewMatrix();
    QVERIFY(tracking().setEnabled(true));
    moveHead(Eigen::Vector3d(200, -600, 300));
    view->renderNow();
    QVERIFY(maxDiff(view->viewMatrix(), viewBefore) > 1e-3);
    QVERIFY(tracking().setEnabled(false));
    QVERIFY(!view->headTracked());
    view->renderNow();
    const views::CameraState after = view->cameraState();
    QVERIFY((after.position - before.position).norm() < 1e-9);
    QVERIFY((after.focalPoint - before.focalPoint).norm() < 1e-9);
    QVERIFY((after.viewUp - before.viewUp).norm() < 1e-9);
    QCOMPARE(after.viewAngleDeg, before.viewAngleDeg);
    QVERIFY2(maxDiff(view->viewMatrix(), viewBefore) < 1e-9,
             qPrintable(describe(view->viewMatrix(), viewBefore)));
    QVERIFY2(maxDiff(view->projectionMatrix(), projectionBefore) < 1e-6,
             qPrintable(describe(view->projectionMatrix(), projectionBefore)));
    // Head updates no longer move it.
    moveHead(Eigen::Vector3d(-100, -900, 100));
    QVERIFY(maxDiff(view->viewMatrix(), viewBefore) < 1e-9);
}

void TestHeadTracking::devicesPanelTurnsItOnOrSaysWhy() {
    auto* dock = window_->findChild<app::DevicesDock*>();
    QVERIFY(dock);
    auto* combo = dock->findChild<QComboBox*>(QStringLiteral("HeadCursor"));
    QVERIFY(combo);
    dock->refresh();
    QCOMPARE(combo->currentData().toString(), kHead); // shows the chosen head
    tracking().setHeadCursor(QString());
    dock->refresh();
    QCOMPARE(combo->currentIndex(), 0); // "(none)"
    // Without a head the toggle does not stay on, and the panel says why.
    dock->headTrackingToggle()->setChecked(true);
    QVERIFY(!dock->headTrackingToggle()->isChecked());
    QVERIFY(!tracking().isEnabled());
    QVERIFY(dock->headTrackingStatusLabel()->text().contains(QStringLiteral("head")));
    dock->refresh(); // the refusal stays shown
    QVERIFY(dock->headTrackingStatusLabel()->text().contains(QStringLiteral("first")));
    // Choosing the head in the combo and checking the toggle turns it on.
    combo->setCurrentIndex(combo->findData(kHead));
    emit combo->activated(combo->currentIndex());
    QCOMPARE(tracking().headCursor(), kHead);
    dock->headTrackingToggle()->setChecked(true);
    QVERIFY(tracking().isEnabled());
    QVERIFY(window_->viewport()->headTracked());
    dock->refresh();
    QVERIFY2(dock->headTrackingStatusLabel()->text().startsWith(QStringLiteral("tracking")),
             qPrintable(dock->headTrackingStatusLabel()->text()));
    dock->headTrackingToggle()->setChecked(false);
    QVERIFY(!window_->viewport()->headTracked());
    // The choice is saved.
    QCOMPARE(QSettings().value(QStringLiteral("input/headTracking/head")).toString(), kHead);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestHeadTracking test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_head_tracking.moc"
