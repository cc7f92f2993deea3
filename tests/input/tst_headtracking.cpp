// tst_headtracking: Kooima's generalised perspective projection against the analytic off-axis
// frustum of a screen in the z = 0 plane (to 1e-9), the same numbers for the screen and eye moved
// by a rigid motion, the screen's corners landing on the clip-space corners, moving the head along
// the screen's normal (only the frustum changes, the view's orientation does not), both eyes of a
// tracked head, and bad input (nullopt, never a crash).
#include <input/HeadTracking.h>

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace input::headtracking;

namespace {

constexpr double kTol = 1e-9;

/// A w x h screen centred on the origin in the z = 0 plane, facing +z.
PhysicalScreen centredScreen(double w, double h) {
    PhysicalScreen s;
    s.lowerLeft = Eigen::Vector3d(-w / 2, -h / 2, 0);
    s.lowerRight = Eigen::Vector3d(w / 2, -h / 2, 0);
    s.upperLeft = Eigen::Vector3d(-w / 2, h / 2, 0);
    return s;
}

/// The textbook off-axis frustum for that screen and an eye at e (e.z() > 0).
Frustum analytic(double w, double h, const Eigen::Vector3d& e, double n, double f) {
    const double s = n / e.z();
    return {
        (-w / 2 - e.x()) * s, (w / 2 - e.x()) * s, (-h / 2 - e.y()) * s, (h / 2 - e.y()) * s, n, f};
}

bool near(const Frustum& a, const Frustum& b) {
    return std::abs(a.left - b.left) < kTol && std::abs(a.right - b.right) < kTol &&
           std::abs(a.bottom - b.bottom) < kTol && std::abs(a.top - b.top) < kTol &&
           a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
}

Eigen::Vector3d toNdc(const EyeView& v, const Eigen::Vector3d& p) {
    const Eigen::Vector4d c = v.projection * v.view * p.homogeneous();
    return c.head<3>() / c.w();
}

} // namespace

class TestHeadTracking : public QObject {
    Q_OBJECT
private slots:
    void frustumMatrixIsGlFrustum() {
        const Frustum f{-0.2, 0.3, -0.1, 0.25, 0.5, 40};
        const Eigen::Matrix4d m = frustumMatrix(f);
        // The near plane's corners go to x, y = +-1, z = -1; the far plane to z = +1.
        const Eigen::Vector4d ll = m * Eigen::Vector4d(f.left, f.bottom, -f.nearPlane, 1);
        QVERIFY((ll.head<3>() / ll.w() - Eigen::Vector3d(-1, -1, -1)).norm() < kTol);
        const Eigen::Vector4d ur = m * Eigen::Vector4d(f.right, f.top, -f.nearPlane, 1);
        QVERIFY((ur.head<3>() / ur.w() - Eigen::Vector3d(1, 1, -1)).norm() < kTol);
        const double k = f.farPlane / f.nearPlane;
        const Eigen::Vector4d far = m * Eigen::Vector4d(f.right * k, f.top * k, -f.farPlane, 1);
        QVERIFY((far.head<3>() / far.w() - Eigen::Vector3d(1, 1, 1)).norm() < kTol);
    }

    void matchesTheAnalyticOffAxisFrustum_data() {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::newRow("centred") << 0.0 << 0.0 << 0.6;
        QTest::newRow("left, low") << -0.35 << -0.2 << 0.55;
        QTest::newRow("beyond the right edge") << 0.9 << 0.1 << 0.4;
        QTest::newRow("far above") << 0.05 << 1.5 << 2.5;
        QTest::newRow("close") << 0.1 << -0.05 << 0.02;
    }
    void matchesTheAnalyticOffAxisFrustum() {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        const double w = 0.52, h = 0.32, n = 0.01, f = 10.0;
        const Eigen::Vector3d eye(x, y, z);
        const auto v = offAxisView(centredScreen(w, h), eye, n, f);
        QVERIFY(v);
        QVERIFY(near(v->frustum, analytic(w, h, eye, n, f)));
        QVERIFY((v->projection - frustumMatrix(analytic(w, h, eye, n, f))).norm() < kTol);
        // Screen axes = tracking axes here: the view is a pure translation by -eye.
        Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
        expected.block<3, 1>(0, 3) = -eye;
        QVERIFY((v->view - expected).norm() < kTol);
        // The screen's corners are the edges of the picture, on the near plane's depth order.
        const PhysicalScreen s = centredScreen(w, h);
        const Eigen::Vector3d upperRight = s.lowerRight + s.upperLeft - s.lowerLeft;
        QVERIFY((toNdc(*v, s.lowerLeft).head<2>() - Eigen::Vector2d(-1, -1)).norm() < 1e-9);
        QVERIFY((toNdc(*v, s.lowerRight).head<2>() - Eigen::Vector2d(1, -1)).norm() < 1e-9);
        QVERIFY((toNdc(*v, s.upperLeft).head<2>() - Eigen::Vector2d(-1, 1)).norm() < 1e-9);
        QVERIFY((toNdc(*v, upperRight).head<2>() - Eigen::Vector2d(1, 1)).norm() < 1e-9);
    }

    void invariantUnderARigidMotionOfScreenAndEye() {
        const double w = 1.2, h = 0.7;
        const Eigen::Vector3d eye(0.2, -0.1, 0.9);
        const auto reference = offAxisView(centredScreen(w, h), eye, 0.05, 20.0);
        QVERIFY(reference);
        // The screen tilted and moved in the room (a wall display seen from the tracking origin).
        Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
        m.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()));
        m.pretranslate(Eigen::Vector3d(1.5, 1.1, -2.0));
        PhysicalScreen s = centredScreen(w, h);
        s.lowerLeft = m * s.lowerLeft;
        s.lowerRight = m * s.lowerRight;
        s.upperLeft = m * s.upperLeft;
        const auto v = offAxisView(s, m * eye, 0.05, 20.0);
        QVERIFY(v);
        QVERIFY(near(v->frustum, reference->frustum));
        QVERIFY((s.normal() - m.linear() * Eigen::Vector3d::UnitZ()).norm() < kTol);
        // view = M^T T: the motion undone, then the reference view.
        QVERIFY((v->view * m.matrix() - reference->view).norm() < 1e-9);
        const Eigen::Vector3d p = m * Eigen::Vector3d(0.1, 0.2, -0.3);
        QVERIFY((toNdc(*v, p) - toNdc(*reference, Eigen::Vector3d(0.1, 0.2, -0.3))).norm() < 1e-9);
    }

    void movingAlongTheNormalChangesOnlyTheFrustum() {
        PhysicalScreen s = centredScreen(0.6, 0.34);
        Eigen::Isometry3d m(Eigen::AngleAxisd(std::numbers::pi / 5, Eigen::Vector3d::UnitY()));
        s.lowerLeft = m * s.lowerLeft;
        s.lowerRight = m * s.lowerRight;
        s.upperLeft = m * s.upperLeft;
        const Eigen::Vector3d start = s.center() + 0.1 * s.right() + 0.5 * s.normal();
        const auto a = offAxisView(s, start, 0.01, 10);
        const auto b = offAxisView(s, start + 0.4 * s.normal(), 0.01, 10);
        QVERIFY(a && b);
        // The same orientation of the view (it always looks along -normal, up = the screen's up).
        QVERIFY((a->view.block<3, 3>(0, 0) - b->view.block<3, 3>(0, 0)).norm() < kTol);
        // In eye space the eye moved back along z only.
        const Eigen::Vector3d shift = a->view.block<3, 1>(0, 3) - b->view.block<3, 1>(0, 3);
        QVERIFY((shift - Eigen::Vector3d(0, 0, 0.4)).norm() < kTol);
        // The frustum narrows by the distance ratio (0.5 / 0.9); its centre offset likewise.
        const double k = 0.5 / 0.9;
        QVERIFY(std::abs(b->frustum.left - k * a->frustum.left) < kTol);
        QVERIFY(std::abs(b->frustum.right - k * a->frustum.right) < kTol);
        QVERIFY(std::abs(b->frustum.top - k * a->frustum.top) < kTol);
        QVERIFY(std::abs(b->frustum.bottom - k * a->frustum.bottom) < kTol);
        QVERIFY(std::abs(a->frustum.left - b->frustum.left) > 1e-4);
    }

    void stereoEyes() {
        const PhysicalScreen s = centredScreen(0.52, 0.32);
        Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
        head.translate(Eigen::Vector3d(0.05, 0.02, 0.7));
        const double ipd = 0.064, n = 0.01;
        const auto st = stereoView(s, head, ipd, n, 10);
        QVERIFY(st);
        QVERIFY((st->left.eye - Eigen::Vector3d(0.05 - ipd / 2, 0.02, 0.7)).norm() < kTol);
        QVERIFY((st->right.eye - Eigen::Vector3d(0.05 + ipd / 2, 0.02, 0.7)).norm() < kTol);
        QVERIFY(near(st->left.frustum, analytic(0.52, 0.32, st->left.eye, n, 10)));
        QVERIFY(near(st->right.frustum, analytic(0.52, 0.32, st->right.eye, n, 10)));
        // The frusta differ by the eye distance scaled to the near plane; up and down are shared.
        QVERIFY(std::abs((st->left.frustum.left - st->right.frustum.left) - ipd * n / 0.7) < kTol);
        QVERIFY(std::abs(st->left.frustum.top - st->right.frustum.top) < kTol);
        // A head turned about its view axis (rolled 90 deg): the eyes are above each other.
        head.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
        const auto rolled = stereoView(s, head, ipd, n, 10);
        QVERIFY(rolled);
        QVERIFY((rolled->right.eye - rolled->left.eye - Eigen::Vector3d(0, ipd, 0)).norm() < kTol);
        QVERIFY(stereoView(s, head, 0.0, n, 10)); // mono: both eyes at the head
    }

    void badInputIsRefused() {
        const PhysicalScreen s = centredScreen(0.5, 0.3);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!offAxisView(s, Eigen::Vector3d(0, 0, -0.5), 0.01, 10));    // behind the screen
        QVERIFY(!offAxisView(s, Eigen::Vector3d(0.1, 0.1, 0.0), 0.01, 10)); // on its plane
        QVERIFY(!offAxisView(s, Eigen::Vector3d(nan, 0, 1), 0.01, 10));
        QVERIFY(!offAxisView(s, Eigen::Vector3d(0, 0, 1), 0.0, 10));
        QVERIFY(!offAxisView(s, Eigen::Vector3d(0, 0, 1), 1.0, 1.0));
        QVERIFY(!offAxisView(s, Eigen::Vector3d(0, 0, 1), 0.1, nan));
        PhysicalScreen flat = s;
        flat.upperLeft = flat.lowerLeft; // no height
        QVERIFY(!flat.isValid());
        QVERIFY(!offAxisView(flat, Eigen::Vector3d(0, 0, 1), 0.01, 10));
        PhysicalScreen skew = s;
        skew.upperLeft += Eigen::Vector3d(0.1, 0, 0); // not a rectangle
        QVERIFY(!skew.isValid());
        QVERIFY(!offAxisView(skew, Eigen::Vector3d(0, 0, 1), 0.01, 10));
        QVERIFY(!stereoView(s, Eigen::Isometry3d::Identity(), -0.06, 0.01, 10));
        QVERIFY(!stereoView(s, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1)), nan, 0.01, 10));
        QVERIFY(s.isValid());
    }
};

QTEST_GUILESS_MAIN(TestHeadTracking)
#include "tst_headtracking.moc"
