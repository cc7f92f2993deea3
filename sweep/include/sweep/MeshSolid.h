// MeshSolid: solids from a given closed triangle mesh (imported mesh parts) rather than from a
// sweep — the checks a mesh must pass, its vertex normals, and its collision approximation.
// HoopSolid::fromMesh() uses these; the model uses meshProblem() to validate files and commands.
// Units: millimetres. Eigen only.
#pragma once

#include "sweep/HoopSolid.h"

#include <cstddef>
#include <string>

namespace sweep {

/// Largest mesh part accepted (vertices, triangles).
constexpr std::size_t kMaxMeshVertices = 2'000'000;
constexpr std::size_t kMaxMeshTriangles = 4'000'000;
/// Most collision primitives (spheres and capsules) one mesh part may become.
constexpr std::size_t kMaxMeshCollisionPrimitives = 512;

/// Empty when `mesh` can be a solid; otherwise one sentence saying what is wrong. Checks: array
/// sizes (positions a multiple of 3, indices of 3, normals empty or one per vertex), size limits,
/// at least 4 triangles, finite coordinates within 1e7 mm, indices in range, no degenerate index
/// triangle, closed (every edge used exactly once in each direction, after welding vertices
/// with identical positions — so consistently oriented) and enclosing a positive volume.
std::string meshProblem(const TriangleMesh& mesh);

/// Area-weighted vertex normals (xyz per vertex) for the mesh's triangles.
std::vector<float> vertexNormals(const TriangleMesh& mesh);

/// Spheres and capsules (runs of voxels along x) covering the mesh's surface: the surface lies
/// inside their union, and every point of the union is within the returned deviation of the
/// surface's solid. The voxel size starts at maxDeviation / 2.25 and grows until at most
/// maxPrimitives primitives are needed, so the achieved deviation can exceed maxDeviation for a
/// large, detailed mesh — it is reported through achievedDeviation. The interior is left hollow
/// (contacts come from outside).
std::vector<Capsule> meshCollisionApproximation(const TriangleMesh& mesh, double maxDeviation,
                                                std::size_t maxPrimitives,
                                                double* achievedDeviation);

} // namespace sweep
