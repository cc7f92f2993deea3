// GltfReader: glTF 2.0 (.gltf JSON and .glb binary) read through tinygltf 2.7 (Debian
// libtinygltf-dev, already the glb writer's library), in this process, instead of Assimp 5.2's glTF
// importer, on which fuzz_mesh found segfaults, inputs that allocate gigabytes and one that never
// ends. tinygltf parses the JSON and the buffers; everything taken from them here is checked
// first: every index into the file's arrays, every accessor's bytes against its buffer view and
// buffer (with 64-bit sums), the component types, the index values against the vertex count, the
// triangle count against the limit before anything is reserved, and the node hierarchy (depth and
// cycles). Triangles, strips and fans are read; points and lines are skipped (counted); the
// default scene's node transforms (matrix or TRS) are applied, with the winding turned where a
// transform mirrors. Images are never decoded. A .gltf's external buffers are read from its folder
// (or below it) only; from memory, none.
#pragma once

#include "ObjReader.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace interchange::detail {

/// The triangles of a glTF's default scene, in the file's unit (metres by the spec) and axes
/// (y-up), transforms applied: shared vertices per primitive, as the file has them. normals and uv
/// are empty when no primitive has them (NORMAL, TEXCOORD_0); skippedPrimitives counts points and
/// lines.
struct GltfMesh : IndexedMesh {
    std::size_t meshes = 0; // glTF meshes (instances) that gave triangles
    QStringList warnings;
};

/// Parses a glTF's bytes: binary when they begin with "glTF", else JSON. `folder`: where a .gltf's
/// external buffers are (empty: they are refused, with a message). nullopt with a one-line *error
/// when the bytes are not a glTF this reads, or would give more than maxTriangles triangles.
std::optional<GltfMesh> parseGltf(const char* data, std::size_t size, const QString& folder,
                                  std::uint64_t maxTriangles, std::uint64_t maxFileBytes,
                                  QString* error);

/// True when the bytes begin with the glb magic "glTF".
bool looksLikeGlb(const char* data, std::size_t size);

} // namespace interchange::detail
