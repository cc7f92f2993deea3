// IsolatedRead: see IsolatedRead.h. Linux (fork, pipe, memfd_create, poll, waitpid).
#include "IsolatedRead.h"

#include <QByteArray>
#include <QDataStream>
#include <QElapsedTimer>
#include <QIODevice>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <malloc.h>
#include <new>
#include <poll.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace interchange::detail {

namespace {

constexpr quint32 kMagic = 0x53534d52; // "SSMR"
constexpr quint32 kVersion = 1;

template <typename T> void writeArray(QDataStream& out, const std::vector<T>& values) {
    out << quint64(values.size());
    out.writeRawData(reinterpret_cast<const char*>(values.data()),
                     static_cast<qint64>(values.size() * sizeof(T)));
}

/// A count that the rest of the bytes cannot hold (a child whose memory an importer garbled
/// before it wrote) is refused before anything is allocated for it.
template <typename T> bool readArray(QDataStream& in, std::vector<T>& values) {
    quint64 count = 0;
    in >> count;
    if (in.status() != QDataStream::Ok || !in.device() ||
        count > static_cast<quint64>(in.device()->bytesAvailable()) / sizeof(T))
        return false;
    values.resize(static_cast<std::size_t>(count));
    const auto bytes = static_cast<qint64>(count * sizeof(T));
    return in.readRawData(reinterpret_cast<char*>(values.data()), bytes) == bytes;
}

QByteArray encode(const std::optional<MeshReadResult>& result, const QString& error) {
    QByteArray bytes;
    if (result) { // one allocation: the arrays and a margin for the rest
        const sweep::TriangleMesh& m = result->mesh;
        bytes.reserve(static_cast<qsizetype>(
            sizeof(float) * (m.positions.size() + m.normals.size() + m.uv.size()) +
            sizeof(std::uint32_t) * m.indices.size() + 65536));
    }
    QDataStream out(&bytes, QIODevice::WriteOnly);
    out << kMagic << kVersion << bool(result);
    if (!result) {
        out << error;
        return bytes;
    }
    const MeshReadResult& r = *result;
    writeArray(out, r.mesh.positions);
    writeArray(out, r.mesh.normals);
    writeArray(out, r.mesh.uv);
    writeArray(out, r.mesh.indices);
    const MeshTopology& t = r.topology;
    out << quint64(r.triangleCount) << quint64(r.sourceMeshCount) << r.format << r.source
        << quint64(t.weldedVertexCount) << quint64(t.degenerateTriangles) << quint64(t.edgeCount)
        << quint64(t.openEdges) << quint64(t.nonManifoldEdges) << quint64(t.misorientedEdges)
        << r.closed << r.consistentlyOriented << r.flipped << r.volumeMm3 << r.warnings;
    return bytes;
}

/// nullopt with *error set from the child's message; or the result; false when garbled.
bool decode(const QByteArray& bytes, std::optional<MeshReadResult>& result, QString* error) {
    QDataStream in(bytes);
    quint32 magic = 0, version = 0;
    bool ok = false;
    in >> magic >> version >> ok;
    if (in.status() != QDataStream::Ok || magic != kMagic || version != kVersion)
        return false;
    if (!ok) {
        QString message;
        in >> message;
        if (in.status() != QDataStream::Ok)
            return false;
        if (error)
            *error = message;
        result.reset();
        return true;
    }
    MeshReadResult r;
    if (!readArray(in, r.mesh.positions) || !readArray(in, r.mesh.normals) ||
        !readArray(in, r.mesh.uv) || !readArray(in, r.mesh.indices))
        return false;
    quint64 triangles = 0, meshes = 0, welded = 0, degenerate = 0, edges = 0, open = 0,
            nonManifold = 0, misoriented = 0;
    in >> triangles >> meshes >> r.format >> r.source >> welded >> degenerate >> edges >> open >>
        nonManifold >> misoriented >> r.closed >> r.consistentlyOriented >> r.flipped >>
        r.volumeMm3 >> r.warnings;
    if (in.status() != QDataStream::Ok)
        return false;
    r.triangleCount = static_cast<std::size_t>(triangles);
    r.sourceMeshCount = static_cast<std::size_t>(meshes);
    r.topology.weldedVertexCount = static_cast<std::size_t>(welded);
    r.topology.degenerateTriangles = static_cast<std::size_t>(degenerate);
    r.topology.edgeCount = static_cast<std::size_t>(edges);
    r.topology.openEdges = static_cast<std::size_t>(open);
    r.topology.nonManifoldEdges = static_cast<std::size_t>(nonManifold);
    r.topology.misorientedEdges = static_cast<std::size_t>(misoriented);
    result = std::move(r);
    return true;
}

bool writeAll(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

/// The private writable memory this process has mapped (VmData, bytes); 0 when unknown. Under a
/// sanitizer that is terabytes of reserved shadow, hence a budget on top of it, not a total.
std::uint64_t mappedDataBytes() {
    const int fd = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    char text[4096];
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0)
        return 0;
    text[n] = '\0';
    const char* line = std::strstr(text, "VmData:");
    return line ? std::strtoull(line + 7, nullptr, 10) * 1024ull : 0;
}

QString gibibytes(std::uint64_t bytes) {
    return QStringLiteral("%1 GB").arg(double(bytes) / double(1ull << 30), 0, 'f', 1);
}

/// In the child: limit its memory, fault as asked (tests), read, write the result into the memory
/// file, end without running anything of the parent's (no atexit handlers, no static destructors,
/// no leak check). Its end closes the pipe, which tells the parent.
[[noreturn]] void runChild(int resultFd, const MeshReadFunction& read, const QString& what,
                           std::uint64_t budget) {
    // Default dispositions: a fault ends the child at once (not Qt Test's or a sanitizer's handler
    // in the copy of the parent), and no core file is left for every malformed file.
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE})
        std::signal(sig, SIG_DFL);
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    // Should the machine run out of memory anyway, the kernel's OOM killer takes this child first,
    // never the editor that holds the user's work.
    if (const int oom = ::open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC); oom >= 0) {
        (void)!::write(oom, "1000", 4);
        ::close(oom);
    }
    if (budget > 0) {
        const std::uint64_t limit = mappedDataBytes() + budget;
        const rlimit data{limit, limit};
        ::setrlimit(RLIMIT_DATA, &data);
    }
    if (std::getenv("STRINGSCULPT_READER_STDERR") == nullptr) { // importers' chatter goes nowhere
        const int devNull = ::open("/dev/null", O_WRONLY);
        if (devNull >= 0) {
            ::dup2(devNull, STDERR_FILENO);
            ::dup2(devNull, STDOUT_FILENO);
            ::close(devNull);
        }
    }
    if (const char* fault = std::getenv("STRINGSCULPT_TEST_READER_FAULT")) {
        if (std::strcmp(fault, "crash") == 0)
            std::raise(SIGSEGV);
        if (std::strcmp(fault, "abort") == 0)
            std::abort();
        if (std::strcmp(fault, "hang") == 0)
            for (;;)
                ::pause();
        if (std::strcmp(fault, "silent") == 0)
            ::_exit(3);
        if (std::strcmp(fault, "oom") == 0) { // an importer that allocates without end
            try {
                for (;;) {
                    constexpr std::size_t kBlock = 64u << 20;
                    if (::mmap(nullptr, kBlock, PROT_READ | PROT_WRITE,
                               MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0) == MAP_FAILED)
                        throw std::bad_alloc();
                }
            } catch (const std::bad_alloc&) {
                const QByteArray bytes = encode(
                    std::nullopt, QStringLiteral("%1: the importer ran out of memory: it needed "
                                                 "more than the reader's %2 for this file")
                                      .arg(what, gibibytes(budget)));
                ::_exit(writeAll(resultFd, bytes.constData(), std::size_t(bytes.size())) ? 0 : 4);
            }
        }
    }
    // Large blocks from fresh pages: the heap the child shares with the parent costs a copied
    // page at every first write (copy-on-write); fresh ones only a zeroed page. Measured on a
    // 9 MB result: the read in the child 260 -> 184 ms (in the parent 60 ms).
    ::mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    QByteArray bytes;
    try {
        QString error;
        const std::optional<MeshReadResult> result = read(&error);
        bytes = encode(result, error);
    } catch (const std::bad_alloc&) {
        bytes = encode(std::nullopt,
                       QStringLiteral("%1: the importer ran out of memory: it needed more than "
                                      "the reader's %2 for this file (a malformed file can make "
                                      "an importer allocate without end)")
                           .arg(what, gibibytes(budget)));
    } catch (...) {
        bytes = encode(std::nullopt,
                       QStringLiteral("%1: the reader failed with an exception").arg(what));
    }
    ::_exit(writeAll(resultFd, bytes.constData(), static_cast<std::size_t>(bytes.size())) ? 0 : 4);
}

QString signalName(int sig) {
    switch (sig) {
    case SIGSEGV:
        return QStringLiteral("SIGSEGV, a memory fault");
    case SIGABRT:
        return QStringLiteral("SIGABRT, it aborted");
    case SIGBUS:
        return QStringLiteral("SIGBUS");
    case SIGFPE:
        return QStringLiteral("SIGFPE");
    case SIGILL:
        return QStringLiteral("SIGILL");
    case SIGKILL:
        return QStringLiteral("SIGKILL, out of memory or killed");
    default:
        return QStringLiteral("signal %1").arg(sig);
    }
}

} // namespace

std::uint64_t defaultReaderMemoryBudget(std::uint64_t fileBytes) {
    const std::uint64_t wanted = std::max<std::uint64_t>(2ull << 30, 24 * fileBytes);
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0)
        return wanted;
    const std::uint64_t physical = std::uint64_t(pages) * std::uint64_t(pageSize);
    return std::min(wanted, physical / 4 * 3);
}

std::optional<MeshReadResult> readInChildProcess(const MeshReadFunction& read, const QString& what,
                                                 double timeLimitSeconds,
                                                 const std::function<bool()>& keepGoing,
                                                 QString* error, std::uint64_t memoryBudgetBytes) {
    auto fail = [&](const QString& message) -> std::optional<MeshReadResult> {
        if (error)
            *error = QStringLiteral("%1: %2").arg(what, message);
        return std::nullopt;
    };
    // The result goes into an anonymous memory file (written in one go, read after the child's
    // end: no hand-offs through a 64 KB pipe, each a wake-up that waits for a core on a busy
    // machine); the pipe only tells when the child has ended.
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return fail(QStringLiteral("cannot start the reader process (%1)")
                        .arg(QString::fromLocal8Bit(std::strerror(errno))));
    const int resultFd = ::memfd_create("stringsculpt-mesh-read", MFD_CLOEXEC);
    if (resultFd < 0) {
        const int saved = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        return fail(QStringLiteral("cannot start the reader process (%1)")
                        .arg(QString::fromLocal8Bit(std::strerror(saved))));
    }
    const pid_t child = ::fork();
    if (child < 0) {
        const int saved = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        ::close(resultFd);
        return fail(QStringLiteral("cannot start the reader process (%1)")
                        .arg(QString::fromLocal8Bit(std::strerror(saved))));
    }
    if (child == 0) {
        ::close(fds[0]);
        runChild(resultFd, read, what,
                 memoryBudgetBytes); // fds[1] stays open until the child's end
    }
    ::close(fds[1]);

    QElapsedTimer clock;
    clock.start();
    const qint64 limitMs = static_cast<qint64>(timeLimitSeconds * 1000.0);
    bool timedOut = false;
    bool cancelled = false;
    bool ended = false; // the pipe's end: the child has exited
    char buffer[256];
    for (;;) {
        const qint64 left = limitMs - clock.elapsed();
        if (left <= 0) {
            timedOut = true;
            break;
        }
        if (keepGoing && !keepGoing()) {
            cancelled = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(std::min<qint64>(left, 100)));
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready < 0)
            break;
        if (ready == 0)
            continue;
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            ended = n == 0; // the child has ended (it writes nothing here)
            break;
        }
    }
    ::close(fds[0]);
    if (!ended) // timed out, cancelled, or the pipe failed: never wait on a child that may hang
        ::kill(child, SIGKILL);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (timedOut || cancelled || WIFSIGNALED(status))
        ::close(resultFd);
    if (cancelled)
        return fail(QStringLiteral("reading was cancelled"));
    if (timedOut)
        return fail(QStringLiteral("reading took longer than %1 s and was stopped (a malformed "
                                   "file can make the importer run without end)")
                        .arg(timeLimitSeconds, 0, 'g', 3));
    if (WIFSIGNALED(status))
        return fail(QStringLiteral("the importer crashed on this file (%1): it is malformed, or "
                                   "uses something the importer mishandles")
                        .arg(signalName(WTERMSIG(status))));
    // The memory file mapped, not copied: decoding reads the arrays straight from it.
    void* mapped = MAP_FAILED;
    std::size_t mappedSize = 0;
    struct stat info {};
    if (::fstat(resultFd, &info) == 0 && info.st_size > 0) {
        mappedSize = static_cast<std::size_t>(info.st_size);
        mapped = ::mmap(nullptr, mappedSize, PROT_READ, MAP_PRIVATE, resultFd, 0);
    }
    ::close(resultFd);
    const QByteArray bytes = mapped == MAP_FAILED
                                 ? QByteArray()
                                 : QByteArray::fromRawData(static_cast<const char*>(mapped),
                                                           static_cast<qsizetype>(mappedSize));
    std::optional<MeshReadResult> result;
    QString childError;
    const bool decoded =
        WIFEXITED(status) && WEXITSTATUS(status) == 0 && decode(bytes, result, &childError);
    if (mapped != MAP_FAILED)
        ::munmap(mapped, mappedSize);
    if (!decoded)
        return fail(QStringLiteral("the importer stopped without a result (exit code %1): the "
                                   "file is malformed, or uses something the importer mishandles")
                        .arg(WIFEXITED(status) ? WEXITSTATUS(status) : -1));
    if (!result && error)
        *error = childError; // the reader's own message, already naming the file
    return result;
}

} // namespace interchange::detail
