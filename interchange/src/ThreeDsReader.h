// ThreeDsReader: the project's own 3D Studio (.3ds) parser, used for every 3DS read instead of
// Assimp 5.2's importer (which ran in a child process for safety and turned the file's z-up
// coordinates y-up on the way). A 3DS file is a tree of chunks (a 16-bit id, a 32-bit length that
// includes the 6-byte header); this reads the triangle meshes of the editor chunk's named objects
// (MAIN 0x4D4D → EDIT3DS 0x3D3D → EDIT_OBJECT 0x4000 → OBJ_TRIMESH 0x4100: its vertex list 0x4110,
// face list 0x4120 and texture coordinates 0x4140). The vertices of a 3DS mesh are stored in
// world coordinates (its local matrix 0x4160 only places the keyframer's pivot), so they are
// taken as they are; materials, lights, cameras and the keyframer are skipped. Every chunk's
// length is checked against its parent, every index against its mesh; every failure is one line
// naming the chunk and its byte offset.
#pragma once

#include "ObjReader.h"

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// The triangles of a 3DS file's meshes, in the file's unit and axes (z-up), one after another.
struct ThreeDsMesh : IndexedMesh {
    std::size_t objects = 0; // meshes that gave triangles
};

/// Parses a 3DS file's bytes. nullopt with a one-line *error when they are not a readable 3DS or
/// would give more than maxTriangles triangles.
std::optional<ThreeDsMesh> parse3ds(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                    QString* error);

/// True when the bytes begin with a 3DS main chunk (0x4D4D) whose length fits the file.
bool looksLike3ds(const char* data, std::size_t size);

} // namespace interchange::detail
