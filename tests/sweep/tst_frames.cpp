// tst_frames: rotation-minimizing frames — exact on circles and planar curves, fourth-order on a
// helix against the closed-form RMF angle, seamless on closed curves, and identical whether
// appended one point at a time or computed in one batch.
#include "SweepTestUtil.h"

#include "sweep/Curves.h"
#include "sweep/HoopSolid.h"
#include "sweep/RotationMinimizingFrames.h"

#include <QtTest/QtTest>

#include <cmath>

using namespace sweep;
using sweeptest::angleAbout;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Helix (a cos t, a sin t, b t) over three turns with exact tangents; returns the error of the
// RMF angle (against the Frenet frame) at the final sample.
double helixError(int samples, double a, double b) {
    const double c = std::sqrt(a * a + b * b);
    const double tEnd = 6.0 * kPi;
    std::vector<Vec3> p(static_cast<std::size_t>(samples)), t(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) {
        const double u = tEnd * i / (samples - 1);
        p[std::size_t(i)] = {a * std::cos(u), a * std::sin(u), b * u};
        t[std::size_t(i)] = Vec3(-a * std::sin(u), a * std::cos(u), b) / c;
    }
    auto frenet = [&](double u, Vec3& n, Vec3& bn) {
        const Vec3 tan = Vec3(-a * std::sin(u), a * std::cos(u), b) / c;
        n = Vec3(-std::cos(u), -std::sin(u), 0.0);
        bn = tan.cross(n);
    };
    Vec3 n0, b0;
    frenet(0.0, n0, b0);
    const std::vector<Frame> f = RotationMinimizingFrames::compute(p, t, false, nullptr, b0);
    Vec3 n1, b1;
    frenet(tEnd, n1, b1);
    const Vec3& r = f.back().normal;
    const double measured = std::atan2(r.dot(b1), r.dot(n1));
    const double exact = -b * tEnd / c;
    return std::abs(std::remainder(measured - exact, 2.0 * kPi));
}

} // namespace

class TestFrames : public QObject {
    Q_OBJECT
private slots:
    void circleFramesAreExact() {
        const double R = 100.0;
        const int n = 500;
        std::vector<Vec3> p, t;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * kPi * i / n;
            p.push_back({R * std::cos(a), R * std::sin(a), 0.0});
            t.push_back({-std::sin(a), std::cos(a), 0.0});
        }
        double seam = 1.0;
        const std::vector<Frame> f =
            RotationMinimizingFrames::compute(p, t, true, nullptr, Vec3::UnitZ(), &seam);
        double worst = 0.0;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * kPi * i / n;
            const Vec3 inward(-std::cos(a), -std::sin(a), 0.0);
            worst = std::max(
                worst, std::abs(angleAbout(inward, f[std::size_t(i)].normal, t[std::size_t(i)])));
        }
        qInfo("circle RMF twist vs exact frame: %.3g rad, closing angle %.3g rad", worst, seam);
        QVERIFY2(worst <= 1e-9, qPrintable(QString("circle RMF twist %1 rad").arg(worst)));
        QVERIFY(std::abs(seam) <= 1e-9);
    }

    void planarSplineFramesStayInPlane() {
        // An open planar Catmull-Rom curve, tilted out of the coordinate planes.
        const Vec3 e1 = Vec3(1, 1, 0).normalized(), e2 = Vec3(-1, 1, 2).normalized();
        CurveSpec spec;
        spec.kind = CurveSpec::Kind::CatmullRom;
        spec.closed = false;
        for (int i = 0; i < 9; ++i)
            spec.points.push_back(40.0 * i * e1 + 30.0 * std::sin(1.3 * i) * e2);
        const HoopSolid hoop = HoopSolid::build(spec, ProfileSpec{});
        const Vec3 planeNormal = e1.cross(e2).normalized();
        double worst = 0.0;
        for (const Frame& f : hoop.frames()) {
            // Exact frame: normal in the plane, binormal = plane normal (up to sign).
            worst = std::max(worst, std::asin(std::min(1.0, std::abs(f.normal.dot(planeNormal)))));
        }
        qInfo("planar spline RMF twist out of the plane: %.3g rad", worst);
        QVERIFY2(worst <= 1e-9, qPrintable(QString("planar RMF twist %1 rad").arg(worst)));
    }

    void helixFourthOrder() {
        const double a = 2.0, b = 1.0;
        const double e1000 = helixError(1000, a, b);
        const double e2000 = helixError(1999, a, b); // same end points, half the step
        qInfo("helix RMF angle error: %.3g rad at 1000 samples, %.3g at 2000, ratio %.1f", e1000,
              e2000, e1000 / e2000);
        QVERIFY2(e1000 <= 1e-8, qPrintable(QString("error %1").arg(e1000)));
        QVERIFY2(e1000 / e2000 >= 12.0, qPrintable(QString("ratio %1").arg(e1000 / e2000)));
    }

    void closedCurveSeamIsSeamless() {
        // A closed non-planar curve whose RMF does not return to its start.
        CurveSpec spec;
        spec.kind = CurveSpec::Kind::CatmullRom;
        spec.closed = true;
        for (int i = 0; i < 12; ++i) { // a (3, 2) torus knot
            const double a = 2.0 * kPi * i / 12;
            const double r = 80 + 25 * std::cos(3 * a);
            spec.points.push_back({r * std::cos(2 * a), r * std::sin(2 * a), 25 * std::sin(3 * a)});
        }
        const HoopSolid hoop = HoopSolid::build(spec, ProfileSpec{});
        QVERIFY2(std::abs(hoop.seamAngle()) > 0.05,
                 "test curve should have a closing angle to correct");
        const double L = hoop.length();
        const Frame start = hoop.frameAt(0.0);
        const Frame end = hoop.frameAt(L - 1e-9);
        const double gap = std::abs(angleAbout(start.normal, end.normal, start.tangent));
        qInfo("closed curve: closing angle %.4f rad distributed, seam gap %.3g rad",
              hoop.seamAngle(), gap);
        QVERIFY2(gap <= 1e-9, qPrintable(QString("seam gap %1 rad").arg(gap)));
        QVERIFY((start.origin - end.origin).norm() < 1e-6);
        // The stored first frame is the frame at s = 0.
        QVERIFY((hoop.frames().front().normal - start.normal).norm() < 1e-12);
        // Frames stay orthonormal and right-handed.
        for (const Frame& f : hoop.frames()) {
            QVERIFY(std::abs(f.normal.norm() - 1) < 1e-12 &&
                    std::abs(f.tangent.dot(f.normal)) < 1e-12);
            QVERIFY((f.tangent.cross(f.normal) - f.binormal).norm() < 1e-12);
        }
    }

    void incrementalEqualsBatch() {
        std::vector<Vec3> p, t;
        for (int i = 0; i < 300; ++i) {
            const double u = 0.05 * i;
            p.push_back({30 * std::cos(u), 20 * std::sin(2 * u), 5 * u});
        }
        t.resize(p.size());
        estimateTangents(p.data(), p.size(), false, t.data());
        const Vec3 up(0.2, 0.1, 1.0);
        const std::vector<Frame> batch =
            RotationMinimizingFrames::compute(p, t, false, nullptr, up);
        RotationMinimizingFrames incremental(up);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const std::size_t before = incremental.size();
            const Frame earlier = before ? incremental[0] : Frame{};
            incremental.append(p[i], t[i]);
            if (before) // appending leaves earlier frames alone
                QVERIFY(incremental[0].normal == earlier.normal);
        }
        QCOMPARE(incremental.size(), batch.size());
        for (std::size_t i = 0; i < batch.size(); ++i) {
            QVERIFY(incremental[i].normal == batch[i].normal);
            QVERIFY(incremental[i].binormal == batch[i].binormal);
        }
    }

    void closeLoopDistributesAngleLinearly() {
        std::vector<Vec3> p, t;
        const int n = 400;
        for (int i = 0; i < n; ++i) {
            const double u = 2 * kPi * i / n;
            p.push_back({(80 + 25 * std::cos(3 * u)) * std::cos(2 * u),
                         (80 + 25 * std::cos(3 * u)) * std::sin(2 * u), 25 * std::sin(3 * u)});
        }
        t.resize(p.size());
        estimateTangents(p.data(), p.size(), true, t.data());
        RotationMinimizingFrames rmf(Vec3::UnitZ());
        for (int i = 0; i < n; ++i)
            rmf.append(p[std::size_t(i)], t[std::size_t(i)]);
        const RotationMinimizingFrames raw = rmf;
        std::vector<double> arc(std::size_t(n), 0.0);
        for (int i = 1; i < n; ++i)
            arc[std::size_t(i)] =
                arc[std::size_t(i) - 1] + (p[std::size_t(i)] - p[std::size_t(i) - 1]).norm();
        const double total = arc.back() + (p.front() - p.back()).norm();
        const double angle = rmf.closeLoop(arc, total);
        QVERIFY(std::abs(angle) > 1e-3);
        // What is left for the closing span is its share of the angle: the field closes up.
        QVERIFY(std::abs(rmf.closingAngle() - angle * (total - arc.back()) / total) < 1e-9);
        for (int i = 0; i < n; i += 37) {
            const double turned = angleAbout(raw[std::size_t(i)].normal, rmf[std::size_t(i)].normal,
                                             t[std::size_t(i)]);
            QVERIFY(std::abs(std::remainder(turned - angle * arc[std::size_t(i)] / total,
                                            2 * kPi)) < 1e-12);
        }
    }
};

QTEST_APPLESS_MAIN(TestFrames)
#include "tst_frames.moc"
