// The project's STL parser (see StlReader.h).
#include "StlReader.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

namespace interchange::detail {

namespace {

constexpr std::size_t kHeader = 84;   // 80 bytes of header, then the triangle count
constexpr std::size_t kTriangle = 50; // normal, three vertices (12 floats), attribute count

std::uint32_t triangleCount(const char* data) {
    std::uint32_t count = 0;
    std::memcpy(&count, data + 80, 4); // little-endian, as the format and this machine are
    return count;
}

float floatAt(const char* p) {
    float f = 0.0f;
    std::memcpy(&f, p, 4);
    return f;
}

bool fail(QString* error, const QString& message) {
    if (error)
        *error = message;
    return false;
}

void appendCorner(ObjCorners& out, const float position[3], const float normal[3]) {
    out.positions.insert(out.positions.end(), position, position + 3);
    out.normals.insert(out.normals.end(), normal, normal + 3);
    out.uv.insert(out.uv.end(), {0.0f, 0.0f});
}

std::optional<ObjCorners> parseBinary(const char* data, std::size_t size,
                                      std::uint64_t maxTriangles, QString* error) {
    if (size < kHeader) {
        fail(error, QStringLiteral("the file is %1 bytes, shorter than a binary STL's 84-byte "
                                   "header, and is not an ASCII STL (no \"solid\" at its start)")
                        .arg(size));
        return std::nullopt;
    }
    const std::uint64_t count = triangleCount(data);
    if (count == 0) {
        fail(error, QStringLiteral("the binary STL holds no triangles"));
        return std::nullopt;
    }
    const std::uint64_t needed = kHeader + kTriangle * count;
    if (needed > size) {
        fail(error, QStringLiteral("the binary STL's header announces %1 triangles (%2 bytes), "
                                   "the file holds %3 bytes: it is cut short or not an STL")
                        .arg(count)
                        .arg(needed)
                        .arg(size));
        return std::nullopt;
    }
    if (count > maxTriangles) {
        fail(error, QStringLiteral("the file holds %1 triangles, more than the %2 allowed")
                        .arg(count)
                        .arg(maxTriangles));
        return std::nullopt;
    }
    ObjCorners out;
    out.groups = 1;
    out.positions.reserve(9 * count);
    out.normals.reserve(9 * count);
    out.uv.reserve(6 * count);
    for (std::uint64_t t = 0; t < count; ++t) {
        const char* p = data + kHeader + kTriangle * t;
        float normal[3], corner[3];
        for (int c = 0; c < 3; ++c)
            normal[c] = floatAt(p + 4 * c);
        for (int k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c)
                corner[c] = floatAt(p + 12 + 12 * k + 4 * c);
            appendCorner(out, corner, normal);
        }
    }
    return out;
}

/// The ASCII form, a line at a time: each line holds one statement.
class AsciiParser {
public:
    AsciiParser(const char* data, std::size_t size, std::uint64_t maxTriangles, QString* error)
        : data_(data), size_(size), maxTriangles_(maxTriangles), error_(error) {}

    std::optional<ObjCorners> parse() {
        ObjCorners out;
        bool inSolid = false, inFacet = false, inLoop = false;
        float normal[3] = {0, 0, 0};
        std::vector<float> loop; // the facet's vertices, 3 floats each
        std::uint64_t triangles = 0;
        while (nextLine()) {
            std::string_view word = token();
            if (word.empty())
                continue;
            if (is(word, "solid")) {
                if (inSolid)
                    return failHere(QStringLiteral("\"solid\" inside a solid (no \"endsolid\" "
                                                   "before it)"));
                inSolid = true;
                ++out.groups;
            } else if (is(word, "endsolid")) {
                if (!inSolid || inFacet)
                    return failHere(QStringLiteral("\"endsolid\" without its solid, or inside a "
                                                   "facet"));
                inSolid = false;
            } else if (is(word, "facet")) {
                if (!inSolid || inFacet)
                    return failHere(QStringLiteral("\"facet\" outside a solid, or inside a facet"));
                inFacet = true;
                loop.clear();
                if (!is(token(), "normal") || !numbers(normal, 3))
                    return failHere(QStringLiteral("expected \"facet normal\" and three numbers"));
            } else if (is(word, "outer")) {
                if (!inFacet || inLoop || !is(token(), "loop"))
                    return failHere(QStringLiteral("expected \"outer loop\" inside a facet"));
                inLoop = true;
            } else if (is(word, "vertex")) {
                float v[3];
                if (!inLoop)
                    return failHere(QStringLiteral("\"vertex\" outside an \"outer loop\""));
                if (!numbers(v, 3))
                    return failHere(QStringLiteral("expected \"vertex\" and three numbers"));
                loop.insert(loop.end(), v, v + 3);
            } else if (is(word, "endloop")) {
                if (!inLoop)
                    return failHere(QStringLiteral("\"endloop\" without \"outer loop\""));
                inLoop = false;
            } else if (is(word, "endfacet")) {
                if (!inFacet || inLoop)
                    return failHere(QStringLiteral("\"endfacet\" without its facet, or before "
                                                   "\"endloop\""));
                inFacet = false;
                const std::size_t corners = loop.size() / 3;
                if (corners < 3) {
                    ++out.skippedPrimitives;
                    continue;
                }
                triangles += corners - 2;
                if (triangles > maxTriangles_)
                    return failHere(
                        QStringLiteral("more than the %1 triangles allowed").arg(maxTriangles_));
                for (std::size_t k = 1; k + 1 < corners; ++k) { // a fan
                    appendCorner(out, &loop[0], normal);
                    appendCorner(out, &loop[3 * k], normal);
                    appendCorner(out, &loop[3 * (k + 1)], normal);
                }
            } else {
                return failHere(
                    QStringLiteral("%1 is not an STL statement").arg(quotedToken(word)));
            }
        }
        if (inFacet || inLoop)
            return failHere(QStringLiteral("the file ends inside a facet"));
        if (out.positions.empty())
            return failHere(QStringLiteral("the ASCII STL holds no facets"));
        return out;
    }

private:
    static bool is(std::string_view word, std::string_view keyword) {
        if (word.size() != keyword.size())
            return false;
        for (std::size_t i = 0; i < word.size(); ++i)
            if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i])
                return false;
        return true;
    }

    bool nextLine() {
        if (next_ >= size_)
            return false;
        ++line_;
        lineStart_ = next_;
        const void* end = std::memchr(data_ + next_, '\n', size_ - next_);
        lineEnd_ = end ? std::size_t(static_cast<const char*>(end) - data_) : size_;
        next_ = lineEnd_ + 1;
        cursor_ = lineStart_;
        return true;
    }

    std::string_view token() {
        while (cursor_ < lineEnd_ && std::isspace(static_cast<unsigned char>(data_[cursor_])))
            ++cursor_;
        const std::size_t start = cursor_;
        while (cursor_ < lineEnd_ && !std::isspace(static_cast<unsigned char>(data_[cursor_])))
            ++cursor_;
        return std::string_view(data_ + start, cursor_ - start);
    }

    bool numbers(float* out, int count) {
        for (int i = 0; i < count; ++i) {
            const std::string_view word = token();
            if (word.empty() || word.size() > 64)
                return false;
            char buffer[65];
            std::memcpy(buffer, word.data(), word.size());
            buffer[word.size()] = '\0';
            char* end = nullptr;
            const double value = std::strtod(buffer, &end);
            if (end != buffer + word.size())
                return false;
            out[i] = static_cast<float>(value); // an overflow is infinite: placement refuses it
        }
        return true;
    }

    std::nullopt_t failHere(const QString& message) {
        fail(error_, QStringLiteral("line %1: %2").arg(line_).arg(message));
        return std::nullopt;
    }

    const char* data_;
    std::size_t size_;
    std::uint64_t maxTriangles_;
    QString* error_;
    std::size_t next_ = 0, lineStart_ = 0, lineEnd_ = 0, cursor_ = 0;
    std::size_t line_ = 0;
};

bool startsWithSolid(const char* data, std::size_t size) {
    std::size_t i = 0;
    while (i < size && i < 256 && std::isspace(static_cast<unsigned char>(data[i])))
        ++i;
    return size - i >= 5 && std::strncmp(data + i, "solid", 5) == 0;
}

} // namespace

bool looksLikeBinaryStl(const char* data, std::size_t size) {
    return size >= kHeader && size == kHeader + kTriangle * std::uint64_t(triangleCount(data));
}

std::optional<ObjCorners> parseStl(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                   QString* error) {
    if (startsWithSolid(data, size) && !looksLikeBinaryStl(data, size))
        return AsciiParser(data, size, maxTriangles, error).parse();
    return parseBinary(data, size, maxTriangles, error);
}

} // namespace interchange::detail
