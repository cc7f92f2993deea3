// fuzz_mesh: interchange::readMeshFromMemory (the mesh importer behind `import`, `meshinfo` and
// File → Import Mesh…) on arbitrary bytes, in this process. The first byte picks the format hint,
// the rest is the file. Every format of the list is read by the project's own parsers (OBJ, STL,
// PLY, OFF, 3DS, glTF, COLLADA, X3D; since 18 Dec 2026 none by Assimp, whose crashes and hangs are
// kept in tests/fuzz/findings/fuzz_mesh and tested there), so a finding here is the project's own
// bug. An empty hint sniffs the content. OBJ, PLY, STL and glTF also have targets of their own
// (fuzz_obj, fuzz_ply, fuzz_stl, fuzz_gltf). Checks: MeshChecks.h.
#include "MeshChecks.h"

#include <cstdlib>

namespace {
const char* const kHints[] = {"obj", "stl", "ply", "off", "3ds", "glb", "gltf", "dae", "x3d", ""};
constexpr std::size_t kHintCount = sizeof(kHints) / sizeof(kHints[0]);
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    // STRINGSCULPT_FUZZ_MESH_HINT=dae (say) fuzzes one format alone.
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
    fuzz::checkMeshRead("fuzz_mesh", result, error, options);
    return 0;
}
