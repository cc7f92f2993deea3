// StlReader: the project's own STL (stereolithography) parser, used for every STL read (by
// extension or hint) instead of Assimp's. Why: STL is the format makers send most, and through
// Assimp it was read in a child process (IsolatedRead.h), ≈ 300 ms of fork and copy-on-write for
// a 9 MB file; Assimp's errors also name no line. It reads binary STL (80-byte header, triangle
// count, 50 bytes a triangle; bytes after the last triangle are ignored) and ASCII STL (`solid` …
// `facet normal` … `outer loop` … `vertex` ×3 … `endloop` `endfacet` … `endsolid`, several solids
// a file, keywords in any case); a facet of more than three vertices becomes a fan, one of fewer
// is skipped. A file that begins with "solid" is ASCII unless its size is exactly what a binary
// STL with its triangle count would have (binary exporters write "solid" in the header too).
// Every failure is one line: "line 12: …" in ASCII, "triangle 7: …" or the sizes in binary.
#pragma once

#include "ObjReader.h"

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// Parses an STL file's bytes into corners (three a triangle, the facet's normal on each, in the
/// file's unit and axes). nullopt with a one-line *error when they are not a readable STL or would
/// give more than maxTriangles triangles.
std::optional<ObjCorners> parseStl(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                   QString* error);

/// True when the bytes are laid out as a binary STL: at least 84 bytes, and exactly
/// 84 + 50 × (the triangle count of bytes 80-83).
bool looksLikeBinaryStl(const char* data, std::size_t size);

} // namespace interchange::detail
