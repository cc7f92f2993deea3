// MeshReader: the project's own parsers for the mesh formats it reads (OBJ, STL, PLY, OFF, 3DS,
// glTF, COLLADA, X3D: ObjReader.h … X3dReader.h), unit scale, up axis, normals where missing and
// the closedness check (see MeshReader.h); STEP and IGES through OpenCASCADE (StepReader.cpp);
// Assimp only for the formats off the list when ReadMeshOptions::anyFormat asks; then the same
// checks.
#include "interchange/MeshReader.h"

#include "ColladaReader.h"
#include "GltfReader.h"
#include "IsolatedRead.h"
#include "ObjReader.h"
#include "OffReader.h"
#include "PlyReader.h"
#include "StepReader.h"
#include "StlReader.h"
#include "ThreeDsReader.h"
#include "X3dReader.h"

#include <sweep/MeshSolid.h>

#include <sweep/MassProperties.h>

#include <assimp/BaseImporter.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace interchange {

namespace {

// Read with validation only; the faces are checked (checkFaces) before Triangulate and SortByPType
// run, because Assimp 5.2's Triangulate dereferences garbage on a face with no indices (a fuzz_mesh
// finding: a PLY whose header is broken in a comment reads with such faces and crashed the editor).
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure;
constexpr unsigned kPostFlags = aiProcess_Triangulate | aiProcess_SortByPType;

struct ReadFailure {
    QString message;
};

// Every face of every mesh has 1..(a sane number of) indices, each naming a vertex of its mesh.
void checkFaces(const aiScene& scene) {
    if (scene.mNumMeshes > 0 && !scene.mMeshes)
        throw ReadFailure{QStringLiteral("malformed mesh file: mesh list missing")};
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh* mesh = scene.mMeshes[m];
        if (!mesh)
            throw ReadFailure{QStringLiteral("malformed mesh file: mesh %1 missing").arg(m)};
        if (mesh->mNumFaces > 0 && !mesh->mFaces)
            throw ReadFailure{
                QStringLiteral("malformed mesh file: mesh %1 has no face list").arg(m)};
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices == 0 || !face.mIndices || face.mNumIndices > 1'000'000)
                throw ReadFailure{
                    QStringLiteral("malformed mesh file: face %1 of mesh %2 has %3 corners")
                        .arg(f)
                        .arg(m)
                        .arg(face.mNumIndices)};
            for (unsigned k = 0; k < face.mNumIndices; ++k)
                if (face.mIndices[k] >= mesh->mNumVertices)
                    throw ReadFailure{
                        QStringLiteral(
                            "malformed mesh file: face %1 of mesh %2 names vertex %3 of %4")
                            .arg(f)
                            .arg(m)
                            .arg(face.mIndices[k])
                            .arg(mesh->mNumVertices)};
        }
    }
}

// Checks the faces, then triangulates and sorts by primitive type. Throws ReadFailure.
/// Assimp's error of a failed read or post-processing as ours. Assimp catches an exception of its
/// importer and keeps only its what(): an allocation that failed reads "std::bad_alloc".
[[noreturn]] void throwImporterError(const Assimp::Importer& importer) {
    const QString message = QString::fromUtf8(importer.GetErrorString()).simplified();
    if (message == QLatin1String("std::bad_alloc"))
        throw std::bad_alloc();
    throw ReadFailure{QStringLiteral("cannot read mesh: %1").arg(message)};
}

const aiScene& postProcess(Assimp::Importer& importer, const aiScene* scene) {
    if (!scene)
        throwImporterError(importer);
    checkFaces(*scene);
    const aiScene* processed = importer.ApplyPostProcessing(kPostFlags);
    if (!processed)
        throwImporterError(importer);
    return *processed;
}

QString megabytes(std::uint64_t bytes) {
    return QString::number(bytes / (1024.0 * 1024.0), 'f', 1) + " MB";
}

/// The message of a read that ran out of memory (in a reader process: beyond its limit).
QString outOfMemory(const ReadMeshOptions& options) {
    if (options.memoryLimitBytes == 0)
        return QStringLiteral("ran out of memory reading the mesh (a malformed file can make an "
                              "importer allocate without end)");
    return QStringLiteral("the importer ran out of memory: it needed more than the reader's %1 GB "
                          "for this file (a malformed file can make an importer allocate without "
                          "end)")
        .arg(double(options.memoryLimitBytes) / double(1ull << 30), 0, 'f', 1);
}

QString oneLine(QString text) {
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return text.simplified();
}

/// A binary STL is 84 bytes of header and count, then 50 bytes per triangle: refuse counts the
/// file cannot hold before any importer reserves memory for them.
void checkBinaryStl(const char* data, std::size_t size, std::uint64_t fileSize) {
    if (size < 84)
        return;
    if (std::strncmp(data, "solid", 5) == 0) {
        // ASCII STL, unless the "solid" header is a lie of a binary exporter: trust the count when
        // it matches the size exactly.
        std::uint32_t count = 0;
        std::memcpy(&count, data + 80, 4);
        if (84ull + 50ull * count != fileSize)
            return;
    }
    std::uint32_t count = 0;
    std::memcpy(&count, data + 80, 4); // little-endian on every platform we build for
    const std::uint64_t needed = 84ull + 50ull * count;
    if (needed > fileSize)
        throw ReadFailure{
            QStringLiteral("binary STL claims %1 triangles (%2) but the file has only %3 bytes")
                .arg(count)
                .arg(megabytes(needed))
                .arg(fileSize)};
    if (count == 0)
        throw ReadFailure{QStringLiteral("binary STL holds no triangles")};
}

/// A binary glTF (starts with "glTF") whose header or chunks declare more bytes than the file has:
/// Assimp 5.2 allocates what the JSON chunk declares before it reads it (fuzz_mesh: a 198-byte
/// glb declaring a 2.6 GB JSON chunk ran the reader out of memory). Chunks are checked as far as
/// `size` (the head of the file) reaches.
void checkGlbChunks(const char* data, std::size_t size, std::uint64_t fileSize) {
    if (size < 12 || std::memcmp(data, "glTF", 4) != 0)
        return;
    std::uint32_t length = 0;
    std::memcpy(&length, data + 8, 4);
    if (length > fileSize)
        throw ReadFailure{QStringLiteral("glb header declares %1 bytes, the file has %2")
                              .arg(length)
                              .arg(fileSize)};
    std::uint64_t offset = 12;
    const std::uint64_t declared = std::min<std::uint64_t>(size, length);
    for (int chunk = 1; offset + 8 <= declared; ++chunk) {
        std::uint32_t chunkLength = 0;
        std::memcpy(&chunkLength, data + offset, 4);
        const std::uint64_t end = offset + 8 + std::uint64_t(chunkLength);
        if (end > fileSize)
            throw ReadFailure{
                QStringLiteral("glb chunk %1 declares %2 bytes, more than the file's %3 bytes hold")
                    .arg(chunk)
                    .arg(chunkLength)
                    .arg(fileSize)};
        offset = end + (4 - end % 4) % 4; // chunks start on 4-byte boundaries
    }
}

/// Numbers after a keyword on header lines, bounded: the file is distrusted.
std::uint64_t parseCount(const QByteArray& token, bool* ok) {
    if (token.isEmpty() || token.size() > 19) {
        *ok = false;
        return 0;
    }
    return token.toULongLong(ok);
}

/// PLY declares its vertex and face counts up front, and Assimp reserved memory for them before
/// reading any: a 200-byte file claiming a billion vertices cost gigabytes. Each count is checked
/// against the least bytes it needs and against the limits first. (OFF's counts are checked by
/// its own parser, OffReader.cpp.)
void checkDeclaredCounts(const char* data, std::size_t size, std::uint64_t fileSize,
                         const ReadMeshOptions& options) {
    const QByteArray head =
        QByteArray::fromRawData(data, static_cast<int>(std::min<std::size_t>(size, 65536)));
    const std::uint64_t maxVertices = 3 * options.maxTriangles;
    auto tooMany = [&](const char* format, const char* what, std::uint64_t count) {
        return ReadFailure{
            QStringLiteral("%1 header declares %2 %3, over the limit of %4")
                .arg(QLatin1String(format))
                .arg(count)
                .arg(QLatin1String(what))
                .arg(std::strcmp(what, "vertices") == 0 ? maxVertices : options.maxTriangles)};
    };
    if (head.startsWith("ply")) {
        // end_header must be a line of its own (Assimp 5.2's PLY reader loops without end when it
        // is followed by other text on its line: a fuzz_mesh finding).
        int end = -1;
        for (int at = head.indexOf("\nend_header"); at >= 0;
             at = head.indexOf("\nend_header", at + 1)) {
            const int after = at + 11;
            if (after >= head.size() || head[after] == '\n' ||
                (head[after] == '\r' && after + 1 < head.size() && head[after + 1] == '\n')) {
                end = at + 1;
                break;
            }
            throw ReadFailure{QStringLiteral("PLY header's end_header line has other text on it")};
        }
        if (end < 0)
            throw ReadFailure{
                QStringLiteral("PLY header has no end_header line in its first 64 KB")};
        bool binary = false;
        std::uint64_t needed = static_cast<std::uint64_t>(end) + 10;
        std::uint64_t count = 0, perElement = 0;
        QByteArray element;
        auto closeElement = [&] {
            needed += count * std::max<std::uint64_t>(perElement, 1);
            if (element == "vertex" && count > maxVertices)
                throw tooMany("PLY", "vertices", count);
            if (element == "face" && count > options.maxTriangles)
                throw tooMany("PLY", "faces", count);
            count = perElement = 0;
        };
        static const std::map<QByteArray, int> sizes = {
            {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
            {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
            {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
        int lineNumber = 0;
        for (const QByteArray& raw : head.left(end).split('\n')) {
            ++lineNumber;
            const QList<QByteArray> f = raw.simplified().split(' ');
            if (f.isEmpty() || f[0].isEmpty())
                continue;
            // Only the header's own keywords: Assimp 5.2's PLY reader loops without end on some
            // headers it cannot parse (a fuzz_mesh finding: a misspelt "property" line).
            if (lineNumber == 1 ? f[0] != "ply"
                                : f[0] != "format" && f[0] != "comment" && f[0] != "obj_info" &&
                                      f[0] != "element" && f[0] != "property")
                throw ReadFailure{
                    QStringLiteral("PLY header line %1 is not a PLY header line").arg(lineNumber)};
            if (f[0] == "property") {
                const bool list = f.size() > 1 && f[1] == "list";
                if (list ? f.size() != 5 || !sizes.count(f[2]) || !sizes.count(f[3])
                         : f.size() != 3 || !sizes.count(f[1]))
                    throw ReadFailure{QStringLiteral("PLY header line %1 is not a valid property")
                                          .arg(lineNumber)};
            }
            if (f[0] == "format" && f.size() > 1)
                binary = f[1].startsWith("binary");
            if (f[0] == "element" && f.size() > 2) {
                closeElement();
                element = f[1];
                bool ok = false;
                count = parseCount(f[2], &ok);
                if (!ok)
                    throw ReadFailure{QStringLiteral("PLY header has a bad element count")};
            }
            if (f[0] == "property" && f.size() > 2) {
                // Binary: the scalar's size, or a list's count field; ASCII: a digit and a blank.
                const bool list = f[1] == "list";
                const auto it = sizes.find(list ? f[2] : f[1]);
                perElement += binary ? (it != sizes.end() ? it->second : 1) : 2;
            }
        }
        closeElement();
        if (needed > fileSize)
            throw ReadFailure{QStringLiteral("PLY header declares more data (at least %1 bytes) "
                                             "than the file holds (%2 bytes)")
                                  .arg(needed)
                                  .arg(fileSize)};
    }
}

void computeNormals(const aiMesh& mesh, std::vector<Eigen::Vector3d>& normals) {
    normals.assign(mesh.mNumVertices, Eigen::Vector3d::Zero());
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3)
            continue;
        const aiVector3D& a = mesh.mVertices[face.mIndices[0]];
        const aiVector3D& b = mesh.mVertices[face.mIndices[1]];
        const aiVector3D& c = mesh.mVertices[face.mIndices[2]];
        const Eigen::Vector3d n = Eigen::Vector3d(b.x - a.x, b.y - a.y, b.z - a.z)
                                      .cross(Eigen::Vector3d(c.x - a.x, c.y - a.y, c.z - a.z));
        for (unsigned k = 0; k < 3; ++k)
            normals[face.mIndices[k]] += n; // area-weighted
    }
    for (Eigen::Vector3d& n : normals)
        n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
}

QString importerName(const Assimp::Importer& importer, const QString& extension) {
    if (extension.isEmpty())
        return {};
    const std::size_t index = importer.GetImporterIndex(extension.toLatin1().constData());
    if (index == static_cast<std::size_t>(-1))
        return extension.toUpper();
    const aiImporterDesc* desc = importer.GetImporterInfo(index);
    return desc && desc->mName ? QString::fromLatin1(desc->mName) : extension.toUpper();
}

/// Everything after Assimp has a scene: limits, merge, scale, topology.
void finishMesh(MeshReadResult& result, const ReadMeshOptions& options);

/// File unit -> mm (options.scale, else the unit given or the extension's default) and the turn
/// of a y-up file to z-up. Throws ReadFailure for a scale that is not positive.
struct Placement {
    double scale;
    Eigen::Matrix3d axes;
};
Placement placementFor(const ReadMeshOptions& options, const QString& extension) {
    const double scale = options.scale > 0.0
                             ? options.scale
                             : millimetresPer(options.units.value_or(defaultUnitFor(extension)));
    if (!std::isfinite(scale) || scale <= 0.0)
        throw ReadFailure{QStringLiteral("scale must be a positive number")};
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    if (options.up.value_or(defaultUpFor(extension)) == UpAxis::Y)
        axes << 1, 0, 0, 0, 0, -1, 0, 1, 0; // y-up -> z-up: (x, y, z) -> (x, -z, y)
    return {scale, axes};
}

/// A vertex of the file (its unit and axes) placed in mm and z-up; throws where it is not finite or
/// would not fit the mesh's floats (a glTF in metres near the float limit, times 1000: fuzz_gltf).
Eigen::Vector3d placed(const float* q, double scale, const Eigen::Matrix3d& axes) {
    const Eigen::Vector3d p = axes * (scale * Eigen::Vector3d(q[0], q[1], q[2]));
    if (!p.allFinite())
        throw ReadFailure{QStringLiteral("a vertex is not finite after the scale")};
    if (p.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max()))
        throw ReadFailure{QStringLiteral("a vertex is beyond the range of the mesh's numbers "
                                         "after the scale (over 3.4e38 mm)")};
    return p;
}

/// An OBJ or a PLY through the project's readers (ObjReader.h, PlyReader.h): its corners placed
/// in mm and z-up, a corner without a normal given its triangle's, then the checks every mesh
/// gets.
MeshReadResult readCorners(std::optional<detail::ObjCorners> corners, const QString& error,
                           const QString& format, const QString& extension,
                           const ReadMeshOptions& options) {
    if (!corners)
        throw ReadFailure{error};
    const auto [scale, axes] = placementFor(options, extension);
    MeshReadResult result;
    result.format = format;
    result.sourceMeshCount = corners->groups;
    sweep::TriangleMesh& out = result.mesh;
    const std::size_t count = corners->positions.size() / 3;
    out.positions.resize(3 * count);
    out.normals.resize(3 * count);
    out.uv = std::move(corners->uv);
    out.indices.resize(count);
    for (std::size_t t = 0; t + 2 < count; t += 3) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = placed(&corners->positions[3 * (t + k)], scale, axes);
        }
        Eigen::Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]);
        face = face.norm() > 0.0 ? face.normalized() : Eigen::Vector3d::UnitZ();
        for (int k = 0; k < 3; ++k) {
            const float* given = &corners->normals[3 * (t + k)];
            Eigen::Vector3d n = axes * Eigen::Vector3d(given[0], given[1], given[2]);
            n = (n.allFinite() && n.norm() > 0.0) ? n.normalized() : face;
            for (int c = 0; c < 3; ++c) {
                out.positions[3 * (t + k) + c] = static_cast<float>(p[k][c]);
                out.normals[3 * (t + k) + c] = static_cast<float>(n[c]);
            }
            out.indices[t + k] = static_cast<std::uint32_t>(t + k);
        }
    }
    finishMesh(result, options);
    return result;
}

MeshReadResult readObj(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    auto corners = detail::parseObj(data, size, options.maxTriangles, &error);
    return readCorners(std::move(corners), error, QStringLiteral("Wavefront OBJ"),
                       QStringLiteral("obj"), options);
}

MeshReadResult readStl(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    auto corners = detail::parseStl(data, size, options.maxTriangles, &error);
    return readCorners(std::move(corners), error, QStringLiteral("STL"), QStringLiteral("stl"),
                       options);
}

/// An indexed mesh of one of the project's readers (PLY, glTF) placed in mm and z-up into `out`:
/// positions checked by `placed`, the indices and texture coordinates taken over (0, 0 where the
/// file has none), normals the file's turned with the axes where it gives one (not zero, finite),
/// else computed from the faces around the vertex.
void placeIndexed(sweep::TriangleMesh& out, detail::IndexedMesh& in, double scale,
                  const Eigen::Matrix3d& axes) {
    const std::vector<float>& positions = in.positions;
    const std::vector<float>& normals = in.normals;
    const std::size_t count = positions.size() / 3;
    out.positions.resize(3 * count);
    for (std::size_t v = 0; v < count; ++v) {
        const Eigen::Vector3d p = placed(&positions[3 * v], scale, axes);
        for (int c = 0; c < 3; ++c)
            out.positions[3 * v + std::size_t(c)] = static_cast<float>(p[c]);
    }
    out.indices = std::move(in.indices);
    out.uv = in.uv.empty() ? std::vector<float>(2 * count, 0.0f) : std::move(in.uv);
    out.normals = sweep::vertexNormals(out);
    if (normals.size() != 3 * count)
        return;
    for (std::size_t v = 0; v < count; ++v) {
        const float* g = &normals[3 * v];
        const Eigen::Vector3d n = axes * Eigen::Vector3d(g[0], g[1], g[2]);
        if (n.allFinite() && n.norm() > 0.0)
            for (int c = 0; c < 3; ++c)
                out.normals[3 * v + std::size_t(c)] = static_cast<float>(n.normalized()[c]);
    }
}

/// What one of the project's indexed readers parsed (nullopt: *error says why), or throws its
/// error.
template <typename Mesh> Mesh parsedOrThrow(std::optional<Mesh> mesh, const QString& error) {
    if (!mesh)
        throw ReadFailure{error};
    return std::move(*mesh);
}

/// An indexed mesh of one of the project's readers (PLY, OFF, 3DS, glTF, COLLADA, X3D) as a
/// result: placed in mm and z-up (placeIndexed: normals the file's, turned with the axes, or
/// computed from the faces), then the checks every mesh gets.
MeshReadResult indexedResult(detail::IndexedMesh& mesh, const QString& format,
                             std::size_t sourceMeshes, const QStringList& warnings,
                             const Placement& placement, const ReadMeshOptions& options) {
    MeshReadResult result;
    result.format = format;
    result.sourceMeshCount = sourceMeshes;
    result.warnings << warnings;
    placeIndexed(result.mesh, mesh, placement.scale, placement.axes);
    finishMesh(result, options);
    return result;
}

/// A PLY through the project's reader (PlyReader.h), indexed as the file shares its vertices.
MeshReadResult readPly(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    detail::PlyMesh ply =
        parsedOrThrow(detail::parsePly(data, size, options.maxTriangles, &error), error);
    return indexedResult(ply, QStringLiteral("Stanford PLY"), 1, {},
                         placementFor(options, QStringLiteral("ply")), options);
}

/// A glTF 2.0 through the project's reader (GltfReader.h, over tinygltf): metres and y-up by the
/// spec, unless told otherwise. `folder`: where a .gltf's external buffers are (empty: from
/// memory, none).
MeshReadResult readGltf(const char* data, std::size_t size, const QString& folder,
                        const ReadMeshOptions& options) {
    QString error;
    detail::GltfMesh gltf = parsedOrThrow(
        detail::parseGltf(data, size, folder, options.maxTriangles, options.maxFileBytes, &error),
        error);
    const bool binary = detail::looksLikeGlb(data, size);
    return indexedResult(
        gltf, binary ? QStringLiteral("glTF 2.0 binary") : QStringLiteral("glTF 2.0"), gltf.meshes,
        gltf.warnings,
        placementFor(options, binary ? QStringLiteral("glb") : QStringLiteral("gltf")), options);
}

/// An OFF through the project's reader (OffReader.h): mm and z-up unless told otherwise.
MeshReadResult readOff(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    detail::IndexedMesh off =
        parsedOrThrow(detail::parseOff(data, size, options.maxTriangles, &error), error);
    return indexedResult(off, QStringLiteral("Object File Format (OFF)"), 1, {},
                         placementFor(options, QStringLiteral("off")), options);
}

/// A 3DS through the project's reader (ThreeDsReader.h): z-up as 3D Studio writes it, in mm
/// unless told otherwise.
MeshReadResult read3ds(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    detail::ThreeDsMesh mesh =
        parsedOrThrow(detail::parse3ds(data, size, options.maxTriangles, &error), error);
    return indexedResult(mesh, QStringLiteral("3D Studio (3DS)"), mesh.objects, {},
                         placementFor(options, QStringLiteral("3ds")), options);
}

/// The options with a file's own unit (mm per file unit) applied, when the caller gave no unit
/// and no scale.
ReadMeshOptions withFileUnit(const ReadMeshOptions& options, double millimetresPerUnit) {
    ReadMeshOptions o = options;
    if (!o.units && o.scale <= 0.0 && millimetresPerUnit > 0.0)
        o.scale = millimetresPerUnit;
    return o;
}

/// A COLLADA file through the project's reader (ColladaReader.h): its own unit (<unit meter>,
/// metres when it has none) and up axis (<up_axis>) unless told otherwise.
MeshReadResult readCollada(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    detail::ColladaMesh dae =
        parsedOrThrow(detail::parseCollada(data, size, options.maxTriangles, &error), error);
    const ReadMeshOptions o = withFileUnit(options, 1000.0 * dae.metresPerUnit);
    Placement placement = placementFor(o, QStringLiteral("dae"));
    if (!options.up) { // the file's own axis: Z_UP as it is, Y_UP turned, X_UP turned
        if (dae.upAxis == 'Z')
            placement.axes.setIdentity();
        else if (dae.upAxis == 'X') // right -y, up +x, in +z -> (x, y, z) -> (-y, -z, x)
            placement.axes << 0, -1, 0, 0, 0, -1, 1, 0, 0;
    }
    MeshReadResult result =
        indexedResult(dae, QStringLiteral("COLLADA"), dae.meshes, dae.warnings, placement, options);
    result.fileUnitMillimetres = o.scale != options.scale ? o.scale : 0.0;
    return result;
}

/// An X3D through the project's reader (X3dReader.h): metres and y-up by the spec, or the unit
/// its head states, unless told otherwise.
MeshReadResult readX3d(const char* data, std::size_t size, const ReadMeshOptions& options) {
    QString error;
    detail::X3dMesh x3d =
        parsedOrThrow(detail::parseX3d(data, size, options.maxTriangles, &error), error);
    const ReadMeshOptions o = withFileUnit(options, 1000.0 * x3d.metresPerUnit);
    MeshReadResult result = indexedResult(x3d, QStringLiteral("X3D"), x3d.shapes, x3d.warnings,
                                          placementFor(o, QStringLiteral("x3d")), options);
    result.fileUnitMillimetres = o.scale != options.scale ? o.scale : 0.0;
    return result;
}

/// The formats the project reads itself (in this process: no child needed), by extension or
/// hint: every format read unless ReadMeshOptions::anyFormat.
enum class OwnReader { None, Obj, Ply, Gltf, Stl, Off, ThreeDs, Collada, X3d };
OwnReader ownReaderNamed(const QString& extension) {
    if (extension == QLatin1String("obj"))
        return OwnReader::Obj;
    if (extension == QLatin1String("stl"))
        return OwnReader::Stl;
    if (extension == QLatin1String("ply"))
        return OwnReader::Ply;
    if (extension == QLatin1String("glb") || extension == QLatin1String("gltf"))
        return OwnReader::Gltf;
    if (extension == QLatin1String("off"))
        return OwnReader::Off;
    if (extension == QLatin1String("3ds"))
        return OwnReader::ThreeDs;
    if (extension == QLatin1String("dae"))
        return OwnReader::Collada;
    if (extension == QLatin1String("x3d"))
        return OwnReader::X3d;
    return OwnReader::None;
}

/// A read by one of the project's own readers.
MeshReadResult readOwn(OwnReader own, const char* data, std::size_t size, const QString& folder,
                       const ReadMeshOptions& options) {
    switch (own) {
    case OwnReader::Obj:
        return readObj(data, size, options);
    case OwnReader::Ply:
        return readPly(data, size, options);
    case OwnReader::Gltf:
        return readGltf(data, size, folder, options);
    case OwnReader::Stl:
        return readStl(data, size, options);
    case OwnReader::Off:
        return readOff(data, size, options);
    case OwnReader::ThreeDs:
        return read3ds(data, size, options);
    case OwnReader::Collada:
        return readCollada(data, size, options);
    case OwnReader::X3d:
        return readX3d(data, size, options);
    case OwnReader::None:
        break;
    }
    throw ReadFailure{QStringLiteral("no reader for this format")};
}

/// The same, or sniffed from the first bytes when there is neither extension nor hint.
OwnReader ownReaderFor(const QString& extension, const char* head, std::size_t size) {
    if (!extension.isEmpty())
        return ownReaderNamed(extension);
    if (detail::looksLikePly(head, size))
        return OwnReader::Ply;
    if (detail::looksLikeGlb(head, size))
        return OwnReader::Gltf;
    if (detail::looksLikeBinaryStl(head, size))
        return OwnReader::Stl;
    if (detail::looksLikeObj(head, size))
        return OwnReader::Obj;
    if (detail::looksLikeOff(head, size))
        return OwnReader::Off;
    if (detail::looksLike3ds(head, size))
        return OwnReader::ThreeDs;
    if (detail::looksLikeCollada(head, size))
        return OwnReader::Collada;
    if (detail::looksLikeX3d(head, size))
        return OwnReader::X3d;
    return OwnReader::None;
}

MeshReadResult finish(const aiScene& scene, const ReadMeshOptions& options,
                      const QString& extension) {
    MeshReadResult result;
    std::uint64_t triangles = 0;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh* mesh = scene.mMeshes[m];
        if (!mesh || !(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                throw ReadFailure{
                    QStringLiteral(
                        "vertex %1 of mesh %2 has a coordinate that is not a finite number")
                        .arg(v + 1)
                        .arg(m + 1)};
        }
    }

    const auto [scale, axes] = placementFor(options, extension);

    // Walk the node tree (iteratively, depth-limited), instancing each mesh with its world
    // transform.
    struct Item {
        const aiNode* node;
        aiMatrix4x4 transform;
        int depth;
    };
    std::vector<Item> stack;
    if (scene.mRootNode)
        stack.push_back({scene.mRootNode, scene.mRootNode->mTransformation, 0});
    sweep::TriangleMesh& out = result.mesh;
    std::vector<Eigen::Vector3d> generated;
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (item.depth > 256)
            throw ReadFailure{QStringLiteral("node tree deeper than 256 levels")};
        const aiMatrix4x4& t = item.transform;
        Eigen::Matrix4d world;
        world << t.a1, t.a2, t.a3, t.a4, t.b1, t.b2, t.b3, t.b4, t.c1, t.c2, t.c3, t.c4, t.d1, t.d2,
            t.d3, t.d4;
        const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
        const Eigen::Vector3d offset = world.topRightCorner<3, 1>();
        Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
        if (!normalMatrix.allFinite())
            normalMatrix = Eigen::Matrix3d::Identity();
        const bool mirrored = linear.determinant() < 0.0;
        for (unsigned k = 0; k < item.node->mNumMeshes; ++k) {
            const unsigned index = item.node->mMeshes[k];
            if (index >= scene.mNumMeshes)
                continue;
            const aiMesh* mesh = scene.mMeshes[index];
            if (!mesh || !(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) ||
                mesh->mNumFaces == 0)
                continue;
            triangles += mesh->mNumFaces;
            if (triangles > options.maxTriangles)
                throw ReadFailure{
                    QStringLiteral("mesh has more than %1 triangles").arg(options.maxTriangles)};
            ++result.sourceMeshCount;
            const auto base = static_cast<std::uint32_t>(out.vertexCount());
            if (!mesh->mNormals)
                computeNormals(*mesh, generated);
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                const aiVector3D& p = mesh->mVertices[v];
                const Eigen::Vector3d q =
                    axes * (scale * (linear * Eigen::Vector3d(p.x, p.y, p.z) + offset));
                if (!q.allFinite())
                    throw ReadFailure{QStringLiteral(
                        "a vertex is not finite after the node transforms and scale")};
                Eigen::Vector3d n = mesh->mNormals
                                        ? Eigen::Vector3d(mesh->mNormals[v].x, mesh->mNormals[v].y,
                                                          mesh->mNormals[v].z)
                                        : generated[v];
                n = axes * (normalMatrix * n);
                n = (n.allFinite() && n.norm() > 0.0) ? n.normalized() : Eigen::Vector3d::UnitZ();
                for (int c = 0; c < 3; ++c) {
                    out.positions.push_back(static_cast<float>(q[c]));
                    out.normals.push_back(static_cast<float>(n[c]));
                }
                const bool hasUv = mesh->mTextureCoords[0] != nullptr;
                out.uv.push_back(hasUv ? mesh->mTextureCoords[0][v].x : 0.0f);
                out.uv.push_back(hasUv ? mesh->mTextureCoords[0][v].y : 0.0f);
            }
            for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
                const aiFace& face = mesh->mFaces[f];
                if (face.mNumIndices != 3)
                    continue; // SortByPType leaves only triangles here
                for (unsigned c = 0; c < 3; ++c) {
                    const unsigned corner = mirrored ? 2 - c : c; // keep outward orientation
                    if (face.mIndices[corner] >= mesh->mNumVertices)
                        throw ReadFailure{QStringLiteral("face index out of range")};
                    out.indices.push_back(base + face.mIndices[corner]);
                }
            }
        }
        for (unsigned c = 0; c < item.node->mNumChildren; ++c)
            if (const aiNode* child = item.node->mChildren[c])
                stack.push_back({child, item.transform * child->mTransformation, item.depth + 1});
    }
    finishMesh(result, options);
    return result;
}

/// The checks every mesh gets once its triangles are in mm and z-up: vertices joined, the size
/// warning, topology, closedness (refused unless allowOpen), orientation and volume.
void finishMesh(MeshReadResult& result, const ReadMeshOptions& options) {
    sweep::TriangleMesh& out = result.mesh;
    result.triangleCount = out.triangleCount();
    if (result.triangleCount == 0)
        throw ReadFailure{QStringLiteral("file holds no triangles")};
    // One vertex per face corner (Assimp's OBJ reader, STL) would triple a mesh and meet the
    // mesh-part vertex limit long before its triangle limit.
    const VertexJoin join = joinIdenticalVertices(out, sweep::kMaxMeshVertices);
    if (join.attributesDropped)
        result.warnings
            << QStringLiteral(
                   "more vertices with their own normals than a mesh part holds (%1): joined by "
                   "position into %2, without the file's normals")
                   .arg(sweep::kMaxMeshVertices)
                   .arg(join.after);

    if (const QString size = sizeWarning(out); !size.isEmpty())
        result.warnings << size;

    result.topology = checkTopology(out, options.weldTolerance);
    result.closed = result.topology.closed();
    result.consistentlyOriented = result.topology.consistentlyOriented();
    if (!options.allowOpen) {
        const QString problem = solidProblem(result);
        if (!problem.isEmpty())
            throw ReadFailure{problem};
    }
    if (result.closed && result.consistentlyOriented) {
        double volume = sweep::computeMassProperties(out, 1.0).volume;
        if (volume < 0.0) {
            for (std::size_t t = 0; t < out.triangleCount(); ++t)
                std::swap(out.indices[3 * t + 1], out.indices[3 * t + 2]);
            for (float& n : out.normals)
                n = -n;
            result.flipped = true;
            result.warnings << QStringLiteral("mesh was inside out: triangles reversed");
            volume = -volume;
        }
        result.volumeMm3 = volume;
    }
}

/// STEP and IGES: OpenCASCADE reads the file in its own unit into mm and tessellates it; then the
/// up axis (default z, as CAD) and the same checks as every mesh.
MeshReadResult readCad(const QString& path, const QString& extension,
                       const ReadMeshOptions& options) {
    QString error;
    std::optional<detail::CadMesh> cad = detail::readCadFile(
        path, extension, options.chordToleranceMm, options.maxTriangles, &error);
    if (!cad)
        throw ReadFailure{error};
    MeshReadResult result;
    result.mesh = std::move(cad->mesh);
    result.sourceMeshCount = std::max<std::size_t>(1, cad->solids);
    result.format = cad->format;
    result.warnings = cad->warnings;
    if (options.units || options.scale > 0.0)
        result.warnings << QStringLiteral(
                               "%1 files carry their unit: read in millimetres, the unit "
                               "given was ignored")
                               .arg(extension.toUpper());
    for (float x : result.mesh.positions)
        if (!std::isfinite(x))
            throw ReadFailure{QStringLiteral("a vertex is not a finite number")};
    if (options.up.value_or(defaultUpFor(extension)) == UpAxis::Y) {
        sweep::TriangleMesh& m = result.mesh;
        for (std::vector<float>* v : {&m.positions, &m.normals})
            for (std::size_t i = 0; i + 2 < v->size(); i += 3) {
                const float y = (*v)[i + 1], z = (*v)[i + 2];
                (*v)[i + 1] = -z; // y-up -> z-up: (x, y, z) -> (x, -z, y)
                (*v)[i + 2] = y;
            }
    }
    finishMesh(result, options);
    return result;
}

/// The formats read unless ReadMeshOptions::anyFormat: the ones the project tests. The rest of
/// Assimp's ~50 importers (game and legacy formats) stay out of reach of untrusted files.
const std::set<std::string>& readableExtensions() {
    static const std::set<std::string> extensions = {"obj",  "stl", "ply", "off", "3ds",
                                                     "gltf", "glb", "dae", "x3d"};
    return extensions;
}

/// An IO system that opens nothing: reading from memory never touches the file system.
class NoFiles : public Assimp::IOSystem {
public:
    bool Exists(const char*) const override { return false; }
    char getOsSeparator() const override { return '/'; }
    Assimp::IOStream* Open(const char*, const char*) override { return nullptr; }
    void Close(Assimp::IOStream* stream) override { delete stream; }
};

void configure(Assimp::Importer& importer, const ReadMeshOptions& options) {
    // Unregistered importers are not deleted by the Importer: delete them here. Assimp's OBJ, PLY,
    // glTF and STL importers go in every case: those formats are read by ObjReader.h,
    // PlyReader.h, GltfReader.h and StlReader.h (which say why).
    for (std::size_t i = importer.GetImporterCount(); i-- > 0;) {
        Assimp::BaseImporter* loader = importer.GetImporter(i);
        const aiImporterDesc* desc = importer.GetImporterInfo(i);
        bool keep = options.anyFormat;
        bool ownFormat = false; // read by the project's own parser
        if (desc && desc->mFileExtensions) {
            const QList<QByteArray> exts = QByteArray(desc->mFileExtensions).split(' ');
            for (const QByteArray& ext : exts) {
                const std::string name = ext.trimmed().toLower().toStdString();
                keep = keep || readableExtensions().count(name) > 0;
                ownFormat =
                    ownFormat || ownReaderNamed(QString::fromStdString(name)) != OwnReader::None;
            }
        }
        if ((!keep || ownFormat) && loader && importer.UnregisterLoader(loader) == aiReturn_SUCCESS)
            delete loader;
    }
    // Points and lines are not surfaces: SortByPType drops them.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
}

/// The importer readMeshFromMemory uses: one per thread and format set (options.anyFormat), made
/// and configured once — Assimp's constructor builds every importer and post-processing step it
/// has, which cost more than reading a small file (the fuzz target, previews). Reads from memory
/// never open a file (NoFiles), so nothing of one read reaches the next but the configuration.
Assimp::Importer& memoryImporter(const ReadMeshOptions& options) {
    thread_local std::unique_ptr<Assimp::Importer> importers[2];
    std::unique_ptr<Assimp::Importer>& importer = importers[options.anyFormat ? 1 : 0];
    if (!importer) {
        importer = std::make_unique<Assimp::Importer>();
        importer->SetIOHandler(new NoFiles); // the importer owns it
        configure(*importer, options);
    }
    return *importer;
}

/// Frees the reused importer's scene when a read ends (returned, failed or thrown).
struct SceneFreer {
    Assimp::Importer& importer;
    ~SceneFreer() { importer.FreeScene(); }
};

void checkFormat(const QString& extension, const ReadMeshOptions& options) {
    if (options.anyFormat || extension.isEmpty())
        return; // no extension: the kept importers sniff the content
    if (!readableExtensions().count(extension.toStdString()))
        throw ReadFailure{QStringLiteral("'.%1' is not a mesh format read here (obj, stl, ply, "
                                         "off, 3ds, gltf, glb, dae, x3d)")
                              .arg(extension)};
}

/// Past the project's own readers, only ReadMeshOptions::anyFormat goes on to Assimp: content that
/// none of them recognises (a file without an extension) is refused here.
void checkAssimpAllowed(const ReadMeshOptions& options) {
    if (!options.anyFormat)
        throw ReadFailure{QStringLiteral("the content is none of the mesh formats read here (obj, "
                                         "stl, ply, off, 3ds, gltf, glb, dae, x3d): give the file "
                                         "the extension of its format")};
}

/// Whether a file is read in a child process when ReadMeshOptions::isolate asks: STEP and IGES
/// (OpenCASCADE, which crashes on some malformed files) and Assimp's formats off the list. The
/// project's own parsers read in this process.
bool readsInChild(const QString& extension, const ReadMeshOptions& options) {
    return detail::isCadExtension(extension) ||
           (options.anyFormat && ownReaderNamed(extension) == OwnReader::None);
}

/// The OBJ's `mtllib` files that are not beside it; `bytes` is the file (already read).
QStringList missingMaterialLibraries(const QString& path, const QByteArray& bytes) {
    QStringList warnings;
    const QDir folder = QFileInfo(path).absoluteDir();
    // mtllib lines sit near the top of an OBJ; look at the first 4 MB only.
    const QByteArray head = QByteArray::fromRawData(
        bytes.constData(), std::min<qsizetype>(bytes.size(), 4 * 1024 * 1024));
    for (const QByteArray& raw : head.split('\n')) {
        const QByteArray line = raw.trimmed();
        if (!line.startsWith("mtllib"))
            continue;
        const QString name = QString::fromUtf8(line.mid(6)).trimmed();
        if (!name.isEmpty() && !QFileInfo::exists(folder.filePath(name)))
            warnings << QStringLiteral("material library '%1' not found: default material used")
                            .arg(name);
    }
    return warnings;
}

} // namespace

std::optional<LengthUnit> lengthUnitFromName(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("mm"))
        return LengthUnit::Millimetre;
    if (n == QLatin1String("cm"))
        return LengthUnit::Centimetre;
    if (n == QLatin1String("m"))
        return LengthUnit::Metre;
    if (n == QLatin1String("in") || n == QLatin1String("inch"))
        return LengthUnit::Inch;
    return std::nullopt;
}

QString solidProblem(const MeshReadResult& result) {
    if (!result.closed) {
        QString message =
            QStringLiteral("mesh is not closed: %1 open edges").arg(result.topology.openEdges);
        if (result.topology.nonManifoldEdges > 0)
            message += QStringLiteral(", %1 edges shared by more than two triangles")
                           .arg(result.topology.nonManifoldEdges);
        return message;
    }
    if (!result.consistentlyOriented)
        return QStringLiteral("mesh is not consistently oriented: %1 edges run the same way in "
                              "both their triangles")
            .arg(result.topology.misorientedEdges);
    return {};
}

void scaleMeshRead(MeshReadResult& result, double factor) {
    if (!std::isfinite(factor) || factor <= 0.0 || factor == 1.0)
        return;
    if (const QString before = sizeWarning(result.mesh); !before.isEmpty())
        result.warnings.removeAll(before);
    for (float& p : result.mesh.positions)
        p = static_cast<float>(p * factor);
    result.volumeMm3 *= factor * factor * factor;
    if (const QString after = sizeWarning(result.mesh); !after.isEmpty())
        result.warnings << after;
}

QString sizeWarning(const sweep::TriangleMesh& mesh) {
    if (mesh.vertexCount() == 0)
        return {};
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        box.extend(Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                   mesh.positions[3 * v + 2]));
    const double across = box.sizes().maxCoeff();
    if (across >= 1.0 && across <= 100'000.0)
        return {};
    return QStringLiteral("the part is %1 mm across, %2: is the file's unit right? (give it with "
                          "--units mm|cm|m|in)")
        .arg(QString::number(across, 'g', 4), across < 1.0 ? QStringLiteral("smaller than 1 mm")
                                                           : QStringLiteral("larger than 100 m"));
}

bool isCadFormat(const QString& extension) {
    return detail::isCadExtension(extension.toLower());
}

LengthUnit defaultUnitFor(const QString& extension) {
    // COLLADA says its own unit (<unit meter>, metres when it does not): read so unless told.
    static const QStringList metres = {"glb", "gltf", "x3d", "x3db", "x3dv", "dae"};
    return metres.contains(extension.toLower()) ? LengthUnit::Metre : LengthUnit::Millimetre;
}

bool formatMayStateUnit(const QString& extension) {
    const QString e = extension.toLower();
    return e == QLatin1String("dae") || e == QLatin1String("x3d");
}

bool formatMayStateUpAxis(const QString& extension) {
    return extension.toLower() == QLatin1String("dae");
}

UpAxis defaultUpFor(const QString& extension) {
    // COLLADA says its own axis (<up_axis>, Y_UP when it does not): read so unless told otherwise.
    static const QStringList yUp = {"obj", "glb", "gltf", "x3d", "x3db", "x3dv", "dae", "zae"};
    return yUp.contains(extension.toLower()) ? UpAxis::Y : UpAxis::Z;
}

double millimetresPer(LengthUnit unit) {
    switch (unit) {
    case LengthUnit::Millimetre:
        return 1.0;
    case LengthUnit::Centimetre:
        return 10.0;
    case LengthUnit::Metre:
        return 1000.0;
    case LengthUnit::Inch:
        return 25.4;
    }
    return 1.0;
}

std::optional<MeshReadResult> readMeshFromMemory(const char* data, std::size_t size,
                                                 const char* formatHint,
                                                 const ReadMeshOptions& options, QString* error) {
    const QString hint = formatHint ? QString::fromLatin1(formatHint).toLower() : QString();
    try {
        if (!data || size == 0)
            throw ReadFailure{QStringLiteral("file is empty")};
        if (detail::isCadExtension(hint))
            throw ReadFailure{QStringLiteral("STEP and IGES files are read from a file, not from "
                                             "memory")};
        if (size > options.maxFileBytes)
            throw ReadFailure{QStringLiteral("file is %1, over the %2 limit")
                                  .arg(megabytes(size), megabytes(options.maxFileBytes))};
        if (hint == QLatin1String("stl"))
            checkBinaryStl(data, size, size);
        checkGlbChunks(data, size, size);
        checkDeclaredCounts(data, size, size, options);
        checkFormat(hint, options);
        if (const OwnReader own = ownReaderFor(hint, data, size); own != OwnReader::None) {
            MeshReadResult result = readOwn(own, data, size, QString(), options);
            result.source = QStringLiteral("memory");
            return result;
        }
        checkAssimpAllowed(options);
        Assimp::Importer& importer = memoryImporter(options);
        const SceneFreer freeScene{importer}; // the importer is reused: drop its scene after
        const QByteArray hintBytes = hint.toLatin1();
        const aiScene& scene = postProcess(
            importer, importer.ReadFileFromMemory(data, size, kReadFlags, hintBytes.constData()));
        MeshReadResult result = finish(scene, options, hint);
        result.format = importerName(importer, hint);
        result.source = QStringLiteral("memory");
        return result;
    } catch (const ReadFailure& failure) {
        if (error)
            *error = failure.message;
    } catch (const std::bad_alloc&) {
        if (error)
            *error = outOfMemory(options);
    } catch (const std::exception& e) {
        if (error)
            *error = QStringLiteral("cannot read mesh: %1")
                         .arg(oneLine(QString::fromLocal8Bit(e.what())));
    }
    return std::nullopt;
}

std::optional<MeshReadResult> readMesh(const QString& path, const ReadMeshOptions& options,
                                       QString* error) {
    auto fail = [&](const QString& message) -> std::optional<MeshReadResult> {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, message);
        return std::nullopt;
    };
    const QFileInfo info(path);
    if (!info.exists())
        return fail(QStringLiteral("no such file"));
    if (info.isDir())
        return fail(QStringLiteral("is a folder, not a mesh file"));
    const auto size = static_cast<std::uint64_t>(info.size());
    if (size == 0)
        return fail(QStringLiteral("file is empty"));
    if (size > options.maxFileBytes)
        return fail(QStringLiteral("file is %1, over the %2 limit")
                        .arg(megabytes(size), megabytes(options.maxFileBytes)));
    const QString extension = info.suffix().toLower();
    // Every mesh format of the list is read by the project's own parsers, in this process; STEP
    // and IGES (OpenCASCADE), files without an extension and, when asked, Assimp's other formats
    // in a child.
    if (options.isolate && readsInChild(extension, options)) {
        ReadMeshOptions inChild = options;
        inChild.isolate = false;
        inChild.keepReading = nullptr; // the parent's callback: not in the child
        inChild.memoryLimitBytes = options.memoryLimitBytes > 0
                                       ? options.memoryLimitBytes
                                       : detail::defaultReaderMemoryBudget(size);
        return detail::readInChildProcess(
            [&](QString* childError) { return readMesh(path, inChild, childError); }, path,
            options.timeLimitSeconds, options.keepReading, error, inChild.memoryLimitBytes);
    }
    try {
        if (detail::isCadExtension(extension)) {
            MeshReadResult result = readCad(info.absoluteFilePath(), extension, options);
            result.source = path;
            return result;
        }
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return fail(file.errorString());
        const QByteArray head = file.read(65536);
        if (extension == QLatin1String("stl"))
            checkBinaryStl(head.constData(), static_cast<std::size_t>(head.size()), size);
        checkGlbChunks(head.constData(), static_cast<std::size_t>(head.size()), size);
        checkDeclaredCounts(head.constData(), static_cast<std::size_t>(head.size()), size, options);
        checkFormat(extension, options);
        if (const OwnReader own =
                ownReaderFor(extension, head.constData(), static_cast<std::size_t>(head.size()));
            own != OwnReader::None) {
            const QByteArray bytes = head + file.readAll();
            if (file.error() != QFileDevice::NoError)
                return fail(file.errorString());
            const auto n = static_cast<std::size_t>(bytes.size());
            MeshReadResult result =
                readOwn(own, bytes.constData(), n, info.absolutePath(), options);
            result.source = path;
            if (own == OwnReader::Obj)
                result.warnings << missingMaterialLibraries(path, bytes);
            return result;
        }
        file.close();
        checkAssimpAllowed(options);
        Assimp::Importer importer;
        configure(importer, options);
        const aiScene& scene = postProcess(
            importer, importer.ReadFile(QFile::encodeName(info.absoluteFilePath()).toStdString(),
                                        kReadFlags));
        MeshReadResult result = finish(scene, options, extension);
        result.format = importerName(importer, extension);
        result.source = path;
        return result;
    } catch (const ReadFailure& failure) {
        return fail(failure.message);
    } catch (const std::bad_alloc&) {
        return fail(outOfMemory(options));
    } catch (const std::exception& e) {
        return fail(
            QStringLiteral("cannot read mesh: %1").arg(oneLine(QString::fromLocal8Bit(e.what()))));
    }
}

} // namespace interchange
