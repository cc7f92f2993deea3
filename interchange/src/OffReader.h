// OffReader: the project's own OFF (Geomview's Object File Format, .off) parser, used for every OFF
// read instead of Assimp 5.2's importer (which reserves what a file's counts declare before it
// reads, ran in a child process for safety, and names no line in its errors). It reads the ASCII
// form: the optional header keyword `[ST][C][N][4]OFF` (texture coordinates, colours, normals,
// homogeneous coordinates; `nOFF` with a dimension of 3 too), the vertex, face and edge counts
// (on the header's line or the next), one vertex a line (x y z [w] [nx ny nz] [colour] [s t]) and
// one face a line (n, then n indices, then an optional colour), with `#` comments and blank lines
// anywhere. Faces of more than three corners are triangulated in their plane (ObjReader.h);
// faces of fewer are skipped (counted). Binary OFF is refused with a message. Every failure is one
// line naming the line of the file.
#pragma once

#include "ObjReader.h"

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// Parses an OFF file's bytes into shared vertices (in the file's unit and axes), with normals
/// where the header says N and texture coordinates where it says ST. nullopt with a one-line
/// *error ("line 12: ...") when they are not a readable OFF or would give more than maxTriangles
/// triangles.
std::optional<IndexedMesh> parseOff(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                    QString* error);

/// True when the first word of the file (after comments) is an OFF header keyword: content
/// sniffing for a file without an extension.
bool looksLikeOff(const char* data, std::size_t size);

} // namespace interchange::detail
