// MeshSolid: checks, normals and the collision approximation of solids given as closed triangle
// meshes (imported mesh parts). See sweep/MeshSolid.h.
#include "sweep/MeshSolid.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace sweep {

namespace {

Vec3 vertexAt(const TriangleMesh& m, std::uint32_t i)
{
    const std::size_t k = 3 * std::size_t(i);
    return Vec3(m.positions[k], m.positions[k + 1], m.positions[k + 2]);
}

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const
    {
        std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h ^= (k.y + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
        h ^= (k.z + 0x8CB92BA72F3D8DD7ull + (h << 6) + (h >> 2));
        return std::size_t(h);
    }
};
std::uint32_t bitsOf(float f)
{
    f += 0.0f; // -0 -> +0
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

} // namespace

std::string meshProblem(const TriangleMesh& m)
{
    if (m.positions.size() % 3 != 0)
        return "The mesh's position array does not hold whole xyz triples (" + std::to_string(m.positions.size()) + " numbers).";
    if (m.indices.size() % 3 != 0)
        return "The mesh's index array does not hold whole triangles (" + std::to_string(m.indices.size()) + " indices).";
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
        return "The mesh has " + std::to_string(m.normals.size() / 3) + " normals for " +
               std::to_string(m.vertexCount()) + " vertices.";
    const std::size_t nv = m.vertexCount(), nt = m.triangleCount();
    if (nv > kMaxMeshVertices || nt > kMaxMeshTriangles)
        return "The mesh is too large (" + std::to_string(nv) + " vertices, " + std::to_string(nt) +
               " triangles; at most " + std::to_string(kMaxMeshVertices) + " and " + std::to_string(kMaxMeshTriangles) +
               "). Decimate it first.";
    if (nt < 4 || nv < 4)
        return "The mesh has too few triangles (" + std::to_string(nt) + ") to enclose a solid.";
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (!std::isfinite(m.positions[i]) || std::abs(m.positions[i]) > detail::kMaxSize)
            return "Vertex " + std::to_string(i / 3) + " of the mesh has a coordinate that is not a finite number within 1e7 mm.";
    for (float x : m.normals)
        if (!std::isfinite(x))
            return "The mesh has a normal that is not a finite number.";
    for (std::size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] >= nv)
            return "Triangle " + std::to_string(i / 3) + " of the mesh refers to vertex " + std::to_string(m.indices[i]) +
                   ", but there are only " + std::to_string(nv) + ".";

    // Weld identical positions, then every directed edge must occur once, and its reverse once.
    std::vector<std::uint32_t> weld(nv);
    {
        std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
        ids.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) {
            const PositionKey key{bitsOf(m.positions[3 * i]), bitsOf(m.positions[3 * i + 1]), bitsOf(m.positions[3 * i + 2])};
            weld[i] = ids.try_emplace(key, std::uint32_t(ids.size())).first->second;
        }
    }
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * nt);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t v[3] = {weld[m.indices[3 * t]], weld[m.indices[3 * t + 1]], weld[m.indices[3 * t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            continue; // a degenerate sliver adds no volume and no boundary
        ++kept;
        for (int k = 0; k < 3; ++k)
            edges.push_back(std::uint64_t(v[k]) << 32 | v[(k + 1) % 3]);
    }
    if (kept < 4)
        return "The mesh has too few non-degenerate triangles (" + std::to_string(kept) + ") to enclose a solid.";
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size(); ++i) {
        if (i + 1 < edges.size() && edges[i + 1] == edges[i])
            return "The mesh is not a closed, consistently oriented surface: an edge is used twice in the same direction "
                   "(flipped triangles or a non-manifold edge).";
        const std::uint64_t reverse = (edges[i] << 32) | (edges[i] >> 32);
        if (!std::binary_search(edges.begin(), edges.end(), reverse))
            return "The mesh is not closed: it has a hole (an edge with a triangle on one side only).";
    }
    // Positive enclosed volume (counter-clockwise seen from outside).
    Vec3 ref = Vec3::Zero();
    for (std::size_t i = 0; i < nv; ++i) ref += vertexAt(m, std::uint32_t(i));
    ref /= double(nv);
    double volume6 = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
        const Vec3 a = vertexAt(m, m.indices[3 * t]) - ref, b = vertexAt(m, m.indices[3 * t + 1]) - ref,
                   c = vertexAt(m, m.indices[3 * t + 2]) - ref;
        volume6 += a.dot(b.cross(c));
    }
    if (!(volume6 > 0.0))
        return volume6 < 0.0 ? "The mesh is inside out (its triangles face inwards); flip its triangles."
                             : "The mesh encloses no volume.";
    return {};
}

std::vector<float> vertexNormals(const TriangleMesh& m)
{
    const std::size_t nv = m.vertexCount();
    std::vector<Vec3> sum(nv, Vec3::Zero());
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const std::uint32_t i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1], i2 = m.indices[3 * t + 2];
        if (i0 >= nv || i1 >= nv || i2 >= nv) continue;
        const Vec3 n = (vertexAt(m, i1) - vertexAt(m, i0)).cross(vertexAt(m, i2) - vertexAt(m, i0)); // |n| = 2 area
        sum[i0] += n;
        sum[i1] += n;
        sum[i2] += n;
    }
    std::vector<float> out(3 * nv, 0.0f);
    for (std::size_t i = 0; i < nv; ++i) {
        const double len = sum[i].norm();
        const Vec3 n = len > 0.0 ? Vec3(sum[i] / len) : Vec3::UnitZ();
        out[3 * i] = float(n.x());
        out[3 * i + 1] = float(n.y());
        out[3 * i + 2] = float(n.z());
    }
    return out;
}

namespace {

/// Primitives for voxel size h: spheres around voxels whose centre lies within r = h*sqrt(3)/2 of
/// the surface (so every surface point's voxel is one of them), runs along x merged into capsules.
/// Returns false (output incomplete) as soon as more than maxPrimitives are needed.
bool coverAtVoxelSize(const TriangleMesh& m, const Eigen::AlignedBox3d& box, double h, std::size_t maxPrimitives,
                      std::vector<Capsule>& out, bool& anyRun)
{
    out.clear();
    anyRun = false;
    const double r = 0.5 * std::sqrt(3.0) * h;
    const Vec3 origin = box.min() - Vec3::Constant(h);
    constexpr std::int64_t kMaxCells = (1 << 21) - 1;
    std::vector<std::uint64_t> cells;
    const std::size_t budget = 64 * maxPrimitives + 100000; // distinct cells before giving up
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const Vec3 a = vertexAt(m, m.indices[3 * t]), b = vertexAt(m, m.indices[3 * t + 1]),
                   c = vertexAt(m, m.indices[3 * t + 2]);
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(r), hi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(r);
        std::int64_t i0[3], i1[3];
        for (int k = 0; k < 3; ++k) {
            i0[k] = std::max<std::int64_t>(0, std::int64_t(std::ceil((lo[k] - origin[k]) / h - 0.5)));
            i1[k] = std::min<std::int64_t>(kMaxCells, std::int64_t(std::floor((hi[k] - origin[k]) / h - 0.5)));
        }
        Vec3 n = (b - a).cross(c - a);
        const double nn = n.norm();
        if (nn > 0.0) n /= nn;
        for (std::int64_t z = i0[2]; z <= i1[2]; ++z)
            for (std::int64_t y = i0[1]; y <= i1[1]; ++y)
                for (std::int64_t x = i0[0]; x <= i1[0]; ++x) {
                    const Vec3 p = origin + h * Vec3(double(x) + 0.5, double(y) + 0.5, double(z) + 0.5);
                    if (nn > 0.0 && std::abs(n.dot(p - a)) > r) continue;
                    if ((closestOnTriangle(p, a, b, c) - p).squaredNorm() > r * r) continue;
                    cells.push_back(std::uint64_t(z) << 42 | std::uint64_t(y) << 21 | std::uint64_t(x));
                }
        if (cells.size() > 4 * budget) {
            std::sort(cells.begin(), cells.end());
            cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
            if (cells.size() > budget) return false;
        }
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    auto centre = [&](std::uint64_t key) {
        const double x = double(key & kMaxCells), y = double((key >> 21) & kMaxCells), z = double(key >> 42);
        return Vec3(origin + h * Vec3(x + 0.5, y + 0.5, z + 0.5));
    };
    for (std::size_t i = 0; i < cells.size();) {
        std::size_t j = i;
        while (j + 1 < cells.size() && cells[j + 1] == cells[j] + 1 && (cells[j + 1] >> 21) == (cells[i] >> 21)) ++j;
        if (out.size() == maxPrimitives) return false;
        out.push_back({centre(cells[i]), centre(cells[j]), r});
        anyRun = anyRun || j > i;
        i = j + 1;
    }
    return true;
}

} // namespace

std::vector<Capsule> meshCollisionApproximation(const TriangleMesh& m, double maxDeviation, std::size_t maxPrimitives,
                                                double* achievedDeviation)
{
    if (!std::isfinite(maxDeviation) || maxDeviation <= 0.0)
        detail::fail("The collision approximation's allowed deviation must be a positive number (mm); got " +
                     detail::number(maxDeviation) + ".");
    maxPrimitives = std::max<std::size_t>(maxPrimitives, 1);
    Eigen::AlignedBox3d box;
    double area = 0.0;
    for (std::size_t i = 0; i < m.vertexCount(); ++i) box.extend(vertexAt(m, std::uint32_t(i)));
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const Vec3 a = vertexAt(m, m.indices[3 * t]);
        area += 0.5 * (vertexAt(m, m.indices[3 * t + 1]) - a).cross(vertexAt(m, m.indices[3 * t + 2]) - a).norm();
    }
    if (box.isEmpty() || !(area > 0.0)) {
        if (achievedDeviation) *achievedDeviation = 0.0;
        return {};
    }
    // Deviation of the cover for voxel size h: spheres alone 2r = sqrt(3) h; capsules add h/2.
    constexpr double kCapsuleFactor = 1.7320508075688772 + 0.5;
    double h = maxDeviation / kCapsuleFactor;
    // Do not start finer than about 8 voxels per allowed primitive over the area, nor with more
    // than 2^21 cells along an axis.
    h = std::max({h, std::sqrt(area / (8.0 * double(maxPrimitives))), box.sizes().maxCoeff() / 1.0e6});
    std::vector<Capsule> out;
    bool anyRun = false;
    for (int attempt = 0; attempt < 200; ++attempt, h *= 1.2)
        if (coverAtVoxelSize(m, box, h, maxPrimitives, out, anyRun)) break;
    if (achievedDeviation) *achievedDeviation = (anyRun ? kCapsuleFactor : 1.7320508075688772) * h;
    return out;
}

} // namespace sweep
