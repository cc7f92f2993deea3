// What every mesh fuzz target asks of a read beyond "no crash, no UB, no leak": a failure says
// why, and a mesh that reads is whole vertices and triangles, within the triangle limit, finite,
// with its indices in range, and closed unless open meshes were allowed.
#pragma once

#include "interchange/MeshReader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace fuzz {

[[noreturn]] inline void fail(const char* target, const char* what) {
    std::fprintf(stderr, "%s: %s\n", target, what);
    std::abort();
}

inline void checkMeshRead(const char* target,
                          const std::optional<interchange::MeshReadResult>& result,
                          const QString& error, const interchange::ReadMeshOptions& options) {
    if (!result) {
        if (error.isEmpty())
            fail(target, "a mesh that does not read must say why");
        return;
    }
    const sweep::TriangleMesh& mesh = result->mesh;
    if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0)
        fail(target, "array sizes are not whole vertices and triangles");
    if (mesh.triangleCount() > options.maxTriangles ||
        result->triangleCount != mesh.triangleCount())
        fail(target, "triangle count over the limit or misreported");
    for (float v : mesh.positions)
        if (!std::isfinite(v))
            fail(target, "a non-finite vertex was accepted");
    for (std::uint32_t i : mesh.indices)
        if (i >= mesh.vertexCount())
            fail(target, "an index out of range was accepted");
    if (!options.allowOpen && !result->closed)
        fail(target, "an open mesh was accepted without allowOpen");
}

/// The project's own readers' targets (fuzz_obj, fuzz_ply): byte 0 bit 0 allows open meshes, the
/// rest is the file, read from memory with `hint` as File → Import Mesh… reads one, then checked.
inline void readOwnFormat(const char* target, const char* hint, const uint8_t* data, size_t size) {
    if (size == 0)
        return;
    interchange::ReadMeshOptions options;
    options.allowOpen = (data[0] & 1) != 0;
    options.maxFileBytes = 1 << 20;
    options.maxTriangles = 200'000;
    QString error;
    const auto result = interchange::readMeshFromMemory(reinterpret_cast<const char*>(data + 1),
                                                        size - 1, hint, options, &error);
    checkMeshRead(target, result, error, options);
}

} // namespace fuzz
