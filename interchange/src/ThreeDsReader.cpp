// The project's 3DS parser (see ThreeDsReader.h).
#include "ThreeDsReader.h"

#include <cstring>
#include <vector>

namespace interchange::detail {

namespace {

constexpr std::uint16_t kMain = 0x4D4D;
constexpr std::uint16_t kEditor = 0x3D3D;
constexpr std::uint16_t kObject = 0x4000;
constexpr std::uint16_t kTriMesh = 0x4100;
constexpr std::uint16_t kVertices = 0x4110;
constexpr std::uint16_t kFaces = 0x4120;
constexpr std::uint16_t kTexture = 0x4140;
constexpr std::size_t kHeader = 6;

std::uint16_t u16(const char* p) {
    std::uint16_t v = 0;
    std::memcpy(&v, p, 2); // little-endian, as the format and this machine are
    return v;
}
std::uint32_t u32(const char* p) {
    std::uint32_t v = 0;
    std::memcpy(&v, p, 4);
    return v;
}
float f32(const char* p) {
    float v = 0.0f;
    std::memcpy(&v, p, 4);
    return v;
}

/// One chunk: its id and the bytes of its body, [begin, end) of the file.
struct Chunk {
    std::uint16_t id = 0;
    std::size_t begin = 0, end = 0;
};

class Parser {
public:
    Parser(const char* data, std::size_t size, std::uint64_t maxTriangles, QString* error)
        : data_(data), size_(size), maxTriangles_(maxTriangles), error_(error) {}

    std::optional<ThreeDsMesh> parse() {
        if (size_ < kHeader || u16(data_) != kMain)
            return fail(QStringLiteral("the file does not begin with a 3DS main chunk (0x4D4D): "
                                       "not a 3DS file"));
        Chunk main;
        if (!chunkAt(0, size_, main))
            return std::nullopt;
        for (std::size_t at = main.begin; at < main.end;) {
            Chunk c;
            if (!chunkAt(at, main.end, c))
                return std::nullopt;
            if (c.id == kEditor && !editor(c))
                return std::nullopt;
            at = c.end;
        }
        if (out_.indices.empty()) {
            fail(QStringLiteral("no triangles: the 3DS holds %1 named objects, none a mesh with "
                                "faces")
                     .arg(objects_));
            return std::nullopt;
        }
        if (!anyUv_)
            out_.uv.clear();
        return std::move(out_);
    }

private:
    /// The chunk at `at`, whose parent ends at `parentEnd`. False (with the error) where its
    /// header or length does not fit.
    bool chunkAt(std::size_t at, std::size_t parentEnd, Chunk& c) {
        if (parentEnd - at < kHeader)
            return failAt(at, QStringLiteral("%1 bytes are left in the parent chunk, fewer than a "
                                             "chunk header's 6")
                                  .arg(parentEnd - at));
        c.id = u16(data_ + at);
        const std::uint64_t length = u32(data_ + at + 2);
        if (length < kHeader || length > parentEnd - at)
            return failAt(at, QStringLiteral("chunk 0x%1 says it is %2 bytes long, but %3 are "
                                             "left in its parent: the file is cut short or "
                                             "damaged")
                                  .arg(c.id, 4, 16, QLatin1Char('0'))
                                  .arg(length)
                                  .arg(parentEnd - at));
        c.begin = at + kHeader;
        c.end = at + std::size_t(length);
        return true;
    }

    bool editor(const Chunk& editor) {
        for (std::size_t at = editor.begin; at < editor.end;) {
            Chunk c;
            if (!chunkAt(at, editor.end, c))
                return false;
            if (c.id == kObject && !object(c))
                return false;
            at = c.end;
        }
        return true;
    }

    bool object(const Chunk& object) {
        ++objects_;
        // The object's name: a NUL-terminated string of at most 64 bytes (3D Studio allows 10).
        const char* nul = static_cast<const char*>(
            std::memchr(data_ + object.begin, '\0', object.end - object.begin));
        if (!nul || nul - (data_ + object.begin) > 64)
            return failAt(object.begin, QStringLiteral("the object's name is not a string of at "
                                                       "most 64 bytes"));
        for (std::size_t at = std::size_t(nul - data_) + 1; at < object.end;) {
            Chunk c;
            if (!chunkAt(at, object.end, c))
                return false;
            if (c.id == kTriMesh && !mesh(c))
                return false;
            at = c.end;
        }
        return true;
    }

    bool mesh(const Chunk& mesh) {
        std::vector<float> points, uv;
        std::vector<std::uint32_t> faces;
        bool sawPoints = false, sawFaces = false;
        for (std::size_t at = mesh.begin; at < mesh.end;) {
            Chunk c;
            if (!chunkAt(at, mesh.end, c))
                return false;
            const std::size_t bytes = c.end - c.begin;
            if (c.id == kVertices || c.id == kFaces || c.id == kTexture) {
                if (bytes < 2)
                    return failAt(at, QStringLiteral("chunk 0x%1 has no count")
                                          .arg(c.id, 4, 16, QLatin1Char('0')));
                const std::size_t count = u16(data_ + c.begin);
                const std::size_t each = c.id == kVertices ? 12 : 8; // faces: 4 u16, uv: 2 floats
                if (2 + count * each > bytes)
                    return failAt(at, QStringLiteral("chunk 0x%1 announces %2 entries of %3 "
                                                     "bytes, but holds %4 bytes")
                                          .arg(c.id, 4, 16, QLatin1Char('0'))
                                          .arg(count)
                                          .arg(each)
                                          .arg(bytes - 2));
                const char* p = data_ + c.begin + 2;
                if (c.id == kVertices) {
                    if (sawPoints)
                        return failAt(at, QStringLiteral("a mesh with two vertex lists"));
                    sawPoints = true;
                    points.resize(3 * count);
                    for (std::size_t i = 0; i < 3 * count; ++i)
                        points[i] = f32(p + 4 * i);
                } else if (c.id == kTexture) {
                    uv.resize(2 * count);
                    for (std::size_t i = 0; i < 2 * count; ++i)
                        uv[i] = f32(p + 4 * i);
                } else { // faces: a, b, c, flags; the face list's own sub-chunks follow
                    if (sawFaces)
                        return failAt(at, QStringLiteral("a mesh with two face lists"));
                    sawFaces = true;
                    faces.resize(3 * count);
                    for (std::size_t f = 0; f < count; ++f)
                        for (int k = 0; k < 3; ++k)
                            faces[3 * f + std::size_t(k)] = u16(p + 8 * f + 2 * std::size_t(k));
                }
            }
            at = c.end;
        }
        const std::size_t vertexCount = points.size() / 3;
        for (std::size_t f = 0; f < faces.size(); ++f)
            if (faces[f] >= vertexCount)
                return failAt(mesh.begin, QStringLiteral("face %1 of object %2 names vertex %3, "
                                                         "but the mesh has %4")
                                              .arg(f / 3 + 1)
                                              .arg(objects_)
                                              .arg(faces[f])
                                              .arg(vertexCount));
        if (faces.empty())
            return true;
        triangles_ += faces.size() / 3;
        if (triangles_ > maxTriangles_)
            return failAt(mesh.begin,
                          QStringLiteral("more than the %1 triangles allowed").arg(maxTriangles_));
        const auto base = static_cast<std::uint32_t>(out_.positions.size() / 3);
        // Texture coordinates: the mesh's own where it has one per vertex, else (0, 0).
        const bool hasUv = uv.size() / 2 == vertexCount;
        anyUv_ = anyUv_ || hasUv;
        if (hasUv)
            out_.uv.insert(out_.uv.end(), uv.begin(), uv.end());
        else
            out_.uv.insert(out_.uv.end(), 2 * vertexCount, 0.0f);
        out_.positions.insert(out_.positions.end(), points.begin(), points.end());
        for (const std::uint32_t index : faces)
            out_.indices.push_back(base + index);
        ++out_.objects;
        return true;
    }

    std::nullopt_t fail(const QString& message) {
        if (error_)
            *error_ = message;
        return std::nullopt;
    }

    bool failAt(std::size_t offset, const QString& message) {
        fail(QStringLiteral("at byte %1: %2").arg(offset).arg(message));
        return false;
    }

    const char* data_;
    std::size_t size_;
    std::uint64_t maxTriangles_;
    QString* error_;
    ThreeDsMesh out_;
    std::size_t objects_ = 0;
    std::uint64_t triangles_ = 0;
    bool anyUv_ = false;
};

} // namespace

bool looksLike3ds(const char* data, std::size_t size) {
    return size >= kHeader && u16(data) == kMain && u32(data + 2) >= kHeader &&
           u32(data + 2) <= size;
}

std::optional<ThreeDsMesh> parse3ds(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                    QString* error) {
    return Parser(data, size, maxTriangles, error).parse();
}

} // namespace interchange::detail
