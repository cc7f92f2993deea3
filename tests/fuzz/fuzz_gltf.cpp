// fuzz_gltf: the project's glTF reader (interchange/src/GltfReader.cpp over tinygltf 2.7) and
// everything after it (placement, normals, vertex joining, topology), through
// interchange::readMeshFromMemory with the "glb" hint (a JSON .gltf is recognised by its first
// bytes not being "glTF"), as File → Import Mesh… reads a .glb or .gltf (in the editor's own
// process since 18 Dec: a bug here would take the editor down). Byte 0: bit 0 allows open meshes;
// the rest is the file. Seeds: a cube as glb and as JSON with a data: URI buffer, a strip and a
// fan, a mirrored node, and fuzz_mesh's glb inputs that crashed Assimp's glTF importer. Checks:
// MeshChecks.h.
#include "MeshChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::readOwnFormat("fuzz_gltf", "glb", data, size);
    return 0;
}
