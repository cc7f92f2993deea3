// PlyReader: the project's own PLY (Stanford polygon file) parser, used for every PLY read (by
// extension, by hint, or sniffed from the "ply" magic) instead of Assimp's. Why not Assimp: its
// 5.2 PLY importer segfaults on malformed binary PLY files and loops without end on some headers
// (fuzz_mesh's findings, docs/RELIABILITY.md); a PLY read by this parser needs no child process.
// It reads ASCII, binary little- and big-endian files, format 1.0: the `vertex` element's x, y, z
// (any numeric type), nx, ny, nz and s, t (or u, v / texture_u, texture_v) when present, and the
// `face` element's vertex_indices (or vertex_index) list; polygons are triangulated as OBJ's are
// (triangulatePolygon), other elements and properties are skipped by their declared sizes. Every
// failure is one line: "line 12: …" in the header or ASCII data, "face 7: …" in binary data.
#pragma once

#include "ObjReader.h"

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace interchange::detail {

/// A PLY's vertices and triangulated faces as the file shares them (indexed), in the file's unit
/// and axes; skippedPrimitives counts faces of fewer than three corners.
using PlyMesh = IndexedMesh;

/// Parses a PLY file's bytes. nullopt with a one-line *error when they are not a readable PLY or
/// would give more than maxTriangles triangles.
std::optional<PlyMesh> parsePly(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                QString* error);

/// True when the bytes start with the PLY magic: "ply" and a line end.
bool looksLikePly(const char* data, std::size_t size);

} // namespace interchange::detail
