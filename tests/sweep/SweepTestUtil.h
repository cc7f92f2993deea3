// SweepTestUtil: helpers shared by the sweep tests — mesh topology checks (watertightness,
// orientation, Euler characteristic), point-to-mesh and point-to-capsule distances, and
// finiteness of mesh arrays.
#pragma once

#include "sweep/HoopSolid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace sweeptest {

using sweep::Vec3;

inline Vec3 vertex(const sweep::TriangleMesh& m, std::size_t i) {
    return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}
inline Vec3 normal(const sweep::TriangleMesh& m, std::size_t i) {
    return {m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]};
}

/// Every undirected edge is used by exactly two triangles, once in each direction (closed and
/// consistently oriented), and every vertex is used.
inline bool isWatertight(const sweep::TriangleMesh& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    std::vector<bool> used(m.vertexCount(), false);
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.indices[3 * t + std::size_t(k)],
                                b = m.indices[3 * t + std::size_t((k + 1) % 3)];
            if (a == b || a >= m.vertexCount())
                return false;
            used[a] = true;
            if (++directed[{a, b}] > 1)
                return false;
        }
    }
    for (const auto& [edge, count] : directed)
        if (directed.find({edge.second, edge.first}) == directed.end())
            return false;
    return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
}

inline long eulerCharacteristic(const sweep::TriangleMesh& m) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = m.indices[3 * t + std::size_t(k)],
                          b = m.indices[3 * t + std::size_t((k + 1) % 3)];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return long(m.vertexCount()) - long(edges.size()) + long(m.triangleCount());
}

inline bool allFinite(const sweep::TriangleMesh& m) {
    auto ok = [](const std::vector<float>& v) {
        return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
    };
    return ok(m.positions) && ok(m.normals) && ok(m.uv);
}

inline double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Ericson, Real-Time Collision Detection 5.1.5 (closest point on triangle).
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return (p - a).norm();
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return (p - b).norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return (p - (a + d1 / (d1 - d3) * ab)).norm();
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return (p - c).norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return (p - (a + d2 / (d2 - d6) * ac)).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
    const double denom = 1.0 / (va + vb + vc);
    return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

inline double distanceToMesh(const sweep::TriangleMesh& m, const Vec3& p) {
    double best = 1e300;
    for (std::size_t t = 0; t < m.triangleCount(); ++t)
        best = std::min(best, pointTriangleDistance(p, vertex(m, m.indices[3 * t]),
                                                    vertex(m, m.indices[3 * t + 1]),
                                                    vertex(m, m.indices[3 * t + 2])));
    return best;
}

inline double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + f * ab)).norm();
}

/// Distance from p to the union of capsules (0 inside).
inline double distanceToCapsules(const std::vector<sweep::Capsule>& caps, const Vec3& p) {
    double best = 1e300;
    for (const auto& c : caps)
        best = std::min(best, distanceToSegment(p, c.a, c.b) - c.radius);
    return std::max(0.0, best);
}

/// Signed angle (rad) from a to b about axis (all perpendicular to axis).
inline double angleAbout(const Vec3& a, const Vec3& b, const Vec3& axis) {
    return std::atan2(a.cross(b).dot(axis), a.dot(b));
}

} // namespace sweeptest

namespace sweeptest {
inline bool isFinite3(const sweep::Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
} // namespace sweeptest
