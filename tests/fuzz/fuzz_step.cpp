// fuzz_step: the STEP and IGES reader (interchange/src/StepReader.cpp, OpenCASCADE underneath)
// behind `import`, `meshinfo` and File → Import Mesh… for .step/.stp/.iges/.igs files. OCCT reads
// files only, so each input is written to one scratch file whose extension byte 0 picks (step,
// stp, iges, igs; even values step, odd iges for the seeds' sake) and read with the public
// interchange::readMesh, as the editor reads it. A small triangle limit and a coarse tolerance keep
// each input fast; read in this process (not isolated). Checks: MeshChecks.h.
#include "MeshChecks.h"

#include <QFile>
#include <QTemporaryDir>

namespace {

[[noreturn]] void fail(const char* what) {
    fuzz::fail("fuzz_step", what);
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
    options.isolate = false; // in this process: a child's coverage would not reach libFuzzer
    QString error;
    const auto result = interchange::readMesh(path, options, &error);
    fuzz::checkMeshRead("fuzz_step", result, error, options);
    return 0;
}
