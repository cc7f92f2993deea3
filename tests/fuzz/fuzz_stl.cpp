// fuzz_stl: the project's own STL parser (interchange/src/StlReader.cpp) and everything after it
// (placement, vertex joining, topology), through interchange::readMeshFromMemory with the "stl"
// hint, as File → Import Mesh… reads a .stl (in the editor's own process: STL is not read in a
// child, so a bug here would take the editor down). Byte 0: bit 0 allows open meshes; the rest is
// the file. Seeds: ASCII and binary tetrahedra (one binary with "solid" in its header), a facet of
// four vertices, a binary file whose header claims more triangles than it holds. Checks:
// MeshChecks.h.
#include "MeshChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::readOwnFormat("fuzz_stl", "stl", data, size);
    return 0;
}
