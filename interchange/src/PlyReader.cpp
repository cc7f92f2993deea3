// PlyReader: see PlyReader.h. The header is read line by line into elements and their
// properties; the data then element by element, record by record, every value through one reader
// that knows the format (ASCII tokens with their line, or sized binary values in the file's byte
// order). Counts are checked against the bytes left before anything is reserved.
#include "PlyReader.h"

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace interchange::detail {

namespace {

struct Failure {
    QString where; // "line 12", "vertex 3", "face 7"
    QString message;
};

/// A value that could not be read; the record loop turns it into a Failure naming the value.
struct ValueError {
    enum Kind { End, NotInteger, NotNumber } kind;
    std::string token;
};

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(std::string_view name) {
    static const std::pair<std::string_view, Type> kNames[] = {
        {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
        {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
        {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
        {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
        {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
        {"float64", Type::Float64}};
    for (const auto& [text, type] : kNames)
        if (text == name)
            return type;
    return std::nullopt;
}

std::size_t sizeOf(Type type) {
    switch (type) {
    case Type::Int8:
    case Type::UInt8:
        return 1;
    case Type::Int16:
    case Type::UInt16:
        return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
        return 4;
    case Type::Float64:
        return 8;
    }
    return 1;
}

bool isInteger(Type type) {
    return type != Type::Float32 && type != Type::Float64;
}

struct Property {
    std::string name;
    Type type = Type::Float32; // of the value, or of a list's items
    bool list = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t line = 0;
};

enum class Format { Ascii, LittleEndian, BigEndian };

QString lineAt(std::size_t line) {
    return QStringLiteral("line %1").arg(line);
}

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t at = 0;
    while (at < line.size()) {
        while (at < line.size() && isBlank(line[at]))
            ++at;
        std::size_t end = at;
        while (end < line.size() && !isBlank(line[end]))
            ++end;
        if (end > at)
            out.push_back(line.substr(at, end - at));
        at = end;
    }
    return out;
}

/// A value of type T from its bytes (in this machine's byte order).
template <class T> double load(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
}

/// Reads the data's values one at a time, as the format says; `where` names the record for
/// messages (the ASCII reader adds its line).
class ValueReader {
public:
    ValueReader(const char* data, std::size_t size, std::size_t offset, Format format,
                std::size_t line)
        : data_(data), size_(size), at_(offset), format_(format), line_(line),
          lastTokenLine_(line - 1) {}

    std::size_t bytesLeft() const { return size_ - at_; }
    /// The fewest bytes a value can take: 1 binary (a char), 2 in ASCII (a digit and a blank).
    std::size_t leastBytesPerValue() const { return format_ == Format::Ascii ? 2 : 1; }

    double read(Type type) { return format_ == Format::Ascii ? readToken(type) : readBinary(type); }

    QString where(const QString& record) const {
        return format_ == Format::Ascii ? lineAt(line_) : record;
    }

private:
    double readToken(Type type) {
        while (at_ < size_ && (isBlank(data_[at_]) || data_[at_] == '\n')) {
            if (data_[at_] == '\n')
                ++line_;
            ++at_;
        }
        if (at_ >= size_) {
            line_ = lastTokenLine_; // the end is on the last line that holds anything
            throw ValueError{ValueError::End, {}};
        }
        lastTokenLine_ = line_;
        std::size_t end = at_;
        while (end < size_ && !isBlank(data_[end]) && data_[end] != '\n')
            ++end;
        std::string_view token(data_ + at_, end - at_);
        at_ = end;
        std::string_view digits = token;
        if (!digits.empty() && digits.front() == '+')
            digits.remove_prefix(1);
        double value = 0.0;
        if (isInteger(type)) {
            long long integer = 0;
            const auto [stop, ec] =
                std::from_chars(digits.data(), digits.data() + digits.size(), integer);
            if (ec != std::errc() || stop != digits.data() + digits.size())
                throw ValueError{ValueError::NotInteger, std::string(token.substr(0, 32))};
            value = static_cast<double>(integer);
        } else {
            const auto [stop, ec] =
                std::from_chars(digits.data(), digits.data() + digits.size(), value);
            if (ec != std::errc() || stop != digits.data() + digits.size())
                throw ValueError{ValueError::NotNumber, std::string(token.substr(0, 32))};
        }
        return value;
    }

    double readBinary(Type type) {
        const std::size_t n = sizeOf(type);
        if (n > size_ - at_)
            throw ValueError{ValueError::End, {}};
        unsigned char bytes[8];
        std::memcpy(bytes, data_ + at_, n);
        at_ += n;
        const bool swap =
            (format_ == Format::BigEndian) != (std::endian::native == std::endian::big);
        if (swap)
            std::reverse(bytes, bytes + n);
        switch (type) {
        case Type::Int8:
            return load<std::int8_t>(bytes);
        case Type::UInt8:
            return load<std::uint8_t>(bytes);
        case Type::Int16:
            return load<std::int16_t>(bytes);
        case Type::UInt16:
            return load<std::uint16_t>(bytes);
        case Type::Int32:
            return load<std::int32_t>(bytes);
        case Type::UInt32:
            return load<std::uint32_t>(bytes);
        case Type::Float32:
            return load<float>(bytes);
        case Type::Float64:
            return load<double>(bytes);
        }
        return 0.0;
    }

    const char* data_;
    std::size_t size_;
    std::size_t at_;
    Format format_;
    std::size_t line_;
    std::size_t lastTokenLine_;
};

struct Polygon {
    std::size_t firstCorner;
    std::uint32_t corners;
};

} // namespace

bool looksLikePly(const char* data, std::size_t size) {
    return size >= 4 && std::memcmp(data, "ply", 3) == 0 && (data[3] == '\n' || data[3] == '\r');
}

std::optional<PlyMesh> parsePly(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                QString* error) {
    try {
        if (!looksLikePly(data, size))
            throw Failure{lineAt(1), QStringLiteral("the file does not start with 'ply'")};
        // The header, line by line, up to end_header.
        std::vector<Element> elements;
        std::optional<Format> format;
        std::size_t at = 0, line = 0, dataOffset = 0;
        bool ended = false;
        while (at < size && !ended) {
            const char* newline = static_cast<const char*>(std::memchr(data + at, '\n', size - at));
            const std::size_t end = newline ? static_cast<std::size_t>(newline - data) : size;
            const std::string_view text(data + at, end - at);
            at = newline ? end + 1 : size;
            ++line;
            const std::vector<std::string_view> f = tokens(text);
            if (line == 1 || f.empty() || f[0] == "comment" || f[0] == "obj_info")
                continue;
            if (f[0] == "end_header") {
                if (f.size() != 1)
                    throw Failure{lineAt(line), QStringLiteral("end_header has other text on it")};
                ended = true;
                dataOffset = at;
            } else if (f[0] == "format") {
                if (f.size() != 3 || f[2] != "1.0")
                    throw Failure{lineAt(line),
                                  QStringLiteral("the format line must read 'format ascii 1.0' "
                                                 "(or binary_little_endian, binary_big_endian)")};
                if (f[1] == "ascii")
                    format = Format::Ascii;
                else if (f[1] == "binary_little_endian")
                    format = Format::LittleEndian;
                else if (f[1] == "binary_big_endian")
                    format = Format::BigEndian;
                else
                    throw Failure{lineAt(line),
                                  QStringLiteral("unknown PLY format %1").arg(quotedToken(f[1]))};
            } else if (f[0] == "element") {
                std::uint64_t count = 0;
                if (f.size() != 3 ||
                    std::from_chars(f[2].data(), f[2].data() + f[2].size(), count).ptr !=
                        f[2].data() + f[2].size())
                    throw Failure{lineAt(line), QStringLiteral("an element line must read "
                                                               "'element NAME COUNT'")};
                elements.push_back({std::string(f[1]), count, {}, line});
            } else if (f[0] == "property") {
                if (elements.empty())
                    throw Failure{lineAt(line),
                                  QStringLiteral("a property before any element line")};
                Property p;
                const bool list = f.size() > 1 && f[1] == "list";
                std::optional<Type> count, item;
                if (list && f.size() == 5) {
                    count = typeNamed(f[2]);
                    item = typeNamed(f[3]);
                } else if (!list && f.size() == 3) {
                    item = typeNamed(f[1]);
                }
                if (!item || (list && !count))
                    throw Failure{lineAt(line),
                                  QStringLiteral("a property line must read 'property TYPE NAME' "
                                                 "or 'property list COUNT_TYPE TYPE NAME'")};
                if (list && !isInteger(*count))
                    throw Failure{lineAt(line), QStringLiteral("a list's count must be an "
                                                               "integer type")};
                p.list = list;
                p.type = *item;
                if (list)
                    p.countType = *count;
                p.name = std::string(f.back());
                elements.back().properties.push_back(std::move(p));
            } else {
                throw Failure{lineAt(line),
                              QStringLiteral("%1 is not a PLY header line").arg(quotedToken(f[0]))};
            }
        }
        if (!ended)
            throw Failure{lineAt(line), QStringLiteral("the header has no end_header line")};
        if (!format)
            throw Failure{lineAt(line), QStringLiteral("the header has no format line")};

        ValueReader in(data, size, dataOffset, *format, line + 1);
        std::vector<float> positions, normals, uvs;
        std::vector<std::uint32_t> indices;
        std::vector<Polygon> polygons;
        std::uint64_t vertexCount = 0;
        bool haveNormals = false, haveUv = false, sawVertices = false, sawFaces = false;
        std::uint64_t triangles = 0;
        for (const Element& element : elements) {
            // Every record takes at least one value's bytes per property: a count beyond what is
            // left is refused before anything is reserved.
            const std::size_t least =
                std::max<std::size_t>(1, element.properties.size()) * in.leastBytesPerValue();
            if (element.count > in.bytesLeft() / least && !element.properties.empty())
                throw Failure{lineAt(element.line),
                              QStringLiteral("element '%1' declares %2 records, more than the "
                                             "file's %3 bytes of data hold")
                                  .arg(QString::fromStdString(element.name))
                                  .arg(element.count)
                                  .arg(in.bytesLeft())};
            const bool isVertex = element.name == "vertex" && !sawVertices;
            const bool isFace = element.name == "face" && !sawFaces;
            auto find = [&](std::initializer_list<std::string_view> names) -> int {
                for (std::size_t k = 0; k < element.properties.size(); ++k)
                    for (std::string_view name : names)
                        if (element.properties[k].name == name && !element.properties[k].list)
                            return static_cast<int>(k);
                return -1;
            };
            int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1, u = -1, v = -1, list = -1;
            if (isVertex) {
                sawVertices = true;
                x = find({"x"});
                y = find({"y"});
                z = find({"z"});
                if (x < 0 || y < 0 || z < 0)
                    throw Failure{lineAt(element.line),
                                  QStringLiteral("the vertex element has no x, y and z")};
                nx = find({"nx"});
                ny = find({"ny"});
                nz = find({"nz"});
                u = find({"s", "u", "texture_u"});
                v = find({"t", "v", "texture_v"});
                haveNormals = nx >= 0 && ny >= 0 && nz >= 0;
                haveUv = u >= 0 && v >= 0;
                vertexCount = element.count;
                positions.reserve(3 * element.count);
                if (haveNormals)
                    normals.reserve(3 * element.count);
                if (haveUv)
                    uvs.reserve(2 * element.count);
            }
            if (isFace) {
                sawFaces = true;
                for (std::size_t k = 0; k < element.properties.size(); ++k)
                    if (element.properties[k].list &&
                        (element.properties[k].name == "vertex_indices" ||
                         element.properties[k].name == "vertex_index"))
                        list = static_cast<int>(k);
                if (list < 0)
                    throw Failure{lineAt(element.line),
                                  QStringLiteral("the face element has no vertex_indices list")};
                if (!isInteger(element.properties[static_cast<std::size_t>(list)].type))
                    throw Failure{lineAt(element.line),
                                  QStringLiteral("the face's vertex indices must be integers")};
                polygons.reserve(element.count);
            }
            if (element.properties.empty())
                continue; // records of no bytes
            const QString name = QString::fromStdString(element.name);
            std::vector<double> values(element.properties.size());
            for (std::uint64_t r = 0; r < element.count; ++r) {
                // Messages name the record ("face 7") or, in ASCII, its line; built only when one
                // is needed.
                auto record = [&] { return QStringLiteral("%1 %2").arg(name).arg(r + 1); };
                for (std::size_t k = 0; k < element.properties.size(); ++k) {
                    const Property& p = element.properties[k];
                    try {
                        if (!p.list) {
                            values[k] = in.read(p.type);
                            continue;
                        }
                        const double count = in.read(p.countType);
                        if (!(count >= 0.0) ||
                            count > static_cast<double>(in.bytesLeft() / in.leastBytesPerValue()))
                            throw Failure{QString(),
                                          QStringLiteral("%1's %2 has %3 items, more than the file "
                                                         "holds")
                                              .arg(record(), QString::fromStdString(p.name))
                                              .arg(QString::number(count, 'f', 0))};
                        const auto items = static_cast<std::uint32_t>(count);
                        const bool corners = isFace && static_cast<int>(k) == list;
                        if (corners) {
                            if (items >= 3) {
                                triangles += items - 2;
                                if (triangles > maxTriangles)
                                    throw Failure{
                                        QString(),
                                        QStringLiteral("more than %1 triangles").arg(maxTriangles)};
                            }
                            polygons.push_back({indices.size(), items});
                        }
                        for (std::uint32_t i = 0; i < items; ++i) {
                            const double item = in.read(p.type);
                            if (corners) {
                                if (!(item >= 0.0) || !(item < static_cast<double>(vertexCount)))
                                    throw Failure{QString(),
                                                  QStringLiteral("%1 names vertex %2, the file "
                                                                 "has %3 (numbered from 0)")
                                                      .arg(record())
                                                      .arg(QString::number(item, 'g', 12))
                                                      .arg(vertexCount)};
                                indices.push_back(static_cast<std::uint32_t>(item));
                            }
                        }
                    } catch (const ValueError& bad) {
                        const QString what =
                            QStringLiteral("%1's %2").arg(record(), QString::fromStdString(p.name));
                        throw Failure{in.where(record()),
                                      bad.kind == ValueError::End
                                          ? QStringLiteral("the file ends before %1").arg(what)
                                          : QStringLiteral("%1 is %2, not %3")
                                                .arg(what, quotedToken(bad.token),
                                                     bad.kind == ValueError::NotInteger
                                                         ? QStringLiteral("an integer")
                                                         : QStringLiteral("a number"))};
                    } catch (Failure& failure) {
                        if (failure.where.isEmpty())
                            failure.where = in.where(record());
                        throw;
                    }
                }
                if (isVertex) {
                    auto coordinate = [&](int k) {
                        const double value = values[static_cast<std::size_t>(k)];
                        const auto single = static_cast<float>(value);
                        if (!std::isfinite(value) || !std::isfinite(single))
                            throw Failure{in.where(record()),
                                          QStringLiteral("a coordinate is not a finite number")};
                        return single;
                    };
                    auto value = [&](int k) { // a normal's or texture coordinate's: 0 if not finite
                        const auto single = static_cast<float>(values[static_cast<std::size_t>(k)]);
                        return std::isfinite(single) ? single : 0.0f;
                    };
                    positions.insert(positions.end(),
                                     {coordinate(x), coordinate(y), coordinate(z)});
                    if (haveNormals)
                        normals.insert(normals.end(), {value(nx), value(ny), value(nz)});
                    if (haveUv)
                        uvs.insert(uvs.end(), {value(u), value(v)});
                }
            }
        }
        if (!sawFaces || polygons.empty())
            throw Failure{lineAt(1), QStringLiteral("the file has no faces (a point cloud is not "
                                                    "a surface)")};

        PlyMesh out;
        out.indices.reserve(3 * triangles);
        std::vector<Eigen::Vector3d> points;
        std::vector<std::uint32_t> order;
        for (const Polygon& polygon : polygons) {
            if (polygon.corners < 3) {
                ++out.skippedPrimitives;
                continue;
            }
            // (Only now: a face of no corners may lie past the last index, or there may be none.)
            const std::uint32_t* corners = indices.data() + polygon.firstCorner;
            if (polygon.corners == 3) {
                out.indices.insert(out.indices.end(), corners, corners + 3);
                continue;
            }
            points.clear();
            for (std::uint32_t k = 0; k < polygon.corners; ++k) {
                const float* p = &positions[3 * std::size_t(corners[k])];
                points.emplace_back(p[0], p[1], p[2]);
            }
            order.clear();
            triangulatePolygon(points, order);
            for (std::uint32_t k : order)
                out.indices.push_back(corners[k]);
        }
        if (out.indices.empty())
            throw Failure{lineAt(1), QStringLiteral("no face of the file has three corners")};
        out.positions = std::move(positions);
        if (haveNormals)
            out.normals = std::move(normals);
        if (haveUv)
            out.uv = std::move(uvs);
        return out;
    } catch (const Failure& failure) {
        if (error)
            *error = failure.where.isEmpty()
                         ? failure.message
                         : QStringLiteral("%1: %2").arg(failure.where, failure.message);
    } catch (const std::bad_alloc&) {
        if (error)
            *error = QStringLiteral("out of memory reading the PLY file");
    }
    return std::nullopt;
}

} // namespace interchange::detail
