// tst_curves: main curves — fillet radius and tangency, splines through their points, every
// predefined shape and profile builds, sampling meets its chord tolerance or count, smoothing
// calms a jittery stroke, and control points can be inserted, moved and deleted.
#include "SweepTestUtil.h"

#include "sweep/Curves.h"
#include "sweep/HoopSolid.h"
#include "sweep/Profiles.h"
#include "sweep/Shapes.h"

#include <QtTest/QtTest>

#include <cmath>
#include <random>

using namespace sweep;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Largest distance of the curve from the sample polyline, checked densely between samples.
double chordError(const Curve& c, const CurveSamples& s) {
    double worst = 0.0;
    const std::size_t spans = s.closed ? s.size() : s.size() - 1;
    for (std::size_t i = 0; i < spans; ++i) {
        const double a = s.parameters[i];
        const double b = i + 1 < s.size() ? s.parameters[i + 1] : c.parameterEnd();
        const Vec3 pa = s.points[i], pb = s.points[(i + 1) % s.size()];
        for (int k = 1; k < 16; ++k)
            worst = std::max(worst,
                             sweeptest::distanceToSegment(c.point(a + (b - a) * k / 16.0), pa, pb));
    }
    return worst;
}

} // namespace

class TestCurves : public QObject {
    Q_OBJECT
private slots:
    void filletRadiusAndTangency() {
        const double r = 10.0;
        const CurvePtr c = makePolylineCurve({{0, 0, 0}, {100, 0, 0}, {100, 100, 0}}, false, r);
        // Pieces: line, arc, line. The arc is centred at (90, 10) with radius 10.
        QCOMPARE(c->parameterEnd(), 3.0);
        const Vec3 centre(90, 10, 0);
        for (int k = 0; k <= 20; ++k) {
            const Vec3 p = c->point(1.0 + k / 20.0);
            QVERIFY(std::abs((p - centre).norm() - r) < 1e-12);
        }
        QVERIFY((c->point(1.0) - Vec3(90, 0, 0)).norm() < 1e-12);
        QVERIFY((c->point(2.0) - Vec3(100, 10, 0)).norm() < 1e-12);
        // Tangency: one-sided tangents agree where the arc meets the lines.
        for (double t : {1.0, 2.0}) {
            const Vec3 left = c->derivative(t, true).normalized(),
                       right = c->derivative(t, false).normalized();
            QVERIFY((left - right).norm() < 1e-12);
        }
        // A radius too big for short segments shrinks, keeps tangency, never fails.
        const CurvePtr tight =
            makePolylineCurve({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}, true, 50.0);
        for (double t : tight->breakpoints()) {
            const Vec3 left = tight->derivative(t, true).normalized(),
                       right = tight->derivative(t, false).normalized();
            QVERIFY((left - right).norm() < 1e-9);
        }
        // Filleted shape: rectangle corners
        const CurvePtr rect = makeRectangleCurve(100, 60, 8);
        ArcLengthTable table(*rect);
        const double expected = 2 * (100 - 16) + 2 * (60 - 16) + 2 * kPi * 8;
        QVERIFY(std::abs(table.length() - expected) < 1e-9);
    }

    void splinesInterpolateAndEnd() {
        const std::vector<Vec3> pts = {
            {0, 0, 0}, {30, 10, 0}, {60, -5, 20}, {90, 40, 10}, {120, 0, 0}};
        const CurvePtr cr = makeCatmullRomCurve(pts, false);
        for (std::size_t i = 0; i < pts.size(); ++i)
            QVERIFY((cr->point(double(i)) - pts[i]).norm() < 1e-12);
        const CurvePtr crClosed = makeCatmullRomCurve(pts, true);
        QVERIFY((crClosed->point(0) - crClosed->point(crClosed->parameterEnd())).norm() < 1e-12);
        const CurvePtr bs = makeBSplineCurve(pts, false);
        QVERIFY((bs->point(0) - pts.front()).norm() < 1e-12);
        QVERIFY((bs->point(bs->parameterEnd()) - pts.back()).norm() < 1e-12);
        const CurvePtr bsClosed = makeBSplineCurve(pts, true);
        QVERIFY((bsClosed->point(0) - bsClosed->point(bsClosed->parameterEnd())).norm() < 1e-12);
        // Tangent-continuous across segment joints.
        for (double t = 1; t < 4; ++t)
            QVERIFY((cr->derivative(t, true).normalized() - cr->derivative(t, false).normalized())
                        .norm() < 1e-9);
    }

    void everyShapeAndProfileBuilds() {
        using K = CurveSpec::Kind;
        std::vector<CurveSpec> curves;
        for (K k : {K::Circle, K::Ellipse, K::Rectangle, K::Triangle, K::RegularPolygon,
                    K::Superellipse, K::LineSegment}) {
            CurveSpec s;
            s.kind = k;
            s.width = 200;
            s.height = 120;
            curves.push_back(s);
            s.cornerRadius = 15;
            curves.push_back(s);
        }
        CurveSpec sup;
        sup.kind = K::Superellipse;
        sup.exponent = 200; // very square: no overflow
        curves.push_back(sup);
        sup.exponent = 1; // a diamond
        curves.push_back(sup);
        for (K k : {K::Polyline, K::CatmullRom, K::BSpline, K::Freehand}) {
            for (bool closed : {false, true}) {
                CurveSpec s;
                s.kind = k;
                s.closed = closed;
                s.points = {{0, 0, 0}, {80, 0, 10}, {80, 80, 0}, {0, 90, -10}};
                s.cornerRadius = 10;
                curves.push_back(s);
            }
        }
        std::vector<ProfileSpec> profiles;
        using P = ProfileSpec::Kind;
        for (P k : {P::Circle, P::Ellipse, P::Rectangle, P::Triangle, P::Polyline}) {
            ProfileSpec p;
            p.kind = k;
            p.width = 10;
            p.height = 6;
            p.points = {{5, 0}, {0, 3}, {-5, 0}, {-2, -4}, {2, -4}};
            profiles.push_back(p);
        }
        ProfileSpec twisted;
        twisted.kind = P::Rectangle;
        twisted.width = 12;
        twisted.height = 4;
        twisted.twistEndDeg = 720;
        twisted.scaleStart = 0.5;
        twisted.scaleEnd = 1.5;
        profiles.push_back(twisted);
        int built = 0;
        for (const CurveSpec& c : curves) {
            for (const ProfileSpec& p : profiles) {
                const HoopSolid h = HoopSolid::build(c, p);
                QVERIFY(h.length() > 0);
                QVERIFY(sweeptest::allFinite(h.mesh()));
                QVERIFY(sweeptest::isWatertight(h.mesh()));
                QVERIFY(h.massProperties(1.0).volume > 0);
                ++built;
            }
        }
        QCOMPARE(built, int(curves.size() * profiles.size()));
        // Shape sizes.
        QVERIFY(std::abs(ArcLengthTable(*makeCircleCurve(200)).length() - 200 * kPi) < 1e-9);
        const double a = 100, b = 60; // ellipse perimeter (Ramanujan II, accurate to ~1e-10 here)
        const double hh = (a - b) * (a - b) / ((a + b) * (a + b));
        const double ramanujan = kPi * (a + b) * (1 + 3 * hh / (10 + std::sqrt(4 - 3 * hh)));
        QVERIFY(std::abs(ArcLengthTable(*makeEllipseCurve(200, 120)).length() - ramanujan) < 1e-3);
        QVERIFY(std::abs(ArcLengthTable(*makeRegularPolygonCurve(6, 100)).length() - 300) < 1e-9);
        QVERIFY(std::abs(ArcLengthTable(*makeLineSegmentCurve(80)).length() - 80) < 1e-12);
        QVERIFY(std::abs(ArcLengthTable(*makeTriangleCurve(60, 40)).length() -
                         (60 + 2 * std::hypot(30, 40))) < 1e-9);
        const Profile circle = Profile::circle(8, 24);
        QVERIFY(std::abs(circle.area() - kPi * 16) < 1e-12);
        QCOMPARE(int(circle.size()), 24);
        QCOMPARE(int(Profile::rectangle(4, 2).size()), 4);
    }

    void samplingMeetsToleranceAndCount() {
        const std::vector<CurvePtr> curves = {
            makeEllipseCurve(300, 100), makeSuperellipseCurve(200, 100, 5),
            makeRectangleCurve(100, 50, 5),
            makeCatmullRomCurve({{0, 0, 0}, {40, 30, 5}, {80, -20, 0}, {120, 10, 30}}, false)};
        for (const CurvePtr& c : curves) {
            const ArcLengthTable table(*c);
            for (double tol : {0.5, 0.05, 0.005}) {
                const CurveSamples s = sampleByTolerance(*c, table, tol);
                QVERIFY2(chordError(*c, s) <= tol * 1.0001,
                         qPrintable(QString("chord %1 > %2").arg(chordError(*c, s)).arg(tol)));
                for (std::size_t i = 0; i < s.size(); ++i)
                    QVERIFY(std::abs(s.tangents[i].norm() - 1) < 1e-12);
            }
            const CurveSamples even = sampleByCount(*c, table, 101);
            QCOMPARE(int(even.size()), 101);
            const double step = table.length() / (c->closed() ? 101 : 100);
            for (std::size_t i = 0; i < even.size(); ++i)
                QVERIFY(std::abs(even.arcLengths[i] - step * double(i)) < 1e-9 * table.length());
        }
        // Straight lines need no interior samples, except to respect maxSpacing.
        const CurvePtr line = makeLineSegmentCurve(100);
        const ArcLengthTable lt(*line);
        QCOMPARE(int(sampleByTolerance(*line, lt, 0.01).size()), 2);
        QVERIFY(sampleByTolerance(*line, lt, 0.01, 2, 1000, 10.0).size() >= 11);
        // Parameter <-> arc length round trip.
        const CurvePtr e = makeEllipseCurve(300, 100);
        const ArcLengthTable et(*e);
        for (double s = 0; s < et.length(); s += 37.3)
            QVERIFY(std::abs(et.arcLengthAt(et.parameterAt(s)) - s) < 1e-9);
    }

    void smoothingReducesJitter() {
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 1.0);
        std::vector<Vec3> clean, noisy;
        for (int i = 0; i < 400; ++i) {
            const double u = 0.01 * i;
            const Vec3 p(200 * std::cos(u), 200 * std::sin(u), 20 * u);
            clean.push_back(p);
            noisy.push_back(p + Vec3(noise(rng), noise(rng), noise(rng)));
        }
        const std::vector<Vec3> smooth = smoothStroke(noisy, false, 8);
        auto rms = [&](const std::vector<Vec3>& v) {
            double sum = 0;
            for (std::size_t i = 0; i < v.size(); ++i)
                sum += (v[i] - clean[i]).squaredNorm();
            return std::sqrt(sum / double(v.size()));
        };
        qInfo("stroke noise rms %.3f mm -> %.3f mm after smoothing", rms(noisy), rms(smooth));
        QVERIFY(rms(smooth) < 0.6 * rms(noisy));
        QVERIFY((smooth.front() - noisy.front()).norm() == 0.0); // open ends kept
        CurveSpec spec;
        spec.kind = CurveSpec::Kind::Freehand;
        spec.closed = false;
        spec.points = noisy;
        const HoopSolid h = HoopSolid::build(spec, ProfileSpec{});
        QVERIFY(sweeptest::isWatertight(h.mesh()));
    }

    void editControlPoints() {
        CurveSpec spec;
        spec.kind = CurveSpec::Kind::CatmullRom;
        spec.closed = false;
        spec.points = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}};
        insertControlPoint(spec, 1, {50, -10, 0});
        QCOMPARE(int(spec.points.size()), 4);
        QVERIFY((spec.points[1] - Vec3(50, -10, 0)).norm() == 0);
        const std::size_t at = insertControlPointNear(spec, {101, 50, 0});
        QCOMPARE(int(at), 3);
        QVERIFY((spec.points[3] - Vec3(101, 50, 0)).norm() == 0);
        QCOMPARE(int(insertControlPointNear(spec, {-20, 0, 0})), 0);           // extends the start
        const std::size_t atEnd = insertControlPointNear(spec, {100, 130, 0}); // extends the end
        QCOMPARE(atEnd, spec.points.size() - 1);
        moveControlPoint(spec, 2, {50, -20, 0});
        QVERIFY((spec.points[2] - Vec3(50, -20, 0)).norm() == 0);
        const std::size_t before = spec.points.size();
        deleteControlPoint(spec, 0);
        QCOMPARE(spec.points.size(), before - 1);
        const HoopSolid h = HoopSolid::build(spec, ProfileSpec{});
        // The edited spline passes through the moved point.
        double nearest = 1e9;
        for (double s = 0; s <= h.length(); s += 0.01)
            nearest = std::min(nearest, (h.frameAt(s).origin - Vec3(50, -20, 0)).norm());
        QVERIFY(nearest < 0.01);
        // Errors: out of range, too few, predefined shape.
        QVERIFY_THROWS_EXCEPTION(SweepError, moveControlPoint(spec, 99, {0, 0, 0}));
        QVERIFY_THROWS_EXCEPTION(SweepError, insertControlPoint(spec, 99, {0, 0, 0}));
        CurveSpec two;
        two.kind = CurveSpec::Kind::Polyline;
        two.closed = false;
        two.points = {{0, 0, 0}, {1, 0, 0}};
        QVERIFY_THROWS_EXCEPTION(SweepError, deleteControlPoint(two, 0));
        CurveSpec circle;
        QVERIFY_THROWS_EXCEPTION(SweepError, insertControlPoint(circle, 0, {0, 0, 0}));
        QVERIFY_THROWS_EXCEPTION(SweepError, moveControlPoint(spec, 0, {std::nan(""), 0, 0}));
    }
};

QTEST_APPLESS_MAIN(TestCurves)
#include "tst_curves.moc"
