// MeshSolid: checks, normals and the collision approximation of solids given as closed triangle
// meshes (imported mesh parts). See sweep/MeshSolid.h.
#include "sweep/MeshSolid.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace sweep {

namespace {

Vec3 vertexAt(const TriangleMesh& m, std::uint32_t i) {
    const std::size_t k = 3 * std::size_t(i);
    return Vec3(m.positions[k], m.positions[k + 1], m.positions[k + 2]);
}

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h ^= (k.y + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
        h ^= (k.z + 0x8CB92BA72F3D8DD7ull + (h << 6) + (h >> 2));
        return std::size_t(h);
    }
};
std::uint32_t bitsOf(float f) {
    f += 0.0f; // -0 -> +0
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return a + ab * (d1 / (d1 - d3));
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

} // namespace

std::string meshProblem(const TriangleMesh& m) {
    if (m.positions.size() % 3 != 0)
        return "The mesh's position array does not hold whole xyz triples (" +
               std::to_string(m.positions.size()) + " numbers).";
    if (m.indices.size() % 3 != 0)
        return "The mesh's index array does not hold whole triangles (" +
               std::to_string(m.indices.size()) + " indices).";
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
        return "The mesh has " + std::to_string(m.normals.size() / 3) + " normals for " +
               std::to_string(m.vertexCount()) + " vertices.";
    const std::size_t nv = m.vertexCount(), nt = m.triangleCount();
    if (nv > kMaxMeshVertices || nt > kMaxMeshTriangles)
        return "The mesh is too large (" + std::to_string(nv) + " vertices, " + std::to_string(nt) +
               " triangles; at most " + std::to_string(kMaxMeshVertices) + " and " +
               std::to_string(kMaxMeshTriangles) + "). Decimate it first.";
    if (nt < 4 || nv < 4)
        return "The mesh has too few triangles (" + std::to_string(nt) + ") to enclose a solid.";
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (!std::isfinite(m.positions[i]) || std::abs(m.positions[i]) > detail::kMaxSize)
            return "Vertex " + std::to_string(i / 3) +
                   " of the mesh has a coordinate that is not a finite number within 1e7 mm.";
    for (float x : m.normals)
        if (!std::isfinite(x))
            return "The mesh has a normal that is not a finite number.";
    for (std::size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] >= nv)
            return "Triangle " + std::to_string(i / 3) + " of the mesh refers to vertex " +
                   std::to_string(m.indices[i]) + ", but there are only " + std::to_string(nv) +
                   ".";

    // Weld identical positions, then every directed edge must occur once, and its reverse once.
    std::vector<std::uint32_t> weld(nv);
    {
        std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
        ids.reserve(nv);
        for (std::size_t i = 0; i < nv; ++i) {
            const PositionKey key{bitsOf(m.positions[3 * i]), bitsOf(m.positions[3 * i + 1]),
                                  bitsOf(m.positions[3 * i + 2])};
            weld[i] = ids.try_emplace(key, std::uint32_t(ids.size())).first->second;
        }
    }
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * nt);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < nt; ++t) {
        const std::uint32_t v[3] = {weld[m.indices[3 * t]], weld[m.indices[3 * t + 1]],
                                    weld[m.indices[3 * t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
            continue; // a degenerate sliver adds no volume and no boundary
        ++kept;
        for (int k = 0; k < 3; ++k)
            edges.push_back(std::uint64_t(v[k]) << 32 | v[(k + 1) % 3]);
    }
    if (kept < 4)
        return "The mesh has too few non-degenerate triangles (" + std::to_string(kept) +
               ") to enclose a solid.";
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
        if (edges[i + 1] == edges[i])
            return "The mesh is not a closed, consistently oriented surface: an edge is used twice "
                   "in the same direction "
                   "(flipped triangles or a non-manifold edge).";
    // No edge repeats, so every edge has its reverse exactly when the reversed edges, sorted, are
    // the same list (one more sort and a linear pass instead of a binary search per edge).
    std::vector<std::uint64_t> reversed(edges.size());
    for (std::size_t i = 0; i < edges.size(); ++i)
        reversed[i] = (edges[i] << 32) | (edges[i] >> 32);
    std::sort(reversed.begin(), reversed.end());
    if (reversed != edges)
        return "The mesh is not closed: it has a hole (an edge with a triangle on one side only).";
    // Positive enclosed volume (counter-clockwise seen from outside).
    Vec3 ref = Vec3::Zero();
    for (std::size_t i = 0; i < nv; ++i)
        ref += vertexAt(m, std::uint32_t(i));
    ref /= double(nv);
    double volume6 = 0.0;
    for (std::size_t t = 0; t < nt; ++t) {
        const Vec3 a = vertexAt(m, m.indices[3 * t]) - ref,
                   b = vertexAt(m, m.indices[3 * t + 1]) - ref,
                   c = vertexAt(m, m.indices[3 * t + 2]) - ref;
        volume6 += a.dot(b.cross(c));
    }
    if (!(volume6 > 0.0))
        return volume6 < 0.0
                   ? "The mesh is inside out (its triangles face inwards); flip its triangles."
                   : "The mesh encloses no volume.";
    return {};
}

std::vector<float> vertexNormals(const TriangleMesh& m) {
    const std::size_t nv = m.vertexCount();
    std::vector<Vec3> sum(nv, Vec3::Zero());
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const std::uint32_t i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1],
                            i2 = m.indices[3 * t + 2];
        if (i0 >= nv || i1 >= nv || i2 >= nv)
            continue;
        const Vec3 n = (vertexAt(m, i1) - vertexAt(m, i0))
                           .cross(vertexAt(m, i2) - vertexAt(m, i0)); // |n| = 2 area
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

/// 1D squared Euclidean distance transform (Felzenszwalb & Huttenlocher) of f over n samples.
void distanceTransform1d(const float* f, int n, float* d, std::vector<int>& v,
                         std::vector<float>& z) {
    constexpr float kInf = 1e20f;
    v.resize(std::size_t(n));
    z.resize(std::size_t(n) + 1);
    int k = 0;
    v[0] = 0;
    z[0] = -kInf;
    z[1] = kInf;
    for (int q = 1; q < n; ++q) {
        float sq = 0.0f;
        while (true) {
            const int p = v[std::size_t(k)];
            sq = ((f[q] + float(q) * float(q)) - (f[p] + float(p) * float(p))) /
                 (2.0f * float(q - p));
            if (sq <= z[std::size_t(k)] && k > 0) {
                --k;
                continue;
            }
            break;
        }
        if (sq <= z[std::size_t(k)]) { // k == 0 and still below: replace
            v[0] = q;
            z[0] = -kInf;
            z[1] = kInf;
            continue;
        }
        ++k;
        v[std::size_t(k)] = q;
        z[std::size_t(k)] = sq;
        z[std::size_t(k) + 1] = kInf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[std::size_t(k) + 1] < float(q))
            ++k;
        const int p = v[std::size_t(k)];
        d[q] = float(q - p) * float(q - p) + f[p];
    }
}

// --- The cover: a voxel grid, its shell and inside, the distance field, a greedy set cover -------

/// The voxel grid of one cover attempt: cell (x, y, z) has its centre at
/// origin + g (x + 1/2, y + 1/2, z + 1/2). A cell's key packs (z, y, x) in 21 bits each, so that
/// sorted keys run row by row along x.
struct CoverGrid {
    Vec3 origin;
    double g = 0.0;
    Eigen::Vector3i dims;
    std::size_t nx = 0, ny = 0, nz = 0;

    std::size_t cellCount() const { return nx * ny * nz; }
    std::size_t index(std::size_t x, std::size_t y, std::size_t z) const {
        return (z * ny + y) * nx + x;
    }
    Vec3 centre(std::size_t x, std::size_t y, std::size_t z) const {
        return Vec3(origin + g * Vec3(double(x) + 0.5, double(y) + 0.5, double(z) + 0.5));
    }
    static constexpr std::uint64_t kMask = (1u << 21) - 1;
    static std::uint64_t key(std::size_t x, std::size_t y, std::size_t z) {
        return std::uint64_t(z) << 42 | std::uint64_t(y) << 21 | x;
    }
    Vec3 keyCentre(std::uint64_t key) const {
        return centre(std::size_t(key & kMask), std::size_t((key >> 21) & kMask),
                      std::size_t(key >> 42));
    }
};

/// The box grown by 2 cells on every side; false when it would have more than 8M cells.
bool makeGrid(const Eigen::AlignedBox3d& box, double g, CoverGrid& grid) {
    grid.g = g;
    grid.origin = box.min() - Vec3::Constant(2.0 * g);
    grid.dims = ((box.sizes() + Vec3::Constant(4.0 * g)) / g).array().ceil().cast<int>().max(1);
    grid.nx = std::size_t(grid.dims.x());
    grid.ny = std::size_t(grid.dims.y());
    grid.nz = std::size_t(grid.dims.z());
    return double(grid.nx) * double(grid.ny) * double(grid.nz) <= 8.0e6;
}

/// Triangle t's corners.
struct Corners {
    Vec3 a, b, c;
};
Corners cornersOf(const TriangleMesh& m, std::size_t t) {
    return {vertexAt(m, m.indices[3 * t]), vertexAt(m, m.indices[3 * t + 1]),
            vertexAt(m, m.indices[3 * t + 2])};
}

/// The shell: cells whose centre lies within shellRadius of a triangle, and the (shell cell key,
/// triangle within reach) pairs. False when the pairs would take more than ~200 MB.
bool markShell(const TriangleMesh& m, const CoverGrid& grid, double shellRadius,
               std::vector<std::uint8_t>& shell,
               std::vector<std::pair<std::uint64_t, std::uint32_t>>& near) {
    const double g = grid.g;
    shell.assign(grid.cellCount(), 0);
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const auto [a, b, c] = cornersOf(m, t);
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(shellRadius);
        const Vec3 hi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(shellRadius);
        std::size_t i0[3], i1[3];
        for (int k = 0; k < 3; ++k) {
            i0[k] = std::size_t(std::max(0.0, std::ceil((lo[k] - grid.origin[k]) / g - 0.5)));
            i1[k] = std::size_t(
                std::max(0.0, std::min(double(grid.dims[k] - 1),
                                       std::floor((hi[k] - grid.origin[k]) / g - 0.5))));
        }
        Vec3 n = (b - a).cross(c - a);
        const double nn = n.norm();
        if (nn > 0.0)
            n /= nn;
        for (std::size_t z = i0[2]; z <= i1[2]; ++z)
            for (std::size_t y = i0[1]; y <= i1[1]; ++y)
                for (std::size_t x = i0[0]; x <= i1[0]; ++x) {
                    const Vec3 p = grid.centre(x, y, z);
                    if (nn > 0.0 && std::abs(n.dot(p - a)) > shellRadius)
                        continue;
                    if ((closestOnTriangle(p, a, b, c) - p).squaredNorm() >
                        shellRadius * shellRadius)
                        continue;
                    shell[grid.index(x, y, z)] = 1;
                    near.emplace_back(CoverGrid::key(x, y, z), std::uint32_t(t));
                    if (near.size() > 12'000'000)
                        return false; // ~200 MB: coarser, then
                }
    }
    return true;
}

/// Inside cells: parity of crossings of a ray along x through each row of centres (slightly off
/// the centres, so that it misses edges and vertices).
std::vector<std::uint8_t> markInside(const TriangleMesh& m, const CoverGrid& grid) {
    const double g = grid.g;
    const Vec3& origin = grid.origin;
    const std::size_t nx = grid.nx, ny = grid.ny, nz = grid.nz;
    std::vector<std::uint8_t> inside(grid.cellCount(), 0);
    std::vector<std::pair<std::size_t, float>> crossings; // (row, x)
    const double dy = 1.234567e-4 * g, dz = 2.345678e-4 * g;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const auto [a, b, c] = cornersOf(m, t);
        const Vec3 v[3] = {a, b, c};
        const double ylo = std::min({v[0].y(), v[1].y(), v[2].y()}),
                     yhi = std::max({v[0].y(), v[1].y(), v[2].y()});
        const double zlo = std::min({v[0].z(), v[1].z(), v[2].z()}),
                     zhi = std::max({v[0].z(), v[1].z(), v[2].z()});
        const auto j0 = std::size_t(std::max(0.0, std::ceil((ylo - dy - origin.y()) / g - 0.5)));
        const auto j1 = std::size_t(
            std::max(0.0, std::min(double(ny - 1), std::floor((yhi - dy - origin.y()) / g - 0.5))));
        const auto k0 = std::size_t(std::max(0.0, std::ceil((zlo - dz - origin.z()) / g - 0.5)));
        const auto k1 = std::size_t(
            std::max(0.0, std::min(double(nz - 1), std::floor((zhi - dz - origin.z()) / g - 0.5))));
        const Vec3 normal = (v[1] - v[0]).cross(v[2] - v[0]);
        if (std::abs(normal.x()) < 1e-300)
            continue; // parallel to the ray
        for (std::size_t k = k0; k <= k1; ++k)
            for (std::size_t j = j0; j <= j1; ++j) {
                const double py = origin.y() + g * (double(j) + 0.5) + dy,
                             pz = origin.z() + g * (double(k) + 0.5) + dz;
                // Point in the triangle's yz projection (edge functions of one sign).
                double e[3];
                for (int q = 0; q < 3; ++q) {
                    const Vec3& p0 = v[q];
                    const Vec3& p1 = v[(q + 1) % 3];
                    e[q] = (p1.y() - p0.y()) * (pz - p0.z()) - (p1.z() - p0.z()) * (py - p0.y());
                }
                if (!((e[0] > 0 && e[1] > 0 && e[2] > 0) || (e[0] < 0 && e[1] < 0 && e[2] < 0)))
                    continue;
                const double x =
                    v[0].x() -
                    (normal.y() * (py - v[0].y()) + normal.z() * (pz - v[0].z())) / normal.x();
                crossings.emplace_back(k * ny + j, float(x));
            }
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size();) {
        const std::size_t row = crossings[i].first;
        std::size_t j = i;
        while (j < crossings.size() && crossings[j].first == row)
            ++j;
        for (std::size_t q = i; q + 1 < j; q += 2) {
            const double xin = crossings[q].second, xout = crossings[q + 1].second;
            const auto c0 = std::size_t(std::max(0.0, std::ceil((xin - origin.x()) / g - 0.5)));
            const double last = std::floor((xout - origin.x()) / g - 0.5);
            for (std::size_t x = c0; double(x) <= last && x < nx; ++x)
                inside[row * nx + x] = 1;
        }
        i = j;
    }
    return inside;
}

/// Squared distance (in cells) from each cell centre to the nearest shell centre: the exact
/// Euclidean distance transform, one 1D pass along each axis.
std::vector<float> distanceToShell(const CoverGrid& grid, const std::vector<std::uint8_t>& shell) {
    const std::size_t nx = grid.nx, ny = grid.ny, nz = grid.nz;
    std::vector<float> edt(grid.cellCount());
    for (std::size_t i = 0; i < edt.size(); ++i)
        edt[i] = shell[i] ? 0.0f : 1e20f;
    std::vector<float> f, d;
    std::vector<int> v;
    std::vector<float> zz;
    auto pass = [&](std::size_t n, std::size_t stride, std::size_t count, auto startOf) {
        f.resize(n);
        d.resize(n);
        for (std::size_t line = 0; line < count; ++line) {
            const std::size_t s0 = startOf(line);
            for (std::size_t q = 0; q < n; ++q)
                f[q] = edt[s0 + q * stride];
            distanceTransform1d(f.data(), int(n), d.data(), v, zz);
            for (std::size_t q = 0; q < n; ++q)
                edt[s0 + q * stride] = d[q];
        }
    };
    pass(nx, 1, ny * nz, [&](std::size_t line) { return line * nx; });
    pass(ny, nx, nx * nz, [&](std::size_t line) { return (line / nx) * nx * ny + line % nx; });
    pass(nz, nx * ny, nx * ny, [&](std::size_t line) { return line; });
    return edt;
}

/// What the cover must cover: one element per shell cell, standing for the surface point nearest
/// its centre (within shellRadius of it); every surface point is within 2 shellRadius of its
/// cell's element. Keys sorted by (z, y, x), so a row's x range is one binary search.
struct Elements {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> near; ///< sorted (key, triangle) pairs
    std::vector<std::uint64_t> keys;
    std::vector<std::size_t> nearStart; ///< element e's triangles: near[nearStart[e] .. [e + 1])
    std::vector<Vec3> points;           ///< the surface point of each element

    std::size_t size() const { return keys.size(); }
};

Elements makeElements(const TriangleMesh& m, const CoverGrid& grid,
                      std::vector<std::pair<std::uint64_t, std::uint32_t>> near) {
    Elements el;
    el.near = std::move(near);
    std::sort(el.near.begin(), el.near.end());
    for (std::size_t i = 0; i < el.near.size(); ++i)
        if (i == 0 || el.near[i].first != el.near[i - 1].first) {
            el.keys.push_back(el.near[i].first);
            el.nearStart.push_back(i);
        }
    el.nearStart.push_back(el.near.size());
    el.points.resize(el.keys.size());
    for (std::size_t e = 0; e < el.keys.size(); ++e) {
        const Vec3 c = grid.keyCentre(el.keys[e]);
        double best2 = std::numeric_limits<double>::infinity();
        for (std::size_t q = el.nearStart[e]; q < el.nearStart[e + 1]; ++q) {
            const auto [a, b, cc] = cornersOf(m, el.near[q].second);
            const Vec3 p = closestOnTriangle(c, a, b, cc);
            if ((p - c).squaredNorm() < best2) {
                best2 = (p - c).squaredNorm();
                el.points[e] = p;
            }
        }
    }
    return el;
}

/// Finds the elements near a cell, within a work budget (rows searched): a grid this fine for
/// this solid would take too long, and the caller then tries a coarser one.
class ShellSearch {
public:
    ShellSearch(const CoverGrid& grid, const Elements& elements, double shellRadius)
        : grid_(grid), elements_(elements), shellRadius_(shellRadius) {}

    bool overBudget() const { return rows_ > kRowBudget; }

    /// Calls f(element index) for the shell cells whose centres (or, with surfacePoints, whose
    /// elements' surface points) lie within `radius` of cell (cx, cy, cz)'s centre.
    template <class F>
    void forEachNear(std::size_t cx, std::size_t cy, std::size_t cz, double radius,
                     bool surfacePoints, F&& f) {
        if (overBudget())
            return;
        const double g = grid_.g;
        const std::vector<std::uint64_t>& keys = elements_.keys;
        const Vec3 p = grid_.centre(cx, cy, cz);
        const double cellRadius = surfacePoints ? radius + shellRadius_ : radius;
        const auto reach = std::int64_t(std::ceil(cellRadius / g));
        for (std::int64_t dz = -reach; dz <= reach; ++dz)
            for (std::int64_t dy = -reach; dy <= reach; ++dy) {
                const std::int64_t zz = std::int64_t(cz) + dz, yy = std::int64_t(cy) + dy;
                if (zz < 0 || yy < 0 || zz >= std::int64_t(grid_.nz) ||
                    yy >= std::int64_t(grid_.ny))
                    continue;
                if (g * g * double(dz * dz + dy * dy) > cellRadius * cellRadius)
                    continue;
                ++rows_;
                const std::uint64_t rowKey = std::uint64_t(zz) << 42 | std::uint64_t(yy) << 21;
                const std::int64_t x0 = std::max<std::int64_t>(0, std::int64_t(cx) - reach),
                                   x1 = std::int64_t(cx) + reach;
                auto it = std::lower_bound(keys.begin(), keys.end(), rowKey | std::uint64_t(x0));
                for (; it != keys.end() && *it <= (rowKey | std::uint64_t(x1)); ++it) {
                    const std::size_t e = std::size_t(it - keys.begin());
                    const Vec3& q = surfacePoints ? elements_.points[e] : grid_.keyCentre(*it);
                    if ((q - p).squaredNorm() <= radius * radius)
                        f(e);
                }
            }
    }

private:
    static constexpr std::size_t kRowBudget = 30'000'000;
    const CoverGrid& grid_;
    const Elements& elements_;
    double shellRadius_;
    std::size_t rows_ = 0;
};

/// A sphere the cover may use: centred at an inside cell, radius (distance to the surface) + delta.
struct Candidate {
    std::size_t x, y, z;
    double radius;
};

/// The candidates: inside cells on a ridge of the distance (no axis neighbour farther from the
/// shell), each with its exact distance to the surface.
std::vector<Candidate> ridgeCandidates(const TriangleMesh& m, const CoverGrid& grid,
                                       const std::vector<std::uint8_t>& inside,
                                       const std::vector<float>& edt, const Elements& elements,
                                       ShellSearch& search, double delta, double shellRadius) {
    const std::size_t nx = grid.nx, ny = grid.ny, nz = grid.nz;
    std::vector<Candidate> candidates;
    for (std::size_t z = 1; z + 1 < nz; ++z)
        for (std::size_t y = 1; y + 1 < ny; ++y)
            for (std::size_t x = 1; x + 1 < nx; ++x) {
                const std::size_t i = grid.index(x, y, z);
                if (!inside[i])
                    continue;
                const float e = edt[i];
                if (e < edt[i - 1] || e < edt[i + 1] || e < edt[i - nx] || e < edt[i + nx] ||
                    e < edt[i - nx * ny] || e < edt[i + nx * ny])
                    continue;
                // Exact distance to the surface: the nearest surface point lies in a shell cell
                // within (distance to the nearest shell centre) + 2 shellRadius.
                const Vec3 p = grid.centre(x, y, z);
                double best2 = std::numeric_limits<double>::infinity();
                search.forEachNear(
                    x, y, z, grid.g * std::sqrt(double(e)) + 2.0 * shellRadius + 1e-9 * grid.g,
                    false, [&](std::size_t el) {
                        for (std::size_t q = elements.nearStart[el]; q < elements.nearStart[el + 1];
                             ++q) {
                            const auto [a, b, c] = cornersOf(m, elements.near[q].second);
                            best2 =
                                std::min(best2, (closestOnTriangle(p, a, b, c) - p).squaredNorm());
                        }
                    });
                if (!std::isfinite(best2))
                    continue;
                candidates.push_back({x, y, z, std::sqrt(best2) + delta});
            }
    return candidates;
}

/// The cover as it is chosen: the spheres so far and which elements they cover.
struct CoverState {
    std::vector<std::uint8_t> covered;
    std::size_t uncovered = 0;
};

/// Lazy greedy set cover: the candidate covering the most uncovered elements next, until all are
/// covered or no candidate covers any more. False when the row budget runs out or more than
/// maxPrimitives spheres would be needed (then coveredShare is the share covered).
bool greedyCover(const CoverGrid& grid, const std::vector<Candidate>& candidates,
                 const Elements& elements, ShellSearch& search, std::size_t maxPrimitives,
                 CoverState& state, std::vector<Capsule>& out, double& coveredShare) {
    auto visit = [&](const Candidate& c, bool mark) {
        std::size_t gain = 0;
        search.forEachNear(c.x, c.y, c.z, c.radius, true, [&](std::size_t e) {
            if (state.covered[e])
                return;
            ++gain;
            if (mark)
                state.covered[e] = 1;
        });
        return gain;
    };
    std::vector<std::pair<std::size_t, std::size_t>> heap; // (gain bound, candidate)
    heap.reserve(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i)
        heap.emplace_back(visit(candidates[i], false), i);
    std::make_heap(heap.begin(), heap.end());
    if (search.overBudget())
        return false;
    while (state.uncovered > 0 && !heap.empty()) {
        std::pop_heap(heap.begin(), heap.end());
        const std::size_t i = heap.back().second;
        heap.pop_back();
        const std::size_t gain = visit(candidates[i], false);
        if (search.overBudget())
            return false;
        if (gain == 0)
            continue;
        if (!heap.empty() && gain < heap.front().first) { // lazy greedy: not the best any more
            heap.emplace_back(gain, i);
            std::push_heap(heap.begin(), heap.end());
            continue;
        }
        if (out.size() == maxPrimitives) {
            coveredShare = 1.0 - double(state.uncovered) / double(elements.size());
            return false;
        }
        visit(candidates[i], true);
        state.uncovered -= gain;
        const Vec3 p = grid.centre(candidates[i].x, candidates[i].y, candidates[i].z);
        out.push_back({p, p, candidates[i].radius});
    }
    return true;
}

/// What no interior sphere reached (features thinner than a voxel): a sphere of radius delta on
/// the surface point itself, which covers its neighbours within delta too. False when more than
/// maxPrimitives spheres would be needed.
bool coverLeftovers(const Elements& elements, double delta, std::size_t maxPrimitives,
                    CoverState& state, std::vector<Capsule>& out) {
    const std::vector<std::uint64_t>& keys = elements.keys;
    for (std::size_t e = 0; e < keys.size() && state.uncovered > 0; ++e) {
        if (state.covered[e])
            continue;
        if (out.size() == maxPrimitives)
            return false;
        const Vec3 p = elements.points[e];
        out.push_back({p, p, delta});
        for (std::size_t f = e; f < keys.size() && (keys[f] >> 42) <= (keys[e] >> 42) + 2; ++f)
            if (!state.covered[f] && (elements.points[f] - p).squaredNorm() <= delta * delta) {
                state.covered[f] = 1;
                --state.uncovered;
            }
    }
    return true;
}

/// The cover for allowed deviation delta and voxel size g (2 * 0.866 g <= delta). Spheres centred
/// at voxel centres inside the solid (ray parity), of radius (exact distance to the surface) +
/// delta, so every point of them is within delta of the solid; chosen greedily (lazy greedy set
/// cover) among the ridge cells of the distance field until every element — the surface point
/// nearest each shell voxel's centre — is covered, so every surface point is within 2 * 0.866 g
/// of the union. Elements no interior sphere reaches (features thinner than a voxel) get a
/// sphere of radius delta on themselves. Returns false when more than maxPrimitives are needed
/// or the grid would be too large.
bool coverAt(const TriangleMesh& m, const Eigen::AlignedBox3d& box, double delta, double g,
             std::size_t maxPrimitives, std::vector<Capsule>& out, double& coveredShare) {
    out.clear();
    coveredShare = 0.0;
    const double shellRadius = 0.5 * std::sqrt(3.0) * g;
    CoverGrid grid;
    if (!makeGrid(box, g, grid))
        return false;
    std::vector<std::uint8_t> shell;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> near;
    if (!markShell(m, grid, shellRadius, shell, near))
        return false;
    const std::vector<std::uint8_t> inside = markInside(m, grid);
    const std::vector<float> edt = distanceToShell(grid, shell);
    const Elements elements = makeElements(m, grid, std::move(near));

    ShellSearch search(grid, elements, shellRadius);
    const std::vector<Candidate> candidates =
        ridgeCandidates(m, grid, inside, edt, elements, search, delta, shellRadius);
    if (search.overBudget())
        return false;
    CoverState state{std::vector<std::uint8_t>(elements.size(), 0), elements.size()};
    if (!greedyCover(grid, candidates, elements, search, maxPrimitives, state, out, coveredShare))
        return false;
    return coverLeftovers(elements, delta, maxPrimitives, state, out);
}

} // namespace

std::vector<Capsule> meshCollisionApproximation(const TriangleMesh& m, double maxDeviation,
                                                std::size_t maxPrimitives,
                                                double* achievedDeviation) {
    if (!std::isfinite(maxDeviation) || maxDeviation <= 0.0)
        detail::fail(
            "The collision approximation's allowed deviation must be a positive number (mm); got " +
            detail::number(maxDeviation) + ".");
    maxPrimitives = std::max<std::size_t>(maxPrimitives, 1);
    Eigen::AlignedBox3d box;
    double area = 0.0;
    for (std::size_t i = 0; i < m.vertexCount(); ++i)
        box.extend(vertexAt(m, std::uint32_t(i)));
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        const Vec3 a = vertexAt(m, m.indices[3 * t]);
        area += 0.5 * (vertexAt(m, m.indices[3 * t + 1]) - a)
                          .cross(vertexAt(m, m.indices[3 * t + 2]) - a)
                          .norm();
    }
    if (box.isEmpty() || !(area > 0.0)) {
        if (achievedDeviation)
            *achievedDeviation = 0.0;
        return {};
    }
    // Voxel size 0.55 delta (so 2 * 0.866 g < delta); no finer than ~2M shell cells over the area
    // or 8M cells in the box.
    constexpr double kVoxelPerDelta = 0.55; // 2 * 0.866 g < delta
    const double coarsest = std::max(
        std::sqrt(area / 2.0e6), std::cbrt((box.sizes() + Vec3::Constant(1e-9)).prod() / 6.0e6));
    double delta = std::max(maxDeviation, coarsest / kVoxelPerDelta);
    std::vector<Capsule> out;
    for (int attempt = 0; attempt < 40; ++attempt) {
        const double g = kVoxelPerDelta * delta;
        double share = 0.0;
        if (coverAt(m, box, delta, g, maxPrimitives, out, share)) {
            if (achievedDeviation)
                *achievedDeviation = delta;
            return out;
        }
        out.clear();
        // The cap covered only `share` of the surface: spheres needed go as 1 / delta^2, so grow
        // delta by about sqrt(1 / share) (at least 1.25, at most 4) rather than creeping up.
        delta *= std::clamp(1.1 * std::sqrt(1.0 / std::max(share, 1e-3)), 1.25, 4.0);
    }
    // Nothing fitted (a mesh of millions of tiny triangles): one sphere round it all, whose points
    // are all within its diameter of the mesh.
    const double radius = 0.5 * box.diagonal().norm() + 1e-9;
    if (achievedDeviation)
        *achievedDeviation = 2.0 * radius;
    return {Capsule{box.center(), box.center(), radius}};
}

} // namespace sweep
