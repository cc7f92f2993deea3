// HoopSolid: assembles a hoop from its specs: exact curve -> arc-length table -> samples within
// the chord tolerance -> rotation-minimizing frames (seam-corrected when closed) -> twisted and
// scaled rings -> mesh. Keeps the exact curve so evaluate() and frameAt() work at any arc length
// (one double-reflection step from the nearest sample behind), and derives mass properties and
// a capsule chain for collisions.
#include "sweep/HoopSolid.h"

#include "sweep/Curves.h"
#include "sweep/MassProperties.h"
#include "sweep/MeshSolid.h"
#include "sweep/Profiles.h"
#include "sweep/RotationMinimizingFrames.h"
#include "sweep/SweepMesh.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace sweep {

using detail::fail;
using detail::kPi;
using detail::number;

struct HoopSolid::Data {
    explicit Data(Profile p) : profile(std::move(p)) {}
    Profile profile;
    SweepOptions options;
    CurvePtr curve;
    std::unique_ptr<ArcLengthTable> table;
    CurveSamples samples;
    std::vector<Frame> frames;
    double seamAngle = 0.0;
    double length = 0.0;
    bool closed = false;
    double twistStart = 0.0, twistEnd = 0.0; // rad
    double scaleStart = 1.0, scaleEnd = 1.0;
    double maxMiterStretch = 1.0; // largest stretch of a ring at a sharp corner
    TriangleMesh mesh;
    bool fromMesh = false; // an imported mesh part: no curve, no centreline
    // A mesh part's collision cover costs a voxelisation: the last one is kept (the physics
    // check asks again after every edit, always with the same deviation).
    mutable std::mutex coverMutex;
    mutable double coverAsked = -1.0, coverAchieved = 0.0;
    mutable std::vector<Capsule> cover;

    double wrap(double s) const {
        if (!std::isfinite(s))
            fail("The arc length to evaluate at is not a finite number.");
        if (closed) {
            s = std::fmod(s, length);
            if (s < 0.0)
                s += length;
            if (s >= length)
                s = 0.0;
            return s;
        }
        return std::clamp(s, 0.0, length);
    }
    double twist(double s) const { return twistStart + (twistEnd - twistStart) * s / length; }
    double scale(double s) const { return scaleStart + (scaleEnd - scaleStart) * s / length; }
};

namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + f * ab)).norm();
}

Frame twisted(const Frame& f, double angle) {
    if (angle == 0.0)
        return f;
    Frame g = f;
    const double c = std::cos(angle), s = std::sin(angle);
    g.normal = c * f.normal + s * f.binormal;
    g.binormal = c * f.binormal - s * f.normal;
    return g;
}

void requireFiniteMesh(const TriangleMesh& m) {
    for (float x : m.positions)
        if (!std::isfinite(x))
            fail("The hoop could not be swept: the curve folds back on itself too sharply. Smooth "
                 "or simplify it.");
    for (float x : m.normals)
        if (!std::isfinite(x))
            fail("The hoop could not be swept: the curve folds back on itself too sharply. Smooth "
                 "or simplify it.");
}

} // namespace

HoopSolid HoopSolid::build(const CurveSpec& curveSpec, const ProfileSpec& profileSpec,
                           const SweepOptions& options) {
    if (!std::isfinite(options.chordTolerance) || options.chordTolerance <= 0.0)
        fail("The chord tolerance must be a positive number (mm); got " +
             number(options.chordTolerance) + ".");
    if (options.minSamples < 2 || options.maxSamples < options.minSamples ||
        options.maxSamples > 10000000)
        fail("The sample limits must satisfy 2 <= minSamples <= maxSamples <= 10000000; got " +
             std::to_string(options.minSamples) + " and " + std::to_string(options.maxSamples) +
             ".");
    if (!detail::isFinite(options.up))
        fail("The up direction must be finite (or zero for automatic).");
    detail::requirePositive(profileSpec.scaleStart, "The profile scale at the start", "factor");
    detail::requirePositive(profileSpec.scaleEnd, "The profile scale at the end", "factor");
    detail::requireFinite(profileSpec.twistStartDeg, "The twist at the start (degrees)");
    detail::requireFinite(profileSpec.twistEndDeg, "The twist at the end (degrees)");

    auto d = std::make_shared<Data>(Profile::fromSpec(profileSpec));
    d->options = options;
    d->curve = makeCurve(curveSpec);
    d->table = std::make_unique<ArcLengthTable>(*d->curve);
    d->length = d->table->length();
    d->closed = d->curve->closed();
    if (!(d->length > 1e-9) || !std::isfinite(d->length))
        fail("The curve has no length; move its points apart.");
    d->twistStart = profileSpec.twistStartDeg * kPi / 180.0;
    d->twistEnd = profileSpec.twistEndDeg * kPi / 180.0;
    d->scaleStart = profileSpec.scaleStart;
    d->scaleEnd = profileSpec.scaleEnd;

    // A twisting profile needs rings close enough that its corners (chord r dtheta^2 / 8) and
    // its twisted faces (a triangle pair off the ruled surface by edge * dtheta / 4) stay within
    // the tolerance.
    double maxSpacing = std::numeric_limits<double>::infinity();
    const double twistRate = std::abs(d->twistEnd - d->twistStart) / d->length;
    if (twistRate > 0.0) {
        const double scale = std::max(d->scaleStart, d->scaleEnd);
        const double radius = d->profile.maxRadius() * scale,
                     edge = d->profile.maxEdgeLength() * scale;
        const double maxStep = std::min(std::sqrt(8.0 * options.chordTolerance / radius),
                                        4.0 * options.chordTolerance / edge);
        maxSpacing = maxStep / twistRate;
    }
    d->samples = sampleByTolerance(*d->curve, *d->table, options.chordTolerance, options.minSamples,
                                   options.maxSamples, maxSpacing);
    const CurveSamples& s = d->samples;
    const std::size_t n = s.size();

    const Vec3 up =
        options.up.norm() > 0.0 ? options.up : automaticUp(s.points.data(), n, s.tangents[0]);
    RotationMinimizingFrames rmf(up);
    rmf.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        rmf.append(s.points[i], s.tangents[i]);
    if (d->closed)
        d->seamAngle = rmf.closeLoop(s.arcLengths, d->length);
    d->frames = rmf.frames();

    std::vector<SweepRing> rings(n);
    const double scaleRate = (d->scaleEnd - d->scaleStart) / d->length;
    for (std::size_t i = 0; i < n; ++i) {
        const Frame f = twisted(d->frames[i], d->twist(s.arcLengths[i]));
        rings[i].origin = f.origin;
        rings[i].tangent = f.tangent;
        rings[i].normal = f.normal;
        rings[i].binormal = f.binormal;
        rings[i].scale = d->scale(s.arcLengths[i]);
        rings[i].scaleRate = scaleRate;
        rings[i].u = s.arcLengths[i];
        // Sharp corner (one-sided tangents differ): miter the ring, stretch capped at 4.
        const double t = s.parameters[i];
        const bool atStart = t <= 0.0, atEnd = t >= d->curve->parameterEnd();
        if ((!atStart && !atEnd) || d->closed) {
            const Vec3 left = d->curve->derivative(atStart ? d->curve->parameterEnd() : t, true);
            const Vec3 right = d->curve->derivative(atEnd ? 0.0 : t, false);
            if (left.norm() > 1e-300 && right.norm() > 1e-300) {
                const Vec3 tl = left.normalized(), tr = right.normalized();
                const double cosTurn = tl.dot(tr);
                const Vec3 bend = tr - tl;
                if (cosTurn < 1.0 - 1e-9 && bend.norm() > 1e-9) {
                    rings[i].miterStretch = std::min(4.0, 1.0 / std::sqrt(0.5 * (1.0 + cosTurn)));
                    rings[i].miterDirection = (bend - bend.dot(f.tangent) * f.tangent).normalized();
                    d->maxMiterStretch = std::max(d->maxMiterStretch, rings[i].miterStretch);
                }
            }
        }
    }
    const SweepSize size = sweptMeshSize(n, d->closed, d->profile.size(), options.caps);
    constexpr std::size_t kMaxVertices = 50'000'000;
    if (size.vertexCount > kMaxVertices)
        fail("The hoop mesh would have " + std::to_string(size.vertexCount) +
             " vertices; raise the chord tolerance or use fewer profile segments.");
    TriangleMesh& mesh = d->mesh;
    mesh.positions.resize(3 * size.vertexCount);
    mesh.normals.resize(3 * size.vertexCount);
    mesh.uv.resize(2 * size.vertexCount);
    mesh.indices.resize(3 * size.triangleCount);
    writeSweptMesh(
        rings.data(), n, d->closed, d->profile, options.caps,
        {mesh.positions.data(), mesh.normals.data(), mesh.uv.data(), mesh.indices.data()});
    requireFiniteMesh(mesh);

    HoopSolid hoop;
    hoop.d_ = std::move(d);
    return hoop;
}

HoopSolid HoopSolid::fromMesh(TriangleMesh mesh) {
    const std::string problem = meshProblem(mesh);
    if (!problem.empty())
        fail(problem);
    mesh.uv.clear(); // normals: kept as given, or none (a renderer then shades each triangle flat)
    auto d = std::make_shared<Data>(Profile::circle(1.0, 8));
    d->fromMesh = true;
    d->closed = true;
    d->mesh = std::move(mesh);
    HoopSolid solid;
    solid.d_ = std::move(d);
    return solid;
}

namespace {
const char* kEmpty = "This hoop is empty: make it with HoopSolid::build().";
const char* kNoCentreline =
    "An imported mesh part has no centreline: it cannot be evaluated along its length "
    "(it carries no holes or frames).";
} // namespace

#define SWEEP_DATA                                                                                 \
    if (!d_)                                                                                       \
        fail(kEmpty);                                                                              \
    const Data& d = *d_

#define SWEEP_CURVE_DATA                                                                           \
    SWEEP_DATA;                                                                                    \
    if (d.fromMesh)                                                                                \
    fail(kNoCentreline)

bool HoopSolid::isMesh() const {
    return d_ && d_->fromMesh;
}

double HoopSolid::length() const {
    SWEEP_DATA;
    return d.length;
}
bool HoopSolid::closed() const {
    SWEEP_DATA;
    return d.closed;
}
const std::vector<Vec3>& HoopSolid::centreline() const {
    SWEEP_DATA;
    return d.samples.points;
}
const std::vector<Frame>& HoopSolid::frames() const {
    SWEEP_DATA;
    return d.frames;
}
const TriangleMesh& HoopSolid::mesh() const {
    SWEEP_DATA;
    return d.mesh;
}
double HoopSolid::seamAngle() const {
    SWEEP_DATA;
    return d.seamAngle;
}
double HoopSolid::scaleAt(double s) const {
    SWEEP_CURVE_DATA;
    return d.scale(d.wrap(s));
}

Frame HoopSolid::frameAt(double sIn) const {
    SWEEP_CURVE_DATA;
    const double s = d.wrap(sIn);
    const std::vector<double>& arc = d.samples.arcLengths;
    const std::size_t n = arc.size();
    std::size_t i = std::size_t(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    i = i == 0 ? 0 : i - 1;
    if (!d.closed && i == n - 1)
        return d.frames[n - 1];
    const double t = d.table->parameterAt(s);
    Frame f =
        RotationMinimizingFrames::step(d.frames[i], d.curve->point(t), d.curve->unitTangent(t));
    if (d.closed && d.seamAngle != 0.0)
        f = twisted(f, d.seamAngle * (s - arc[i]) / d.length);
    return f;
}

Frame HoopSolid::sweptFrameAt(double sIn) const {
    SWEEP_CURVE_DATA;
    const double s = d.wrap(sIn);
    return twisted(frameAt(s), d.twist(s));
}

SurfacePoint HoopSolid::evaluate(double sIn, double v) const {
    SWEEP_CURVE_DATA;
    if (!std::isfinite(v))
        fail("The profile angle to evaluate at is not a finite number.");
    const double s = d.wrap(sIn);
    const ProfilePoint q = d.profile.boundaryAt(v);
    auto position = [&](double at, Frame* frameOut) {
        const Frame f = sweptFrameAt(at);
        if (frameOut)
            *frameOut = f;
        return Vec3(f.origin +
                    d.scale(d.wrap(at)) * (q.point.x() * f.normal + q.point.y() * f.binormal));
    };
    SurfacePoint out;
    out.position = position(s, &out.frame);
    // Normal = dS/dv x dS/ds: dS/dv analytic from the outline, dS/ds by central difference.
    const Vec3 dv = q.tangent.x() * out.frame.normal + q.tangent.y() * out.frame.binormal;
    const double h = 1e-4 * std::max(1.0, d.length / 1000.0);
    double a = s - h, b = s + h;
    if (!d.closed) {
        a = std::max(0.0, a);
        b = std::min(d.length, b);
    }
    const Vec3 ds = (position(b, nullptr) - position(a, nullptr)) / (b - a);
    const Vec3 n = dv.cross(ds);
    const Vec3 fallback = q.normal.x() * out.frame.normal + q.normal.y() * out.frame.binormal;
    out.normal = n.norm() > 1e-12 ? Vec3(n.normalized()) : fallback;
    if (out.normal.dot(fallback) < 0.0)
        out.normal = fallback;
    return out;
}

MassProperties HoopSolid::massProperties(double density) const {
    SWEEP_DATA;
    if (!std::isfinite(density) || density < 0.0)
        fail("The density must be zero or a positive number (g/mm^3); got " + number(density) +
             ".");
    return computeMassProperties(d.mesh, density);
}

std::vector<Capsule> HoopSolid::collisionApproximation(double maxDeviation,
                                                       double* achievedDeviation) const {
    SWEEP_DATA;
    if (d.fromMesh) {
        std::lock_guard<std::mutex> lock(d.coverMutex);
        if (d.coverAsked != maxDeviation) {
            d.cover = meshCollisionApproximation(d.mesh, maxDeviation, kMaxMeshCollisionPrimitives,
                                                 &d.coverAchieved);
            d.coverAsked = maxDeviation;
        }
        if (achievedDeviation)
            *achievedDeviation = d.coverAchieved;
        return d.cover;
    }
    if (!std::isfinite(maxDeviation) || maxDeviation <= 0.0)
        fail(
            "The collision approximation's allowed deviation must be a positive number (mm); got " +
            number(maxDeviation) + ".");
    const std::vector<Vec3>& c = d.samples.points;
    const std::vector<double>& arc = d.samples.arcLengths;
    const std::size_t n = c.size();
    const std::size_t last = d.closed ? n : n - 1; // closed: index n is sample 0 again at s = L
    auto point = [&](std::size_t k) -> const Vec3& { return c[k % n]; };
    auto arcAt = [&](std::size_t k) { return k == n ? d.length : arc[k]; };
    const double rMax = d.profile.maxRadius(), rMin = d.profile.minRadius();
    const double tol = d.options.chordTolerance;

    struct Span {
        double radius, deviation;
    };
    auto evaluateSpan = [&](std::size_t i, std::size_t j) {
        double delta = 0.0;
        for (std::size_t k = i + 1; k < j; ++k)
            delta = std::max(delta, distanceToSegment(point(k), point(i), point(j)));
        const double si = d.scale(arcAt(i)), sj = d.scale(arcAt(j));
        const double sMax = std::max(si, sj), sMin = std::min(si, sj);
        return Span{sMax * rMax, sMax * rMax - sMin * rMin + delta + tol};
    };

    std::vector<Capsule> capsules;
    double worst = 0.0;
    constexpr std::size_t kMaxSpan = 512;
    std::size_t i = 0;
    while (i < last) {
        std::size_t j = i + 1;
        Span span = evaluateSpan(i, j);
        while (j < last && j - i < kMaxSpan) {
            const Span next = evaluateSpan(i, j + 1);
            if (next.deviation > maxDeviation)
                break;
            span = next;
            ++j;
        }
        capsules.push_back({point(i), point(j), span.radius});
        worst = std::max(worst, span.deviation);
        i = j;
    }
    // A mitered sharp corner reaches (stretch - 1) r beyond the capsules' round joint.
    worst = std::max(worst,
                     (d.maxMiterStretch - 1.0) * rMax * std::max(d.scaleStart, d.scaleEnd) + tol);
    if (!d.closed) {
        // Capsule ends are hemispheres of the capsule radius; the solid ends in its caps.
        for (std::size_t k : {std::size_t(0), n - 1}) {
            const double sigma = d.scale(arc[k]);
            const double radius = sigma * rMax;
            const double excess = d.options.caps == CapStyle::Flat
                                      ? radius
                                      : std::max(0.0, sigma * d.profile.capHeight() - radius);
            worst = std::max(worst, excess + sigma * (rMax - rMin) + tol);
        }
    }
    if (achievedDeviation)
        *achievedDeviation = worst;
    return capsules;
}

#undef SWEEP_CURVE_DATA
#undef SWEEP_DATA

} // namespace sweep
