// MeshCheck: is a triangle mesh closed and consistently oriented? Coincident vertices (within a
// tolerance) are welded first, so meshes stored as triangle soups (STL) or split at normal seams
// (OBJ, glTF) are judged by their surface, not their vertex lists. Pure C++ (sweep types only).
#pragma once

#include <sweep/HoopSolid.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace interchange {

struct MeshTopology {
    std::size_t weldedVertexCount = 0;
    std::size_t degenerateTriangles = 0; // two corners welded together: ignored for edges
    std::size_t edgeCount = 0;           // undirected, after welding
    std::size_t openEdges = 0;           // used by one triangle
    std::size_t nonManifoldEdges = 0;    // used by more than two
    std::size_t misorientedEdges = 0;    // used twice in the same direction
    bool closed() const { return openEdges == 0 && nonManifoldEdges == 0 && edgeCount > 0; }
    bool consistentlyOriented() const { return misorientedEdges == 0; }
};

/// Tolerance <= 0: 1e-6 of the bounding-box diagonal. Vertices closer than the tolerance are one.
MeshTopology checkTopology(const sweep::TriangleMesh& mesh, double weldTolerance = 0.0);

/// Welded vertex index per vertex (the first vertex of each cluster stands for it).
std::vector<std::uint32_t> weldVertices(const sweep::TriangleMesh& mesh, double tolerance);

/// What joinIdenticalVertices did.
struct VertexJoin {
    std::size_t before = 0;
    std::size_t after = 0;
    bool attributesDropped = false; // joined by position alone: normals and uv were dropped
};

/// Vertices that repeat another bit for bit (position, normal and uv) become one, and the triangles
/// are renumbered: importers hand over one vertex per face corner (Assimp's OBJ reader does), which
/// triples a smooth mesh. If more than maxVertices still remain (a triangle soup whose corners all
/// carry their face's normal, like STL or an OBJ without normals), vertices are joined by position
/// alone and normals and uv are dropped: the views then give it crease-split normals, as they do
/// to every part read from a .sculpt file (which keeps positions only). Triangles and their
/// orientation do not change.
VertexJoin joinIdenticalVertices(sweep::TriangleMesh& mesh, std::size_t maxVertices);

} // namespace interchange
