// SweepMesh: writes swept meshes into caller-owned arrays. The per-vertex work is a handful of
// single-precision multiply-adds per component from a ring's frame and the profile's float
// arrays; triangle indices are written strip by strip. Open ends get round (dome) or flat (fan)
// caps that reuse the end ring's vertices, so every mesh is watertight by index.
#include "sweep/SweepMesh.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>

namespace sweep {

using detail::fail;
using detail::kPi;

int roundCapRings(std::size_t profileSize) {
    return int(std::clamp<std::size_t>(profileSize / 4, 2, 16));
}

SweepSize sweptMeshSize(std::size_t ringCount, bool closed, std::size_t m, CapStyle caps) {
    SweepSize s;
    if (ringCount < 2 || m < 3)
        return s;
    s.vertexCount = ringCount * m;
    s.triangleCount = (closed ? ringCount : ringCount - 1) * 2 * m;
    if (!closed) {
        if (caps == CapStyle::Round) {
            const std::size_t k = std::size_t(roundCapRings(m));
            s.vertexCount += 2 * (k * m + 1);
            s.triangleCount += 2 * (2 * k * m + m);
        } else {
            s.vertexCount += 2;
            s.triangleCount += 2 * m;
        }
    }
    return s;
}

namespace {

/// Vertices of one ring: position = origin + scale (x N + y B), normal = nx N + ny B (tilted
/// along the tangent when the scale changes along the curve). The xyz output is written as one
/// contiguous run: the ring's vectors are laid out as a 12-float pattern (4 vertices) and the
/// profile's coordinates come pre-interleaved, so the loops vectorize without gathers.
void writeRing(const SweepRing& r, const Profile& p, float* __restrict pos, float* __restrict nrm,
               float* __restrict uv) {
    const std::size_t m = p.size();
    const std::size_t total = 3 * m;
    const float* __restrict x3 = p.fx3().data();
    const float* __restrict y3 = p.fy3().data();
    const float* __restrict nx3 = p.fnx3().data();
    const float* __restrict ny3 = p.fny3().data();
    const float s = float(r.scale);
    // Position axes: the frame's, stretched along the miter direction at a sharp corner.
    Vec3 xAxis = r.normal, yAxis = r.binormal;
    if (r.miterStretch != 1.0) {
        const double extra = r.miterStretch - 1.0;
        xAxis += extra * r.normal.dot(r.miterDirection) * r.miterDirection;
        yAxis += extra * r.binormal.dot(r.miterDirection) * r.miterDirection;
    }
    const float xa[3] = {float(xAxis.x()), float(xAxis.y()), float(xAxis.z())};
    const float ya[3] = {float(yAxis.x()), float(yAxis.y()), float(yAxis.z())};
    const float o[3] = {float(r.origin.x()), float(r.origin.y()), float(r.origin.z())};
    const float n[3] = {float(r.normal.x()), float(r.normal.y()), float(r.normal.z())};
    const float b[3] = {float(r.binormal.x()), float(r.binormal.y()), float(r.binormal.z())};
    float O[12], SN[12], SB[12], N[12], B[12];
    for (int c = 0; c < 12; ++c) {
        O[c] = o[c % 3];
        N[c] = n[c % 3];
        B[c] = b[c % 3];
        SN[c] = s * xa[c % 3];
        SB[c] = s * ya[c % 3];
    }
    std::size_t k = 0;
    for (; k + 12 <= total; k += 12)
        for (int c = 0; c < 12; ++c)
            pos[k + std::size_t(c)] =
                O[c] + x3[k + std::size_t(c)] * SN[c] + y3[k + std::size_t(c)] * SB[c];
    for (int c = 0; k < total; ++k, ++c)
        pos[k] = O[c] + x3[k] * SN[c] + y3[k] * SB[c];
    if (r.scaleRate == 0.0) {
        k = 0;
        for (; k + 12 <= total; k += 12)
            for (int c = 0; c < 12; ++c)
                nrm[k + std::size_t(c)] =
                    nx3[k + std::size_t(c)] * N[c] + ny3[k + std::size_t(c)] * B[c];
        for (int c = 0; k < total; ++k, ++c)
            nrm[k] = nx3[k] * N[c] + ny3[k] * B[c];
    } else {
        const float* nx = p.fnx().data();
        const float* ny = p.fny().data();
        const float* dot = p.fdot().data();
        const float tilt = -float(r.scaleRate);
        const float Tx = float(r.tangent.x()), Ty = float(r.tangent.y()), Tz = float(r.tangent.z());
        for (std::size_t j = 0; j < m; ++j) {
            const float a = nx[j], bb = ny[j], c = tilt * dot[j];
            const float vx = a * n[0] + bb * b[0] + c * Tx, vy = a * n[1] + bb * b[1] + c * Ty,
                        vz = a * n[2] + bb * b[2] + c * Tz;
            const float inv = 1.0f / std::sqrt(vx * vx + vy * vy + vz * vz);
            nrm[3 * j + 0] = vx * inv;
            nrm[3 * j + 1] = vy * inv;
            nrm[3 * j + 2] = vz * inv;
        }
    }
    if (uv) {
        const float* __restrict v2 = p.fv2().data();
        const float u = float(r.u);
        const float U[4] = {u, 0.0f, u, 0.0f};
        std::size_t q = 0;
        for (; q + 4 <= 2 * m; q += 4)
            for (int c = 0; c < 4; ++c)
                uv[q + std::size_t(c)] = v2[q + std::size_t(c)] + U[c];
        for (int c = 0; q < 2 * m; ++q, ++c)
            uv[q] = v2[q] + U[c];
    }
}

/// The strip between consecutive rings whose first vertices are a and a + m: the profile's
/// template plus a, one contiguous vectorizable loop.
std::uint32_t* writeNextStrip(std::uint32_t a, const Profile& p, std::uint32_t* __restrict out) {
    const std::uint32_t* __restrict t = p.stripTemplate().data();
    const std::size_t count = p.stripTemplate().size();
    for (std::size_t k = 0; k < count; ++k)
        out[k] = t[k] + a;
    return out + count;
}

/// Two triangles per profile edge between ring a (behind) and ring b (ahead, outward side).
std::uint32_t* writeStrip(std::uint32_t a, std::uint32_t b, std::uint32_t m, std::uint32_t* out) {
    for (std::uint32_t j = 0; j + 1 < m; ++j) {
        out[0] = a + j;
        out[1] = a + j + 1;
        out[2] = b + j;
        out[3] = a + j + 1;
        out[4] = b + j + 1;
        out[5] = b + j;
        out += 6;
    }
    const std::uint32_t j = m - 1;
    out[0] = a + j;
    out[1] = a;
    out[2] = b + j;
    out[3] = a;
    out[4] = b;
    out[5] = b + j;
    return out + 6;
}

/// A cap over the ring whose vertices start at rimBase. Writes its own vertices from vertexBase.
/// end: the cap closes the far end (outward direction +tangent). Returns the new index pointer.
std::uint32_t* writeCap(const SweepRing& rim, std::uint32_t rimBase, bool end, const Profile& p,
                        CapStyle caps, std::uint32_t vertexBase, float* pos, float* nrm, float* uv,
                        std::uint32_t* out) {
    const std::uint32_t m = std::uint32_t(p.size());
    const Vec3 e = end ? Vec3(rim.tangent) : Vec3(-rim.tangent);
    auto put = [&](std::uint32_t vertex, const Vec3& x, const Vec3& n, double v) {
        float* P = pos + 3 * std::size_t(vertex - vertexBase);
        float* N = nrm + 3 * std::size_t(vertex - vertexBase);
        P[0] = float(x.x());
        P[1] = float(x.y());
        P[2] = float(x.z());
        N[0] = float(n.x());
        N[1] = float(n.y());
        N[2] = float(n.z());
        if (uv) {
            float* U = uv + 2 * std::size_t(vertex - vertexBase);
            U[0] = float(rim.u);
            U[1] = float(v);
        }
    };
    if (caps == CapStyle::Flat) {
        const std::uint32_t centre = vertexBase;
        put(centre, rim.origin, e, 0.0);
        for (std::uint32_t j = 0; j < m; ++j) {
            const std::uint32_t j1 = (j + 1) % m;
            out[0] = centre;
            out[1] = rimBase + (end ? j : j1);
            out[2] = rimBase + (end ? j1 : j);
            out += 3;
        }
        return out;
    }
    const int rings = roundCapRings(m);
    const double h = rim.scale * p.capHeight();
    std::uint32_t previous = rimBase;
    std::uint32_t vertex = vertexBase;
    for (int k = 1; k <= rings; ++k) {
        const double phi = 0.5 * kPi * k / (rings + 1);
        const double c = std::cos(phi), s = std::sin(phi);
        const std::uint32_t base = vertex;
        for (std::uint32_t j = 0; j < m; ++j) {
            const Vec2& q = p.points()[j];
            const Vec2& n2 = p.normals()[j];
            const Vec3 inPlane = q.x() * rim.normal + q.y() * rim.binormal;
            const Vec3 n3 = n2.x() * rim.normal + n2.y() * rim.binormal;
            const Vec3 x = rim.origin + c * rim.scale * inPlane + h * s * e;
            const Vec3 n = (h * c * n3 + s * rim.scale * q.dot(n2) * e).normalized();
            put(vertex++, x, n, p.angles()[j]);
        }
        out = end ? writeStrip(previous, base, m, out) : writeStrip(base, previous, m, out);
        previous = base;
    }
    const std::uint32_t tip = vertex;
    put(tip, rim.origin + h * e, e, 0.0);
    for (std::uint32_t j = 0; j < m; ++j) {
        const std::uint32_t j1 = (j + 1) % m;
        if (end) {
            out[0] = previous + j;
            out[1] = previous + j1;
            out[2] = tip;
        } else {
            out[0] = tip;
            out[1] = previous + j1;
            out[2] = previous + j;
        }
        out += 3;
    }
    return out;
}

std::uint32_t capVertexCount(std::size_t m, CapStyle caps) {
    return caps == CapStyle::Flat ? 1u : std::uint32_t(std::size_t(roundCapRings(m)) * m + 1);
}

} // namespace

SweepSize writeSweptMesh(const SweepRing* rings, std::size_t n, bool closed, const Profile& profile,
                         CapStyle caps, const SweepBuffers& out) {
    const SweepSize size = sweptMeshSize(n, closed, profile.size(), caps);
    if (size.vertexCount == 0)
        return size;
    if (size.vertexCount > std::size_t(0xffffffffu))
        fail("The hoop mesh would have more than 4 billion vertices; raise the chord tolerance.");
    const std::size_t m = profile.size();
    for (std::size_t i = 0; i < n; ++i)
        writeRing(rings[i], profile, out.positions + 3 * i * m, out.normals + 3 * i * m,
                  out.uv ? out.uv + 2 * i * m : nullptr);
    std::uint32_t* idx = out.indices;
    const std::uint32_t mm = std::uint32_t(m);
    for (std::size_t i = 0; i + 1 < n; ++i)
        idx = writeNextStrip(std::uint32_t(i * m), profile, idx);
    if (closed) {
        writeStrip(std::uint32_t((n - 1) * m), 0, mm, idx);
        return size;
    }
    std::uint32_t vertex = std::uint32_t(n * m);
    const std::uint32_t capVertices = capVertexCount(m, caps);
    auto at = [&](float* base, int stride) {
        return base ? base + std::size_t(stride) * vertex : nullptr;
    };
    idx = writeCap(rings[0], 0, false, profile, caps, vertex, at(out.positions, 3),
                   at(out.normals, 3), at(out.uv, 2), idx);
    vertex += capVertices;
    writeCap(rings[n - 1], std::uint32_t((n - 1) * m), true, profile, caps, vertex,
             at(out.positions, 3), at(out.normals, 3), at(out.uv, 2), idx);
    return size;
}

SweepSize sweepPolyline(const Vec3* points, std::size_t count, bool closed, const Profile& profile,
                        const SweepBuffers& out, CapStyle caps, SweepScratch* scratch,
                        const Vec3& up) {
    if (count < (closed ? 3u : 2u))
        fail(std::string("A ") + (closed ? "closed" : "open") + " sweep needs at least " +
             (closed ? "3" : "2") + " points; got " + std::to_string(count) + ".");
    for (std::size_t i = 0; i < count; ++i)
        if (!detail::isFinite(points[i]))
            fail("Point " + std::to_string(i + 1) +
                 " of the swept polyline is not a finite number (NaN or infinity).");
    if (!detail::isFinite(up))
        fail("The up direction must be finite (or zero for automatic).");
    SweepScratch local;
    SweepScratch& s = scratch ? *scratch : local;
    s.tangents.resize(count);
    s.rings.resize(count);
    s.arcLengths.resize(count);
    // Pass 0, one sweep over the points: Bessel tangents (as estimateTangents), arc lengths, and
    // the Newell normal for the automatic up direction.
    Vec3* tangents = s.tangents.data();
    double* arc = s.arcLengths.data();
    Vec3 newell = Vec3::Zero();
    double extent2 = 0.0;
    {
        const Vec3 origin = points[0];
        Vec3 dPrev = closed ? Vec3(points[0] - points[count - 1]) : Vec3(points[1] - points[0]);
        double hPrev = dPrev.norm();
        arc[0] = 0.0;
        for (std::size_t i = 0; i < count; ++i) {
            const bool last = i + 1 == count;
            const Vec3 d = last ? Vec3(points[0] - points[i]) : Vec3(points[i + 1] - points[i]);
            const double h = d.norm();
            const Vec3 fallback = i > 0 ? tangents[i - 1] : Vec3(Vec3::UnitX());
            if (!closed && (i == 0 || last)) {
                const Vec3& chord = i == 0 ? d : dPrev;
                const double len = i == 0 ? h : hPrev;
                tangents[i] = len > 1e-300 ? Vec3(chord / len) : fallback;
            } else {
                Vec3 v;
                if (hPrev > 1e-300 && h > 1e-300)
                    v = (h / hPrev) * dPrev +
                        (hPrev / h) * d; // derivative of the chord-length quadratic
                else
                    v = hPrev > 1e-300 ? dPrev : d;
                const double len = v.norm();
                tangents[i] = len > 1e-300 ? Vec3(v / len) : (h > 1e-300 ? Vec3(d / h) : fallback);
            }
            if (!last)
                arc[i + 1] = arc[i] + h;
            const Vec3 a = points[i] - origin, b = (last ? points[0] : points[i + 1]) - origin;
            newell += a.cross(b);
            extent2 = std::max(extent2, a.squaredNorm());
            dPrev = d;
            hPrev = h;
        }
    }
    const Vec3* t = tangents;
    Vec3 firstUp = up;
    if (!(up.norm() > 0.0)) {
        const double nn = newell.norm();
        const bool planeOk =
            nn > 1e-9 * extent2 && nn > 0.0 && (newell / nn).cross(t[0]).norm() > 0.1;
        firstUp = planeOk ? Vec3(newell / nn)
                          : Vec3(std::abs(t[0].z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY());
    }
    // Pass 1: rotation-minimizing frames straight into the rings.
    {
        const Frame f0 = RotationMinimizingFrames::initial(points[0], t[0], firstUp);
        SweepRing& r = s.rings[0];
        r.origin = points[0];
        r.tangent = t[0];
        r.normal = f0.normal;
        r.binormal = f0.binormal;
        r.scale = 1.0;
        r.scaleRate = 0.0;
        r.u = 0.0;
    }
    // Each step's two reflections are folded into one matrix M = H2 H1 that depends only on the
    // input, so the chain from one normal to the next is a single matrix-vector product (short
    // latency); the normal is re-orthonormalized every few steps against round-off.
    Vec3 n = s.rings[0].normal;
    for (std::size_t i = 1; i < count; ++i) {
        const Vec3 v1 = points[i] - points[i - 1];
        const double c1 = v1.squaredNorm();
        const double k1 = c1 > 1e-300 ? 2.0 / c1 : 0.0;
        const Vec3 tL = t[i - 1] - k1 * v1.dot(t[i - 1]) * v1;
        const Vec3 v2 = t[i] - tL;
        const double c2 = v2.squaredNorm();
        const double k2 = c2 > 1e-300 ? 2.0 / c2 : 0.0;
        Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - k1 * v1 * v1.transpose() -
                            k2 * v2 * v2.transpose() + (k1 * k2 * v2.dot(v1)) * v2 * v1.transpose();
        n = M * n;
        if ((i & 15u) == 0 || i + 1 == count) {
            n -= n.dot(t[i]) * t[i];
            const double len = n.norm();
            n = len > 1e-12
                    ? Vec3(n / len)
                    : RotationMinimizingFrames::initial(points[i], t[i], s.rings[i - 1].binormal)
                          .normal;
        }
        SweepRing& r = s.rings[i];
        r.origin = points[i];
        r.tangent = t[i];
        r.normal = n;
        r.binormal = t[i].cross(n);
        r.scale = 1.0;
        r.scaleRate = 0.0;
        r.u = arc[i];
    }
    // Pass 2 (closed): turn ring i by closingAngle * s_i / total. cos/sin follow by a rotation
    // recurrence with the small per-ring increment (Taylor to 7th order), no sincos per ring.
    if (closed) {
        const SweepRing& last = s.rings[count - 1];
        const SweepRing& first = s.rings[0];
        const Vec3 back =
            reflectNormal(last.origin, last.tangent, last.normal, first.origin, first.tangent);
        const double closingAngle =
            std::atan2(back.cross(first.normal).dot(first.tangent), back.dot(first.normal));
        const double total = s.arcLengths[count - 1] + (points[0] - points[count - 1]).norm();
        if (closingAngle != 0.0 && total > 0.0) {
            double cosA = 1.0, sinA = 0.0, previousAngle = 0.0;
            for (std::size_t i = 1; i < count; ++i) {
                SweepRing& r = s.rings[i];
                const double angle = closingAngle * s.arcLengths[i] / total;
                const double d = angle - previousAngle;
                previousAngle = angle;
                if (std::abs(d) < 0.05) {
                    const double d2 = d * d;
                    const double cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0));
                    const double sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
                    const double c = cosA * cd - sinA * sd;
                    sinA = sinA * cd + cosA * sd;
                    cosA = c;
                } else {
                    cosA = std::cos(angle);
                    sinA = std::sin(angle);
                }
                const Vec3 n = cosA * r.normal + sinA * r.binormal;
                r.binormal = cosA * r.binormal - sinA * r.normal;
                r.normal = n;
            }
        }
    }
    return writeSweptMesh(s.rings.data(), count, closed, profile, caps, out);
}

void sweepPolyline(const std::vector<Vec3>& points, bool closed, const Profile& profile,
                   TriangleMesh& mesh, CapStyle caps, const Vec3& up) {
    const SweepSize size = sweptMeshSize(points.size(), closed, profile.size(), caps);
    mesh.positions.resize(3 * size.vertexCount);
    mesh.normals.resize(3 * size.vertexCount);
    mesh.uv.resize(2 * size.vertexCount);
    mesh.indices.resize(3 * size.triangleCount);
    sweepPolyline(points.data(), points.size(), closed, profile,
                  {mesh.positions.data(), mesh.normals.data(), mesh.uv.data(), mesh.indices.data()},
                  caps, nullptr, up);
}

// ---------- IncrementalStrokeSweeper ----------

IncrementalStrokeSweeper::IncrementalStrokeSweeper(Profile profile, const StrokeOptions& options)
    : profile_(std::move(profile)), options_(options) {
    if (!std::isfinite(options_.minSpacing) || options_.minSpacing < 0.0)
        fail("The stroke's minimum point spacing must be zero or a positive number (mm).");
    if (!std::isfinite(options_.smoothing) || options_.smoothing < 0.0 || options_.smoothing >= 1.0)
        fail("The stroke smoothing must be at least 0 and below 1.");
    if (!detail::isFinite(options_.up))
        fail("The stroke's up direction must be finite (or zero for automatic).");
    state_.frames = RotationMinimizingFrames(options_.up);
}

void IncrementalStrokeSweeper::reserve(std::size_t n) {
    const std::size_t m = profile_.size();
    points_.reserve(n);
    state_.frames.reserve(n);
    const std::size_t vertices = n * m + 2 * (std::size_t(roundCapRings(m)) * m + 1);
    state_.mesh.positions.reserve(3 * vertices);
    state_.mesh.normals.reserve(3 * vertices);
    state_.mesh.uv.reserve(2 * vertices);
    state_.mesh.indices.reserve(3 * 2 * m * (n + 2 * std::size_t(roundCapRings(m)) + 2));
    // Touch the reserved memory now, so appends while drawing do not pay for first-touch page
    // faults: the cost per point then stays flat however long the stroke gets.
    auto prefault = [](auto& v) {
        const std::size_t size = v.size();
        v.resize(v.capacity());
        v.resize(size);
    };
    prefault(state_.mesh.positions);
    prefault(state_.mesh.normals);
    prefault(state_.mesh.uv);
    prefault(state_.mesh.indices);
}

void IncrementalStrokeSweeper::emitRing(std::size_t index, const Vec3& tangent, State& st) const {
    const Vec3& point = points_[index];
    const Frame& f = st.frames.append(point, tangent);
    if (index > 0)
        st.length += (point - points_[index - 1]).norm();
    SweepRing ring;
    ring.origin = f.origin;
    ring.tangent = f.tangent;
    ring.normal = f.normal;
    ring.binormal = f.binormal;
    ring.u = st.length;
    TriangleMesh& mesh = st.mesh;
    const std::size_t m = profile_.size();
    const std::uint32_t base = std::uint32_t(mesh.vertexCount());
    mesh.positions.resize(mesh.positions.size() + 3 * m);
    mesh.normals.resize(mesh.normals.size() + 3 * m);
    mesh.uv.resize(mesh.uv.size() + 2 * m);
    writeRing(ring, profile_, mesh.positions.data() + 3 * base, mesh.normals.data() + 3 * base,
              mesh.uv.data() + 2 * std::size_t(base));
    if (index > 0) {
        const std::size_t old = mesh.indices.size();
        mesh.indices.resize(old + 6 * m);
        writeStrip(st.lastRingBase, base, std::uint32_t(m), mesh.indices.data() + old);
    }
    st.lastRingBase = base;
    const bool first = index == 0, last = index + 1 == points_.size() && &st != &state_;
    if (first || last) {
        const std::uint32_t capBase = std::uint32_t(mesh.vertexCount());
        const std::uint32_t capVertices = capVertexCount(m, options_.caps);
        const std::size_t capTriangles =
            options_.caps == CapStyle::Flat ? m : 2 * std::size_t(roundCapRings(m)) * m + m;
        mesh.positions.resize(mesh.positions.size() + 3 * capVertices);
        mesh.normals.resize(mesh.normals.size() + 3 * capVertices);
        mesh.uv.resize(mesh.uv.size() + 2 * capVertices);
        const std::size_t old = mesh.indices.size();
        mesh.indices.resize(old + 3 * capTriangles);
        writeCap(ring, base, !first, profile_, options_.caps, capBase,
                 mesh.positions.data() + 3 * std::size_t(capBase),
                 mesh.normals.data() + 3 * std::size_t(capBase),
                 mesh.uv.data() + 2 * std::size_t(capBase), mesh.indices.data() + old);
    }
}

bool IncrementalStrokeSweeper::append(const Vec3& input) {
    if (!detail::isFinite(input))
        return false;
    smoothed_ = points_.empty()
                    ? input
                    : Vec3(smoothed_ + (1.0 - options_.smoothing) * (input - smoothed_));
    const Vec3 p = smoothed_;
    if (!points_.empty() && (p - points_.back()).norm() <= std::max(options_.minSpacing, 1e-9))
        return false;
    points_.push_back(p);
    const std::size_t k = points_.size() - 1;
    if (k == 1) {
        emitRing(0, (points_[1] - points_[0]).normalized(), state_);
    } else if (k >= 2) {
        Vec3 t[3];
        estimateTangents(&points_[k - 2], 3, false, t);
        emitRing(k - 1, t[1], state_);
    }
    return true;
}

TriangleMesh IncrementalStrokeSweeper::closedMesh() const {
    const std::size_t n = points_.size();
    if (n < 2)
        return {};
    State copy = state_;
    emitRing(n - 1, (points_[n - 1] - points_[n - 2]).normalized(), copy);
    return std::move(copy.mesh);
}

} // namespace sweep
