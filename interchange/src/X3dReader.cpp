// X3dReader: see X3dReader.h. The XML is read once, with QXmlStreamReader, into a small tree of
// the nodes that matter for geometry (grouping nodes, shapes, their geometry and coordinates;
// every other element as a leaf that says what it was). DEF names are looked up in a hash as the
// document goes: a USE becomes a second parent of the node it names, which must be complete by
// then, so the tree cannot hold a cycle, and each node knows how many nodes it expands to, so
// that instancing cannot multiply the work without bound. The scene is then walked with the
// transforms, each geometry node built once (checked, triangulated, only the vertices its
// triangles use) and copied out for each instance.
#include "X3dReader.h"

#include <Eigen/Geometry>

#include <QByteArray>
#include <QHash>
#include <QMap>
#include <QXmlStreamReader>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <numbers>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace interchange::detail {

namespace {

struct Failure {
    QString message;
};

[[noreturn]] void failAt(qint64 line, const QString& message) {
    throw Failure{QStringLiteral("line %1: %2").arg(line).arg(message)};
}

constexpr std::size_t kMaxDepth = 256; // the project's nesting limit (XML and USE alike)
constexpr int kSegments = 32;          // around a sphere, cylinder or cone
constexpr int kRings = 16;             // from pole to pole of a sphere
constexpr std::uint64_t kSaturated = 1ull << 62;
constexpr std::uint64_t kInstancedNodes = 1ull << 22; // what USE may add to the scene's nodes
constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

enum class Kind : std::uint8_t {
    Scene,
    Group,     // Group, StaticGroup, Collision, Anchor, Billboard, CADAssembly, CADLayer, CADFace
    Transform, // Transform, CADPart
    Switch,
    Lod,
    Shape,
    IndexedFaceSet,
    IndexedTriangleSet,
    IndexedTriangleStripSet,
    IndexedTriangleFanSet,
    IndexedQuadSet,
    TriangleSet,
    TriangleStripSet,
    TriangleFanSet,
    QuadSet,
    Box,
    Sphere,
    Cylinder,
    Cone,
    Coordinate, // Coordinate, CoordinateDouble
    Normal,
    TextureCoordinate,
    LinesOrPoints, // not surfaces: counted in skippedPrimitives
    Unread,        // surfaces this reader does not build (Text, Extrusion, ElevationGrid, …)
    Inline,        // another file: never fetched
    Prototype,     // ProtoInstance: prototypes are not expanded
    Ignored,       // no geometry (appearance, lights, viewpoints, sensors, metadata, …)
    Unknown,
};

bool isGeometry(Kind kind) {
    return (kind >= Kind::IndexedFaceSet && kind <= Kind::Cone) || kind == Kind::LinesOrPoints ||
           kind == Kind::Unread;
}

bool isGrouping(Kind kind) {
    return kind <= Kind::Lod;
}

bool isLeaf(Kind kind) {
    return kind >= Kind::LinesOrPoints;
}

bool endsWith(QStringView name, const char* suffix) {
    return name.endsWith(QLatin1String(suffix));
}

Kind kindOf(QStringView name) {
    static const QHash<QString, Kind> kinds = {
        {QStringLiteral("Group"), Kind::Group},
        {QStringLiteral("StaticGroup"), Kind::Group},
        {QStringLiteral("Collision"), Kind::Group},
        {QStringLiteral("Anchor"), Kind::Group},
        {QStringLiteral("Billboard"), Kind::Group},
        {QStringLiteral("CADAssembly"), Kind::Group},
        {QStringLiteral("CADLayer"), Kind::Group},
        {QStringLiteral("CADFace"), Kind::Group},
        {QStringLiteral("Transform"), Kind::Transform},
        {QStringLiteral("CADPart"), Kind::Transform},
        {QStringLiteral("Switch"), Kind::Switch},
        {QStringLiteral("LOD"), Kind::Lod},
        {QStringLiteral("Shape"), Kind::Shape},
        {QStringLiteral("IndexedFaceSet"), Kind::IndexedFaceSet},
        {QStringLiteral("IndexedTriangleSet"), Kind::IndexedTriangleSet},
        {QStringLiteral("IndexedTriangleStripSet"), Kind::IndexedTriangleStripSet},
        {QStringLiteral("IndexedTriangleFanSet"), Kind::IndexedTriangleFanSet},
        {QStringLiteral("IndexedQuadSet"), Kind::IndexedQuadSet},
        {QStringLiteral("TriangleSet"), Kind::TriangleSet},
        {QStringLiteral("TriangleStripSet"), Kind::TriangleStripSet},
        {QStringLiteral("TriangleFanSet"), Kind::TriangleFanSet},
        {QStringLiteral("QuadSet"), Kind::QuadSet},
        {QStringLiteral("Box"), Kind::Box},
        {QStringLiteral("Sphere"), Kind::Sphere},
        {QStringLiteral("Cylinder"), Kind::Cylinder},
        {QStringLiteral("Cone"), Kind::Cone},
        {QStringLiteral("Coordinate"), Kind::Coordinate},
        {QStringLiteral("CoordinateDouble"), Kind::Coordinate},
        {QStringLiteral("Normal"), Kind::Normal},
        {QStringLiteral("TextureCoordinate"), Kind::TextureCoordinate},
        {QStringLiteral("IndexedLineSet"), Kind::LinesOrPoints},
        {QStringLiteral("LineSet"), Kind::LinesOrPoints},
        {QStringLiteral("PointSet"), Kind::LinesOrPoints},
        {QStringLiteral("Polyline2D"), Kind::LinesOrPoints},
        {QStringLiteral("Polypoint2D"), Kind::LinesOrPoints},
        {QStringLiteral("Arc2D"), Kind::LinesOrPoints},
        {QStringLiteral("Circle2D"), Kind::LinesOrPoints},
        {QStringLiteral("NurbsCurve"), Kind::LinesOrPoints},
        {QStringLiteral("Text"), Kind::Unread},
        {QStringLiteral("Extrusion"), Kind::Unread},
        {QStringLiteral("ElevationGrid"), Kind::Unread},
        {QStringLiteral("GeoElevationGrid"), Kind::Unread},
        {QStringLiteral("ArcClose2D"), Kind::Unread},
        {QStringLiteral("Disk2D"), Kind::Unread},
        {QStringLiteral("Rectangle2D"), Kind::Unread},
        {QStringLiteral("TriangleSet2D"), Kind::Unread},
        {QStringLiteral("NurbsPatchSurface"), Kind::Unread},
        {QStringLiteral("NurbsTrimmedSurface"), Kind::Unread},
        {QStringLiteral("NurbsSweptSurface"), Kind::Unread},
        {QStringLiteral("NurbsSwungSurface"), Kind::Unread},
        {QStringLiteral("Inline"), Kind::Inline},
        {QStringLiteral("ProtoInstance"), Kind::Prototype},
        {QStringLiteral("Appearance"), Kind::Ignored},
        {QStringLiteral("Material"), Kind::Ignored},
        {QStringLiteral("TwoSidedMaterial"), Kind::Ignored},
        {QStringLiteral("ImageTexture"), Kind::Ignored},
        {QStringLiteral("PixelTexture"), Kind::Ignored},
        {QStringLiteral("MovieTexture"), Kind::Ignored},
        {QStringLiteral("MultiTexture"), Kind::Ignored},
        {QStringLiteral("TextureTransform"), Kind::Ignored},
        {QStringLiteral("FillProperties"), Kind::Ignored},
        {QStringLiteral("LineProperties"), Kind::Ignored},
        {QStringLiteral("Color"), Kind::Ignored},
        {QStringLiteral("ColorRGBA"), Kind::Ignored},
        {QStringLiteral("FogCoordinate"), Kind::Ignored},
        {QStringLiteral("MultiTextureCoordinate"), Kind::Ignored},
        {QStringLiteral("TextureCoordinateGenerator"), Kind::Ignored},
        {QStringLiteral("FontStyle"), Kind::Ignored},
        {QStringLiteral("WorldInfo"), Kind::Ignored},
        {QStringLiteral("NavigationInfo"), Kind::Ignored},
        {QStringLiteral("Viewpoint"), Kind::Ignored},
        {QStringLiteral("OrthoViewpoint"), Kind::Ignored},
        {QStringLiteral("ViewpointGroup"), Kind::Ignored},
        {QStringLiteral("Background"), Kind::Ignored},
        {QStringLiteral("TextureBackground"), Kind::Ignored},
        {QStringLiteral("Fog"), Kind::Ignored},
        {QStringLiteral("LocalFog"), Kind::Ignored},
        {QStringLiteral("Sound"), Kind::Ignored},
        {QStringLiteral("AudioClip"), Kind::Ignored},
        {QStringLiteral("Script"), Kind::Ignored},
        {QStringLiteral("ROUTE"), Kind::Ignored},
        {QStringLiteral("IMPORT"), Kind::Ignored},
        {QStringLiteral("EXPORT"), Kind::Ignored},
        {QStringLiteral("ProtoDeclare"), Kind::Ignored},
        {QStringLiteral("ExternProtoDeclare"), Kind::Ignored},
        {QStringLiteral("component"), Kind::Ignored},
        {QStringLiteral("meta"), Kind::Ignored},
    };
    if (const auto it = kinds.constFind(name.toString()); it != kinds.cend())
        return *it;
    if (name.startsWith(QLatin1String("Metadata")) || endsWith(name, "Sensor") ||
        endsWith(name, "Interpolator") || endsWith(name, "Light") || endsWith(name, "Trigger") ||
        endsWith(name, "Sequencer") || endsWith(name, "Filter"))
        return Kind::Ignored; // events, lights and metadata: nothing to build
    return Kind::Unknown;
}

/// One element of the tree. Grouping nodes hold their children (a USE: the node it names);
/// geometry and coordinate nodes their attributes, read when the scene first reaches them.
struct Node {
    Kind kind = Kind::Unknown;
    bool complete = false; // its end tag was read (a USE of it from inside would be a cycle)
    qint64 line = 0;
    QString name; // the element's name, for messages
    std::vector<std::pair<QString, QString>> attributes;
    std::vector<std::uint32_t> children;
    std::uint64_t expanded = 1; // nodes it stands for with its USEs expanded (saturating)
    int transform = -1;         // index of its local transform (Transform)
    qint64 choice = -1;         // Switch whichChoice
};

/// A geometry node built once: its triangles over only the vertices they use, in its own
/// coordinates, wound as the file says after ccw.
struct Geometry {
    std::vector<double> positions; // 3 per vertex
    std::vector<float> normals;    // 3 per vertex or empty
    std::vector<float> uv;         // 2 per vertex or empty
    std::vector<std::uint32_t> indices;
    std::size_t skipped = 0; // polygons or strips of fewer than 3 corners
};

bool isSeparator(char c) {
    return c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/// Calls f(token) for each number of an X3D list (spaces, commas or newlines between them),
/// read from the attribute's UTF-16 as it is (a token with other than ASCII in it is handed over
/// in UTF-8, for its message).
template <class F> void forEachToken(const QString& text, F&& f) {
    const QChar* p = text.constData();
    const QChar* const end = p + text.size();
    auto separator = [](QChar c) { return c.unicode() < 0x80 && isSeparator(char(c.unicode())); };
    std::string token;
    while (p < end) {
        while (p < end && separator(*p))
            ++p;
        const QChar* const start = p;
        token.clear();
        bool ascii = true;
        for (; p < end && !separator(*p); ++p) {
            ascii = ascii && p->unicode() < 0x80;
            if (ascii)
                token.push_back(char(p->unicode()));
        }
        if (!ascii)
            token = QStringView(start, p).toUtf8().toStdString();
        if (p > start)
            f(std::string_view(token));
    }
}

QString fieldName(const Node& node, const char* field) {
    return QStringLiteral("%1 %2").arg(node.name, QLatin1String(field));
}

double parseDouble(std::string_view token, const Node& node, const char* field) {
    std::string_view digits = token;
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1);
    double value = 0.0;
    const auto [stop, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
        failAt(node.line, QStringLiteral("%1 value %2 is not a finite number")
                              .arg(fieldName(node, field), quotedToken(token)));
    if (ec != std::errc() || stop != digits.data() + digits.size() || digits.empty())
        failAt(node.line, QStringLiteral("%1 value %2 is not a number")
                              .arg(fieldName(node, field), quotedToken(token)));
    if (!std::isfinite(value))
        failAt(node.line, QStringLiteral("%1 value %2 is not a finite number")
                              .arg(fieldName(node, field), quotedToken(token)));
    return value;
}

std::int64_t parseInteger(std::string_view token, const Node& node, const char* field) {
    std::string_view digits = token;
    bool negative = false;
    if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) {
        negative = digits.front() == '-';
        digits.remove_prefix(1);
    }
    int base = 10;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        base = 16; // SFInt32 may be written in hexadecimal
        digits.remove_prefix(2);
    }
    std::int64_t value = 0;
    const auto [stop, ec] =
        std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
    if (ec != std::errc() || stop != digits.data() + digits.size() || digits.empty() ||
        value > std::numeric_limits<std::int32_t>::max())
        failAt(node.line, QStringLiteral("%1 value %2 is not a whole number (32 bits)")
                              .arg(fieldName(node, field), quotedToken(token)));
    return negative ? -value : value;
}

const QString* attributeOf(const Node& node, const char* name) {
    for (const auto& [key, value] : node.attributes)
        if (key == QLatin1String(name))
            return &value;
    return nullptr;
}

std::vector<double> doubles(const Node& node, const char* field) {
    std::vector<double> out;
    if (const QString* text = attributeOf(node, field))
        forEachToken(
            *text, [&](std::string_view token) { out.push_back(parseDouble(token, node, field)); });
    return out;
}

std::vector<std::int64_t> integers(const Node& node, const char* field) {
    std::vector<std::int64_t> out;
    if (const QString* text = attributeOf(node, field))
        forEachToken(*text, [&](std::string_view token) {
            out.push_back(parseInteger(token, node, field));
        });
    return out;
}

/// A field of `count` numbers (an SFVec3f, an SFRotation), or `fallback` when it is absent.
std::vector<double> fixed(const Node& node, const char* field, std::size_t count,
                          std::vector<double> fallback) {
    if (!attributeOf(node, field))
        return fallback;
    std::vector<double> values = doubles(node, field);
    if (values.size() != count)
        failAt(node.line, QStringLiteral("%1 needs %2 numbers, it has %3")
                              .arg(fieldName(node, field))
                              .arg(count)
                              .arg(values.size()));
    return values;
}

double single(const Node& node, const char* field, double fallback) {
    return fixed(node, field, 1, {fallback})[0];
}

bool boolean(const Node& node, const char* field, bool fallback) {
    const QString* text = attributeOf(node, field);
    if (!text)
        return fallback;
    const QString value = text->trimmed();
    if (value.compare(QLatin1String("true"), Qt::CaseInsensitive) == 0)
        return true;
    if (value.compare(QLatin1String("false"), Qt::CaseInsensitive) == 0)
        return false;
    failAt(node.line, QStringLiteral("%1 is %2, not true or false")
                          .arg(fieldName(node, field), quotedToken(value.left(32).toStdString())));
}

Eigen::Matrix4d rotation(const std::vector<double>& r) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    const Eigen::Vector3d axis(r[0], r[1], r[2]);
    if (axis.norm() > 0.0 && std::isfinite(axis.norm()))
        m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(r[3], axis.normalized()).toRotationMatrix();
    return m;
}

Eigen::Matrix4d translation(const std::vector<double>& t, double sign = 1.0) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topRightCorner<3, 1>() = sign * Eigen::Vector3d(t[0], t[1], t[2]);
    return m;
}

/// X3D's Transform: T · C · R · SR · S · -SR · -C.
Eigen::Matrix4d transformOf(const Node& node) {
    const auto t = fixed(node, "translation", 3, {0, 0, 0});
    const auto r = fixed(node, "rotation", 4, {0, 0, 1, 0});
    const auto s = fixed(node, "scale", 3, {1, 1, 1});
    const auto c = fixed(node, "center", 3, {0, 0, 0});
    const auto so = fixed(node, "scaleOrientation", 4, {0, 0, 1, 0});
    Eigen::Matrix4d scale = Eigen::Matrix4d::Identity();
    scale.diagonal().head<3>() = Eigen::Vector3d(s[0], s[1], s[2]);
    const Eigen::Matrix4d sr = rotation(so);
    const Eigen::Matrix4d m = translation(t) * translation(c) * rotation(r) * sr * scale *
                              sr.transpose() * translation(c, -1.0);
    if (!m.allFinite())
        failAt(node.line, QStringLiteral("%1's transform is not finite").arg(node.name));
    return m;
}

/// Maps a geometry's coordinate indices to the vertices it keeps (those its triangles use): a
/// table when the coordinates are few against the corners, else a hash, so that many small
/// geometries on one large Coordinate stay linear.
class VertexMap {
public:
    VertexMap(std::size_t points, std::size_t corners)
        : table_(points <= 2 * corners + 1024 ? points : 0, kNoNode), useTable_(!table_.empty()) {}

    std::uint32_t operator()(std::uint32_t point) {
        if (useTable_) {
            std::uint32_t& slot = table_[point];
            if (slot == kNoNode) {
                slot = std::uint32_t(sources_.size());
                sources_.push_back(point);
            }
            return slot;
        }
        const auto [it, added] = hash_.try_emplace(point, std::uint32_t(sources_.size()));
        if (added)
            sources_.push_back(point);
        return it->second;
    }
    const std::vector<std::uint32_t>& sources() const { return sources_; }

private:
    std::vector<std::uint32_t> table_;
    bool useTable_;
    std::unordered_map<std::uint32_t, std::uint32_t> hash_;
    std::vector<std::uint32_t> sources_;
};

struct Warnings {
    QMap<QString, std::size_t> linesOrPoints, unread, unknown;
    std::size_t inlines = 0, prototypes = 0, degenerate = 0, outsideShape = 0;

    static QString list(const QMap<QString, std::size_t>& names, std::size_t* total) {
        QStringList parts;
        *total = 0;
        for (auto it = names.cbegin(); it != names.cend(); ++it) {
            *total += it.value();
            if (parts.size() == 6) {
                parts << QStringLiteral("…");
                continue;
            }
            const QString name =
                it.key().size() > 40 ? it.key().left(40) + QStringLiteral("…") : it.key();
            if (parts.size() < 6)
                parts << (it.value() > 1 ? QStringLiteral("%1 ×%2").arg(name).arg(it.value())
                                         : name);
        }
        return parts.join(QStringLiteral(", "));
    }

    QStringList lines() const {
        QStringList out;
        std::size_t n = 0;
        QString names = list(linesOrPoints, &n);
        if (n)
            out << QStringLiteral("%1 line or point geometry nodes were skipped (not surfaces): %2")
                       .arg(n)
                       .arg(names);
        names = list(unread, &n);
        if (n)
            out << QStringLiteral("%1 geometry nodes this reader does not build were skipped: %2")
                       .arg(n)
                       .arg(names);
        names = list(unknown, &n);
        if (n)
            out << QStringLiteral("%1 unknown nodes were skipped: %2").arg(n).arg(names);
        if (inlines)
            out << QStringLiteral("%1 Inline nodes were skipped (other files are never fetched)")
                       .arg(inlines);
        if (prototypes)
            out << QStringLiteral("%1 ProtoInstance nodes were skipped (prototypes are not "
                                  "expanded)")
                       .arg(prototypes);
        if (outsideShape)
            out << QStringLiteral("%1 geometry nodes outside a Shape were skipped")
                       .arg(outsideShape);
        if (degenerate)
            out << QStringLiteral("%1 polygons or strips of fewer than 3 corners were skipped")
                       .arg(degenerate);
        return out;
    }
};

/// The offset of the first byte that is not UTF-8, when the file is meant to be UTF-8 (no UTF-16
/// byte order mark, no other encoding declared); nullopt when it is UTF-8 or meant otherwise.
std::optional<std::size_t> invalidUtf8(const char* data, std::size_t size) {
    const auto* p = reinterpret_cast<const unsigned char*>(data);
    if (size >= 2 && ((p[0] == 0xFF && p[1] == 0xFE) || (p[0] == 0xFE && p[1] == 0xFF)))
        return std::nullopt;
    const std::string_view head(data, std::min<std::size_t>(size, 256));
    if (head.substr(0, 5) == "<?xml") {
        const std::string_view declaration = head.substr(0, head.find("?>"));
        const std::size_t at = declaration.find("encoding");
        if (at != std::string_view::npos) {
            QString name = QString::fromLatin1(declaration.substr(at + 8).data(),
                                               qsizetype(declaration.size() - at - 8));
            name.remove(QLatin1Char('=')).remove(QLatin1Char('"')).remove(QLatin1Char('\''));
            name = name.trimmed().section(QLatin1Char(' '), 0, 0).toLower();
            if (name != QLatin1String("utf-8") && name != QLatin1String("utf8"))
                return std::nullopt;
        }
    }
    std::size_t i = 0;
    auto continuation = [&](std::size_t k, unsigned char low = 0x80, unsigned char high = 0xBF) {
        return i + k < size && p[i + k] >= low && p[i + k] <= high;
    };
    while (i < size) {
        const unsigned char c = p[i];
        std::size_t length = 0;
        if (c < 0x80)
            length = 1;
        else if (c >= 0xC2 && c <= 0xDF && continuation(1))
            length = 2;
        else if (c == 0xE0 && continuation(1, 0xA0) && continuation(2))
            length = 3;
        else if (((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) && continuation(1) &&
                 continuation(2))
            length = 3;
        else if (c == 0xED && continuation(1, 0x80, 0x9F) && continuation(2))
            length = 3;
        else if (c == 0xF0 && continuation(1, 0x90) && continuation(2) && continuation(3))
            length = 4;
        else if (c >= 0xF1 && c <= 0xF3 && continuation(1) && continuation(2) && continuation(3))
            length = 4;
        else if (c == 0xF4 && continuation(1, 0x80, 0x8F) && continuation(2) && continuation(3))
            length = 4;
        if (length == 0)
            return i;
        i += length;
    }
    return std::nullopt;
}

/// The line (from 1) of a byte offset.
qint64 lineAt(const char* data, std::size_t offset) {
    return qint64(std::count(data, data + offset, '\n')) + 1;
}

class Reader {
public:
    Reader(const char* data, std::size_t size, std::uint64_t maxTriangles)
        : data_(data), size_(size), maxTriangles_(maxTriangles) {}

    X3dMesh read() {
        parseDocument();
        if (scene_ == kNoNode)
            throw Failure{QStringLiteral("no triangles: the X3D file has no <Scene>")};
        const Node& scene = nodes_[scene_];
        if (scene.expanded > std::uint64_t(nodes_.size()) + kInstancedNodes)
            failAt(scene.line, QStringLiteral("DEF/USE instancing expands the scene to more "
                                              "than %1 nodes")
                                   .arg(std::uint64_t(nodes_.size()) + kInstancedNodes));
        visit(scene_, Eigen::Matrix4d::Identity(), 0);
        out_.skippedPrimitives = skippedPrimitives_;
        out_.warnings = warnings_.lines();
        if (out_.indices.empty()) {
            QString had = shapesSeen_ == 0 ? QStringLiteral("the scene holds no shapes")
                          : shapesSeen_ == 1
                              ? QStringLiteral("the scene holds 1 shape, without triangles")
                              : QStringLiteral("the scene holds %1 shapes, none with triangles")
                                    .arg(shapesSeen_);
            if (!out_.warnings.isEmpty())
                had += QStringLiteral("; ") + out_.warnings.join(QStringLiteral("; "));
            throw Failure{QStringLiteral("no triangles: %1").arg(had)};
        }
        if (!anyNormals_)
            out_.normals.clear();
        if (!anyUv_)
            out_.uv.clear();
        return std::move(out_);
    }

private:
    enum class Mode : std::uint8_t { Root, Head, Live, Skip };
    struct Open {
        Mode mode;
        std::uint32_t node; // kNoNode where the element is not in the tree
    };

    std::uint32_t addNode(Kind kind, qint64 line, QStringView name) {
        Node node;
        node.kind = kind;
        node.line = line;
        node.name = name.toString();
        nodes_.push_back(std::move(node));
        return std::uint32_t(nodes_.size() - 1);
    }

    void define(const QXmlStreamAttributes& attributes, std::uint32_t node) {
        const QStringView name = attributes.value(QLatin1String("DEF"));
        if (!name.isEmpty())
            defined_.insert(name.toString(), node); // a later DEF of the same name wins
    }

    /// Whether a child goes in its grouping parent's list of children: the children field only
    /// (not metadata, not a Collision's proxy).
    static bool isChildField(const QXmlStreamAttributes& attributes) {
        const QStringView field = attributes.value(QLatin1String("containerField"));
        if (field.isEmpty())
            return true;
        return field == QLatin1String("children") || field == QLatin1String("choice") ||
               field == QLatin1String("level");
    }

    void readUnit(const QXmlStreamReader& xml) {
        const QXmlStreamAttributes attributes = xml.attributes();
        if (attributes.value(QLatin1String("category")).trimmed() != QLatin1String("length") ||
            unitRead_)
            return;
        unitRead_ = true;
        const qint64 line = xml.lineNumber();
        if (!attributes.hasAttribute(QLatin1String("conversionFactor")))
            failAt(line, QStringLiteral("the length unit has no conversionFactor"));
        const QByteArray text =
            attributes.value(QLatin1String("conversionFactor")).trimmed().toUtf8();
        const std::string_view token(text.constData(), std::size_t(text.size()));
        double factor = 0.0;
        const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), factor);
        if (ec != std::errc() || stop != token.data() + token.size() || !std::isfinite(factor) ||
            !(factor > 0.0))
            failAt(line, QStringLiteral("the length unit's conversionFactor %1 is not a positive "
                                        "number (metres per unit)")
                             .arg(quotedToken(token)));
        out_.metresPerUnit = factor;
    }

    void startElement(const QXmlStreamReader& xml, std::vector<Open>& open) {
        const qint64 line = xml.lineNumber();
        const QStringView name = xml.name();
        if (open.size() >= kMaxDepth)
            failAt(line, QStringLiteral("the elements nest deeper than %1 levels").arg(kMaxDepth));
        if (open.empty()) {
            if (name != QLatin1String("X3D"))
                failAt(line, QStringLiteral("the root element is <%1>, not <X3D>: not an X3D file")
                                 .arg(name.left(32)));
            open.push_back({Mode::Root, kNoNode});
            return;
        }
        const Open parent = open.back();
        const QXmlStreamAttributes attributes = xml.attributes();
        switch (parent.mode) {
        case Mode::Root:
            if (name == QLatin1String("head")) {
                open.push_back({Mode::Head, kNoNode});
            } else if (name == QLatin1String("Scene") && scene_ == kNoNode) {
                scene_ = addNode(Kind::Scene, line, name);
                open.push_back({Mode::Live, scene_});
            } else {
                open.push_back({Mode::Skip, kNoNode});
            }
            return;
        case Mode::Head:
            if (name == QLatin1String("unit"))
                readUnit(xml);
            open.push_back({Mode::Skip, kNoNode});
            return;
        case Mode::Skip: {
            // Not part of the scene (a prototype's body, an unknown node's insides); a DEF here
            // still names something a USE may reach, which is then skipped, not an error.
            std::uint32_t node = kNoNode;
            if (attributes.hasAttribute(QLatin1String("DEF"))) {
                Kind kind = kindOf(name);
                node = addNode(isLeaf(kind) ? kind : Kind::Unknown, line, name);
                nodes_[node].complete = true;
                define(attributes, node);
            }
            open.push_back({Mode::Skip, node});
            return;
        }
        case Mode::Live:
            break;
        }
        Node& parentNode = nodes_[parent.node];
        const bool grouping = isGrouping(parentNode.kind);
        if (attributes.hasAttribute(QLatin1String("USE"))) {
            const QString used = attributes.value(QLatin1String("USE")).toString();
            const auto it = defined_.constFind(used);
            if (it == defined_.cend())
                failAt(line, QStringLiteral("USE %1 names no node DEF'd before it")
                                 .arg(quotedToken(used.left(32).toStdString())));
            if (!nodes_[*it].complete)
                failAt(line, QStringLiteral("USE %1 names a node that contains it (a cycle)")
                                 .arg(quotedToken(used.left(32).toStdString())));
            if (!grouping || isChildField(attributes))
                parentNode.children.push_back(*it);
            open.push_back({Mode::Skip, kNoNode}); // a USE has no contents of its own
            return;
        }
        const Kind kind = kindOf(name);
        const bool metadata = name.startsWith(QLatin1String("Metadata")) &&
                              !attributes.hasAttribute(QLatin1String("containerField"));
        const std::uint32_t node = addNode(kind, line, name);
        define(attributes, node);
        if (!grouping || (!metadata && isChildField(attributes)))
            nodes_[parent.node].children.push_back(node);
        Node& n = nodes_[node];
        if (kind == Kind::Transform || isGeometry(kind) || kind == Kind::Coordinate ||
            kind == Kind::Normal || kind == Kind::TextureCoordinate || kind == Kind::Switch) {
            n.attributes.reserve(std::size_t(attributes.size()));
            for (const QXmlStreamAttribute& a : attributes)
                n.attributes.emplace_back(a.name().toString(), a.value().toString());
        }
        if (kind == Kind::Transform) {
            transforms_.push_back(transformOf(n));
            n.transform = int(transforms_.size() - 1);
            n.attributes.clear();
        } else if (kind == Kind::Switch) {
            const std::vector<std::int64_t> choice = integers(n, "whichChoice");
            if (choice.size() > 1)
                failAt(line, QStringLiteral("Switch whichChoice needs 1 number, it has %1")
                                 .arg(choice.size()));
            n.choice = choice.empty() ? -1 : choice[0];
            n.attributes.clear();
        }
        const bool hasChildren =
            isGrouping(kind) || kind == Kind::Shape ||
            (isGeometry(kind) && kind != Kind::LinesOrPoints && kind != Kind::Unread);
        open.push_back({hasChildren ? Mode::Live : Mode::Skip, node});
    }

    void endElement(std::vector<Open>& open) {
        const Open closing = open.back();
        open.pop_back();
        if (closing.node == kNoNode)
            return;
        Node& node = nodes_[closing.node];
        if (node.complete)
            return;
        std::uint64_t expanded = 1;
        for (std::uint32_t child : node.children)
            expanded = std::min(kSaturated, expanded + nodes_[child].expanded);
        node.expanded = expanded;
        node.complete = true;
    }

    void parseDocument() {
        QXmlStreamReader xml(QByteArray::fromRawData(data_, qsizetype(size_)));
        std::vector<Open> open;
        bool rootClosed = false;
        while (!xml.atEnd() && !rootClosed) {
            switch (xml.readNext()) {
            case QXmlStreamReader::StartElement:
                startElement(xml, open);
                break;
            case QXmlStreamReader::EndElement:
                if (!open.empty())
                    endElement(open);
                rootClosed = open.empty();
                break;
            default: // text, comments, processing instructions, the DTD
                break;
            }
        }
        if (xml.hasError()) {
            // QXmlStreamReader decodes ahead and reports bad UTF-8 on line 1: name its own line.
            if (const std::optional<std::size_t> bad = invalidUtf8(data_, size_)) {
                const auto byte = unsigned(static_cast<unsigned char>(data_[*bad]));
                failAt(lineAt(data_, *bad),
                       QStringLiteral("byte 0x%1 is not UTF-8 text (the encoding of an XML file "
                                      "that declares no other)")
                           .arg(QString::number(byte, 16).toUpper().rightJustified(
                               2, QLatin1Char('0'))));
            }
            QString reason = xml.errorString().simplified();
            if (reason.size() > 120)
                reason = reason.left(117) + QStringLiteral("...");
            if (open.empty() && !rootClosed)
                failAt(xml.lineNumber(), QStringLiteral("not an XML file (%1)").arg(reason));
            failAt(xml.lineNumber(), QStringLiteral("the XML is not well-formed: %1").arg(reason));
        }
        if (!rootClosed)
            throw Failure{
                QStringLiteral("line %1: the file holds no <X3D> element").arg(xml.lineNumber())};
    }

    // The scene, walked.

    void visit(std::uint32_t index, const Eigen::Matrix4d& world, std::size_t depth) {
        const Node& node = nodes_[index];
        if (depth > kMaxDepth)
            failAt(node.line, QStringLiteral("the scene nests deeper than %1 levels (with its "
                                             "USEs)")
                                  .arg(kMaxDepth));
        switch (node.kind) {
        case Kind::Scene:
        case Kind::Group:
            for (std::uint32_t child : node.children)
                visit(child, world, depth + 1);
            return;
        case Kind::Transform: {
            const Eigen::Matrix4d local = world * transforms_[std::size_t(node.transform)];
            for (std::uint32_t child : node.children)
                visit(child, local, depth + 1);
            return;
        }
        case Kind::Switch:
            if (node.choice >= 0 && std::uint64_t(node.choice) < node.children.size())
                visit(node.children[std::size_t(node.choice)], world, depth + 1);
            return;
        case Kind::Lod:
            if (!node.children.empty())
                visit(node.children.front(), world, depth + 1);
            return;
        case Kind::Shape:
            addShape(node, world);
            return;
        case Kind::Inline:
            ++warnings_.inlines;
            return;
        case Kind::Prototype:
            ++warnings_.prototypes;
            return;
        case Kind::Ignored:
        case Kind::Coordinate:
        case Kind::Normal:
        case Kind::TextureCoordinate:
            return;
        case Kind::Unknown:
            ++warnings_.unknown[node.name];
            return;
        default:
            if (isGeometry(node.kind))
                ++warnings_.outsideShape;
            return;
        }
    }

    void addShape(const Node& shape, const Eigen::Matrix4d& world) {
        ++shapesSeen_;
        std::uint32_t geometryIndex = kNoNode, unknown = kNoNode;
        for (std::uint32_t child : shape.children) {
            if (isGeometry(nodes_[child].kind)) {
                geometryIndex = child;
                break;
            }
            if (nodes_[child].kind == Kind::Unknown && unknown == kNoNode)
                unknown = child; // most likely a geometry node of a component not read here
        }
        if (geometryIndex == kNoNode) {
            if (unknown != kNoNode)
                ++warnings_.unknown[nodes_[unknown].name];
            return;
        }
        const Node& node = nodes_[geometryIndex];
        if (node.kind == Kind::LinesOrPoints) {
            ++warnings_.linesOrPoints[node.name];
            ++skippedPrimitives_;
            return;
        }
        if (node.kind == Kind::Unread) {
            ++warnings_.unread[node.name];
            return;
        }
        const Geometry& g = geometry(geometryIndex);
        skippedPrimitives_ += g.skipped;
        warnings_.degenerate += g.skipped;
        if (g.indices.empty())
            return;
        const std::uint64_t triangles = g.indices.size() / 3;
        if (triangles > maxTriangles_ - std::min(maxTriangles_, triangles_))
            failAt(node.line,
                   QStringLiteral("the scene holds more than %1 triangles").arg(maxTriangles_));
        triangles_ += triangles;
        const std::size_t vertices = g.positions.size() / 3;
        const std::size_t first = out_.positions.size() / 3;
        if (std::uint64_t(first) + vertices >= std::numeric_limits<std::uint32_t>::max())
            failAt(node.line, QStringLiteral("the scene holds more vertices than 32-bit indices "
                                             "reach"));
        const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
        const Eigen::Vector3d offset = world.topRightCorner<3, 1>();
        // No reserve here: one of exactly the size needed per instance would copy the whole
        // output again for each of many small instances; push_back grows it geometrically.
        for (std::size_t v = 0; v < vertices; ++v) {
            const Eigen::Vector3d q =
                linear * Eigen::Vector3d(g.positions[3 * v], g.positions[3 * v + 1],
                                         g.positions[3 * v + 2]) +
                offset;
            if (!q.allFinite() ||
                q.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max()))
                failAt(node.line, QStringLiteral("%1 point %2 is not a finite float after the "
                                                 "transforms above it")
                                      .arg(node.name)
                                      .arg(v));
            out_.positions.insert(out_.positions.end(), {float(q[0]), float(q[1]), float(q[2])});
        }
        out_.normals.resize(out_.positions.size(), 0.0f);
        if (!g.normals.empty()) {
            anyNormals_ = true;
            Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
            if (!normalMatrix.allFinite())
                normalMatrix = Eigen::Matrix3d::Identity(); // a flat transform: its area is 0
            for (std::size_t v = 0; v < vertices; ++v) {
                Eigen::Vector3d n =
                    normalMatrix *
                    Eigen::Vector3d(g.normals[3 * v], g.normals[3 * v + 1], g.normals[3 * v + 2]);
                n = (n.allFinite() && n.norm() > 0.0) ? n.normalized() : Eigen::Vector3d::Zero();
                for (int c = 0; c < 3; ++c)
                    out_.normals[3 * (first + v) + std::size_t(c)] = float(n[c]);
            }
        }
        out_.uv.resize(out_.positions.size() / 3 * 2, 0.0f);
        if (!g.uv.empty()) {
            anyUv_ = true;
            std::copy(g.uv.begin(), g.uv.end(), out_.uv.begin() + std::ptrdiff_t(2 * first));
        }
        // A mirroring transform turns the surface inside out: turn the winding back.
        const bool mirrored = linear.determinant() < 0.0;
        const auto base = std::uint32_t(first);
        for (std::size_t k = 0; k < g.indices.size(); k += 3) {
            const std::uint32_t a = base + g.indices[k];
            std::uint32_t b = base + g.indices[k + 1], c = base + g.indices[k + 2];
            if (mirrored)
                std::swap(b, c);
            out_.indices.insert(out_.indices.end(), {a, b, c});
        }
        ++out_.shapes;
    }

    // Geometry nodes, built once each.

    /// The child of a geometry node of the given kind (its coord, normal or texCoord field).
    const Node* childOf(const Node& node, Kind kind) const {
        for (std::uint32_t child : node.children)
            if (nodes_[child].kind == kind)
                return &nodes_[child];
        return nullptr;
    }

    /// The numbers of a Coordinate's point, a Normal's vector or a TextureCoordinate's point, in
    /// groups of `width`, parsed once however many geometries share the node.
    const std::vector<double>& vectors(const Node* node, int width) {
        static const std::vector<double> none;
        if (!node)
            return none;
        const auto index = std::uint32_t(node - nodes_.data());
        if (const auto it = vectorCache_.find(index); it != vectorCache_.end())
            return it->second;
        const char* field = node->kind == Kind::Normal ? "vector" : "point";
        std::vector<double> values = doubles(*node, field);
        if (values.size() / std::size_t(width) >= kNoNode)
            failAt(node->line, QStringLiteral("%1 holds more points than 32-bit indices reach")
                                   .arg(fieldName(*node, field)));
        if (values.size() % std::size_t(width) != 0)
            failAt(node->line, QStringLiteral("%1 holds %2 numbers, not a whole number of %3D "
                                              "%4")
                                   .arg(fieldName(*node, field))
                                   .arg(values.size())
                                   .arg(width)
                                   .arg(node->kind == Kind::Normal ? QStringLiteral("vectors")
                                                                   : QStringLiteral("points")));
        return vectorCache_.emplace(index, std::move(values)).first->second;
    }

    void checkTriangles(const Node& node, std::uint64_t triangles) const {
        if (triangles > maxTriangles_)
            failAt(node.line, QStringLiteral("%1 holds more than %2 triangles")
                                  .arg(node.name)
                                  .arg(maxTriangles_));
    }

    const Geometry& geometry(std::uint32_t index) {
        if (const auto it = geometryCache_.find(index); it != geometryCache_.end())
            return it->second;
        Geometry g = build(nodes_[index]);
        return geometryCache_.emplace(index, std::move(g)).first->second;
    }

    Geometry build(const Node& node) {
        switch (node.kind) {
        case Kind::Box:
            return box(node);
        case Kind::Sphere:
            return sphere(node);
        case Kind::Cylinder:
        case Kind::Cone:
            return cylinder(node);
        default:
            return mesh(node);
        }
    }

    /// The triangle sets: their corners as coordinate indices, then the vertices those use.
    Geometry mesh(const Node& node) {
        Geometry g;
        const Node* coordinate = childOf(node, Kind::Coordinate);
        if (!coordinate)
            return g; // no coordinates: nothing to draw, by the spec
        const std::vector<double>& points = vectors(coordinate, 3);
        const std::size_t pointCount = points.size() / 3;
        const bool ccw = boolean(node, "ccw", true);
        const bool normalPerVertex = boolean(node, "normalPerVertex", true);
        std::vector<std::uint32_t> corners; // 3 a triangle, indices into points
        std::vector<std::int64_t> index;
        // Whether a Normal or TextureCoordinate may be taken per coordinate: an index field that
        // is absent or the same as the coordinates'.
        bool normalsPerPoint = normalPerVertex, uvPerPoint = true;

        auto checkIndex = [&](std::int64_t i, const char* field) -> std::uint32_t {
            if (i < 0 || std::uint64_t(i) >= pointCount)
                failAt(node.line, QStringLiteral("%1 %2 is outside the %3 points of its "
                                                 "Coordinate")
                                      .arg(fieldName(node, field))
                                      .arg(i)
                                      .arg(pointCount));
            return std::uint32_t(i);
        };
        auto consecutive = [&](std::uint64_t count, const char* field) {
            if (count > pointCount)
                failAt(node.line, QStringLiteral("%1 needs %2 points, its Coordinate has %3")
                                      .arg(fieldName(node, field))
                                      .arg(count)
                                      .arg(pointCount));
        };
        // Runs of an index list between -1 separators, as [begin, end) offsets.
        auto runs = [&](const std::vector<std::int64_t>& list, const char* field) {
            std::vector<std::pair<std::size_t, std::size_t>> out;
            std::size_t start = 0;
            for (std::size_t k = 0; k <= list.size(); ++k) {
                if (k == list.size() || list[k] == -1) {
                    if (k > start) // "-1 -1" holds no polygon at all
                        out.emplace_back(start, k);
                    start = k + 1;
                } else {
                    checkIndex(list[k], field);
                }
            }
            return out;
        };
        auto strips = [&](std::uint64_t first, std::uint64_t count, bool fan) {
            // Strips alternate their winding; both kinds drop the zero-area triangles that join
            // strips.
            for (std::uint64_t k = 2; k < count; ++k) {
                std::uint32_t a = std::uint32_t(first + k - 2), b = std::uint32_t(first + k - 1),
                              c = std::uint32_t(first + k);
                if (fan)
                    a = std::uint32_t(first);
                else if (k % 2 == 1)
                    std::swap(a, b);
                corners.insert(corners.end(), {a, b, c});
            }
        };

        switch (node.kind) {
        case Kind::IndexedFaceSet: {
            index = integers(node, "coordIndex");
            const auto polygons = runs(index, "coordIndex");
            std::uint64_t triangles = 0;
            for (const auto& [begin, end] : polygons)
                triangles += end - begin >= 3 ? end - begin - 2 : 0;
            checkTriangles(node, triangles);
            corners.reserve(3 * triangles);
            std::vector<Eigen::Vector3d> polygon;
            std::vector<std::uint32_t> order;
            for (const auto& [begin, end] : polygons) {
                if (end - begin < 3) {
                    ++g.skipped;
                    continue;
                }
                polygon.clear();
                for (std::size_t k = begin; k < end; ++k) {
                    const double* p = &points[3 * std::size_t(index[k])];
                    polygon.emplace_back(p[0], p[1], p[2]);
                }
                order.clear();
                triangulatePolygon(polygon, order);
                for (std::uint32_t k : order)
                    corners.push_back(std::uint32_t(index[begin + k]));
            }
            normalsPerPoint = normalPerVertex && (!attributeOf(node, "normalIndex") ||
                                                  integers(node, "normalIndex") == index);
            uvPerPoint =
                !attributeOf(node, "texCoordIndex") || integers(node, "texCoordIndex") == index;
            break;
        }
        case Kind::IndexedTriangleSet:
        case Kind::IndexedQuadSet: {
            const std::size_t n = node.kind == Kind::IndexedTriangleSet ? 3 : 4;
            index = integers(node, "index");
            for (std::int64_t i : index)
                checkIndex(i, "index");
            checkTriangles(node, index.size() / n * (n - 2));
            corners.reserve(index.size() / n * 3 * (n - 2));
            for (std::size_t k = 0; k + n <= index.size(); k += n) {
                corners.insert(corners.end(), {std::uint32_t(index[k]), std::uint32_t(index[k + 1]),
                                               std::uint32_t(index[k + 2])});
                if (n == 4)
                    corners.insert(corners.end(),
                                   {std::uint32_t(index[k]), std::uint32_t(index[k + 2]),
                                    std::uint32_t(index[k + 3])});
            }
            if (index.size() % n)
                ++g.skipped; // an incomplete last triangle or quad
            break;
        }
        case Kind::IndexedTriangleStripSet:
        case Kind::IndexedTriangleFanSet: {
            index = integers(node, "index");
            const auto list = runs(index, "index");
            std::uint64_t triangles = 0;
            for (const auto& [begin, end] : list)
                triangles += end - begin >= 3 ? end - begin - 2 : 0;
            checkTriangles(node, triangles);
            // The strips as runs of consecutive entries of `index`, then mapped through it.
            corners.reserve(3 * triangles);
            for (const auto& [begin, end] : list) {
                if (end - begin < 3) {
                    ++g.skipped;
                    continue;
                }
                const std::size_t from = corners.size();
                strips(begin, end - begin, node.kind == Kind::IndexedTriangleFanSet);
                for (std::size_t k = from; k < corners.size(); ++k)
                    corners[k] = std::uint32_t(index[corners[k]]);
            }
            break;
        }
        case Kind::TriangleSet:
        case Kind::QuadSet: {
            const std::size_t n = node.kind == Kind::TriangleSet ? 3 : 4;
            checkTriangles(node, pointCount / n * (n - 2));
            corners.reserve(pointCount / n * 3 * (n - 2));
            for (std::size_t k = 0; k + n <= pointCount; k += n) {
                const auto p = std::uint32_t(k);
                corners.insert(corners.end(), {p, p + 1, p + 2});
                if (n == 4)
                    corners.insert(corners.end(), {p, p + 2, p + 3});
            }
            if (pointCount % n)
                ++g.skipped;
            break;
        }
        case Kind::TriangleStripSet:
        case Kind::TriangleFanSet: {
            const char* field = node.kind == Kind::TriangleStripSet ? "stripCount" : "fanCount";
            const std::vector<std::int64_t> counts = integers(node, field);
            std::uint64_t total = 0, triangles = 0;
            for (std::int64_t count : counts) {
                if (count < 0)
                    failAt(
                        node.line,
                        QStringLiteral("%1 %2 is negative").arg(fieldName(node, field)).arg(count));
                total += std::uint64_t(count); // each at most 2^31: no overflow in 64 bits
                triangles += count >= 3 ? std::uint64_t(count) - 2 : 0;
                consecutive(total, field);
            }
            checkTriangles(node, triangles);
            corners.reserve(3 * triangles);
            std::uint64_t first = 0;
            for (std::int64_t count : counts) {
                if (count < 3)
                    ++g.skipped;
                else
                    strips(first, std::uint64_t(count), node.kind == Kind::TriangleFanSet);
                first += std::uint64_t(count);
            }
            break;
        }
        default:
            break;
        }
        if (!ccw) // clockwise in the file: turned so that the output is counter-clockwise
            for (std::size_t k = 0; k < corners.size(); k += 3)
                std::swap(corners[k + 1], corners[k + 2]);

        // Zero-area triangles that strips and fans use to join are left out.
        VertexMap map(pointCount, corners.size());
        g.indices.reserve(corners.size());
        for (std::size_t k = 0; k + 2 < corners.size(); k += 3) {
            const std::uint32_t a = corners[k], b = corners[k + 1], c = corners[k + 2];
            const bool joining = (node.kind == Kind::IndexedTriangleStripSet ||
                                  node.kind == Kind::IndexedTriangleFanSet) &&
                                 (a == b || b == c || a == c);
            if (joining)
                continue;
            g.indices.insert(g.indices.end(), {map(a), map(b), map(c)});
        }
        const std::vector<std::uint32_t>& sources = map.sources();
        g.positions.reserve(3 * sources.size());
        for (std::uint32_t s : sources)
            g.positions.insert(g.positions.end(),
                               {points[3 * std::size_t(s)], points[3 * std::size_t(s) + 1],
                                points[3 * std::size_t(s) + 2]});
        if (sources.empty())
            return g;
        // Normals and texture coordinates only where they belong to the coordinates one to one.
        const Node* normal = normalsPerPoint ? childOf(node, Kind::Normal) : nullptr;
        const std::vector<double>& normals = vectors(normal, 3);
        if (normal && normals.size() / 3 >= pointCount) {
            g.normals.reserve(3 * sources.size());
            for (std::uint32_t s : sources)
                for (int c = 0; c < 3; ++c)
                    g.normals.push_back(float(normals[3 * std::size_t(s) + std::size_t(c)]));
        }
        const Node* texCoord = uvPerPoint ? childOf(node, Kind::TextureCoordinate) : nullptr;
        const std::vector<double>& uv = vectors(texCoord, 2);
        if (texCoord && uv.size() / 2 >= pointCount) {
            g.uv.reserve(2 * sources.size());
            for (std::uint32_t s : sources)
                for (int c = 0; c < 2; ++c)
                    g.uv.push_back(float(uv[2 * std::size_t(s) + std::size_t(c)]));
        }
        return g;
    }

    static double positive(const Node& node, const char* field, double value) {
        if (!(value > 0.0))
            failAt(node.line, QStringLiteral("%1 is %2, not a positive length")
                                  .arg(fieldName(node, field))
                                  .arg(value));
        return value;
    }

    Geometry box(const Node& node) {
        const std::vector<double> size = fixed(node, "size", 3, {2, 2, 2});
        Geometry g;
        for (int v = 0; v < 8; ++v)
            for (int c = 0; c < 3; ++c)
                g.positions.push_back((v >> c & 1 ? 0.5 : -0.5) *
                                      positive(node, "size", size[std::size_t(c)]));
        // Vertex v has x, y, z at its bits 0, 1, 2; each face counter-clockwise from outside.
        static const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
        for (const auto& f : faces)
            g.indices.insert(g.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
        return g;
    }

    /// A ring of kSegments points at height y, radius r (counter-clockwise seen from +y's
    /// opposite: x = r cos t, z = r sin t).
    static std::uint32_t ring(Geometry& g, double r, double y) {
        const auto first = std::uint32_t(g.positions.size() / 3);
        for (int k = 0; k < kSegments; ++k) {
            const double t = 2.0 * std::numbers::pi * k / kSegments;
            g.positions.insert(g.positions.end(), {r * std::cos(t), y, r * std::sin(t)});
        }
        return first;
    }

    static std::uint32_t point(Geometry& g, double y) {
        g.positions.push_back(0.0);
        g.positions.push_back(y);
        g.positions.push_back(0.0);
        return std::uint32_t(g.positions.size() / 3 - 1);
    }

    /// The quads between an upper and a lower ring, outward.
    static void band(Geometry& g, std::uint32_t upper, std::uint32_t lower) {
        for (std::uint32_t k = 0; k < std::uint32_t(kSegments); ++k) {
            const std::uint32_t next = (k + 1) % kSegments;
            g.indices.insert(g.indices.end(), {lower + k, upper + k, upper + next, lower + k,
                                               upper + next, lower + next});
        }
    }

    /// A fan from a pole or a cap's centre; `up`: the fan faces +y.
    static void fan(Geometry& g, std::uint32_t hub, std::uint32_t rim, bool up) {
        for (std::uint32_t k = 0; k < std::uint32_t(kSegments); ++k) {
            const std::uint32_t next = (k + 1) % kSegments;
            if (up)
                g.indices.insert(g.indices.end(), {hub, rim + next, rim + k});
            else
                g.indices.insert(g.indices.end(), {hub, rim + k, rim + next});
        }
    }

    Geometry sphere(const Node& node) {
        const double r = positive(node, "radius", single(node, "radius", 1.0));
        Geometry g;
        g.positions.reserve(3 * ((kRings - 1) * kSegments + 2));
        const std::uint32_t north = point(g, r);
        std::uint32_t upper = 0;
        for (int j = 1; j < kRings; ++j) {
            const double phi = std::numbers::pi * j / kRings;
            const std::uint32_t lower = ring(g, r * std::sin(phi), r * std::cos(phi));
            if (j == 1)
                fan(g, north, lower, true);
            else
                band(g, upper, lower);
            upper = lower;
        }
        fan(g, point(g, -r), upper, false);
        return g;
    }

    /// A Cylinder, or a Cone (a cylinder whose top ring is its apex).
    Geometry cylinder(const Node& node) {
        const bool cone = node.kind == Kind::Cone;
        const double h = positive(node, "height", single(node, "height", 2.0));
        const double r = cone ? positive(node, "bottomRadius", single(node, "bottomRadius", 1.0))
                              : positive(node, "radius", single(node, "radius", 1.0));
        const bool side = boolean(node, "side", true);
        const bool bottom = boolean(node, "bottom", true);
        const bool top = !cone && boolean(node, "top", true);
        Geometry g;
        const std::uint32_t lower = ring(g, r, -h / 2);
        if (cone) {
            const std::uint32_t apex = side ? point(g, h / 2) : 0;
            for (std::uint32_t k = 0; side && k < std::uint32_t(kSegments); ++k)
                g.indices.insert(g.indices.end(), {lower + k, apex, lower + (k + 1) % kSegments});
        } else if (side || top) {
            const std::uint32_t upper = ring(g, r, h / 2);
            if (side)
                band(g, upper, lower);
            if (top)
                fan(g, point(g, h / 2), upper, true);
        }
        if (bottom)
            fan(g, point(g, -h / 2), lower, false);
        if (g.indices.empty())
            g.positions.clear();
        return g;
    }

    const char* data_;
    std::size_t size_;
    std::uint64_t maxTriangles_;
    std::vector<Node> nodes_;
    std::vector<Eigen::Matrix4d> transforms_;
    QHash<QString, std::uint32_t> defined_;
    std::uint32_t scene_ = kNoNode;
    bool unitRead_ = false;
    std::unordered_map<std::uint32_t, std::vector<double>> vectorCache_;
    std::unordered_map<std::uint32_t, Geometry> geometryCache_;
    std::uint64_t triangles_ = 0;
    std::size_t shapesSeen_ = 0;
    std::size_t skippedPrimitives_ = 0;
    Warnings warnings_;
    bool anyNormals_ = false;
    bool anyUv_ = false;
    X3dMesh out_;
};

/// The bytes after a UTF-8 byte order mark.
std::string_view withoutBom(const char* data, std::size_t size) {
    std::string_view bytes(data, size);
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF")
        bytes.remove_prefix(3);
    return bytes;
}

} // namespace

std::optional<X3dMesh> parseX3d(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                QString* error) {
    auto fail = [&](const QString& message) -> std::optional<X3dMesh> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const std::string_view bytes = withoutBom(data, size);
    if (bytes.substr(0, 4) == "#X3D" || bytes.substr(0, 5) == "#VRML")
        return fail(QStringLiteral("line 1: the file is in X3D's classic VRML encoding (it begins "
                                   "with %1), which is not read: save it as X3D XML (.x3d)")
                        .arg(bytes.substr(0, 4) == "#X3D" ? QStringLiteral("#X3D")
                                                          : QStringLiteral("#VRML")));
    if (bytes.substr(0, 4) == std::string_view("\xE0\x00\x00\x01", 4))
        return fail(QStringLiteral("line 1: the file is binary X3D (Fast Infoset, .x3db), which "
                                   "is not read: save it as X3D XML (.x3d)"));
    if (bytes.substr(0, 2) == "\x1F\x8B")
        return fail(QStringLiteral("line 1: the file is gzip-compressed (.x3dz), which is not "
                                   "read: uncompress it first"));
    if (size == 0)
        return fail(QStringLiteral("the file is empty"));
    if (size > std::size_t(std::numeric_limits<qsizetype>::max()))
        return fail(QStringLiteral("the file is too large for the X3D reader"));
    try {
        return Reader(data, size, maxTriangles).read();
    } catch (const Failure& failure) {
        return fail(failure.message);
    } catch (const std::bad_alloc&) {
        return fail(QStringLiteral("out of memory reading the X3D file"));
    }
}

bool looksLikeX3d(const char* data, std::size_t size) {
    const std::string_view head(data, std::min<std::size_t>(size, 1024));
    for (std::size_t at = head.find("<X3D"); at != std::string_view::npos;
         at = head.find("<X3D", at + 1)) {
        const std::size_t after = at + 4;
        if (after >= head.size())
            return false;
        const char c = head[after];
        if (c == '>' || c == '/' || c == ' ' || c == '\t' || c == '\n' || c == '\r')
            return true;
    }
    return false;
}

} // namespace interchange::detail
