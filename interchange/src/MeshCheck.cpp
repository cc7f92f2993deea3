// MeshCheck: vertex welding on a hash grid and edge counting by sorting (see MeshCheck.h).
#include "interchange/MeshCheck.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace interchange {

namespace {

struct CellHash {
    std::size_t operator()(const Eigen::Vector3i& c) const {
        return (static_cast<std::size_t>(c.x()) * 73856093u) ^
               (static_cast<std::size_t>(c.y()) * 19349663u) ^
               (static_cast<std::size_t>(c.z()) * 83492791u);
    }
};
struct CellEqual {
    bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
};

double defaultTolerance(const sweep::TriangleMesh& mesh) {
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        box.extend(Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                   mesh.positions[3 * v + 2]));
    const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
    return std::max(diagonal * 1e-6, 1e-12);
}

std::uint32_t bitsOf(float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

/// Joins vertices whose compared floats are equal bit for bit; withAttributes false compares
/// positions only and drops normals and uv. One pass: vertices [0, kept) are the distinct ones
/// found so far, compacted in place (kept never exceeds the vertex being read, so nothing unread
/// is overwritten), and an open-addressing table of their indices (two slots per vertex) finds
/// the one a vertex repeats. A mesh near the reader's limits costs 12 bytes a vertex more.
void joinBy(sweep::TriangleMesh& m, bool withAttributes) {
    const std::size_t n = m.vertexCount();
    if (n == 0)
        return;
    const bool normals = withAttributes && m.normals.size() == 3 * n;
    const bool uv = withAttributes && m.uv.size() == 2 * n;
    auto word = [&](std::size_t v, int k) -> std::uint32_t {
        if (k < 3)
            return bitsOf(m.positions[3 * v + std::size_t(k)]);
        if (k < 6)
            return normals ? bitsOf(m.normals[3 * v + std::size_t(k - 3)]) : 0u;
        return uv ? bitsOf(m.uv[2 * v + std::size_t(k - 6)]) : 0u;
    };
    auto hash = [&](std::size_t v) {
        std::uint64_t h = 1469598103934665603ull; // FNV-1a over the eight words
        for (int k = 0; k < 8; ++k)
            h = (h ^ word(v, k)) * 1099511628211ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    };
    auto same = [&](std::size_t a, std::size_t b) {
        for (int k = 0; k < 8; ++k)
            if (word(a, k) != word(b, k))
                return false;
        return true;
    };
    std::size_t capacity = 16;
    while (capacity < 2 * n)
        capacity *= 2;
    constexpr std::uint32_t kEmpty = 0xffffffffu;
    std::vector<std::uint32_t> table(capacity, kEmpty);
    std::vector<std::uint32_t> remap(n);
    std::size_t kept = 0;
    for (std::size_t v = 0; v < n; ++v) {
        std::size_t slot = hash(v) & (capacity - 1);
        while (table[slot] != kEmpty && !same(table[slot], v))
            slot = (slot + 1) & (capacity - 1);
        if (table[slot] != kEmpty) {
            remap[v] = table[slot];
            continue;
        }
        if (kept != v) { // move v down to its new index
            for (int c = 0; c < 3; ++c)
                m.positions[3 * kept + std::size_t(c)] = m.positions[3 * v + std::size_t(c)];
            if (normals)
                for (int c = 0; c < 3; ++c)
                    m.normals[3 * kept + std::size_t(c)] = m.normals[3 * v + std::size_t(c)];
            if (uv)
                for (int c = 0; c < 2; ++c)
                    m.uv[2 * kept + std::size_t(c)] = m.uv[2 * v + std::size_t(c)];
        }
        table[slot] = static_cast<std::uint32_t>(kept);
        remap[v] = static_cast<std::uint32_t>(kept);
        ++kept;
    }
    m.positions.resize(3 * kept);
    m.positions.shrink_to_fit();
    if (normals) {
        m.normals.resize(3 * kept);
        m.normals.shrink_to_fit();
    } else {
        m.normals = {};
    }
    if (uv) {
        m.uv.resize(2 * kept);
        m.uv.shrink_to_fit();
    } else {
        m.uv = {};
    }
    for (std::uint32_t& i : m.indices)
        i = i < n ? remap[i] : i; // out-of-range indices stay refused later
}

} // namespace

VertexJoin joinIdenticalVertices(sweep::TriangleMesh& mesh, std::size_t maxVertices) {
    VertexJoin join;
    join.before = mesh.vertexCount();
    joinBy(mesh, true);
    if (mesh.vertexCount() > maxVertices) {
        joinBy(mesh, false);
        join.attributesDropped = true;
    }
    join.after = mesh.vertexCount();
    return join;
}

std::vector<std::uint32_t> weldVertices(const sweep::TriangleMesh& mesh, double tolerance) {
    if (!(tolerance > 0.0))
        tolerance = defaultTolerance(mesh);
    const std::size_t n = mesh.vertexCount();
    std::vector<std::uint32_t> rep(n);
    // Cells of the tolerance's size: a vertex's partner lies in its own cell or a neighbour.
    std::unordered_map<Eigen::Vector3i, std::vector<std::uint32_t>, CellHash, CellEqual> grid;
    grid.reserve(n);
    const double tol2 = tolerance * tolerance;
    auto at = [&](std::size_t v) {
        return Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                               mesh.positions[3 * v + 2]);
    };
    for (std::size_t v = 0; v < n; ++v) {
        const Eigen::Vector3d p = at(v);
        const Eigen::Vector3d scaled = p / tolerance;
        // Coordinates far beyond int range cannot be gridded; treat them as unique (callers
        // reject non-finite input before, but a zero tolerance — every vertex on one point —
        // makes 0/0; fuzz_gltf found it).
        const bool griddable = scaled.allFinite() && scaled.cwiseAbs().maxCoeff() < 1e9;
        Eigen::Vector3i cell = Eigen::Vector3i::Zero();
        if (griddable)
            cell = Eigen::Vector3i(static_cast<int>(std::floor(scaled.x())),
                                   static_cast<int>(std::floor(scaled.y())),
                                   static_cast<int>(std::floor(scaled.z())));
        std::uint32_t found = static_cast<std::uint32_t>(v);
        if (griddable) {
            for (int dx = -1; dx <= 1 && found == v; ++dx)
                for (int dy = -1; dy <= 1 && found == v; ++dy)
                    for (int dz = -1; dz <= 1 && found == v; ++dz) {
                        auto it = grid.find(cell + Eigen::Vector3i(dx, dy, dz));
                        if (it == grid.end())
                            continue;
                        for (std::uint32_t other : it->second)
                            if ((at(other) - p).squaredNorm() <= tol2) {
                                found = other;
                                break;
                            }
                    }
        }
        rep[v] = found;
        if (found == v && griddable)
            grid[cell].push_back(static_cast<std::uint32_t>(v));
    }
    return rep;
}

MeshTopology checkTopology(const sweep::TriangleMesh& mesh, double weldTolerance) {
    MeshTopology topology;
    const std::vector<std::uint32_t> rep = weldVertices(mesh, weldTolerance);
    std::size_t distinct = 0;
    for (std::size_t v = 0; v < rep.size(); ++v)
        if (rep[v] == v)
            ++distinct;
    topology.weldedVertexCount = distinct;

    // Each directed edge as (min << 32 | max) * 2 + (direction: 0 when min -> max).
    std::vector<std::uint64_t> edges;
    edges.reserve(mesh.indices.size());
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        std::uint32_t c[3];
        bool valid = true;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t index = mesh.indices[3 * t + k];
            if (index >= rep.size()) {
                valid = false;
                break;
            }
            c[k] = rep[index];
        }
        if (!valid || c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
            ++topology.degenerateTriangles;
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = c[k], b = c[(k + 1) % 3];
            const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
            edges.push_back(((lo << 31 | hi) << 1) | (a < b ? 0u : 1u));
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        std::size_t forward = 0, backward = 0;
        while (j < edges.size() && (edges[j] >> 1) == (edges[i] >> 1)) {
            ((edges[j] & 1u) ? backward : forward)++;
            ++j;
        }
        ++topology.edgeCount;
        const std::size_t uses = j - i;
        if (uses == 1)
            ++topology.openEdges;
        else if (uses > 2)
            ++topology.nonManifoldEdges;
        else if (forward != 1 || backward != 1)
            ++topology.misorientedEdges;
        i = j;
    }
    return topology;
}

} // namespace interchange
