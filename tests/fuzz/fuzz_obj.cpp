// fuzz_obj: the project's own OBJ parser (interchange/src/ObjReader.cpp) and everything after it
// (triangulation, placement, vertex joining, topology), through interchange::readMeshFromMemory
// with the "obj" hint, as File → Import Mesh… reads a .obj. Byte 0: bit 0 allows open meshes;
// the rest is the file. Checks: MeshChecks.h.
#include "MeshChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::readOwnFormat("fuzz_obj", "obj", data, size);
    return 0;
}
