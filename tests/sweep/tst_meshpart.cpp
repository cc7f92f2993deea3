// tst_meshpart: solids from given closed meshes (imported mesh parts) — exact mass properties of a
// box and of a swept torus's mesh, welding of unwelded meshes, refusal of open, flipped,
// inside-out, non-finite and out-of-range meshes with one clear sentence, no centreline (evaluate
// refuses), and the collision cover: it covers the surface, stays within the reported deviation,
// and is capped in count for a detailed mesh.
#include "SweepTestUtil.h"

#include "sweep/HoopSolid.h"
#include "sweep/MassProperties.h"
#include "sweep/MeshSolid.h"

#include <QtTest/QtTest>

#include <cmath>
#include <random>

using namespace sweep;

namespace {

/// Box [0,a]x[0,b]x[0,c] shifted by o, 8 shared vertices, 12 outward triangles.
TriangleMesh box(double a, double b, double c, const Vec3& o = Vec3::Zero()) {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        m.positions.push_back(float(o.x() + ((i & 1) ? a : 0.0)));
        m.positions.push_back(float(o.y() + ((i & 2) ? b : 0.0)));
        m.positions.push_back(float(o.z() + ((i & 4) ? c : 0.0)));
    }
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

/// The same box with every triangle's corners as its own vertices (as an STL file gives them).
TriangleMesh unwelded(const TriangleMesh& m) {
    TriangleMesh out;
    for (std::uint32_t i : m.indices) {
        for (int k = 0; k < 3; ++k)
            out.positions.push_back(m.positions[3 * i + k]);
        out.indices.push_back(std::uint32_t(out.indices.size()));
    }
    return out;
}

HoopSolid sweptTorus(double R, double r, double tolerance = 0.05, int segments = 24) {
    CurveSpec c;
    c.width = 2 * R;
    ProfileSpec p;
    p.width = 2 * r;
    p.segments = segments;
    SweepOptions o;
    o.chordTolerance = tolerance;
    return HoopSolid::build(c, p, o);
}

double distanceToBox(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    return (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero()).norm();
}

/// Distance from p to the union of the primitives (0 inside).
double distanceToUnion(const Vec3& p, const std::vector<Capsule>& caps) {
    double best = std::numeric_limits<double>::infinity();
    for (const Capsule& c : caps) {
        const Vec3 ab = c.b - c.a;
        const double l2 = ab.squaredNorm();
        const double f = l2 > 0.0 ? std::clamp((p - c.a).dot(ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::max(0.0, (p - (c.a + f * ab)).norm() - c.radius));
    }
    return best;
}

/// Random points on the mesh's triangles.
std::vector<Vec3> surfaceSamples(const TriangleMesh& m, int count) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> out;
    for (int i = 0; i < count; ++i) {
        const std::size_t t = std::size_t(u(rng) * double(m.triangleCount())) % m.triangleCount();
        double s = u(rng), q = u(rng);
        if (s + q > 1.0) {
            s = 1.0 - s;
            q = 1.0 - q;
        }
        const Vec3 a = sweeptest::vertex(m, m.indices[3 * t]),
                   b = sweeptest::vertex(m, m.indices[3 * t + 1]),
                   c = sweeptest::vertex(m, m.indices[3 * t + 2]);
        out.push_back(a + s * (b - a) + q * (c - a));
    }
    return out;
}

/// Largest distance to the solid of points on the primitives' surfaces (200 directions each).
template <class Distance>
double worstUnionDistance(const std::vector<Capsule>& caps, Distance solidDistance) {
    std::vector<Vec3> directions;
    const double golden = 3.14159265358979 * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < 200; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / 200.0, r = std::sqrt(1.0 - z * z);
        directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    double worst = 0.0;
    for (const Capsule& c : caps)
        for (int k = 0; k <= 4; ++k)
            for (const Vec3& d : directions)
                worst = std::max(worst,
                                 solidDistance(Vec3(c.a + (c.b - c.a) * (k / 4.0) + c.radius * d)));
    return worst;
}

} // namespace

class TestMeshPart : public QObject {
    Q_OBJECT
private slots:
    void boxMassPropertiesAreExact() {
        const double a = 40, b = 30, c = 20;
        const HoopSolid solid = HoopSolid::fromMesh(box(a, b, c, Vec3(10, -5, 100)));
        QVERIFY(solid.isMesh());
        const MassProperties mp = solid.massProperties(0.0012);
        QVERIFY(std::abs(mp.volume - a * b * c) < 1e-9 * a * b * c);
        QVERIFY(std::abs(mp.mass - 0.0012 * a * b * c) < 1e-9);
        QVERIFY((mp.centerOfMass - Vec3(10 + a / 2, -5 + b / 2, 100 + c / 2)).norm() < 1e-9);
        const double m = mp.mass;
        QVERIFY(std::abs(mp.inertia(0, 0) - m * (b * b + c * c) / 12) < 1e-9 * m * a * a);
        QVERIFY(std::abs(mp.inertia(1, 1) - m * (a * a + c * c) / 12) < 1e-9 * m * a * a);
        QVERIFY(std::abs(mp.inertia(2, 2) - m * (a * a + b * b) / 12) < 1e-9 * m * a * a);
        QVERIFY(std::abs(mp.inertia(0, 1)) < 1e-9 * m * a * a);
        // No normals given: none made up (drawn flat); vertexNormals() gives smooth unit ones.
        QVERIFY(solid.mesh().normals.empty());
        TriangleMesh withNormals = solid.mesh();
        withNormals.normals = vertexNormals(withNormals);
        QCOMPARE(withNormals.normals.size(), withNormals.positions.size());
        for (std::size_t i = 0; i < withNormals.vertexCount(); ++i)
            QVERIFY(std::abs(sweeptest::normal(withNormals, i).norm() - 1.0) < 1e-5);
        // Every corner's normal points out of the box.
        const Vec3 middle = solid.massProperties(1.0).centerOfMass;
        for (std::size_t i = 0; i < withNormals.vertexCount(); ++i)
            QVERIFY(
                sweeptest::normal(withNormals, i).dot(sweeptest::vertex(withNormals, i) - middle) >
                0.5 * (sweeptest::vertex(withNormals, i) - middle).norm());
    }

    void sweptTorusMeshGivesTheSameMassProperties() {
        const HoopSolid torus = sweptTorus(100, 4);
        const HoopSolid part = HoopSolid::fromMesh(torus.mesh());
        const MassProperties a = torus.massProperties(0.0012), b = part.massProperties(0.0012);
        QCOMPARE(b.volume, a.volume);
        QCOMPARE(b.mass, a.mass);
        QVERIFY((b.centerOfMass - a.centerOfMass).norm() == 0.0);
        QVERIFY((b.inertia - a.inertia).norm() == 0.0);
        QCOMPARE(part.mesh().positions, torus.mesh().positions);
        QCOMPARE(part.mesh().indices, torus.mesh().indices);
    }

    void unweldedMeshIsClosedAfterWelding() {
        const TriangleMesh m = unwelded(box(10, 10, 10));
        QCOMPARE(m.vertexCount(), std::size_t(36));
        QVERIFY(meshProblem(m).empty());
        QVERIFY(std::abs(HoopSolid::fromMesh(m).massProperties(1.0).volume - 1000.0) < 1e-9);
    }

    void noCentreline() {
        const HoopSolid solid = HoopSolid::fromMesh(box(10, 10, 10));
        QVERIFY(solid.centreline().empty());
        QVERIFY(solid.frames().empty());
        QCOMPARE(solid.length(), 0.0);
        QCOMPARE(solid.seamAngle(), 0.0);
        QVERIFY_THROWS_EXCEPTION(SweepError, solid.evaluate(0.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(SweepError, solid.frameAt(0.0));
        QVERIFY_THROWS_EXCEPTION(SweepError, solid.sweptFrameAt(0.0));
        QVERIFY_THROWS_EXCEPTION(SweepError, solid.scaleAt(0.0));
        try {
            solid.evaluate(1.0, 0.0);
        } catch (const SweepError& e) {
            QVERIFY(std::string(e.what()).find("no centreline") != std::string::npos);
        }
        QVERIFY(!sweptTorus(50, 2).isMesh());
    }

    void badMeshesAreRefused_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("words");
        QTest::newRow("hole") << 0 << "hole";
        QTest::newRow("flipped triangle") << 1 << "same direction";
        QTest::newRow("inside out") << 2 << "inside out";
        QTest::newRow("NaN") << 3 << "finite";
        QTest::newRow("index out of range") << 4 << "refers to vertex";
        QTest::newRow("ragged positions") << 5 << "xyz triples";
        QTest::newRow("ragged indices") << 6 << "whole triangles";
        QTest::newRow("too few") << 7 << "too few";
        QTest::newRow("normals count") << 8 << "normals";
        QTest::newRow("huge coordinate") << 9 << "finite";
    }
    void badMeshesAreRefused() {
        QFETCH(int, which);
        QFETCH(QString, words);
        TriangleMesh m = box(10, 10, 10);
        switch (which) {
        case 0:
            m.indices.resize(m.indices.size() - 3);
            break;
        case 1:
            std::swap(m.indices[0], m.indices[1]);
            break;
        case 2:
            for (std::size_t t = 0; t < m.triangleCount(); ++t)
                std::swap(m.indices[3 * t], m.indices[3 * t + 1]);
            break;
        case 3:
            m.positions[4] = std::nanf("");
            break;
        case 4:
            m.indices[5] = 8;
            break;
        case 5:
            m.positions.push_back(1.0f);
            break;
        case 6:
            m.indices.push_back(0);
            break;
        case 7:
            m.indices.resize(9);
            break;
        case 8:
            m.normals.assign(9, 0.0f);
            break;
        case 9:
            m.positions[0] = 3e7f;
            break;
        }
        const std::string problem = meshProblem(m);
        QVERIFY2(problem.find(words.toStdString()) != std::string::npos, problem.c_str());
        QVERIFY(problem.find('\n') == std::string::npos);
        QVERIFY_THROWS_EXCEPTION(SweepError, HoopSolid::fromMesh(m));
    }

    void boxCollisionCoverWithinBound() {
        const Vec3 lo(10, -5, 100), size(40, 30, 20);
        const HoopSolid solid = HoopSolid::fromMesh(box(size.x(), size.y(), size.z(), lo));
        for (double allowed : {4.0, 1.0}) {
            double achieved = -1.0;
            const std::vector<Capsule> caps = solid.collisionApproximation(allowed, &achieved);
            QVERIFY(!caps.empty());
            QVERIFY(caps.size() <= kMaxMeshCollisionPrimitives);
            // Within the allowance, or else the count cap is what stopped it (and it says so).
            QVERIFY2(achieved > 0.0 &&
                         (achieved <= allowed || caps.size() > kMaxMeshCollisionPrimitives / 2),
                     qPrintable(QString::number(achieved)));
            if (allowed == 4.0)
                QVERIFY(achieved <= allowed);
            double gap = 0.0; // surface outside the union
            for (const Vec3& p : surfaceSamples(solid.mesh(), 2000))
                gap = std::max(gap, distanceToUnion(p, caps));
            QVERIFY2(gap <= achieved, qPrintable(QStringLiteral("%1 > %2").arg(gap).arg(achieved)));
            const double worst = worstUnionDistance(
                caps, [&](const Vec3& q) { return distanceToBox(q, lo, lo + size); });
            QVERIFY2(worst <= achieved + 1e-9,
                     qPrintable(QStringLiteral("%1 > %2").arg(worst).arg(achieved)));
            qInfo("box 40x30x20, allowed %.1f mm: %zu primitives, achieved %.3f mm, worst sampled "
                  "%.3f out, %.3f in",
                  allowed, caps.size(), achieved, worst, gap);
        }
    }

    void coverOfATinyAllowanceIsStillSound() {
        // So fine an allowance that no grid fits: the cover still covers and says how far it is.
        const HoopSolid solid = HoopSolid::fromMesh(box(40, 30, 20));
        double achieved = -1.0;
        const std::vector<Capsule> caps =
            meshCollisionApproximation(solid.mesh(), 1e-4, 3, &achieved);
        QVERIFY(!caps.empty() && caps.size() <= 3);
        double gap = 0.0;
        for (const Vec3& p : surfaceSamples(solid.mesh(), 500))
            gap = std::max(gap, distanceToUnion(p, caps));
        QVERIFY(gap <= achieved);
        const double worst = worstUnionDistance(
            caps, [&](const Vec3& q) { return distanceToBox(q, Vec3::Zero(), Vec3(40, 30, 20)); });
        QVERIFY2(worst <= achieved, qPrintable(QStringLiteral("%1 > %2").arg(worst).arg(achieved)));
    }

    void detailedMeshIsCappedAndReported() {
        const double R = 100, r = 4;
        const HoopSolid torus = sweptTorus(R, r, 0.002, 64);
        const HoopSolid part = HoopSolid::fromMesh(torus.mesh());
        QVERIFY(part.mesh().triangleCount() > 50000);
        double achieved = -1.0;
        QElapsedTimer timer;
        timer.start();
        const std::vector<Capsule> caps = part.collisionApproximation(0.05, &achieved);
        const qint64 ms = timer.elapsed();
        QVERIFY(caps.size() <= kMaxMeshCollisionPrimitives);
        QVERIFY(achieved > 0.05); // the cap bound: reported, not hidden
        double gap = 0.0;
        for (const Vec3& p : surfaceSamples(part.mesh(), 2000))
            gap = std::max(gap, distanceToUnion(p, caps));
        QVERIFY2(gap <= achieved, qPrintable(QStringLiteral("%1 > %2").arg(gap).arg(achieved)));
        auto torusDistance = [&](const Vec3& q) {
            // + 0.002: the mesh lies within its chord tolerance of the exact torus.
            return std::max(0.0, std::hypot(std::hypot(q.x(), q.y()) - R, q.z()) - r - 0.002);
        };
        const double worst = worstUnionDistance(caps, torusDistance);
        QVERIFY2(worst <= achieved + 1e-6,
                 qPrintable(QStringLiteral("%1 > %2").arg(worst).arg(achieved)));
        qInfo("worst sampled %.3f out, %.3f in", worst, gap);
        qInfo(
            "torus mesh %zu triangles, allowed 0.05 mm: %zu primitives, achieved %.3f mm, %lld ms",
            part.mesh().triangleCount(), caps.size(), achieved, ms);
    }
};

QTEST_APPLESS_MAIN(TestMeshPart)
#include "tst_meshpart.moc"
