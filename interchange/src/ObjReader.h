// ObjReader: the project's own Wavefront OBJ parser, used for every OBJ read (by extension, by
// hint, or sniffed from content) instead of Assimp's. Why not Assimp: its 5.2 OBJ importer fills a
// 16 MB stream cache for every file whatever its size (≈ 5 ms per read, 65-114 ms under ASan,
// which capped the mesh fuzzer near 80 inputs a second), and its errors name no line. This one
// reads polygons (triangulated by ear clipping in the polygon's plane, fans beyond 64 corners),
// v, v/vt, v//vn and v/vt/vn corners with negative (relative) indices, `\` line continuations and
// comments; points, lines, materials, groups' names and free-form geometry are skipped. Every
// failure is one line naming the line of the file.
#pragma once

#include <Eigen/Core>

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace interchange::detail {

/// One entry per face corner of the triangulated faces, in the file's unit and axes (as Assimp
/// hands OBJ over): three corners a triangle, in the file's winding.
struct ObjCorners {
    std::vector<float> positions;      // 3 per corner
    std::vector<float> normals;        // 3 per corner; (0, 0, 0) where the corner names no normal
    std::vector<float> uv;             // 2 per corner; (0, 0) where it names no texture coordinate
    std::size_t groups = 0;            // `o`/`g` groups that hold faces (at least 1 with faces)
    std::size_t skippedPrimitives = 0; // points and lines (not surfaces)
};

/// A mesh as its file shares the vertices (indexed), in the file's unit and axes: what the PLY and
/// glTF readers hand over (MeshReader.cpp's placeIndexed places it in mm, z-up).
struct IndexedMesh {
    std::vector<float> positions;       // 3 per vertex
    std::vector<float> normals;         // 3 per vertex, or empty when the file has none
    std::vector<float> uv;              // 2 per vertex, or empty when the file has none
    std::vector<std::uint32_t> indices; // 3 per triangle, in the file's winding
    std::size_t skippedPrimitives = 0;  // faces, points or lines that are not triangles
};

/// Parses an OBJ file's bytes. nullopt with a one-line *error ("line 12: ...") when they are not
/// a readable OBJ or would give more than maxTriangles triangles.
std::optional<ObjCorners> parseObj(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                   QString* error);

/// A token of a file for a message: in quotes, cut after 24 characters.
QString quotedToken(std::string_view token);

/// Ear clipping in the polygon's plane (Newell normal), keeping the polygon's winding; appends
/// triangles as corner positions within the polygon. Falls back to a fan where no ear is found
/// (a degenerate or self-intersecting polygon) and for more than 64 corners. Shared by the OBJ
/// and PLY readers.
void triangulatePolygon(const std::vector<Eigen::Vector3d>& points,
                        std::vector<std::uint32_t>& triangles);

/// True when the first lines look like an OBJ (a `v `, `vn `, `vt `, `f `, `o `, `g `, `mtllib` or
/// `usemtl` statement at the start of a line within the first 1 KB): content sniffing for a file
/// without an extension.
bool looksLikeObj(const char* data, std::size_t size);

} // namespace interchange::detail
