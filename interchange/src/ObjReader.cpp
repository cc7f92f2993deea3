// ObjReader: see ObjReader.h. One pass over the lines collects vertices and polygons (corners as
// indices, so a face may name a vertex defined after it, as Assimp allows); a second pass checks
// the indices and triangulates, now that every position is known.
#include "ObjReader.h"

#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

namespace interchange::detail {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kEarClippingCorners = 64; // larger polygons become fans (linear time)

struct Failure {
    std::size_t line;
    QString message;
};

struct Corner {
    std::uint32_t v = kNone, vt = kNone, vn = kNone; // 0-based, kNone: not named
};

struct Polygon {
    std::size_t firstCorner;
    std::uint32_t corners;
    std::size_t line;
};

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// The next blank-separated token of `rest` (empty at the end); `rest` moves past it.
std::string_view nextToken(std::string_view& rest) {
    std::size_t begin = 0;
    while (begin < rest.size() && isBlank(rest[begin]))
        ++begin;
    std::size_t end = begin;
    while (end < rest.size() && !isBlank(rest[end]))
        ++end;
    const std::string_view token = rest.substr(begin, end - begin);
    rest.remove_prefix(end);
    return token;
}

/// A coordinate: a finite number that fits a float (what the mesh stores).
float parseCoordinate(std::string_view token, std::size_t line) {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1); // from_chars takes no '+'
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
        throw Failure{line, QStringLiteral("coordinate %1 is not a finite number (out of range)")
                                .arg(quotedToken(token))};
    if (ec != std::errc() || end != digits.data() + digits.size())
        throw Failure{line, QStringLiteral("%1 is not a number").arg(quotedToken(token))};
    const auto single = static_cast<float>(value);
    if (!std::isfinite(value) || !std::isfinite(single))
        throw Failure{
            line, QStringLiteral("coordinate %1 is not a finite number").arg(quotedToken(token))};
    return single;
}

/// `count` coordinates of a v/vn line (at least `required` of them), the rest ignored (a vertex's
/// w or colour).
void parseCoordinates(std::string_view rest, int required, int count, std::vector<float>& into,
                      std::size_t line, const char* what) {
    int read = 0;
    for (std::string_view token = nextToken(rest); !token.empty() && read < count;
         token = nextToken(rest), ++read)
        into.push_back(parseCoordinate(token, line));
    if (read < required)
        throw Failure{line, QStringLiteral("%1 needs %2 numbers, the line has %3")
                                .arg(QLatin1String(what))
                                .arg(required)
                                .arg(read)};
    for (; read < count; ++read)
        into.push_back(0.0f);
}

/// One index of a corner: 1-based, or negative counting back from the last one defined so far.
std::uint32_t parseIndex(std::string_view token, std::size_t defined, std::size_t line,
                         const char* what) {
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
        throw Failure{line, QStringLiteral("%1 index %2 is not a whole number")
                                .arg(QLatin1String(what), quotedToken(token))};
    if (value == 0)
        throw Failure{line,
                      QStringLiteral("%1 index 0 (OBJ counts from 1)").arg(QLatin1String(what))};
    long long resolved = value > 0 ? value - 1 : static_cast<long long>(defined) + value;
    if (resolved < 0)
        throw Failure{line, QStringLiteral("%1 index %2 reaches back before the first %1 (%3 "
                                           "defined so far)")
                                .arg(QLatin1String(what))
                                .arg(value)
                                .arg(defined)};
    if (resolved >= static_cast<long long>(kNone))
        throw Failure{
            line, QStringLiteral("%1 index %2 is too large").arg(QLatin1String(what)).arg(value)};
    return static_cast<std::uint32_t>(resolved);
}

/// "v", "v/vt", "v//vn" or "v/vt/vn".
Corner parseCorner(std::string_view token, std::size_t vertices, std::size_t uvs,
                   std::size_t normals, std::size_t line) {
    Corner corner;
    const std::size_t slash1 = token.find('/');
    corner.v = parseIndex(token.substr(0, slash1), vertices, line, "vertex");
    if (slash1 == std::string_view::npos)
        return corner;
    const std::string_view rest = token.substr(slash1 + 1);
    const std::size_t slash2 = rest.find('/');
    const std::string_view uv = rest.substr(0, slash2);
    if (!uv.empty())
        corner.vt = parseIndex(uv, uvs, line, "texture coordinate");
    if (slash2 != std::string_view::npos) {
        const std::string_view normal = rest.substr(slash2 + 1);
        if (normal.find('/') != std::string_view::npos)
            throw Failure{
                line,
                QStringLiteral("face corner %1 has more than three parts").arg(quotedToken(token))};
        if (!normal.empty())
            corner.vn = parseIndex(normal, normals, line, "normal");
    }
    return corner;
}

} // namespace

QString quotedToken(std::string_view token) {
    constexpr std::size_t kShown = 24;
    QString text =
        QString::fromUtf8(token.data(), static_cast<qsizetype>(std::min(token.size(), kShown)));
    if (token.size() > kShown)
        text += QStringLiteral("…");
    return QStringLiteral("'%1'").arg(text);
}

void triangulatePolygon(const std::vector<Eigen::Vector3d>& points,
                        std::vector<std::uint32_t>& triangles) {
    const std::size_t n = points.size();
    if (n == 3) { // a triangle as it is (most faces): no ring to allocate
        triangles.insert(triangles.end(), {0u, 1u, 2u});
        return;
    }
    auto fan = [&](const std::vector<std::uint32_t>& ring) {
        for (std::size_t k = 1; k + 1 < ring.size(); ++k)
            triangles.insert(triangles.end(), {ring[0], ring[k], ring[k + 1]});
    };
    std::vector<std::uint32_t> ring(n);
    for (std::size_t k = 0; k < n; ++k)
        ring[k] = static_cast<std::uint32_t>(k);
    if (n == 3 || n > kEarClippingCorners) {
        fan(ring);
        return;
    }
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n; ++k)
        normal += points[k].cross(points[(k + 1) % n]);
    if (!(normal.norm() > 0.0) || !normal.allFinite()) {
        fan(ring);
        return;
    }
    normal.normalize();
    const Eigen::Vector3d u = normal.unitOrthogonal();
    const Eigen::Vector3d w = normal.cross(u);
    std::vector<Eigen::Vector2d> flat(n);
    for (std::size_t k = 0; k < n; ++k)
        flat[k] = {points[k].dot(u), points[k].dot(w)};
    auto cross = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const Eigen::Vector2d ab = flat[b] - flat[a], ac = flat[c] - flat[a];
        return ab.x() * ac.y() - ab.y() * ac.x();
    };
    while (ring.size() > 3) {
        bool clipped = false;
        for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
            const std::uint32_t a = ring[(k + ring.size() - 1) % ring.size()];
            const std::uint32_t b = ring[k];
            const std::uint32_t c = ring[(k + 1) % ring.size()];
            if (!(cross(a, b, c) > 0.0))
                continue; // reflex or flat corner
            bool empty = true;
            for (std::uint32_t q : ring)
                if (q != a && q != b && q != c && cross(a, b, q) >= 0.0 && cross(b, c, q) >= 0.0 &&
                    cross(c, a, q) >= 0.0) {
                    empty = false;
                    break;
                }
            if (!empty)
                continue;
            triangles.insert(triangles.end(), {a, b, c});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped) {
            fan(ring);
            return;
        }
    }
    triangles.insert(triangles.end(), {ring[0], ring[1], ring[2]});
}

std::optional<ObjCorners> parseObj(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                   QString* error) {
    std::vector<float> positions, uvs, normals;
    std::vector<Corner> corners;
    std::vector<Polygon> polygons;
    ObjCorners out;
    std::uint64_t triangles = 0;
    bool groupHasFaces = false;
    std::size_t physicalLine = 0;
    std::string joined;
    std::size_t pos = 0;
    try {
        while (pos < size) {
            const std::size_t line = ++physicalLine;
            auto readLine = [&]() {
                const void* found = std::memchr(data + pos, '\n', size - pos);
                const std::size_t eol =
                    found ? static_cast<std::size_t>(static_cast<const char*>(found) - data) : size;
                std::string_view text(data + pos, eol - pos);
                pos = eol < size ? eol + 1 : size;
                while (!text.empty() && isBlank(text.back()))
                    text.remove_suffix(1);
                return text;
            };
            std::string_view text = readLine();
            if (!text.empty() && text.back() == '\\') { // continued on the next line
                joined.assign(text.substr(0, text.size() - 1));
                while (pos < size) {
                    ++physicalLine;
                    const std::string_view next = readLine();
                    joined += ' ';
                    if (!next.empty() && next.back() == '\\') {
                        joined.append(next.substr(0, next.size() - 1));
                        continue;
                    }
                    joined.append(next);
                    break;
                }
                text = joined;
            }
            if (const std::size_t hash = text.find('#'); hash != std::string_view::npos)
                text = text.substr(0, hash);
            std::string_view rest = text;
            const std::string_view keyword = nextToken(rest);
            if (keyword == "v") {
                parseCoordinates(rest, 3, 3, positions, line, "a vertex (v)");
            } else if (keyword == "vn") {
                parseCoordinates(rest, 3, 3, normals, line, "a normal (vn)");
            } else if (keyword == "vt") {
                parseCoordinates(rest, 1, 2, uvs, line, "a texture coordinate (vt)");
            } else if (keyword == "f" || keyword == "fo") {
                const std::size_t first = corners.size();
                for (std::string_view token = nextToken(rest); !token.empty();
                     token = nextToken(rest))
                    corners.push_back(parseCorner(token, positions.size() / 3, uvs.size() / 2,
                                                  normals.size() / 3, line));
                const std::size_t count = corners.size() - first;
                if (count < 3) { // a point or a line, not a surface
                    corners.resize(first);
                    ++out.skippedPrimitives;
                    continue;
                }
                if (count > std::numeric_limits<std::uint32_t>::max())
                    throw Failure{line, QStringLiteral("a face with %1 corners").arg(count)};
                triangles += count - 2;
                if (triangles > maxTriangles)
                    throw Failure{
                        line, QStringLiteral("mesh has more than %1 triangles").arg(maxTriangles)};
                polygons.push_back({first, static_cast<std::uint32_t>(count), line});
                if (!groupHasFaces) {
                    groupHasFaces = true;
                    ++out.groups;
                }
            } else if (keyword == "l" || keyword == "p") {
                ++out.skippedPrimitives;
            } else if (keyword == "o" || keyword == "g") {
                groupHasFaces = false;
            } // mtllib, usemtl, s, vp, free-form geometry, unknown statements: skipped
        }

        const std::size_t vertexCount = positions.size() / 3;
        const std::size_t uvCount = uvs.size() / 2;
        const std::size_t normalCount = normals.size() / 3;
        out.positions.reserve(9 * triangles);
        out.normals.reserve(9 * triangles);
        out.uv.reserve(6 * triangles);
        std::vector<Eigen::Vector3d> points;
        std::vector<std::uint32_t> order;
        for (const Polygon& polygon : polygons) {
            points.clear();
            for (std::uint32_t k = 0; k < polygon.corners; ++k) {
                const Corner& c = corners[polygon.firstCorner + k];
                if (c.v >= vertexCount)
                    throw Failure{polygon.line,
                                  QStringLiteral("face names vertex %1, the file has %2")
                                      .arg(std::uint64_t(c.v) + 1)
                                      .arg(vertexCount)};
                if (c.vt != kNone && c.vt >= uvCount)
                    throw Failure{
                        polygon.line,
                        QStringLiteral("face names texture coordinate %1, the file has %2")
                            .arg(std::uint64_t(c.vt) + 1)
                            .arg(uvCount)};
                if (c.vn != kNone && c.vn >= normalCount)
                    throw Failure{polygon.line,
                                  QStringLiteral("face names normal %1, the file has %2")
                                      .arg(std::uint64_t(c.vn) + 1)
                                      .arg(normalCount)};
                const float* p = &positions[3 * std::size_t(c.v)];
                points.emplace_back(p[0], p[1], p[2]);
            }
            order.clear();
            triangulatePolygon(points, order);
            for (std::uint32_t k : order) {
                const Corner& c = corners[polygon.firstCorner + k];
                const float* p = &positions[3 * std::size_t(c.v)];
                out.positions.insert(out.positions.end(), {p[0], p[1], p[2]});
                if (c.vn != kNone) {
                    const float* n = &normals[3 * std::size_t(c.vn)];
                    out.normals.insert(out.normals.end(), {n[0], n[1], n[2]});
                } else {
                    out.normals.insert(out.normals.end(), {0.0f, 0.0f, 0.0f});
                }
                if (c.vt != kNone)
                    out.uv.insert(out.uv.end(),
                                  {uvs[2 * std::size_t(c.vt)], uvs[2 * std::size_t(c.vt) + 1]});
                else
                    out.uv.insert(out.uv.end(), {0.0f, 0.0f});
            }
        }
        return out;
    } catch (const Failure& failure) {
        if (error)
            *error = QStringLiteral("line %1: %2").arg(failure.line).arg(failure.message);
    } catch (const std::bad_alloc&) {
        if (error)
            *error = QStringLiteral("out of memory reading the OBJ file");
    }
    return std::nullopt;
}

bool looksLikeObj(const char* data, std::size_t size) {
    const std::size_t head = std::min<std::size_t>(size, 1024);
    if (std::memchr(data, '\0', head))
        return false; // binary
    static const char* const kStatements[] = {"v ", "vn ", "vt ", "f ",     "o ",
                                              "g ", "v\t", "f\t", "mtllib", "usemtl"};
    std::size_t pos = 0;
    while (pos < head) {
        while (pos < head && isBlank(data[pos]))
            ++pos;
        const std::string_view line(data + pos, head - pos);
        for (const char* statement : kStatements)
            if (line.substr(0, std::strlen(statement)) == statement)
                return true;
        const void* eol = std::memchr(data + pos, '\n', head - pos);
        if (!eol)
            break;
        pos = static_cast<std::size_t>(static_cast<const char*>(eol) - data) + 1;
    }
    return false;
}

} // namespace interchange::detail
