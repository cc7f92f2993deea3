// bench_interchange: export speed on the stress sculpture (1,000 hoops, 100,000 strings; made by
// tests/stress/stress_sculpt --generate, so that it is exactly the sculpture scripts/stress uses).
// Each format is written through interchange::exportDocument, as File → Export and
// `stringsculpt-cli export` do, into a temporary folder:
//   glb_ms, stl_ms        strings as tubes (the default export), best of 3 runs, wall clock;
//   glb_hoops_ms, stl_hoops_ms   hoops only (strings left out), best of 3;
//   obj_tubes_ms          OBJ + MTL with the strings as tubes, one run (text: the slow one);
//   anchor_write_ms       writing as many bytes as the glb file has with one fwrite (the floor:
//                         the disk and the page cache), best of 3;
//   *_mb                  the files' sizes; *_cpu_ms the process CPU time of the best run;
//   read_hoops_stl_ms     reading hoops.stl back (the project's STL parser, in this process, as
//                         the editor reads every mesh format since 18 Dec 2026: the keys
//                         read_hoops_stl_isolated_ms and read_isolation_overhead_ms, a read in
//                         a child process, are gone with Assimp's STL importer), best of 3;
//                         read_hoops_ply_ms the same hoops as an indexed binary PLY read by the
//                         project's PLY parser, read_ply_vs_stl its time over read_hoops_stl_ms.
// Headline, last: glb_vs_stl = glb_ms / stl_ms (same geometry, same run; target <= 2).
//   bench_interchange [FILE] [--hoops N] [--strings M] [--smoke] [--only glb|stl|obj]
// FILE: benchmark that sculpture instead of generating one. --smoke: 20 hoops, 400 strings, one
// run each (ctest). --only: that format's tube export alone, once (for a profiler: perf record).
// Needs stress_sculpt beside it (build/bin) unless FILE is given.
#include <interchange/Export.h>
#include <interchange/MeshReader.h>
#include <model/Document.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

struct Timing {
    double wallMs = 1e300;
    double cpuMs = 1e300;
    double mb = 0.0;
};

void print(const char* key, double value) {
    std::printf("%s=%.6g\n", key, value);
    std::fflush(stdout);
}

/// Best of `runs` exports of the document to `path`; false (with the error on stderr) on failure.
bool timeExport(const model::Document& document, const QString& path,
                interchange::StringsAs strings, int runs, Timing& t) {
    interchange::ExportOptions options;
    options.strings = strings;
    for (int run = 0; run < runs; ++run) {
        QFile::remove(path);
        QElapsedTimer clock;
        clock.start();
        const std::clock_t c0 = std::clock();
        QString error;
        if (!interchange::exportDocument(document, options, path, &error)) {
            std::fprintf(stderr, "bench_interchange: %s: %s\n", qPrintable(path),
                         qPrintable(error));
            return false;
        }
        t.cpuMs = std::min(t.cpuMs, 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
        t.wallMs = std::min(t.wallMs, double(clock.nsecsElapsed()) / 1e6);
    }
    t.mb = double(QFileInfo(path).size()) / 1048576.0;
    return t.mb > 0.0;
}

/// One fwrite of `bytes` bytes to `path`, best of `runs` (what any writer of that file needs).
double timeWrite(const QString& path, qint64 bytes, int runs) {
    std::vector<char> data(static_cast<std::size_t>(bytes), 'x');
    double best = 1e300;
    for (int run = 0; run < runs; ++run) {
        QFile::remove(path);
        QElapsedTimer clock;
        clock.start();
        std::FILE* f = std::fopen(QFile::encodeName(path).constData(), "wb");
        if (!f)
            return -1.0;
        const std::size_t written = std::fwrite(data.data(), 1, data.size(), f);
        std::fclose(f);
        if (written != data.size())
            return -1.0;
        best = std::min(best, double(clock.nsecsElapsed()) / 1e6);
    }
    QFile::remove(path);
    return best;
}

/// An indexed binary little-endian PLY of `mesh` (float x, y, z; uchar-int faces).
bool writeBinaryPly(const QString& path, const sweep::TriangleMesh& mesh) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    const std::size_t vertices = mesh.positions.size() / 3, faces = mesh.indices.size() / 3;
    QByteArray bytes = QStringLiteral("ply\nformat binary_little_endian 1.0\nelement vertex %1\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face %2\nproperty list uchar int vertex_indices\n"
                                      "end_header\n")
                           .arg(vertices)
                           .arg(faces)
                           .toLatin1();
    bytes.append(reinterpret_cast<const char*>(mesh.positions.data()),
                 qsizetype(mesh.positions.size() * sizeof(float)));
    for (std::size_t f = 0; f < faces; ++f) {
        bytes.append(char(3));
        for (int k = 0; k < 3; ++k) {
            const auto index = static_cast<std::int32_t>(mesh.indices[3 * f + std::size_t(k)]);
            bytes.append(reinterpret_cast<const char*>(&index), 4);
        }
    }
    return file.write(bytes) == bytes.size();
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);
    const bool smoke = args.contains(QStringLiteral("--smoke"));
    int hoops = smoke ? 20 : 1000, strings = smoke ? 400 : 100000;
    QString file, only;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--only") && i + 1 < args.size())
            only = args[++i];
        else if (args[i] == QLatin1String("--hoops") && i + 1 < args.size())
            hoops = args[++i].toInt();
        else if (args[i] == QLatin1String("--strings") && i + 1 < args.size())
            strings = args[++i].toInt();
        else if (args[i] == QLatin1String("--smoke"))
            continue;
        else if (!args[i].startsWith(QLatin1String("--")) && file.isEmpty())
            file = args[i];
        else {
            std::fprintf(stderr, "usage: bench_interchange [FILE] [--hoops N] [--strings M] "
                                 "[--smoke] [--only glb|stl|obj]\n");
            return 2;
        }
    }
    const int runs = smoke ? 1 : 3;

    QTemporaryDir temp;
    if (!temp.isValid()) {
        std::fprintf(stderr, "bench_interchange: no temporary folder\n");
        return 1;
    }
    if (file.isEmpty()) {
        // The stress sculpture, made by the stress test's own generator.
        file = temp.filePath(QStringLiteral("stress.sculpt"));
        const QString generator =
            QCoreApplication::applicationDirPath() + QStringLiteral("/stress_sculpt");
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        process.setProcessEnvironment(env);
        process.start(generator, {QStringLiteral("--generate"), file, QStringLiteral("--hoops"),
                                  QString::number(hoops), QStringLiteral("--strings"),
                                  QString::number(strings)});
        if (!process.waitForFinished(600000) || process.exitStatus() != QProcess::NormalExit ||
            process.exitCode() != 0) {
            std::fprintf(stderr, "bench_interchange: %s could not make the sculpture: %s\n",
                         qPrintable(generator),
                         qPrintable(process.errorString() + QLatin1Char(' ') +
                                    QString::fromLocal8Bit(process.readAllStandardError())));
            return 1;
        }
    }
    model::Document document;
    QElapsedTimer clock;
    clock.start();
    QString error;
    if (!document.load(file, &error)) {
        std::fprintf(stderr, "bench_interchange: %s: %s\n", qPrintable(file), qPrintable(error));
        return 1;
    }
    document.updateDerived(); // sweep every hoop now: the exports below time only the export
    print("load_ms", double(clock.nsecsElapsed()) / 1e6);
    print("hoops", double(document.hoops().size()));
    print("strings", double(document.stringCount()));

    using S = interchange::StringsAs;
    Timing glb, stl, glbHoops, stlHoops, obj;
    const QString out = temp.path() + QLatin1Char('/');
    if (!only.isEmpty()) {
        Timing t;
        if (!timeExport(document, out + "only." + only, S::Tubes, 1, t))
            return 1;
        print(qPrintable(only + QStringLiteral("_ms")), t.wallMs);
        return 0;
    }
    if (!timeExport(document, out + "tubes.glb", S::Tubes, runs, glb) ||
        !timeExport(document, out + "tubes.stl", S::Tubes, runs, stl) ||
        !timeExport(document, out + "hoops.glb", S::None, runs, glbHoops) ||
        !timeExport(document, out + "hoops.stl", S::None, runs, stlHoops) ||
        !timeExport(document, out + "tubes.obj", S::Tubes, 1, obj))
        return 1;
    const double anchor = timeWrite(out + "anchor.bin", QFileInfo(out + "tubes.glb").size(), runs);
    print("glb_mb", glb.mb);
    print("stl_mb", stl.mb);
    print("obj_tubes_mb", obj.mb);
    print("glb_cpu_ms", glb.cpuMs);
    print("stl_cpu_ms", stl.cpuMs);
    print("glb_hoops_ms", glbHoops.wallMs);
    print("stl_hoops_ms", stlHoops.wallMs);
    print("glb_hoops_vs_stl_hoops", glbHoops.wallMs / stlHoops.wallMs);
    print("anchor_write_ms", anchor);
    print("glb_vs_anchor_write", glb.wallMs / anchor);
    print("obj_tubes_ms", obj.wallMs);
    double readHere = 1e300;
    for (int run = 0; run < runs; ++run) {
        interchange::ReadMeshOptions read;
        read.allowOpen = true;
        QString error;
        QElapsedTimer timer;
        timer.start();
        if (!interchange::readMesh(out + "hoops.stl", read, &error)) {
            std::fprintf(stderr, "bench_interchange: %s\n", qPrintable(error));
            return 1;
        }
        readHere = std::min(readHere, double(timer.nsecsElapsed()) / 1e6);
    }
    print("read_hoops_stl_ms", readHere);
    // The same hoops as a binary PLY (indexed: what scanners and MeshLab write), read by the
    // project's own PLY parser (in this process, as the editor reads PLY).
    {
        interchange::ReadMeshOptions read;
        read.isolate = false;
        read.allowOpen = true;
        QString error;
        const auto hoops = interchange::readMesh(out + "hoops.stl", read, &error);
        if (!hoops || !writeBinaryPly(out + "hoops.ply", hoops->mesh)) {
            std::fprintf(stderr, "bench_interchange: cannot write hoops.ply %s\n",
                         qPrintable(error));
            return 1;
        }
        double readPly = 1e300;
        for (int run = 0; run < runs; ++run) {
            QElapsedTimer timer;
            timer.start();
            const auto back = interchange::readMesh(out + "hoops.ply", read, &error);
            if (!back || back->triangleCount != hoops->triangleCount) {
                std::fprintf(stderr, "bench_interchange: %s\n", qPrintable(error));
                return 1;
            }
            readPly = std::min(readPly, double(timer.nsecsElapsed()) / 1e6);
        }
        print("ply_hoops_mb", double(QFileInfo(out + "hoops.ply").size()) / 1e6);
        print("read_hoops_ply_ms", readPly);
        print("read_ply_vs_stl", readPly / readHere);
    }
    print("glb_ms", glb.wallMs);
    print("stl_ms", stl.wallMs);
    print("glb_vs_stl", glb.wallMs / stl.wallMs);
    return 0;
}
