// fuzz_obj: the project's own OBJ parser (interchange/src/ObjReader.cpp) and everything after it
// (triangulation, placement, vertex joining, topology), through interchange::readMeshFromMemory
// with the "obj" hint, as File → Import Mesh… reads a .obj. Byte 0: bit 0 allows open meshes;
// the rest is the file. Checks: MeshChecks.h.
#include "MeshChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    interchange::ReadMeshOptions options;
    options.allowOpen = (data[0] & 1) != 0;
    options.maxFileBytes = 1 << 20;
    options.maxTriangles = 200'000;
    QString error;
    const auto result = interchange::readMeshFromMemory(reinterpret_cast<const char*>(data + 1),
                                                        size - 1, "obj", options, &error);
    fuzz::checkMeshRead("fuzz_obj", result, error, options);
    return 0;
}
