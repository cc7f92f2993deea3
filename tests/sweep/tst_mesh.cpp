// tst_mesh: swept meshes and what is derived from them — watertight and outward for closed and
// open hoops, the torus's volume, centre of mass and inertia against closed forms, evaluate()
// on the surface, the capsule chain within its bound, and the incremental stroke sweeper.
#include "SweepTestUtil.h"

#include "sweep/Curves.h"
#include "sweep/HoopSolid.h"
#include "sweep/MassProperties.h"
#include "sweep/SweepMesh.h"

#include <QtTest/QtTest>

#include <cmath>

using namespace sweep;
using namespace sweeptest;

namespace {

constexpr double kPi = 3.14159265358979323846;

HoopSolid torus(double R, double r) {
    CurveSpec c;
    c.kind = CurveSpec::Kind::Circle;
    c.width = 2 * R;
    ProfileSpec p;
    p.kind = ProfileSpec::Kind::Circle;
    p.width = 2 * r;
    return HoopSolid::build(c, p);
}

CurveSpec knot() {
    CurveSpec c;
    c.kind = CurveSpec::Kind::CatmullRom;
    c.closed = true;
    for (int i = 0; i < 12; ++i) {
        const double t = 2 * kPi * i / 12;
        c.points.push_back({(80 + 25 * std::cos(3 * t)) * std::cos(2 * t),
                            (80 + 25 * std::cos(3 * t)) * std::sin(2 * t), 25 * std::sin(3 * t)});
    }
    return c;
}

CurveSpec openStroke() {
    CurveSpec c;
    c.kind = CurveSpec::Kind::BSpline;
    c.closed = false;
    c.points = {{0, 0, 0}, {40, 20, 10}, {80, -10, 30}, {120, 30, 20}, {160, 0, 0}};
    return c;
}

// Each vertex normal points away from the centreline ring it belongs to.
bool normalsPointOutward(const HoopSolid& h) {
    const TriangleMesh& m = h.mesh();
    const std::size_t rings = h.centreline().size();
    // Closed meshes are rings only: ring i owns vertices [i*k, (i+1)*k).
    const std::size_t k = m.vertexCount() / rings;
    for (std::size_t i = 0; i < rings; ++i)
        for (std::size_t j = 0; j < k; ++j) {
            const std::size_t v = i * k + j;
            if ((vertex(m, v) - h.centreline()[i]).dot(normal(m, v)) <= 0)
                return false;
        }
    return true;
}

} // namespace

class TestMesh : public QObject {
    Q_OBJECT
private slots:
    void closedHoopIsWatertightTorus() {
        for (const HoopSolid& h : {torus(100, 4), HoopSolid::build(knot(), ProfileSpec{})}) {
            QVERIFY(h.closed());
            QVERIFY(isWatertight(h.mesh()));
            QCOMPARE(eulerCharacteristic(h.mesh()), 0L);
            QVERIFY(allFinite(h.mesh()));
            QVERIFY(h.massProperties(1).volume > 0);
            QVERIFY(normalsPointOutward(h));
        }
    }

    void openStrokeIsCappedAndWatertight() {
        for (CapStyle caps : {CapStyle::Round, CapStyle::Flat}) {
            SweepOptions o;
            o.caps = caps;
            for (ProfileSpec::Kind k : {ProfileSpec::Kind::Circle, ProfileSpec::Kind::Rectangle,
                                        ProfileSpec::Kind::Triangle}) {
                ProfileSpec p;
                p.kind = k;
                const HoopSolid h = HoopSolid::build(openStroke(), p, o);
                QVERIFY(!h.closed());
                QVERIFY(isWatertight(h.mesh()));
                QCOMPARE(eulerCharacteristic(h.mesh()), 2L);
                QVERIFY(allFinite(h.mesh()));
                const MassProperties mp = h.massProperties(1);
                QVERIFY(mp.volume > 0);
                // Side vertices outward.
                const TriangleMesh& m = h.mesh();
                const std::size_t k2 = p.kind == ProfileSpec::Kind::Circle ? std::size_t(p.segments)
                                       : p.kind == ProfileSpec::Kind::Rectangle ? 4
                                                                                : 3;
                for (std::size_t i = 0; i < h.centreline().size(); ++i)
                    for (std::size_t j = 0; j < k2; ++j)
                        QVERIFY(
                            (vertex(m, i * k2 + j) - h.centreline()[i]).dot(normal(m, i * k2 + j)) >
                            0);
            }
        }
        // A round-capped tube of radius r: volume = pi r^2 L + (4/3) pi r^3.
        SweepOptions o;
        ProfileSpec p;
        p.width = 10;
        p.segments = 64;
        CurveSpec line;
        line.kind = CurveSpec::Kind::LineSegment;
        line.width = 100;
        const HoopSolid strut = HoopSolid::build(line, p, o);
        const double exact = kPi * 25 * 100 + 4.0 / 3.0 * kPi * 125;
        const double v = strut.massProperties(1).volume;
        qInfo("capped strut volume %.3f vs %.3f (%.3f %%)", v, exact, 100 * (v / exact - 1));
        QVERIFY(std::abs(v / exact - 1) < 0.01);
    }

    void torusMassProperties() {
        const double R = 100, r = 4, density = 0.00124; // PLA-ish, g/mm^3
        const HoopSolid h = torus(R, r);
        const MassProperties mp = h.massProperties(density);
        const double exactVolume = 2 * kPi * kPi * R * r * r;
        const double volumeError = std::abs(mp.volume / exactVolume - 1);
        qInfo("torus volume %.4f mm^3 vs %.4f: error %.4f %% (%zu triangles)", mp.volume,
              exactVolume, 100 * volumeError, h.mesh().triangleCount());
        QVERIFY(volumeError < 1e-3);
        QVERIFY(std::abs(mp.mass - density * mp.volume) < 1e-12);
        QVERIFY(mp.centerOfMass.norm() < 1e-3);
        const double M = density * exactVolume;
        const double Izz = M * (R * R + 0.75 * r * r), Ixx = M * (0.5 * R * R + 0.625 * r * r);
        qInfo("torus inertia: Ixx %.6g (exact %.6g), Izz %.6g (exact %.6g)", mp.inertia(0, 0), Ixx,
              mp.inertia(2, 2), Izz);
        QVERIFY(std::abs(mp.inertia(2, 2) / Izz - 1) < 2e-3);
        QVERIFY(std::abs(mp.inertia(0, 0) / Ixx - 1) < 2e-3);
        QVERIFY(std::abs(mp.inertia(1, 1) / Ixx - 1) < 2e-3);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (i != j)
                    QVERIFY(std::abs(mp.inertia(i, j)) < 1e-5 * Izz);
        // A shifted torus: same inertia about its own centre of mass.
        CurveSpec c;
        c.kind = CurveSpec::Kind::Polyline; // exercise another path: a fine polygon circle, offset
        for (int i = 0; i < 720; ++i)
            c.points.push_back({500 + R * std::cos(2 * kPi * i / 720),
                                -300 + R * std::sin(2 * kPi * i / 720), 250});
        ProfileSpec p;
        p.width = 2 * r;
        const MassProperties shifted = HoopSolid::build(c, p).massProperties(density);
        QVERIFY((shifted.centerOfMass - Vec3(500, -300, 250)).norm() < 1e-2);
        QVERIFY(std::abs(shifted.inertia(2, 2) / Izz - 1) < 2e-3);
    }

    void evaluateLandsOnSurface() {
        // Circle profile on a 3D curve: exactly at radius r from the curve, normal radial.
        const HoopSolid knotHoop = HoopSolid::build(knot(), ProfileSpec{});
        const double r = 4.0;
        double worstMesh = 0.0;
        for (int k = 0; k < 40; ++k) {
            const double s = knotHoop.length() * k / 40.0 + 0.37;
            const double v = 0.3 + 2 * kPi * k / 13.0;
            const SurfacePoint sp = knotHoop.evaluate(s, v);
            const Frame f = knotHoop.frameAt(s);
            QVERIFY(std::abs((sp.position - f.origin).norm() - r) < 1e-9);
            QVERIFY(std::abs((sp.position - f.origin).dot(f.tangent)) < 1e-9);
            QVERIFY(sp.normal.dot((sp.position - f.origin).normalized()) > 1 - 1e-6);
            worstMesh = std::max(worstMesh, distanceToMesh(knotHoop.mesh(), sp.position));
        }
        qInfo("evaluate(): max distance to the mesh %.4f mm (chord tolerance 0.05)", worstMesh);
        QVERIFY(worstMesh <= 0.05 + 1e-4);
        // Twisted, tapering rectangle: still on the mesh, normal roughly the face normal.
        ProfileSpec rect;
        rect.kind = ProfileSpec::Kind::Rectangle;
        rect.width = 12;
        rect.height = 5;
        rect.twistEndDeg = 360;
        rect.scaleEnd = 1.5;
        const HoopSolid tw = HoopSolid::build(knot(), rect);
        worstMesh = 0;
        for (int k = 0; k < 30; ++k) {
            const double s = tw.length() * (k + 0.5) / 30.0;
            const SurfacePoint sp = tw.evaluate(s, 0.1 + k * 0.2);
            worstMesh = std::max(worstMesh, distanceToMesh(tw.mesh(), sp.position));
            QVERIFY(std::abs(sp.normal.norm() - 1) < 1e-9);
        }
        QVERIFY2(worstMesh <= 0.05 + 1e-3, qPrintable(QString("twisted %1").arg(worstMesh)));
        // v = 0 lies along the swept frame's normal.
        const SurfacePoint sp0 = tw.evaluate(10.0, 0.0);
        QVERIFY((sp0.position - sp0.frame.origin).normalized().dot(sp0.frame.normal) > 1 - 1e-9);
        // Wrapping on closed curves.
        QVERIFY((knotHoop.evaluate(5.0, 1.0).position -
                 knotHoop.evaluate(5.0 + knotHoop.length(), 1.0).position)
                    .norm() < 1e-6);
    }

    void sharpCornersAreMitered() {
        // Straight tubes meeting at a sharp corner join on the bisector plane, so the volume is
        // the profile area times the centreline length (Pappus holds for mitered polygons).
        CurveSpec rect;
        rect.kind = CurveSpec::Kind::Rectangle;
        rect.width = 200;
        rect.height = 120;
        ProfileSpec round;
        round.width = 8;
        ProfileSpec square;
        square.kind = ProfileSpec::Kind::Rectangle;
        square.width = 8;
        square.height = 8;
        for (const ProfileSpec& p : {round, square}) {
            const HoopSolid h = HoopSolid::build(rect, p);
            QVERIFY(isWatertight(h.mesh()));
            const double area = p.kind == ProfileSpec::Kind::Circle ? kPi * 16 : 64;
            const double exact = area * 640;
            const double v = h.massProperties(1).volume;
            qInfo("mitered rectangle hoop volume %.3f vs %.3f (%.4f %%)", v, exact,
                  100 * (v / exact - 1));
            QVERIFY(std::abs(v / exact - 1) < 1e-4);
        }
        // A triangle's 120-degree turns too.
        CurveSpec tri;
        tri.kind = CurveSpec::Kind::Triangle;
        tri.width = 150;
        tri.height = 130;
        const double perimeter = 150 + 2 * std::hypot(75.0, 130.0);
        const double v = HoopSolid::build(tri, square).massProperties(1).volume;
        QVERIFY(std::abs(v / (64 * perimeter) - 1) < 1e-4);
    }

    void uvCoordinatesAreKept() {
        const HoopSolid h = torus(100, 4);
        const TriangleMesh& m = h.mesh();
        QCOMPARE(m.uv.size(), 2 * m.vertexCount());
        const std::size_t k = 24;
        for (std::size_t i = 0; i < h.centreline().size(); ++i)
            for (std::size_t j = 0; j < k; ++j) {
                const float u = m.uv[2 * (i * k + j)], v = m.uv[2 * (i * k + j) + 1];
                QVERIFY(u >= 0 && u <= h.length());
                QVERIFY(v >= 0 && v < 2 * kPi + 1e-5);
                // The vertex is where evaluate(u, v) says (within the polygon's chord error).
                const SurfacePoint sp = h.evaluate(u, v);
                QVERIFY((sp.position - vertex(m, i * k + j)).norm() < 0.05);
            }
    }

    void collisionBoundHolds() {
        std::vector<HoopSolid> hoops = {torus(100, 4), HoopSolid::build(knot(), ProfileSpec{}),
                                        HoopSolid::build(openStroke(), ProfileSpec{})};
        for (const HoopSolid& h : hoops) {
            for (double maxDev : {2.0, 0.5, 0.1}) {
                double achieved = -1;
                const std::vector<Capsule> caps = h.collisionApproximation(maxDev, &achieved);
                QVERIFY(!caps.empty());
                QVERIFY(achieved >= 0);
                QVERIFY2(achieved <= maxDev,
                         qPrintable(QString("achieved %1 > %2").arg(achieved).arg(maxDev)));
                // Surface points lie within the bound of the capsule union...
                double worstOut = 0;
                for (int k = 0; k < 400; ++k) {
                    const SurfacePoint sp = h.evaluate(h.length() * k / 400.0, 2 * kPi * k / 17.0);
                    worstOut = std::max(worstOut, distanceToCapsules(caps, sp.position));
                }
                QVERIFY2(worstOut <= achieved + 1e-9,
                         qPrintable(QString("out %1 > %2").arg(worstOut).arg(achieved)));
                // ...and capsule surface points within the bound of the solid (a tube of radius 4).
                std::vector<Vec3> dense;
                for (double s = 0; s <= h.length(); s += 0.02)
                    dense.push_back(h.frameAt(s).origin);
                double worstIn = 0;
                for (std::size_t c = 0; c < caps.size();
                     c += std::max<std::size_t>(1, caps.size() / 25)) {
                    const Capsule& cap = caps[c];
                    const Vec3 axis = (cap.b - cap.a).norm() > 0
                                          ? Vec3((cap.b - cap.a).normalized())
                                          : Vec3::UnitX();
                    const Vec3 side = axis.unitOrthogonal();
                    for (int k = 0; k < 8; ++k) {
                        const Vec3 dir = rotateAboutAxis(side, axis, 2 * kPi * k / 8);
                        const Vec3 q = cap.a + 0.5 * (cap.b - cap.a) + cap.radius * dir;
                        double d = 1e9;
                        for (const Vec3& p : dense)
                            d = std::min(d, (q - p).norm());
                        worstIn = std::max(worstIn, d - 4.0);
                    }
                }
                QVERIFY2(worstIn <= achieved + 1e-6,
                         qPrintable(QString("in %1 > %2").arg(worstIn).arg(achieved)));
            }
        }
    }

    void incrementalStrokeMatchesBatch() {
        std::vector<Vec3> pts;
        for (int i = 0; i < 200; ++i) {
            const double u = 0.04 * i;
            pts.push_back({50 * std::cos(u), 40 * std::sin(1.5 * u), 10 * u});
        }
        const Profile profile = Profile::circle(6, 16);
        StrokeOptions so;
        so.minSpacing = 0;
        so.smoothing = 0;
        so.up = Vec3(0, 0, 1);
        IncrementalStrokeSweeper sweeper(profile, so);
        for (const Vec3& p : pts)
            QVERIFY(sweeper.append(p));
        QVERIFY(!sweeper.append(pts.back())); // a repeated point is dropped
        const TriangleMesh closedMesh = sweeper.closedMesh();
        QVERIFY(isWatertight(closedMesh));
        QCOMPARE(eulerCharacteristic(closedMesh), 2L);
        QVERIFY(computeMassProperties(closedMesh, 1).volume > 0);
        TriangleMesh batch;
        sweepPolyline(pts, false, profile, batch, CapStyle::Round, so.up);
        QCOMPARE(closedMesh.vertexCount(), batch.vertexCount());
        QCOMPARE(closedMesh.triangleCount(), batch.triangleCount());
        // Ring i of the stroke: ring 0 at 0, then the start cap, then rings 1.. in order. The
        // batch hot path folds each step into one matrix, so agreement is to float precision.
        const std::size_t m = profile.size();
        const std::size_t cap = std::size_t(roundCapRings(m)) * m + 1;
        for (std::size_t i = 0; i < pts.size(); ++i)
            for (std::size_t j = 0; j < m; ++j) {
                const std::size_t inc = i == 0 ? j : m + cap + (i - 1) * m + j;
                QVERIFY((vertex(closedMesh, inc) - vertex(batch, i * m + j)).norm() < 1e-5);
            }
        // Partial mesh grows by one ring and one strip per point.
        IncrementalStrokeSweeper s2(profile, so);
        std::size_t lastVertices = 0;
        for (std::size_t i = 0; i < 20; ++i) {
            s2.append(pts[i]);
            if (i >= 3) {
                QCOMPARE(s2.partialMesh().vertexCount() - lastVertices, m);
            }
            lastVertices = s2.partialMesh().vertexCount();
        }
        QVERIFY(!s2.append(Vec3(std::nan(""), 0, 0)));
    }

    void rawSweepClosedPolyline() {
        std::vector<Vec3> pts;
        for (int i = 0; i < 1000; ++i) {
            const double t = 2 * kPi * i / 1000;
            pts.push_back({(80 + 20 * std::cos(3 * t)) * std::cos(2 * t),
                           (80 + 20 * std::cos(3 * t)) * std::sin(2 * t), 20 * std::sin(3 * t)});
        }
        const Profile profile = Profile::circle(8, 32);
        const SweepSize size = sweptMeshSize(pts.size(), true, profile.size(), CapStyle::Round);
        std::vector<float> pos(3 * size.vertexCount), nrm(3 * size.vertexCount),
            uv(2 * size.vertexCount);
        std::vector<std::uint32_t> idx(3 * size.triangleCount);
        SweepScratch scratch;
        const SweepSize written = sweepPolyline(pts.data(), pts.size(), true, profile,
                                                {pos.data(), nrm.data(), uv.data(), idx.data()},
                                                CapStyle::Round, &scratch);
        QCOMPARE(written.vertexCount, size.vertexCount);
        TriangleMesh m;
        m.positions = pos;
        m.normals = nrm;
        m.uv = uv;
        m.indices = idx;
        QVERIFY(isWatertight(m));
        QCOMPARE(eulerCharacteristic(m), 0L);
        QVERIFY(computeMassProperties(m, 1).volume > 0);
        // Seam: the last ring's frame carried one step on misses the first ring's frame by just
        // the closing span's share of the raw closing angle; the ring field is seamless.
        const std::vector<Frame> raw = RotationMinimizingFrames::compute(
            pts, scratch.tangents, false, nullptr,
            automaticUp(pts.data(), pts.size(), scratch.tangents.front()));
        const Frame rawCarried =
            RotationMinimizingFrames::step(raw.back(), pts.front(), scratch.tangents.front());
        const double phi =
            angleAbout(rawCarried.normal, raw.front().normal, scratch.tangents.front());
        const double span = (pts.front() - pts.back()).norm();
        const double total = scratch.arcLengths.back() + span;
        Frame f;
        f.origin = scratch.rings.back().origin;
        f.tangent = scratch.rings.back().tangent;
        f.normal = scratch.rings.back().normal;
        f.binormal = scratch.rings.back().binormal;
        const Frame carried =
            RotationMinimizingFrames::step(f, pts.front(), scratch.tangents.front());
        const double gap =
            angleAbout(carried.normal, scratch.rings.front().normal, scratch.tangents.front());
        QVERIFY(std::abs(phi) > 1e-3);
        QVERIFY2(std::abs(gap - phi * span / total) < 1e-9,
                 qPrintable(QString("gap %1 expected %2").arg(gap).arg(phi * span / total)));
    }

private:
    static Vec3 rotateAboutAxis(const Vec3& v, const Vec3& axis, double a) {
        return std::cos(a) * v + std::sin(a) * axis.cross(v) +
               (1 - std::cos(a)) * axis.dot(v) * axis;
    }
};

QTEST_APPLESS_MAIN(TestMesh)
#include "tst_mesh.moc"
