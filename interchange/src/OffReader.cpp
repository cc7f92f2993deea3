// The project's OFF parser (see OffReader.h).
#include "OffReader.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

namespace interchange::detail {

namespace {

/// The header keyword's prefixes: which optional fields each vertex line carries.
struct Header {
    bool texture = false;     // ST: s t at the end of each vertex
    bool colour = false;      // C: a colour (3 or 4 numbers) after the normal
    bool normal = false;      // N: nx ny nz after the position
    bool homogeneous = false; // 4: x y z w
    bool dimension = false;   // n: a dimension line follows (3 only)
    bool binary = false;      // "OFF BINARY"
};

/// The header keyword of a word: nullopt when it is not one.
std::optional<Header> headerOf(std::string_view word) {
    Header h;
    std::size_t i = 0;
    if (word.substr(i, 2) == "ST") {
        h.texture = true;
        i += 2;
    }
    if (word.substr(i, 1) == "C") {
        h.colour = true;
        ++i;
    }
    if (word.substr(i, 1) == "N") {
        h.normal = true;
        ++i;
    }
    if (word.substr(i, 1) == "4") {
        h.homogeneous = true;
        ++i;
    }
    if (word.substr(i, 1) == "n") {
        h.dimension = true;
        ++i;
    }
    if (word.substr(i) != "OFF")
        return std::nullopt;
    return h;
}

/// Lines and their whitespace-separated words, `#` to the end of a line being a comment.
class Lines {
public:
    Lines(const char* data, std::size_t size) : data_(data), size_(size) {}

    /// The next line that holds a word; false at the end of the file.
    bool next() {
        while (next_ < size_) {
            ++line_;
            const std::size_t start = next_;
            const void* end = std::memchr(data_ + next_, '\n', size_ - next_);
            end_ = end ? std::size_t(static_cast<const char*>(end) - data_) : size_;
            next_ = end_ + 1;
            if (const void* hash = std::memchr(data_ + start, '#', end_ - start))
                end_ = std::size_t(static_cast<const char*>(hash) - data_);
            cursor_ = start;
            skipSpace();
            if (cursor_ < end_)
                return true;
        }
        return false;
    }

    std::string_view word() {
        skipSpace();
        const std::size_t start = cursor_;
        while (cursor_ < end_ && !std::isspace(static_cast<unsigned char>(data_[cursor_])))
            ++cursor_;
        return std::string_view(data_ + start, cursor_ - start);
    }

    /// The words left on the line, parsed as numbers into `out` (cleared first). False, with the
    /// word in *bad, when one is not a number.
    bool numbers(std::vector<double>& out, std::string_view* bad) {
        out.clear();
        for (std::string_view w = word(); !w.empty(); w = word()) {
            double value = 0.0;
            if (!parseNumber(w, value)) {
                *bad = w;
                return false;
            }
            out.push_back(value);
            if (out.size() > 64) // no OFF line holds this many: stop reading a garbage line
                return true;
        }
        return true;
    }

    std::size_t line() const { return line_; }

    static bool parseNumber(std::string_view w, double& value) {
        if (w.empty() || w.size() > 64)
            return false;
        char buffer[65];
        std::memcpy(buffer, w.data(), w.size());
        buffer[w.size()] = '\0';
        char* end = nullptr;
        value = std::strtod(buffer, &end);
        return end == buffer + w.size();
    }

private:
    void skipSpace() {
        while (cursor_ < end_ && std::isspace(static_cast<unsigned char>(data_[cursor_])))
            ++cursor_;
    }

    const char* data_;
    std::size_t size_;
    std::size_t next_ = 0, end_ = 0, cursor_ = 0, line_ = 0;
};

/// A count or an index: a whole number from 0 to 2^53.
bool wholeNumber(double value, std::uint64_t& out) {
    if (!(value >= 0.0) || value != std::floor(value) || value > 9007199254740992.0)
        return false;
    out = static_cast<std::uint64_t>(value);
    return true;
}

} // namespace

bool looksLikeOff(const char* data, std::size_t size) {
    Lines lines(data, std::min<std::size_t>(size, 1024));
    return lines.next() && headerOf(lines.word()).has_value();
}

std::optional<IndexedMesh> parseOff(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                    QString* error) {
    Lines lines(data, size);
    auto fail = [&](const QString& message) -> std::optional<IndexedMesh> {
        if (error)
            *error = QStringLiteral("line %1: %2").arg(lines.line()).arg(message);
        return std::nullopt;
    };
    if (!lines.next()) {
        if (error)
            *error = QStringLiteral("the file holds nothing but comments and blank lines");
        return std::nullopt;
    }
    // The header keyword is optional: a file may begin with its counts.
    Header header;
    std::vector<double> numbers;
    std::string_view bad;
    const std::string_view first = lines.word();
    if (const std::optional<Header> h = headerOf(first)) {
        header = *h;
        const std::string_view rest = lines.word();
        if (rest == "BINARY")
            return fail(QStringLiteral("binary OFF is not read here: save the mesh as ASCII OFF, "
                                       "or as PLY or STL"));
        if (!lines.numbers(numbers, &bad))
            return fail(
                QStringLiteral("%1 after the header is not a number").arg(quotedToken(bad)));
        if (!rest.empty()) {
            double value = 0.0;
            if (!Lines::parseNumber(rest, value))
                return fail(
                    QStringLiteral("%1 after the header is not a number").arg(quotedToken(rest)));
            numbers.insert(numbers.begin(), value);
        }
        if (header.dimension) { // nOFF: the dimension first, on its own line or after the keyword
            if (numbers.empty()) {
                if (!lines.next())
                    return fail(QStringLiteral("the file ends before the dimension of nOFF"));
                if (!lines.numbers(numbers, &bad))
                    return fail(QStringLiteral("%1 is not a dimension").arg(quotedToken(bad)));
            }
            if (numbers.empty() || numbers.front() != 3.0)
                return fail(QStringLiteral("only three-dimensional nOFF is read (the dimension "
                                           "is not 3)"));
            numbers.erase(numbers.begin());
        }
        if (numbers.empty()) {
            if (!lines.next())
                return fail(QStringLiteral("the file ends before the vertex and face counts"));
            if (!lines.numbers(numbers, &bad))
                return fail(QStringLiteral("%1 is not a count").arg(quotedToken(bad)));
        }
    } else {
        double value = 0.0;
        if (!Lines::parseNumber(first, value))
            return fail(QStringLiteral("%1 is neither an OFF header nor a count: not an OFF file")
                            .arg(quotedToken(first)));
        if (!lines.numbers(numbers, &bad))
            return fail(QStringLiteral("%1 is not a count").arg(quotedToken(bad)));
        numbers.insert(numbers.begin(), value);
    }
    if (numbers.size() < 2 || numbers.size() > 3)
        return fail(QStringLiteral("expected the vertex, face and edge counts (three numbers), "
                                   "found %1")
                        .arg(numbers.size()));
    // The counts are checked against the limits and the file's size before anything is reserved:
    // a vertex line is at least 6 bytes ("0 0 0\n"), a face line at least 8 ("3 0 1 2\n").
    std::uint64_t vertexCount = 0, faceCount = 0;
    if (!wholeNumber(numbers[0], vertexCount))
        return fail(QStringLiteral("the vertex count %1 is not a whole number").arg(numbers[0]));
    if (!wholeNumber(numbers[1], faceCount))
        return fail(QStringLiteral("the face count %1 is not a whole number").arg(numbers[1]));
    const std::uint64_t maxVertices = std::min<std::uint64_t>(
        3 * std::min<std::uint64_t>(maxTriangles, std::uint64_t(1) << 40), 0xFFFFFFFFu);
    if (vertexCount > maxVertices)
        return fail(QStringLiteral("the file declares %1 vertices, over the limit of %2")
                        .arg(vertexCount)
                        .arg(maxVertices));
    if (faceCount > maxTriangles)
        return fail(QStringLiteral("the file declares %1 faces, over the limit of %2 triangles")
                        .arg(faceCount)
                        .arg(maxTriangles));
    if (6 * vertexCount + 8 * faceCount > size)
        return fail(QStringLiteral("the file declares %1 vertices and %2 faces, more than the "
                                   "file's %3 bytes can hold")
                        .arg(vertexCount)
                        .arg(faceCount)
                        .arg(size));

    IndexedMesh out;
    out.positions.reserve(3 * vertexCount);
    if (header.normal)
        out.normals.reserve(3 * vertexCount);
    if (header.texture)
        out.uv.reserve(2 * vertexCount);
    const std::size_t fixed =
        (header.homogeneous ? 4 : 3) + (header.normal ? 3 : 0) + (header.texture ? 2 : 0);
    for (std::uint64_t v = 0; v < vertexCount; ++v) {
        if (!lines.next())
            return fail(QStringLiteral("the file ends after %1 of its %2 vertices")
                            .arg(v)
                            .arg(vertexCount));
        if (!lines.numbers(numbers, &bad))
            return fail(
                QStringLiteral("%1 in vertex %2 is not a number").arg(quotedToken(bad)).arg(v + 1));
        if (numbers.size() < fixed)
            return fail(QStringLiteral("vertex %1 has %2 numbers; this OFF's vertices need at "
                                       "least %3")
                            .arg(v + 1)
                            .arg(numbers.size())
                            .arg(fixed));
        double w = header.homogeneous ? numbers[3] : 1.0;
        if (!(std::abs(w) > 0.0))
            return fail(QStringLiteral("vertex %1 has the homogeneous coordinate 0").arg(v + 1));
        for (int c = 0; c < 3; ++c)
            out.positions.push_back(static_cast<float>(numbers[std::size_t(c)] / w));
        std::size_t at = header.homogeneous ? 4 : 3;
        if (header.normal) {
            for (int c = 0; c < 3; ++c)
                out.normals.push_back(static_cast<float>(numbers[at + std::size_t(c)]));
            at += 3;
        }
        if (header.texture) { // the last two numbers: a colour of 3 or 4 may come between
            out.uv.push_back(static_cast<float>(numbers[numbers.size() - 2]));
            out.uv.push_back(static_cast<float>(numbers[numbers.size() - 1]));
        }
    }
    std::vector<Eigen::Vector3d> polygon;
    std::vector<std::uint32_t> triangles;
    std::uint64_t triangleCount = 0;
    for (std::uint64_t f = 0; f < faceCount; ++f) {
        if (!lines.next())
            return fail(
                QStringLiteral("the file ends after %1 of its %2 faces").arg(f).arg(faceCount));
        const std::string_view countWord = lines.word();
        double value = 0.0;
        std::uint64_t corners = 0;
        if (!Lines::parseNumber(countWord, value) || !wholeNumber(value, corners) || corners > 4096)
            return fail(QStringLiteral("face %1 begins with %2, not its number of corners (0 to "
                                       "4096)")
                            .arg(f + 1)
                            .arg(quotedToken(countWord)));
        polygon.clear();
        std::vector<std::uint32_t> indices;
        indices.reserve(corners);
        for (std::uint64_t k = 0; k < corners; ++k) {
            const std::string_view w = lines.word();
            std::uint64_t index = 0;
            if (!Lines::parseNumber(w, value) || !wholeNumber(value, index) ||
                index >= vertexCount) {
                if (w.empty())
                    return fail(QStringLiteral("face %1 names %2 corners but lists %3")
                                    .arg(f + 1)
                                    .arg(corners)
                                    .arg(k));
                return fail(QStringLiteral("face %1: corner %2 is %3, not a vertex of the %4")
                                .arg(f + 1)
                                .arg(k + 1)
                                .arg(quotedToken(w))
                                .arg(vertexCount));
            }
            indices.push_back(static_cast<std::uint32_t>(index));
            const float* p = &out.positions[3 * index];
            polygon.emplace_back(p[0], p[1], p[2]);
        }
        // What follows on the line is the face's colour: not read.
        if (corners < 3) {
            ++out.skippedPrimitives;
            continue;
        }
        triangleCount += corners - 2;
        if (triangleCount > maxTriangles)
            return fail(QStringLiteral("more than the %1 triangles allowed").arg(maxTriangles));
        if (corners == 3) {
            out.indices.insert(out.indices.end(), indices.begin(), indices.end());
            continue;
        }
        triangles.clear();
        triangulatePolygon(polygon, triangles);
        for (const std::uint32_t corner : triangles)
            out.indices.push_back(indices[corner]);
    }
    if (out.indices.empty()) {
        if (error)
            *error = QStringLiteral("no triangles: the OFF holds %1 vertices and %2 faces, none "
                                    "with three or more corners")
                         .arg(vertexCount)
                         .arg(faceCount);
        return std::nullopt;
    }
    return out;
}

} // namespace interchange::detail
