// fuzz_mesh: interchange::readMeshFromMemory (the mesh importer behind `import`, `meshinfo` and
// File → Import Mesh…) on arbitrary bytes. The first byte picks the format hint, the rest is the
// file. Beyond "no crash, no UB, no leak": a failure always says why, and a mesh that reads is
// within the limits, finite, and its indices are in range.
#include "interchange/MeshReader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {
const char* const kHints[] = {"obj", "stl", "ply", "off", "3ds", "glb", "gltf", "dae", "x3d", ""};
constexpr std::size_t kHintCount = sizeof(kHints) / sizeof(kHints[0]);

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_mesh: %s\n", what);
    std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    // STRINGSCULPT_FUZZ_MESH_HINT=ply (say) fuzzes one format alone: with Assimp uninstrumented, a
    // heap overflow inside it shows only later, when ASan recycles the block, so the format that
    // wrote it is found this way.
    static const char* const only = std::getenv("STRINGSCULPT_FUZZ_MESH_HINT");
    const char* hint = only ? only : kHints[data[0] % kHintCount];
    interchange::ReadMeshOptions options;
    options.allowOpen =
        (data[0] / kHintCount) % 2 == 1; // reach the topology report with open meshes too
    options.maxFileBytes = 1 << 20;
    options.maxTriangles = 200'000;
    QString error;
    const auto result = interchange::readMeshFromMemory(reinterpret_cast<const char*>(data + 1),
                                                        size - 1, hint, options, &error);
    if (!result) {
        if (error.isEmpty())
            fail("a mesh that does not read must say why");
        return 0;
    }
    const sweep::TriangleMesh& mesh = result->mesh;
    if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0)
        fail("array sizes are not whole vertices and triangles");
    if (mesh.triangleCount() > options.maxTriangles ||
        result->triangleCount != mesh.triangleCount())
        fail("triangle count over the limit or misreported");
    for (float v : mesh.positions)
        if (!std::isfinite(v))
            fail("a non-finite vertex was accepted");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.vertexCount())
            fail("an index out of range was accepted");
    if (!options.allowOpen && !result->closed)
        fail("an open mesh was accepted without allowOpen");
    return 0;
}
