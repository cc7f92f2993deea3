// fuzz_step: the STEP and IGES reader (interchange/src/StepReader.cpp, OpenCASCADE underneath)
// behind `import`, `meshinfo` and File → Import Mesh… for .step/.stp/.iges/.igs files. OCCT reads
// files only, so each input is written to one scratch file whose extension byte 0 picks (step,
// stp, iges, igs; even values step, odd iges for the seeds' sake) and read with the public
// interchange::readMesh, as the editor reads it. A small triangle limit and a coarse tolerance keep
// each input fast. Beyond "no crash, no UB, no leak": a failure says why, and a mesh that reads is
// within the limit, finite, and its indices are in range.
#include "interchange/MeshReader.h"

#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_step: %s\n", what);
    std::abort();
}

QTemporaryDir* scratch = nullptr;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    if (!scratch) {
        scratch = new QTemporaryDir;
        if (!scratch->isValid())
            fail("no scratch folder");
    }
    static const char* const kExtensions[] = {"step", "iges", "stp", "igs"};
    const QString path =
        scratch->filePath(QStringLiteral("input.") + QLatin1String(kExtensions[data[0] % 4]));
    {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
            fail("cannot write the scratch file");
        file.write(reinterpret_cast<const char*>(data + 1), qint64(size - 1));
    }
    interchange::ReadMeshOptions options;
    options.allowOpen = (data[0] / 4) % 2 == 1;
    options.maxTriangles = 20'000;
    options.maxFileBytes = 1 << 20;
    options.chordToleranceMm = 0.2;
    QString error;
    const auto result = interchange::readMesh(path, options, &error);
    if (!result) {
        if (error.isEmpty())
            fail("a file that does not read must say why");
        return 0;
    }
    const sweep::TriangleMesh& mesh = result->mesh;
    if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0)
        fail("array sizes are not whole vertices and triangles");
    if (mesh.triangleCount() > options.maxTriangles)
        fail("triangle count over the limit");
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
