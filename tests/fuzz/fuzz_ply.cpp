// fuzz_ply: the project's own PLY parser (interchange/src/PlyReader.cpp) and everything after it
// (triangulation, placement, vertex joining, topology), through interchange::readMeshFromMemory
// with the "ply" hint, as File → Import Mesh… reads a .ply (in the editor's own process: PLY is
// not read in a child, so a bug here would take the editor down). Byte 0: bit 0 allows open
// meshes; the rest is the file. Seeds: ASCII and binary cubes and Assimp's PLY findings (crashes
// and hangs of Assimp 5.2's PLY importer, which this parser replaced). Checks: MeshChecks.h.
#include "MeshChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::readOwnFormat("fuzz_ply", "ply", data, size);
    return 0;
}
