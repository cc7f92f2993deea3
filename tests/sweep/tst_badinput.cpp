// tst_badinput: input the library cannot sweep gives a SweepError whose message says what to
// fix, and input it can make sense of (repeated points, zero-length segments, reversals) gives
// a defined, finite result — never a crash or a NaN.
#include "SweepTestUtil.h"

#include "sweep/Curves.h"
#include "sweep/HoopSolid.h"
#include "sweep/Profiles.h"
#include "sweep/RotationMinimizingFrames.h"
#include "sweep/SweepMesh.h"

#include <QtTest/QtTest>

#include <cmath>
#include <functional>
#include <limits>

using namespace sweep;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Runs f, expects a SweepError whose message mentions `mention`; returns the message.
QString expectError(const std::function<void()>& f, const char* mention) {
    try {
        f();
    } catch (const SweepError& e) {
        const QString msg = QString::fromUtf8(e.what());
        if (!msg.contains(QString::fromUtf8(mention), Qt::CaseInsensitive))
            return QStringLiteral("message lacks '%1': %2").arg(mention, msg);
        return QString();
    } catch (const std::exception& e) {
        return QStringLiteral("wrong exception: %1").arg(e.what());
    }
    return QStringLiteral("no error thrown");
}

CurveSpec points(CurveSpec::Kind kind, std::vector<Vec3> p, bool closed) {
    CurveSpec c;
    c.kind = kind;
    c.points = std::move(p);
    c.closed = closed;
    return c;
}

} // namespace

#define EXPECT_SWEEP_ERROR(expr, mention)                                                          \
    do {                                                                                           \
        const QString problem = expectError([&] { (void)(expr); }, mention);                       \
        QVERIFY2(problem.isEmpty(), qPrintable(problem));                                          \
    } while (0)

class TestBadInput : public QObject {
    Q_OBJECT
private slots:
    void tooFewPoints() {
        using K = CurveSpec::Kind;
        for (K k : {K::Polyline, K::CatmullRom, K::BSpline, K::Freehand}) {
            EXPECT_SWEEP_ERROR(HoopSolid::build(points(k, {}, false), ProfileSpec{}), "at least 2");
            EXPECT_SWEEP_ERROR(HoopSolid::build(points(k, {{1, 2, 3}}, false), ProfileSpec{}),
                               "at least 2");
            EXPECT_SWEEP_ERROR(HoopSolid::build(points(k, {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, false),
                                                ProfileSpec{}),
                               "distinct");
            EXPECT_SWEEP_ERROR(
                HoopSolid::build(points(k, {{0, 0, 0}, {10, 0, 0}}, true), ProfileSpec{}),
                "at least 3");
        }
        const Profile profile = Profile::circle(4, 8);
        TriangleMesh m;
        EXPECT_SWEEP_ERROR(sweepPolyline(std::vector<Vec3>{{0, 0, 0}}, false, profile, m),
                           "at least 2");
    }

    void nanAndInfinity() {
        using K = CurveSpec::Kind;
        for (K k : {K::Polyline, K::CatmullRom, K::BSpline, K::Freehand})
            EXPECT_SWEEP_ERROR(
                HoopSolid::build(points(k, {{0, 0, 0}, {kNaN, 1, 0}, {5, 5, 0}}, false),
                                 ProfileSpec{}),
                "point 2");
        CurveSpec inf = points(K::Polyline,
                               {{0, 0, 0}, {std::numeric_limits<double>::infinity(), 1, 0}}, false);
        EXPECT_SWEEP_ERROR(HoopSolid::build(inf, ProfileSpec{}), "not a finite");
        CurveSpec circle;
        circle.width = kNaN;
        EXPECT_SWEEP_ERROR(HoopSolid::build(circle, ProfileSpec{}), "diameter");
        ProfileSpec p;
        p.width = kNaN;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, p), "width");
        ProfileSpec tw;
        tw.twistEndDeg = kNaN;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, tw), "twist");
        const Profile profile = Profile::circle(4, 8);
        TriangleMesh m;
        EXPECT_SWEEP_ERROR(
            sweepPolyline(std::vector<Vec3>{{0, 0, 0}, {kNaN, 0, 0}}, false, profile, m),
            "not a finite");
        const HoopSolid h = HoopSolid::build(CurveSpec{}, ProfileSpec{});
        EXPECT_SWEEP_ERROR(h.evaluate(kNaN, 0), "not a finite");
        EXPECT_SWEEP_ERROR(h.evaluate(0, kNaN), "not a finite");
        EXPECT_SWEEP_ERROR(h.massProperties(kNaN), "density");
        EXPECT_SWEEP_ERROR(h.collisionApproximation(0), "deviation");
    }

    void badSizes() {
        using K = CurveSpec::Kind;
        for (K k : {K::Circle, K::Ellipse, K::Rectangle, K::Triangle, K::RegularPolygon,
                    K::Superellipse, K::LineSegment}) {
            CurveSpec c;
            c.kind = k;
            c.width = 0;
            EXPECT_SWEEP_ERROR(HoopSolid::build(c, ProfileSpec{}), "positive");
            c.width = -5;
            EXPECT_SWEEP_ERROR(HoopSolid::build(c, ProfileSpec{}), "positive");
        }
        CurveSpec poly;
        poly.kind = K::RegularPolygon;
        poly.sides = 2;
        EXPECT_SWEEP_ERROR(HoopSolid::build(poly, ProfileSpec{}), "sides");
        CurveSpec sup;
        sup.kind = K::Superellipse;
        sup.exponent = 0.5;
        EXPECT_SWEEP_ERROR(HoopSolid::build(sup, ProfileSpec{}), "exponent");
        CurveSpec rect;
        rect.kind = K::Rectangle;
        rect.cornerRadius = -1;
        EXPECT_SWEEP_ERROR(HoopSolid::build(rect, ProfileSpec{}), "corner radius");
        ProfileSpec p;
        p.segments = 2;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, p), "segments");
        ProfileSpec line;
        line.kind = ProfileSpec::Kind::Polyline;
        line.points = {{0, 0}, {1, 1}, {2, 2}};
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, line), "no area");
        line.points = {{0, 0}, {1, 1}};
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, line), "at least 3");
        ProfileSpec scale;
        scale.scaleEnd = 0;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, scale), "scale");
        SweepOptions o;
        o.chordTolerance = 0;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, ProfileSpec{}, o), "chord tolerance");
        o = {};
        o.minSamples = 1;
        EXPECT_SWEEP_ERROR(HoopSolid::build(CurveSpec{}, ProfileSpec{}, o), "minSamples");
        CurveSpec huge;
        huge.width = 1e300;
        EXPECT_SWEEP_ERROR(HoopSolid::build(huge, ProfileSpec{}), "too large");
        EXPECT_SWEEP_ERROR(
            HoopSolid::build(points(K::Polyline, {{0, 0, 0}, {1e12, 0, 0}}, false), ProfileSpec{}),
            "limit");
        const HoopSolid empty;
        EXPECT_SWEEP_ERROR(empty.length(), "empty");
        EXPECT_SWEEP_ERROR(empty.mesh(), "empty");
    }

    void definedResultsForDegenerateButUsableInput() {
        using K = CurveSpec::Kind;
        const std::vector<std::vector<Vec3>> cases = {
            {{0, 0, 0}, {0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 10, 0}}, // repeated points
            {{0, 0, 0}, {10, 0, 0}, {0, 0, 0}},                          // reversal
            {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}},             // collinear
            {{0, 0, 0}, {1e-12, 0, 0}, {10, 0, 0}},                      // near-zero segment
            {{0, 0, 0}, {0, 0, 10}, {0, 0, 20}},                         // along the up axis
        };
        for (K k : {K::Polyline, K::CatmullRom, K::BSpline, K::Freehand}) {
            for (const auto& pts : cases) {
                CurveSpec c = points(k, pts, false);
                c.cornerRadius = 3;
                const HoopSolid h = HoopSolid::build(c, ProfileSpec{});
                QVERIFY(sweeptest::allFinite(h.mesh()));
                QVERIFY(sweeptest::isWatertight(h.mesh()));
                for (double s : {0.0, 0.5 * h.length(), h.length(), -1.0, 1e9}) {
                    const SurfacePoint sp = h.evaluate(s, 1.0);
                    QVERIFY(sweeptest::isFinite3(sp.position) && sweeptest::isFinite3(sp.normal));
                }
                const MassProperties mp = h.massProperties(1);
                QVERIFY(std::isfinite(mp.volume) && std::isfinite(mp.inertia.sum()));
            }
        }
        // Closed curve with a repeated closing point and duplicates.
        const HoopSolid closed = HoopSolid::build(
            points(K::Polyline, {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 0, 0}}, true),
            ProfileSpec{});
        QVERIFY(sweeptest::isWatertight(closed.mesh()));
        // Raw sweep with repeated points: finite output.
        TriangleMesh m;
        sweepPolyline({{0, 0, 0}, {0, 0, 0}, {5, 0, 0}, {5, 0, 0}, {5, 5, 0}}, false,
                      Profile::circle(2, 8), m);
        QVERIFY(sweeptest::allFinite(m));
        // Huge radius fillet and tolerance that asks for too many samples: clamped, not failed.
        CurveSpec rect;
        rect.kind = K::Rectangle;
        rect.cornerRadius = 1e6;
        QVERIFY(sweeptest::allFinite(HoopSolid::build(rect, ProfileSpec{}).mesh()));
        SweepOptions fine;
        fine.chordTolerance = 1e-9;
        fine.maxSamples = 500;
        const HoopSolid capped = HoopSolid::build(CurveSpec{}, ProfileSpec{}, fine);
        QVERIFY(capped.centreline().size() <= 500);
        CurveSpec big; // 10 km circle at 0.05 mm: more samples than allowed, still quick
        big.width = 1e7;
        QVERIFY(HoopSolid::build(big, ProfileSpec{}).centreline().size() <= 20000);
        // Polyline profile given clockwise is turned counter-clockwise (outward normals).
        ProfileSpec cw;
        cw.kind = ProfileSpec::Kind::Polyline;
        cw.points = {{0, 3}, {3, -2}, {-3, -2}};
        QVERIFY(HoopSolid::build(CurveSpec{}, cw).massProperties(1).volume > 0);
    }
};

QTEST_APPLESS_MAIN(TestBadInput)
#include "tst_badinput.moc"
