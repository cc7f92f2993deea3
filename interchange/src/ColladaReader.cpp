// ColladaReader: see ColladaReader.h. The XML is read once, start to end, into the few things a
// mesh needs (float arrays, sources, vertices, primitives, nodes, controllers, visual scenes), each
// kept by id in a hash; numbers are parsed as their element ends. The scene is then counted before
// anything is built: every node's triangles once (memoized, so a node that instance_node shares
// many times, even exponentially, costs one count), which puts the triangle limit before any
// memory is reserved and finds cycles and over-deep nesting. Each geometry the scene uses is
// triangulated once, in its own space; each instance then transforms that copy.
#include "ColladaReader.h"

#include <Eigen/Geometry>

#include <QHash>
#include <QXmlStreamReader>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

namespace interchange::detail {

namespace {

// Nesting of XML elements, and of nodes through instance_node: the project's limit elsewhere.
constexpr int kMaxDepth = 256;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 48; // counts, strides, offsets
constexpr std::size_t kMaxAttributes = 256; // on one element; namespaces declared in the file
constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

struct Failure {
    qint64 line; // 0: the message names no line of the file
    QString message;
};

[[noreturn]] void fail(qint64 line, const QString& message) {
    throw Failure{line, message};
}

std::uint64_t addSat(std::uint64_t a, std::uint64_t b) {
    return a > kSaturated - b ? kSaturated : a + b;
}

std::uint64_t mulSat(std::uint64_t a, std::uint64_t b) {
    return a != 0 && b > kSaturated / a ? kSaturated : a * b;
}

bool isXmlSpace(QChar c) {
    return c == u' ' || c == u'\t' || c == u'\n' || c == u'\r';
}

/// Qt's text for a message: control characters (which a broken file may hold, and Qt quotes)
/// written as \xNN, so that the message stays one printable line.
QString printable(const QString& text) {
    QString out;
    for (const QChar c : text) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            out += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            out += c;
    }
    return out;
}

/// A token of the file for a message: in quotes, cut after 24 characters.
QString quoted(QStringView token) {
    const QByteArray bytes = printable(token.left(25).toString()).toUtf8();
    return quotedToken(std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

/// Calls f(token, line) for each whitespace-separated token of `text`, which begins on `line`.
template <class F> void forEachToken(QStringView text, qint64 line, F&& f) {
    const qsizetype n = text.size();
    qsizetype at = 0;
    while (at < n) {
        while (at < n && isXmlSpace(text[at])) {
            if (text[at] == u'\n')
                ++line;
            ++at;
        }
        qsizetype end = at;
        while (end < n && !isXmlSpace(text[end]))
            ++end;
        if (end > at)
            f(text.mid(at, end - at), line);
        at = end;
    }
}

/// The token as ASCII in `buffer` (without a leading '+', which from_chars does not take); false
/// where it cannot be a number (too long, or not ASCII).
constexpr qsizetype kTokenChars = 128;
bool asciiToken(QStringView token, char (&buffer)[kTokenChars], std::size_t& length) {
    if (token.startsWith(u'+'))
        token = token.mid(1);
    if (token.isEmpty() || token.size() >= kTokenChars)
        return false;
    for (qsizetype k = 0; k < token.size(); ++k) {
        const char16_t c = token[k].unicode();
        if (c > 127)
            return false;
        buffer[k] = char(c);
    }
    length = std::size_t(token.size());
    return true;
}

/// A finite number of the file; `what` names where it is ("<matrix>").
double parseReal(QStringView token, qint64 line, const QString& what) {
    char buffer[kTokenChars];
    std::size_t length = 0;
    double value = 0.0;
    if (!asciiToken(token, buffer, length))
        fail(line, QStringLiteral("%1 in %2 is not a number").arg(quoted(token), what));
    const auto [end, ec] = std::from_chars(buffer, buffer + length, value);
    if (ec == std::errc::result_out_of_range)
        fail(line, QStringLiteral("%1 in %2 is not a finite number").arg(quoted(token), what));
    if (ec != std::errc() || end != buffer + length)
        fail(line, QStringLiteral("%1 in %2 is not a number").arg(quoted(token), what));
    if (!std::isfinite(value))
        fail(line, QStringLiteral("%1 in %2 is not a finite number").arg(quoted(token), what));
    return value;
}

/// An index or a count of the file's text: a whole number from 0 to 2^32 - 2.
std::uint32_t parseIndex(QStringView token, qint64 line, const QString& what) {
    char buffer[kTokenChars];
    std::size_t length = 0;
    long long value = 0;
    if (!asciiToken(token, buffer, length))
        fail(line, QStringLiteral("%1 in %2 is not a whole number").arg(quoted(token), what));
    const auto [end, ec] = std::from_chars(buffer, buffer + length, value);
    if (ec == std::errc::result_out_of_range)
        fail(line, QStringLiteral("%1 in %2 is too large").arg(quoted(token), what));
    if (ec != std::errc() || end != buffer + length)
        fail(line, QStringLiteral("%1 in %2 is not a whole number").arg(quoted(token), what));
    if (value < 0)
        fail(line, QStringLiteral("%1 in %2 is negative").arg(quoted(token), what));
    if (value >= static_cast<long long>(kNone))
        fail(line, QStringLiteral("%1 in %2 is too large").arg(quoted(token), what));
    return static_cast<std::uint32_t>(value);
}

/// Whole numbers of a <p> or <vcount>, with the lines they are on (one entry where the line
/// changes), so that a bad index found later names its own line.
struct IndexList {
    std::vector<std::uint32_t> values;
    std::vector<std::pair<std::size_t, qint64>> lines; // (first value on the line, line)

    void add(std::uint32_t value, qint64 line) {
        if (lines.empty() || lines.back().second != line)
            lines.emplace_back(values.size(), line);
        values.push_back(value);
    }
    qint64 lineOf(std::size_t k) const {
        auto it = std::upper_bound(lines.begin(), lines.end(), k,
                                   [](std::size_t v, const auto& e) { return v < e.first; });
        return it == lines.begin() ? 0 : std::prev(it)->second;
    }
};

struct FloatArray {
    QString id;
    qint64 line = 0;
    std::vector<float> values;
};

struct Accessor {
    bool present = false;
    QString array; // the float_array's id
    std::uint64_t count = 0, stride = 1, offset = 0;
    qint64 line = 0;
    const FloatArray* values = nullptr; // resolved and checked (checkedSource)
};

struct Source {
    QString id;
    qint64 line = 0;
    Accessor accessor;
    bool checked = false;
};

struct Input {
    QString semantic;
    QString source; // the url, '#id'
    std::uint64_t offset = 0;
    std::uint64_t set = 0;
    bool hasSet = false;
    qint64 line = 0;
};

struct Vertices {
    QString id;
    qint64 line = 0;
    std::vector<Input> inputs;
};

enum class Kind { Triangles, Polylist, Polygons, Tristrips, Trifans };

const char* elementName(Kind kind) {
    switch (kind) {
    case Kind::Triangles:
        return "triangles";
    case Kind::Polylist:
        return "polylist";
    case Kind::Polygons:
        return "polygons";
    case Kind::Tristrips:
        return "tristrips";
    case Kind::Trifans:
        return "trifans";
    }
    return "";
}

/// Where an attribute (normal or uv) of a corner comes from: a primitive input (its own index in
/// the tuple) or the mesh's <vertices> (the position's index).
struct Attribute {
    const Source* source = nullptr;
    bool fromVertices = false;
    std::uint64_t offset = 0;
};

struct Primitive {
    Kind kind = Kind::Triangles;
    qint64 line = 0;
    bool hasCount = false;
    std::uint64_t count = 0;
    std::vector<Input> inputs;
    IndexList p;                    // all <p> of the element, one after another
    std::vector<std::size_t> pEnds; // where each <p> ends in p (polygons, strips, fans)
    IndexList vcount;
    // Found by planning (Reader::plan):
    std::uint64_t stride = 1; // indices per corner: the largest input offset + 1
    std::uint64_t vertexOffset = 0;
    const Source* positions = nullptr;
    Attribute normals, uv;
};

/// A geometry triangulated in its own space, as its instances copy it: vertices shared by
/// POSITION index; normals and uv per vertex, or empty where the file gives a vertex none or more
/// than one.
struct LocalMesh {
    std::vector<double> positions;
    std::vector<float> normals, uv;
    std::vector<std::uint32_t> indices;
};

struct Geometry {
    QString id;
    qint64 line = 0;
    bool hasMesh = false;
    QString otherKind; // <spline>, <convex_mesh>, ... (not read)
    std::vector<Primitive> primitives;
    std::size_t lines = 0; // <lines>, <linestrips> (skipped)
    int state = 0;         // 0: not planned, 2: planned
    std::uint64_t triangles = 0;
    std::size_t skipped = 0; // degenerate polygons and line elements
    std::unique_ptr<LocalMesh> built;
};

struct Entry {
    enum Type { Geometry, Controller, Node, Child } type;
    QString url; // Geometry, Controller, Node: '#id'
    int target = -1;
    qint64 line = 0;
    std::uint64_t triangles = 0;
};

struct Node {
    QString id, name;
    qint64 line = 0;
    int local = -1; // its transform in Reader::matrices_; -1: none (most nodes of a big file)
    std::vector<Entry> entries;
    int state = 0; // 0: not counted, 1: being counted, 2: counted
    std::uint64_t triangles = 0;
    int height = 1; // the longest chain of nodes from here down, this one included
    // Where a chain of nodes with nothing but one node each ends (Reader::jump), and the chain's
    // transform in Reader::matrices_.
    int jumpTarget = -1;
    int jumpMatrix = -1;
};

struct Controller {
    QString id;
    qint64 line = 0;
    QString source; // the skin's or morph's source url
    qint64 sourceLine = 0;
    bool morph = false;
    Eigen::Matrix4d bind = Eigen::Matrix4d::Identity();
    int state = 0;
    int geometry = -1;
    Eigen::Matrix4d toGeometry = Eigen::Matrix4d::Identity(); // bind shapes down the chain
};

struct VisualScene {
    QString id;
    qint64 line = 0;
    std::vector<int> roots;
};

/// "1 geometry", "2 geometries".
QString counted(std::size_t n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(QLatin1String(n == 1 ? one : many));
}

QString label(const QString& id, const QString& name, qint64 line) {
    if (!id.isEmpty())
        return QStringLiteral("'%1'").arg(id);
    if (!name.isEmpty())
        return QStringLiteral("'%1'").arg(name);
    return QStringLiteral("at line %1").arg(line);
}

class Reader {
public:
    Reader(const char* data, std::size_t size, std::uint64_t maxTriangles)
        : bytes_(QByteArray::fromRawData(data, qsizetype(size))), xml_(bytes_),
          maxTriangles_(maxTriangles) {}

    ColladaMesh read() {
        readDocument();
        std::uint64_t total = 0;
        std::vector<Entry> roots;
        qint64 where = 0;
        QString what;
        if (sceneUrl_.isEmpty()) {
            // No scene: every geometry once, as it is.
            for (std::size_t g = 0; g < geometries_.size(); ++g)
                roots.push_back({Entry::Geometry, QString(), int(g), geometries_[g].line,
                                 planGeometry(int(g))});
            what = QStringLiteral("the file has no <scene>, and none in its %1")
                       .arg(counted(geometries_.size(), "<geometry>", "<geometry> elements"));
        } else {
            const int scene = resolve(sceneIds_, sceneUrl_, sceneLine_,
                                      QStringLiteral("<instance_visual_scene url=%1>"),
                                      QStringLiteral("<visual_scene>"));
            where = sceneLine_;
            for (int root : scenes_[std::size_t(scene)].roots)
                roots.push_back({Entry::Child, QString(), root, nodes_[std::size_t(root)].line,
                                 countNode(root, 1)});
            what = usedGeometries_ == 0
                       ? QStringLiteral("the visual scene %1 instantiates no geometry (the file "
                                        "has %2 <geometry>)")
                             .arg(label(scenes_[std::size_t(scene)].id, {}, sceneLine_))
                             .arg(geometries_.size())
                       : QStringLiteral("none in the %1 the scene uses")
                             .arg(counted(usedGeometries_, "geometry", "geometries"));
        }
        for (const Entry& e : roots)
            total = addSat(total, e.triangles);
        if (total > maxTriangles_)
            fail(where, QStringLiteral("%1 more than %2 triangles")
                            .arg(QLatin1String(sceneUrl_.isEmpty() ? "the file's geometries hold"
                                                                   : "the scene holds"))
                            .arg(maxTriangles_));
        if (total == 0) {
            if (geometries_.empty())
                what = QStringLiteral("the file has no <geometry>");
            if (skipped_ > 0)
                what += QStringLiteral(" (%1 skipped)")
                            .arg(counted(skipped_, "line element or degenerate polygon",
                                         "line elements or degenerate polygons"));
            if (nonMesh_ > 0)
                what += QStringLiteral(" (%1 not a <mesh>)")
                            .arg(counted(nonMesh_, "geometry is", "geometries are"));
            fail(0, QStringLiteral("no triangles: %1").arg(what));
        }
        out_.indices.reserve(std::size_t(3 * total));
        for (const Entry& e : roots) {
            if (e.triangles == 0)
                continue;
            if (e.type == Entry::Geometry)
                emitGeometry(e.target, Eigen::Matrix4d::Identity(), e.line);
            else
                emitNode(e.target, Eigen::Matrix4d::Identity(), 1);
        }
        if (!anyNormals_)
            out_.normals.clear();
        if (!anyUv_)
            out_.uv.clear();
        out_.skippedPrimitives = skipped_;
        addWarnings();
        return std::move(out_);
    }

private:
    // ---- XML ----

    QXmlStreamReader::TokenType next() {
        const QXmlStreamReader::TokenType token = xml_.readNext();
        switch (token) {
        case QXmlStreamReader::StartElement:
            if (++depth_ > kMaxDepth)
                fail(xml_.lineNumber(),
                     QStringLiteral("elements are nested deeper than %1 levels").arg(kMaxDepth));
            break;
        case QXmlStreamReader::EndElement:
            --depth_;
            break;
        case QXmlStreamReader::DTD:
            // Entities would let a small file expand into a huge text (4 KB per reference in
            // Qt): COLLADA files declare none.
            if (!xml_.entityDeclarations().isEmpty())
                fail(xml_.lineNumber(), QStringLiteral("the file declares XML entities "
                                                       "(<!ENTITY>), which are not read"));
            break;
        case QXmlStreamReader::Invalid:
            fail(xml_.lineNumber(), QStringLiteral("not well-formed XML: %1").arg(xmlProblem()));
        case QXmlStreamReader::EndDocument:
            fail(xml_.lineNumber(), QStringLiteral("the file ends inside <COLLADA>"));
        default:
            break;
        }
        return token;
    }

    /// Qt's reason for an XML error; a control character named by its code (Qt's message quotes
    /// it, which shows nothing).
    QString xmlProblem() const {
        if (xml_.error() == QXmlStreamReader::NotWellFormedError) {
            qint64 line = 1;
            for (qsizetype at = 0; at < bytes_.size(); ++at) {
                const auto c = static_cast<unsigned char>(bytes_[at]);
                if (c == '\n')
                    ++line;
                else if (line == xml_.lineNumber() && c < 0x20 && c != '\t' && c != '\r')
                    return QStringLiteral("control character 0x%1, which XML does not allow")
                        .arg(c, 2, 16, QLatin1Char('0'));
                else if (line > xml_.lineNumber())
                    break;
            }
        }
        return printable(xml_.errorString().left(160));
    }

    /// Reads past the end of the element whose start was just read.
    void skipElement() {
        const int depth = depth_;
        while (depth_ >= depth)
            next();
    }

    /// Calls onChild(name) at each child element's start; what onChild does not read of the child
    /// is skipped. Returns after the element's end.
    template <class F> void forEachChild(F&& onChild) {
        const int depth = depth_;
        for (;;) {
            const QXmlStreamReader::TokenType token = next();
            if (token == QXmlStreamReader::StartElement) {
                const int child = depth_;
                onChild(xml_.name());
                if (depth_ >= child)
                    skipElement();
            } else if (token == QXmlStreamReader::EndElement && depth_ < depth) {
                return;
            }
        }
    }

    /// Calls read() at each child element named `name` (a <library_*>'s entries); the other
    /// children are skipped.
    template <class F> void forEachChildNamed(QStringView name, F&& read) {
        forEachChild([&](QStringView child) {
            if (child == name)
                read();
        });
    }

    /// The text of the element whose start was just read (child elements skipped) and the line it
    /// begins on.
    struct Text {
        QString text;
        qint64 line = 0;
    };
    Text readText() {
        Text t;
        t.line = xml_.lineNumber();
        qint64 endLine = t.line;
        const int depth = depth_;
        for (;;) {
            const QXmlStreamReader::TokenType token = next();
            if (token == QXmlStreamReader::Characters) {
                const QStringView chunk = xml_.text();
                const qint64 chunkEnd = xml_.lineNumber();
                const qint64 chunkStart = chunkEnd - chunk.count(u'\n');
                if (t.text.isEmpty())
                    t.line = chunkStart;
                else // a comment or a child between the chunks: keep the lines counted
                    for (qint64 l = endLine; l < chunkStart; ++l)
                        t.text += u'\n';
                t.text += chunk;
                endLine = chunkEnd;
            } else if (token == QXmlStreamReader::StartElement) {
                skipElement();
            } else if (token == QXmlStreamReader::EndElement && depth_ < depth) {
                return t;
            }
        }
    }

    /// Exactly `count` finite numbers of the current element (<matrix>, <translate>...).
    std::vector<double> readNumbers(std::size_t count, const QString& what) {
        const qint64 line = xml_.lineNumber();
        const Text t = readText();
        std::vector<double> values;
        forEachToken(t.text, t.line, [&](QStringView token, qint64 at) {
            if (values.size() == count)
                fail(at, QStringLiteral("%1 holds more than %2 numbers").arg(what).arg(count));
            values.push_back(parseReal(token, at, what));
        });
        if (values.size() != count)
            fail(line, QStringLiteral("%1 holds %2 numbers, not %3")
                           .arg(what)
                           .arg(values.size())
                           .arg(count));
        return values;
    }

    /// 16 numbers, row by row (as COLLADA writes a matrix).
    Eigen::Matrix4d readMatrix(const QString& what) {
        const std::vector<double> v = readNumbers(16, what);
        Eigen::Matrix4d m;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                m(r, c) = v[std::size_t(4 * r + c)];
        return m;
    }

    QString attribute(const char* name) const {
        return xml_.attributes().value(QLatin1String(name)).toString();
    }

    /// A whole-number attribute; `fallback` when absent.
    std::uint64_t countAttribute(const char* key, std::uint64_t fallback, bool* present = nullptr) {
        const QLatin1String name(key);
        const QXmlStreamAttributes attributes = xml_.attributes();
        if (present)
            *present = attributes.hasAttribute(name);
        if (!attributes.hasAttribute(name))
            return fallback;
        const QStringView text = attributes.value(name).trimmed();
        auto element = [&] {
            return QStringLiteral("<%1 %2=%3>")
                .arg(xml_.name().toString(), name.toString(), quoted(text));
        };
        char buffer[kTokenChars];
        std::size_t length = 0;
        std::uint64_t value = 0;
        if (!asciiToken(text, buffer, length))
            fail(xml_.lineNumber(), QStringLiteral("%1 is not a whole number").arg(element()));
        const auto [end, ec] = std::from_chars(buffer, buffer + length, value);
        if ((ec != std::errc() && ec != std::errc::result_out_of_range) || end != buffer + length)
            fail(xml_.lineNumber(), QStringLiteral("%1 is not a whole number").arg(element()));
        if (ec == std::errc::result_out_of_range || value > kMaxCount)
            fail(xml_.lineNumber(), QStringLiteral("%1 is too large").arg(element()));
        return value;
    }

    /// Keeps the first element of an id (a later one with the same id is counted and ignored).
    template <class List, class T> void keep(List& list, QHash<QString, int>& ids, T item) {
        if (!item.id.isEmpty()) {
            if (ids.contains(item.id))
                ++duplicateIds_;
            else
                ids.insert(item.id, int(list.size()));
        }
        list.push_back(std::move(item));
    }

    /// Qt's XML reader takes time quadratic in the attributes of an element (it compares each
    /// with the ones before) and in the namespace declarations in scope (looked up for every
    /// element): a fuzzer's megabyte of them runs for seconds. This pass over the bytes, linear,
    /// refuses more than kMaxAttributes of either before Qt sees them (COLLADA elements have a
    /// handful, files one or two namespaces). Comments, CDATA, processing instructions and the
    /// DOCTYPE are passed over; attribute values are quoted, so a '>' in one is no tag's end.
    void checkAttributeCounts() const {
        const std::string_view text(bytes_.constData(), std::size_t(bytes_.size()));
        qint64 line = 1;
        std::size_t namespaces = 0;
        auto skipTo = [&](std::size_t from, std::string_view end) {
            const std::size_t at = text.find(end, from);
            const std::size_t stop = at == std::string_view::npos ? text.size() : at + end.size();
            line += std::count(text.begin() + std::ptrdiff_t(from),
                               text.begin() + std::ptrdiff_t(stop), '\n');
            return stop;
        };
        std::size_t at = 0;
        while (at < text.size()) {
            const char c = text[at];
            if (c == '\n')
                ++line;
            if (c != '<') {
                ++at;
                continue;
            }
            const std::string_view rest = text.substr(at);
            if (rest.starts_with("<!--")) {
                at = skipTo(at + 4, "-->");
            } else if (rest.starts_with("<![CDATA[")) {
                at = skipTo(at + 9, "]]>");
            } else if (rest.starts_with("<?")) {
                at = skipTo(at + 2, "?>");
            } else {
                // A tag (or the DOCTYPE, whose internal subset is in brackets): to its '>'
                // outside quotes and brackets, counting the attributes ('=') on the way.
                const qint64 start = line;
                std::size_t attributes = 0;
                int brackets = 0;
                char quote = 0;
                std::size_t k = at + 1;
                for (; k < text.size(); ++k) {
                    const char d = text[k];
                    if (d == '\n')
                        ++line;
                    if (quote) {
                        if (d == quote)
                            quote = 0;
                    } else if (d == '"' || d == '\'') {
                        quote = d;
                    } else if (d == '[') {
                        ++brackets;
                    } else if (d == ']') {
                        --brackets;
                    } else if (d == '>' && brackets <= 0) {
                        break;
                    } else if (d == '=') {
                        ++attributes;
                    } else if (d == 'x' && text.substr(k).starts_with("xmlns") &&
                               isXmlSpace(QChar(text[k - 1]))) {
                        ++namespaces;
                    }
                }
                if (attributes > kMaxAttributes)
                    fail(start, QStringLiteral("an element has more than %1 attributes")
                                    .arg(kMaxAttributes));
                if (namespaces > kMaxAttributes)
                    fail(start, QStringLiteral("the file declares more than %1 XML namespaces")
                                    .arg(kMaxAttributes));
                at = k + 1;
            }
        }
    }

    void readDocument() {
        if (bytes_.isEmpty())
            fail(0, QStringLiteral("the file is empty"));
        checkAttributeCounts();
        for (;;) {
            const QXmlStreamReader::TokenType token = next();
            if (token == QXmlStreamReader::StartElement)
                break;
        }
        if (xml_.name() != u"COLLADA")
            fail(xml_.lineNumber(),
                 QStringLiteral("the root element is <%1>, not <COLLADA>: not a COLLADA file")
                     .arg(xml_.qualifiedName().left(40).toString()));
        forEachChild([&](QStringView name) {
            if (name == u"asset")
                readAsset();
            else if (name == u"library_geometries")
                forEachChildNamed(u"geometry", [&] { readGeometry(); });
            else if (name == u"library_visual_scenes")
                forEachChildNamed(u"visual_scene", [&] { readVisualScene(); });
            else if (name == u"library_nodes")
                forEachChildNamed(u"node", [&] { readNode(); });
            else if (name == u"library_controllers")
                forEachChildNamed(u"controller", [&] { readController(); });
            else if (name == u"scene")
                forEachChild([&](QStringView child) {
                    if (child == u"instance_visual_scene" && sceneUrl_.isEmpty()) {
                        sceneLine_ = xml_.lineNumber();
                        sceneUrl_ = attribute("url");
                        if (sceneUrl_.isEmpty())
                            fail(sceneLine_, QStringLiteral("<instance_visual_scene> has no url"));
                    }
                });
        });
        // What follows the root element is not read.
    }

    void readAsset() {
        forEachChild([&](QStringView name) {
            if (name == u"unit") {
                if (!xml_.attributes().hasAttribute(QLatin1String("meter")))
                    return; // the default, 1
                const QString text = attribute("meter").trimmed();
                const qint64 line = xml_.lineNumber();
                char buffer[kTokenChars];
                std::size_t length = 0;
                double meter = 0.0;
                bool ok = asciiToken(text, buffer, length);
                if (ok) {
                    const auto [end, ec] = std::from_chars(buffer, buffer + length, meter);
                    ok = ec == std::errc() && end == buffer + length;
                }
                if (!ok || !std::isfinite(meter) || !(meter > 0.0))
                    fail(line, QStringLiteral("<unit meter=%1> is not a positive number of metres")
                                   .arg(quoted(text)));
                out_.metresPerUnit = meter;
            } else if (name == u"up_axis") {
                const qint64 line = xml_.lineNumber();
                const QString axis = readText().text.trimmed();
                if (axis == u"X_UP")
                    out_.upAxis = 'X';
                else if (axis == u"Y_UP")
                    out_.upAxis = 'Y';
                else if (axis == u"Z_UP")
                    out_.upAxis = 'Z';
                else
                    fail(line, QStringLiteral("<up_axis> is %1, not X_UP, Y_UP or Z_UP")
                                   .arg(quoted(axis)));
            }
        });
    }

    // ---- geometry ----

    void readGeometry() {
        Geometry geometry;
        geometry.id = attribute("id");
        geometry.line = xml_.lineNumber();
        forEachChild([&](QStringView name) {
            if (name == u"mesh") {
                geometry.hasMesh = true;
                readMesh(geometry);
            } else if (name != u"asset" && name != u"extra" && geometry.otherKind.isEmpty()) {
                geometry.otherKind = name.toString();
            }
        });
        keep(geometries_, geometryIds_, std::move(geometry));
    }

    void readMesh(Geometry& geometry) {
        forEachChild([&](QStringView name) {
            if (name == u"source")
                readSource();
            else if (name == u"vertices")
                readVertices();
            else if (name == u"triangles")
                readPrimitive(geometry, Kind::Triangles);
            else if (name == u"polylist")
                readPrimitive(geometry, Kind::Polylist);
            else if (name == u"polygons")
                readPrimitive(geometry, Kind::Polygons);
            else if (name == u"tristrips")
                readPrimitive(geometry, Kind::Tristrips);
            else if (name == u"trifans")
                readPrimitive(geometry, Kind::Trifans);
            else if (name == u"lines" || name == u"linestrips")
                ++geometry.lines;
        });
    }

    void readSource() {
        Source source;
        source.id = attribute("id");
        source.line = xml_.lineNumber();
        forEachChild([&](QStringView name) {
            if (name == u"float_array") {
                readFloatArray();
            } else if (name == u"technique_common") {
                forEachChild([&](QStringView child) {
                    if (child != u"accessor" || source.accessor.present)
                        return;
                    Accessor& a = source.accessor;
                    a.present = true;
                    a.line = xml_.lineNumber();
                    a.array = attribute("source");
                    a.count = countAttribute("count", 0);
                    a.stride = countAttribute("stride", 1);
                    a.offset = countAttribute("offset", 0);
                });
            }
        });
        keep(sources_, sourceIds_, std::move(source));
    }

    void readFloatArray() {
        FloatArray array;
        array.id = attribute("id");
        array.line = xml_.lineNumber();
        bool hasCount = false;
        const std::uint64_t count = countAttribute("count", 0, &hasCount);
        const QString what = QStringLiteral("<float_array id='%1'>").arg(array.id.left(40));
        const Text t = readText();
        // The count is the file's: reserve no more than the text can hold.
        array.values.reserve(std::size_t(std::min<std::uint64_t>(count, t.text.size() / 2 + 1)));
        forEachToken(t.text, t.line, [&](QStringView token, qint64 line) {
            const double value = parseReal(token, line, what);
            const auto single = static_cast<float>(value);
            if (!std::isfinite(single))
                fail(line, QStringLiteral("%1 in %2 is beyond the range of a float")
                               .arg(quoted(token), what));
            array.values.push_back(single);
        });
        if (hasCount && array.values.size() < count)
            fail(array.line, QStringLiteral("%1 holds %2 numbers, its count says %3")
                                 .arg(what)
                                 .arg(array.values.size())
                                 .arg(count));
        if (hasCount && array.values.size() > count) {
            array.values.resize(std::size_t(count)); // what the accessors are written for
            ++longArrays_;
        }
        keep(arrays_, arrayIds_, std::move(array));
    }

    Input readInput() {
        Input input;
        input.line = xml_.lineNumber();
        input.semantic = attribute("semantic");
        input.source = attribute("source");
        input.offset = countAttribute("offset", 0);
        input.set = countAttribute("set", 0, &input.hasSet);
        return input;
    }

    void readVertices() {
        Vertices vertices;
        vertices.id = attribute("id");
        vertices.line = xml_.lineNumber();
        forEachChild([&](QStringView name) {
            if (name == u"input")
                vertices.inputs.push_back(readInput());
        });
        keep(vertices_, verticesIds_, std::move(vertices));
    }

    void readIndices(IndexList& into, const QString& what) {
        const Text t = readText();
        forEachToken(t.text, t.line, [&](QStringView token, qint64 line) {
            into.add(parseIndex(token, line, what), line);
        });
    }

    void readPrimitive(Geometry& geometry, Kind kind) {
        Primitive primitive;
        primitive.kind = kind;
        primitive.line = xml_.lineNumber();
        primitive.count = countAttribute("count", 0, &primitive.hasCount);
        const QString p = QStringLiteral("<p>");
        const bool perP = kind != Kind::Triangles && kind != Kind::Polylist;
        forEachChild([&](QStringView name) {
            if (name == u"input") {
                primitive.inputs.push_back(readInput());
            } else if (name == u"p") {
                readIndices(primitive.p, p);
                primitive.pEnds.push_back(primitive.p.values.size());
            } else if (name == u"vcount" && kind == Kind::Polylist) {
                readIndices(primitive.vcount, QStringLiteral("<vcount>"));
            } else if (name == u"ph" && kind == Kind::Polygons) {
                // A polygon with holes: its outer <p> only (the holes, <h>, are not cut).
                ++holes_;
                bool outer = false;
                forEachChild([&](QStringView child) {
                    if (child == u"p" && !outer) {
                        outer = true;
                        readIndices(primitive.p, p);
                        primitive.pEnds.push_back(primitive.p.values.size());
                    }
                });
            }
        });
        if (!perP)
            primitive.pEnds.clear();
        geometry.primitives.push_back(std::move(primitive));
    }

    // ---- scene ----

    void readVisualScene() {
        VisualScene scene;
        scene.id = attribute("id");
        scene.line = xml_.lineNumber();
        forEachChild([&](QStringView name) {
            if (name == u"node")
                scene.roots.push_back(readNode());
        });
        keep(scenes_, sceneIds_, std::move(scene));
    }

    /// Reads a <node> and the nodes in it; its index in nodes_.
    int readNode() {
        Node node;
        node.id = attribute("id");
        node.name = attribute("name");
        node.line = xml_.lineNumber();
        const int index = int(nodes_.size());
        keep(nodes_, nodeIds_, std::move(node));
        // nodes_ grows while the children are read: reach this node by its index only.
        forEachChild([&](QStringView name) {
            auto transform = [&](const Eigen::Matrix4d& m) {
                int& local = nodes_[std::size_t(index)].local;
                if (local < 0) {
                    local = int(matrices_.size());
                    matrices_.push_back(m);
                } else {
                    matrices_[std::size_t(local)] = matrices_[std::size_t(local)] * m;
                }
            };
            if (name == u"matrix") {
                transform(readMatrix(QStringLiteral("<matrix>")));
            } else if (name == u"translate") {
                const std::vector<double> v = readNumbers(3, QStringLiteral("<translate>"));
                Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
                m.topRightCorner<3, 1>() = Eigen::Vector3d(v[0], v[1], v[2]);
                transform(m);
            } else if (name == u"rotate") {
                const std::vector<double> v = readNumbers(4, QStringLiteral("<rotate>"));
                const Eigen::Vector3d axis(v[0], v[1], v[2]);
                Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
                if (axis.norm() > 0.0 && std::isfinite(axis.norm())) // no axis: no turn
                    m.topLeftCorner<3, 3>() =
                        Eigen::AngleAxisd(v[3] * std::numbers::pi / 180.0, axis.normalized())
                            .matrix();
                transform(m);
            } else if (name == u"scale") {
                const std::vector<double> v = readNumbers(3, QStringLiteral("<scale>"));
                Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
                m.diagonal().head<3>() = Eigen::Vector3d(v[0], v[1], v[2]);
                transform(m);
            } else if (name == u"lookat" || name == u"skew") {
                ++ignoredTransforms_;
            } else if (name == u"instance_geometry" || name == u"instance_node" ||
                       name == u"instance_controller") {
                Entry e{name == u"instance_geometry" ? Entry::Geometry
                        : name == u"instance_node"   ? Entry::Node
                                                     : Entry::Controller,
                        attribute("url"), -1, xml_.lineNumber(), 0};
                if (e.url.isEmpty())
                    fail(e.line, QStringLiteral("<%1> has no url").arg(name.toString()));
                nodes_[std::size_t(index)].entries.push_back(std::move(e));
            } else if (name == u"node") {
                const qint64 line = xml_.lineNumber();
                const int child = readNode();
                nodes_[std::size_t(index)].entries.push_back(
                    {Entry::Child, QString(), child, line, 0});
            }
        });
        return index;
    }

    void readController() {
        Controller controller;
        controller.id = attribute("id");
        controller.line = xml_.lineNumber();
        forEachChild([&](QStringView name) {
            if ((name != u"skin" && name != u"morph") || !controller.source.isEmpty())
                return;
            controller.morph = name == u"morph";
            controller.source = attribute("source");
            controller.sourceLine = xml_.lineNumber();
            if (controller.source.isEmpty())
                fail(controller.sourceLine,
                     QStringLiteral("<%1> has no source").arg(name.toString()));
            forEachChild([&](QStringView child) {
                if (child == u"bind_shape_matrix" && !controller.morph)
                    controller.bind = readMatrix(QStringLiteral("<bind_shape_matrix>"));
            });
        });
        keep(controllers_, controllerIds_, std::move(controller));
    }

    // ---- references ----

    /// The index that `url` ('#id') names in `ids`; fails naming `what` (a pattern with %1 for the
    /// url) and the kind of element looked for.
    int resolve(const QHash<QString, int>& ids, const QString& url, qint64 line,
                const QString& what, const QString& kind) const {
        const QString element = what.arg(quoted(url));
        if (!url.startsWith(u'#'))
            fail(
                line,
                url.contains(u'#')
                    ? QStringLiteral("%1 names another file, which is not read (only "
                                     "references within the file are)")
                          .arg(element)
                    : QStringLiteral("%1 is not a reference within the file ('#id')").arg(element));
        const auto it = ids.constFind(url.mid(1));
        if (it == ids.constEnd())
            fail(line, QStringLiteral("%1 names no %2 in the file").arg(element, kind));
        return it.value();
    }

    /// The source an input names, its accessor checked against its float_array, with at least
    /// `components` numbers per element.
    const Source* checkedSource(const QString& url, qint64 line, int components,
                                const QString& semantic) {
        const int index = resolve(sourceIds_, url, line,
                                  QStringLiteral("<input semantic='%1' source=%2>")
                                      .arg(semantic.left(24), QStringLiteral("%1")),
                                  QStringLiteral("<source>"));
        Source& source = sources_[std::size_t(index)];
        Accessor& a = source.accessor;
        const QString name = label(source.id, {}, source.line);
        if (!a.present)
            fail(source.line, QStringLiteral("source %1 has no <accessor>").arg(name));
        if (a.stride < std::uint64_t(components))
            fail(a.line, QStringLiteral("the accessor of source %1 has stride %2, too short for %3 "
                                        "(%4 numbers each)")
                             .arg(name)
                             .arg(a.stride)
                             .arg(semantic.left(24))
                             .arg(components));
        if (source.checked)
            return &source;
        const int array =
            resolve(arrayIds_, a.array, a.line, QStringLiteral("<accessor source=%1>"),
                    QStringLiteral("<float_array>"));
        a.values = &arrays_[std::size_t(array)];
        if (a.count > 0) {
            // The last element's last number, in 64 bits (count, stride and offset are the file's).
            const std::uint64_t end =
                addSat(a.offset, addSat(mulSat(a.count - 1, a.stride), std::uint64_t(components)));
            if (end > a.values->values.size())
                fail(a.line,
                     QStringLiteral("the accessor of source %1 (count %2, stride %3, offset %4) "
                                    "reaches number %5 of <float_array id='%6'>, which "
                                    "holds %7")
                         .arg(name)
                         .arg(a.count)
                         .arg(a.stride)
                         .arg(a.offset)
                         .arg(end)
                         .arg(a.values->id.left(40))
                         .arg(a.values->values.size()));
        }
        source.checked = true;
        return &source;
    }

    /// Checks a primitive's inputs and its indices' counts, and counts its triangles (and its
    /// degenerate polygons, in `skipped`) without building anything.
    std::uint64_t plan(Primitive& pr, std::size_t& skipped) {
        const QString element = QStringLiteral("<%1>").arg(QLatin1String(elementName(pr.kind)));
        const Input* vertex = nullptr;
        const Input* normal = nullptr;
        const Input* uv = nullptr;
        std::uint64_t maxOffset = 0;
        for (const Input& input : pr.inputs) {
            maxOffset = std::max(maxOffset, input.offset);
            if (input.semantic == u"VERTEX" && !vertex)
                vertex = &input;
            else if (input.semantic == u"NORMAL" && !normal)
                normal = &input;
            else if (input.semantic == u"TEXCOORD" && !uv && input.set == 0)
                uv = &input; // set 0 (or no set) only
        }
        if (!vertex)
            fail(pr.line, QStringLiteral("%1 has no VERTEX input").arg(element));
        pr.stride = maxOffset + 1;
        pr.vertexOffset = vertex->offset;
        const int v = resolve(verticesIds_, vertex->source, vertex->line,
                              QStringLiteral("<input semantic='VERTEX' source=%1>"),
                              QStringLiteral("<vertices>"));
        const Vertices& vertices = vertices_[std::size_t(v)];
        for (const Input& input : vertices.inputs) {
            if (input.semantic == u"POSITION" && !pr.positions)
                pr.positions = checkedSource(input.source, input.line, 3, input.semantic);
            else if (input.semantic == u"NORMAL" && !pr.normals.source)
                pr.normals = {checkedSource(input.source, input.line, 3, input.semantic), true, 0};
            else if (input.semantic == u"TEXCOORD" && !pr.uv.source && input.set == 0)
                pr.uv = {checkedSource(input.source, input.line, 2, input.semantic), true, 0};
        }
        if (!pr.positions)
            fail(vertices.line, QStringLiteral("<vertices> %1 has no POSITION input")
                                    .arg(label(vertices.id, {}, vertices.line)));
        if (normal && !pr.normals.source)
            pr.normals = {checkedSource(normal->source, normal->line, 3, normal->semantic), false,
                          normal->offset};
        if (uv && !pr.uv.source)
            pr.uv = {checkedSource(uv->source, uv->line, 2, uv->semantic), false, uv->offset};

        const std::uint64_t indices = pr.p.values.size();
        std::uint64_t triangles = 0;
        auto polygon = [&](std::uint64_t corners) {
            if (corners < 3)
                ++skipped;
            else
                triangles = addSat(triangles, corners - 2);
        };
        switch (pr.kind) {
        case Kind::Triangles: {
            const std::uint64_t count = pr.hasCount ? pr.count : indices / (3 * pr.stride);
            const std::uint64_t needed = mulSat(mulSat(count, 3), pr.stride);
            if (needed > indices)
                fail(pr.line, QStringLiteral("<triangles count='%1'> needs %2 indices (%3 per "
                                             "corner), its <p> holds %4")
                                  .arg(count)
                                  .arg(needed == kSaturated ? QStringLiteral("more than 2^64")
                                                            : QString::number(needed))
                                  .arg(pr.stride)
                                  .arg(indices));
            triangles = count;
            break;
        }
        case Kind::Polylist: {
            std::uint64_t corners = 0;
            for (std::uint32_t n : pr.vcount.values) {
                corners = addSat(corners, n);
                polygon(n);
            }
            const std::uint64_t needed = mulSat(corners, pr.stride);
            if (needed > indices)
                fail(pr.line, QStringLiteral("<polylist>'s <vcount> adds up to %1 corners, which "
                                             "need %2 indices (%3 per corner); its <p> holds %4")
                                  .arg(corners)
                                  .arg(needed == kSaturated ? QStringLiteral("more than 2^64")
                                                            : QString::number(needed))
                                  .arg(pr.stride)
                                  .arg(indices));
            break;
        }
        case Kind::Polygons:
        case Kind::Tristrips:
        case Kind::Trifans: {
            std::size_t begin = 0;
            for (std::size_t end : pr.pEnds) {
                const std::uint64_t n = end - begin;
                if (n % pr.stride != 0)
                    fail(pr.p.lineOf(begin),
                         QStringLiteral("a <p> of %1 holds %2 indices, not a multiple of %3 (the "
                                        "indices per corner)")
                             .arg(element)
                             .arg(n)
                             .arg(pr.stride));
                polygon(n / pr.stride);
                begin = end;
            }
            break;
        }
        }
        return triangles;
    }

    /// A geometry's triangles, counted once (its primitives planned).
    std::uint64_t planGeometry(int g) {
        Geometry& geometry = geometries_[std::size_t(g)];
        if (geometry.state == 2)
            return geometry.triangles;
        geometry.state = 2;
        ++usedGeometries_;
        if (!geometry.hasMesh) {
            ++nonMesh_;
            if (!geometry.otherKind.isEmpty())
                otherKinds_ << geometry.otherKind;
        }
        for (Primitive& pr : geometry.primitives)
            geometry.triangles = addSat(geometry.triangles, plan(pr, geometry.skipped));
        geometry.skipped += geometry.lines;
        lineElements_ += geometry.lines;
        skipped_ += geometry.skipped;
        if (geometry.triangles > maxTriangles_)
            fail(geometry.line, QStringLiteral("geometry %1 holds more than %2 triangles")
                                    .arg(label(geometry.id, {}, geometry.line))
                                    .arg(maxTriangles_));
        return geometry.triangles;
    }

    /// The geometry a controller (a skin or a morph, maybe of another controller) shapes, and the
    /// bind shape matrices on the way.
    void resolveController(int c, int depth) {
        Controller& controller = controllers_[std::size_t(c)];
        if (controller.state == 2)
            return;
        if (controller.state == 1 || depth > kMaxDepth)
            fail(controller.sourceLine,
                 QStringLiteral("the source of controller %1 leads back to itself")
                     .arg(label(controller.id, {}, controller.line)));
        if (controller.source.isEmpty())
            fail(controller.line, QStringLiteral("controller %1 has no <skin> or <morph>")
                                      .arg(label(controller.id, {}, controller.line)));
        controller.state = 1;
        const QString url = controller.source;
        const qint64 line = controller.sourceLine;
        const QString element =
            QLatin1String(controller.morph ? "<morph source=%1>" : "<skin source=%1>");
        if (url.startsWith(u'#') && controllerIds_.contains(url.mid(1))) {
            const int inner = controllerIds_.value(url.mid(1));
            resolveController(inner, depth + 1);
            Controller& again = controllers_[std::size_t(c)];
            const Controller& shaped = controllers_[std::size_t(inner)];
            again.geometry = shaped.geometry;
            again.toGeometry = again.bind * shaped.toGeometry;
        } else {
            controller.geometry = resolve(geometryIds_, url, line, element,
                                          QStringLiteral("<geometry> or <controller>"));
            controller.toGeometry = controller.bind;
        }
        Controller& done = controllers_[std::size_t(c)];
        ++(done.morph ? morphs_ : skins_);
        done.state = 2;
    }

    /// A node's triangles, its entries' and its descendants', counted once; entries that give
    /// none are dropped (the emission visits nothing else).
    std::uint64_t countNode(int n, int depth) {
        {
            Node& node = nodes_[std::size_t(n)];
            if (node.state == 2) {
                if (depth + node.height - 1 > kMaxDepth)
                    fail(node.line, QStringLiteral("node %1 is nested deeper than %2 levels "
                                                   "(counting <instance_node>)")
                                        .arg(label(node.id, node.name, node.line))
                                        .arg(kMaxDepth));
                return node.triangles;
            }
            if (depth > kMaxDepth)
                fail(node.line, QStringLiteral("node %1 is nested deeper than %2 levels (counting "
                                               "<instance_node>)")
                                    .arg(label(node.id, node.name, node.line))
                                    .arg(kMaxDepth));
            node.state = 1;
        }
        std::uint64_t sum = 0;
        int height = 1;
        // nodes_ does not grow here; entries are reached by index since countNode recurses.
        const std::size_t entries = nodes_[std::size_t(n)].entries.size();
        for (std::size_t k = 0; k < entries; ++k) {
            Entry e = nodes_[std::size_t(n)].entries[k];
            switch (e.type) {
            case Entry::Geometry:
                e.target = resolve(geometryIds_, e.url, e.line,
                                   QStringLiteral("<instance_geometry url=%1>"),
                                   QStringLiteral("<geometry>"));
                e.triangles = planGeometry(e.target);
                break;
            case Entry::Controller:
                e.target = resolve(controllerIds_, e.url, e.line,
                                   QStringLiteral("<instance_controller url=%1>"),
                                   QStringLiteral("<controller>"));
                resolveController(e.target, 1);
                e.triangles = planGeometry(controllers_[std::size_t(e.target)].geometry);
                break;
            case Entry::Node:
                e.target =
                    resolve(nodeIds_, e.url, e.line, QStringLiteral("<instance_node url=%1>"),
                            QStringLiteral("<node>"));
                [[fallthrough]];
            case Entry::Child: {
                const Node& target = nodes_[std::size_t(e.target)];
                if (target.state == 1)
                    fail(e.line,
                         QStringLiteral("<instance_node url=%1> makes a cycle: node %2 "
                                        "contains itself")
                             .arg(quoted(e.url), label(target.id, target.name, target.line)));
                e.triangles = countNode(e.target, depth + 1);
                height = std::max(height, 1 + nodes_[std::size_t(e.target)].height);
                break;
            }
            }
            sum = addSat(sum, e.triangles);
            nodes_[std::size_t(n)].entries[k] = std::move(e);
        }
        Node& node = nodes_[std::size_t(n)];
        std::erase_if(node.entries, [](const Entry& e) { return e.triangles == 0; });
        node.entries.shrink_to_fit();
        node.triangles = sum;
        node.height = height;
        node.state = 2;
        return sum;
    }

    // ---- emission ----

    /// Where a chain of nodes that hold nothing but one node each ends, and the chain's
    /// transform: the emission jumps over it, so that its work is bounded by the triangles it
    /// gives, however deep and shared the chains.
    std::pair<int, Eigen::Matrix4d> jump(int n) {
        Node& node = nodes_[std::size_t(n)];
        if (node.jumpTarget < 0) {
            if (node.entries.size() == 1 &&
                (node.entries[0].type == Entry::Node || node.entries[0].type == Entry::Child)) {
                const auto [target, matrix] = jump(node.entries[0].target);
                Node& again = nodes_[std::size_t(n)];
                again.jumpMatrix = int(matrices_.size());
                matrices_.push_back(localOf(again) * matrix);
                again.jumpTarget = target;
            } else {
                node.jumpMatrix = node.local;
                node.jumpTarget = n;
            }
        }
        const Node& done = nodes_[std::size_t(n)];
        return {done.jumpTarget, done.jumpMatrix < 0 ? Eigen::Matrix4d::Identity()
                                                     : matrices_[std::size_t(done.jumpMatrix)]};
    }

    Eigen::Matrix4d localOf(const Node& node) const {
        return node.local < 0 ? Eigen::Matrix4d::Identity() : matrices_[std::size_t(node.local)];
    }

    void emitNode(int n, const Eigen::Matrix4d& parent, int depth) {
        if (depth > kMaxDepth) // already excluded by countNode; kept for the stack's sake
            fail(nodes_[std::size_t(n)].line, QStringLiteral("nodes are nested too deeply"));
        const auto [t, matrix] = jump(n);
        const Eigen::Matrix4d world = parent * matrix;
        const Node& node = nodes_[std::size_t(t)];
        if (!world.allFinite())
            fail(node.line, QStringLiteral("the transform of node %1 is not finite")
                                .arg(label(node.id, node.name, node.line)));
        for (const Entry& e : node.entries) {
            switch (e.type) {
            case Entry::Geometry:
                emitGeometry(e.target, world, e.line);
                break;
            case Entry::Controller: {
                const Controller& c = controllers_[std::size_t(e.target)];
                emitGeometry(c.geometry, world * c.toGeometry, e.line);
                break;
            }
            case Entry::Node:
            case Entry::Child:
                emitNode(e.target, world, depth + 1);
                break;
            }
        }
    }

    /// Builds a geometry's LocalMesh (once): its polygons triangulated, every index checked.
    const LocalMesh& built(int g) {
        Geometry& geometry = geometries_[std::size_t(g)];
        if (geometry.built)
            return *geometry.built;
        auto mesh = std::make_unique<LocalMesh>();
        std::vector<char> normalSet, uvSet; // per vertex: given yet
        bool normalsKept = true, uvKept = true;
        // Vertices are shared by POSITION index (per position source: one, in a mesh that keeps
        // the spec's single <vertices>).
        std::vector<std::pair<const Source*, std::vector<std::uint32_t>>> remaps;
        std::vector<std::uint32_t> ring;
        std::vector<Eigen::Vector3d> points;
        std::vector<std::uint32_t> order;
        for (const Primitive& pr : geometry.primitives) {
            std::vector<std::uint32_t>* remap = nullptr;
            for (auto& [source, map] : remaps)
                if (source == pr.positions)
                    remap = &map;
            if (!remap) {
                remaps.emplace_back(
                    pr.positions,
                    std::vector<std::uint32_t>(std::size_t(pr.positions->accessor.count), kNone));
                remap = &remaps.back().second;
            }
            const Accessor& pa = pr.positions->accessor;
            const std::vector<std::uint32_t>& p = pr.p.values;
            const QString element = QStringLiteral("<%1>").arg(QLatin1String(elementName(pr.kind)));

            // Index k of the tuples, checked against the source it indexes.
            auto index = [&](std::uint64_t at, const Accessor& a, const char* semantic,
                             const Source* source) -> std::size_t {
                const std::uint32_t value = p[std::size_t(at)];
                if (value >= a.count)
                    fail(pr.p.lineOf(std::size_t(at)),
                         QStringLiteral("<p> index %1 (%2) of %3 is past the %4 elements of "
                                        "source %5")
                             .arg(value)
                             .arg(QLatin1String(semantic), element)
                             .arg(a.count)
                             .arg(label(source->id, {}, source->line)));
                return value;
            };
            auto number = [](const Accessor& a, std::size_t element, int c) {
                return a.values->values[std::size_t(a.offset + element * a.stride) + c];
            };
            auto attributeOf = [&](const Attribute& attr, std::uint64_t tuple, std::size_t position,
                                   const char* semantic, int components, std::vector<float>& values,
                                   std::vector<char>& set, std::uint32_t vertex, bool& kept) {
                if (!kept)
                    return;
                if (!attr.source) {
                    kept = false; // a corner without one
                    return;
                }
                const Accessor& a = attr.source->accessor;
                const std::size_t element =
                    attr.fromVertices
                        ? position
                        : index(tuple * pr.stride + attr.offset, a, semantic, attr.source);
                if (attr.fromVertices && element >= a.count)
                    fail(pr.p.lineOf(std::size_t(tuple * pr.stride + pr.vertexOffset)),
                         QStringLiteral("position %1 has no %2 in source %3 (it has %4)")
                             .arg(element)
                             .arg(QLatin1String(semantic))
                             .arg(label(attr.source->id, {}, attr.source->line))
                             .arg(a.count));
                float* slot = &values[std::size_t(vertex) * std::size_t(components)];
                if (!set[vertex]) {
                    for (int c = 0; c < components; ++c)
                        slot[c] = number(a, element, c);
                    set[vertex] = 1;
                    return;
                }
                for (int c = 0; c < components; ++c)
                    if (slot[c] != number(a, element, c))
                        kept = false; // two different ones at one position
            };
            auto corner = [&](std::uint64_t tuple) -> std::uint32_t {
                const std::size_t position =
                    index(tuple * pr.stride + pr.vertexOffset, pa, "VERTEX", pr.positions);
                std::uint32_t& vertex = (*remap)[position];
                if (vertex == kNone) {
                    if (mesh->positions.size() / 3 >= kNone - 1)
                        fail(pr.line, QStringLiteral("the geometry has too many vertices"));
                    vertex = std::uint32_t(mesh->positions.size() / 3);
                    for (int c = 0; c < 3; ++c)
                        mesh->positions.push_back(number(pa, position, c));
                    mesh->normals.resize(mesh->normals.size() + 3, 0.0f);
                    mesh->uv.resize(mesh->uv.size() + 2, 0.0f);
                    normalSet.push_back(0);
                    uvSet.push_back(0);
                }
                attributeOf(pr.normals, tuple, position, "NORMAL", 3, mesh->normals, normalSet,
                            vertex, normalsKept);
                attributeOf(pr.uv, tuple, position, "TEXCOORD", 2, mesh->uv, uvSet, vertex, uvKept);
                return vertex;
            };
            // A polygon of `n` corners from tuple `first` on, triangulated in its plane.
            auto polygon = [&](std::uint64_t first, std::uint64_t n) {
                if (n < 3)
                    return; // degenerate: counted by plan
                ring.clear();
                points.clear();
                for (std::uint64_t k = 0; k < n; ++k) {
                    const std::uint32_t v = corner(first + k);
                    ring.push_back(v);
                    points.emplace_back(mesh->positions[3 * std::size_t(v)],
                                        mesh->positions[3 * std::size_t(v) + 1],
                                        mesh->positions[3 * std::size_t(v) + 2]);
                }
                order.clear();
                triangulatePolygon(points, order);
                for (std::uint32_t k : order)
                    mesh->indices.push_back(ring[k]);
            };
            switch (pr.kind) {
            case Kind::Triangles: {
                const std::uint64_t count = pr.hasCount ? pr.count : p.size() / (3 * pr.stride);
                for (std::uint64_t t = 0; t < count; ++t)
                    for (int k = 0; k < 3; ++k)
                        mesh->indices.push_back(corner(3 * t + std::uint64_t(k)));
                break;
            }
            case Kind::Polylist: {
                std::uint64_t first = 0;
                for (std::uint32_t n : pr.vcount.values) {
                    polygon(first, n);
                    first += n;
                }
                break;
            }
            case Kind::Polygons:
            case Kind::Tristrips:
            case Kind::Trifans: {
                std::size_t begin = 0;
                for (std::size_t end : pr.pEnds) {
                    const std::uint64_t first = begin / pr.stride;
                    const std::uint64_t n = (end - begin) / pr.stride;
                    begin = end;
                    if (pr.kind == Kind::Polygons) {
                        polygon(first, n);
                    } else if (n >= 3 && pr.kind == Kind::Tristrips) {
                        std::uint32_t a = corner(first), b = corner(first + 1);
                        for (std::uint64_t k = 2; k < n; ++k) {
                            const std::uint32_t c = corner(first + k);
                            // Every other triangle of a strip turns back: keep the winding.
                            if (k % 2 == 0)
                                mesh->indices.insert(mesh->indices.end(), {a, b, c});
                            else
                                mesh->indices.insert(mesh->indices.end(), {b, a, c});
                            a = b;
                            b = c;
                        }
                    } else if (n >= 3) {
                        const std::uint32_t hub = corner(first);
                        std::uint32_t b = corner(first + 1);
                        for (std::uint64_t k = 2; k < n; ++k) {
                            const std::uint32_t c = corner(first + k);
                            mesh->indices.insert(mesh->indices.end(), {hub, b, c});
                            b = c;
                        }
                    }
                }
                break;
            }
            }
        }
        if (!normalsKept)
            mesh->normals.clear();
        if (!uvKept)
            mesh->uv.clear();
        geometry.built = std::move(mesh);
        return *geometry.built;
    }

    void emitGeometry(int g, const Eigen::Matrix4d& world, qint64 line) {
        const LocalMesh& mesh = built(g);
        if (mesh.indices.empty())
            return;
        const std::size_t count = mesh.positions.size() / 3;
        const std::size_t first = out_.positions.size() / 3;
        if (std::uint64_t(first) + count >= kNone)
            fail(line, QStringLiteral("the scene holds more than %1 vertices").arg(kNone - 1));
        triangles_ += mesh.indices.size() / 3;
        if (triangles_ > maxTriangles_) // counted before; this holds whatever the triangulation
            fail(line, QStringLiteral("the scene holds more than %1 triangles").arg(maxTriangles_));
        const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
        const Eigen::Vector3d offset = world.topRightCorner<3, 1>();
        Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
        if (!normalMatrix.allFinite())
            normalMatrix = Eigen::Matrix3d::Identity(); // a flat transform: its area is 0 anyway
        const QString& id = geometries_[std::size_t(g)].id;
        for (std::size_t v = 0; v < count; ++v) {
            const Eigen::Vector3d q =
                linear * Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                         mesh.positions[3 * v + 2]) +
                offset;
            if (!q.allFinite() ||
                q.cwiseAbs().maxCoeff() > double(std::numeric_limits<float>::max()))
                fail(line, QStringLiteral("a vertex of geometry '%1' is beyond the range of a "
                                          "float once transformed")
                               .arg(id.left(40)));
            for (int c = 0; c < 3; ++c)
                out_.positions.push_back(float(q[c]));
        }
        out_.normals.resize(out_.positions.size(), 0.0f);
        if (!mesh.normals.empty()) {
            anyNormals_ = true;
            for (std::size_t v = 0; v < count; ++v) {
                Eigen::Vector3d n =
                    normalMatrix * Eigen::Vector3d(mesh.normals[3 * v], mesh.normals[3 * v + 1],
                                                   mesh.normals[3 * v + 2]);
                n = (n.allFinite() && n.norm() > 0.0) ? n.normalized() : Eigen::Vector3d::Zero();
                for (int c = 0; c < 3; ++c)
                    out_.normals[3 * (first + v) + std::size_t(c)] = float(n[c]);
            }
        }
        out_.uv.resize(out_.positions.size() / 3 * 2, 0.0f);
        if (!mesh.uv.empty()) {
            anyUv_ = true;
            std::copy(mesh.uv.begin(), mesh.uv.end(), out_.uv.begin() + std::ptrdiff_t(2 * first));
        }
        // A mirroring transform turns the surface inside out: turn the winding back.
        const bool mirrored = linear.determinant() < 0.0;
        for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
            const auto a = std::uint32_t(first + mesh.indices[k]);
            auto b = std::uint32_t(first + mesh.indices[k + 1]);
            auto c = std::uint32_t(first + mesh.indices[k + 2]);
            if (mirrored)
                std::swap(b, c);
            out_.indices.insert(out_.indices.end(), {a, b, c});
        }
        ++out_.meshes;
    }

    void addWarnings() {
        QStringList& w = out_.warnings;
        if (lineElements_ > 0)
            w << QStringLiteral("%1 skipped (not surfaces)")
                     .arg(counted(lineElements_, "<lines> or <linestrips> element was",
                                  "<lines> or <linestrips> elements were"));
        if (skipped_ > lineElements_)
            w << QStringLiteral("%1 fewer than 3 corners: skipped")
                     .arg(counted(skipped_ - lineElements_, "polygon or strip has",
                                  "polygons or strips have"));
        if (holes_ > 0)
            w << QStringLiteral("%1 with holes (<ph>) read without the holes")
                     .arg(counted(holes_, "polygon", "polygons"));
        if (ignoredTransforms_ > 0)
            w << QStringLiteral("%1 ignored")
                     .arg(counted(ignoredTransforms_, "<lookat> or <skew> transform",
                                  "<lookat> or <skew> transforms"));
        if (skins_ > 0)
            w << QStringLiteral("%1 read in the bind shape (joints are not applied)")
                     .arg(counted(skins_, "skin", "skins"));
        if (morphs_ > 0)
            w << QStringLiteral("%1 read as the base mesh (targets are not applied)")
                     .arg(counted(morphs_, "morph", "morphs"));
        if (nonMesh_ > 0)
            w << QStringLiteral("%1 not a <mesh>: skipped%2")
                     .arg(counted(nonMesh_, "geometry is", "geometries are"))
                     .arg(otherKinds_.isEmpty()
                              ? QString()
                              : QStringLiteral(" (<%1>)").arg(otherKinds_.first().left(24)));
        if (longArrays_ > 0)
            w << QStringLiteral("%1 more numbers than the count: the rest ignored")
                     .arg(counted(longArrays_, "<float_array> holds",
                                  "<float_array> elements hold"));
        if (duplicateIds_ > 0)
            w << QStringLiteral("%1 an id already used: the first was taken")
                     .arg(counted(duplicateIds_, "element repeats", "elements repeat"));
    }

    QByteArray bytes_;
    QXmlStreamReader xml_;
    std::uint64_t maxTriangles_;
    int depth_ = 0;

    std::vector<FloatArray> arrays_;
    std::vector<Source> sources_;
    std::vector<Vertices> vertices_;
    std::vector<Geometry> geometries_;
    std::deque<Node> nodes_; // a deque: a big file's nodes are never moved as it grows
    std::vector<Eigen::Matrix4d> matrices_; // nodes' transforms, and those of chains (jump)
    std::vector<Controller> controllers_;
    std::vector<VisualScene> scenes_;
    QHash<QString, int> arrayIds_, sourceIds_, verticesIds_, geometryIds_, nodeIds_, controllerIds_,
        sceneIds_;
    QString sceneUrl_;
    qint64 sceneLine_ = 0;

    std::size_t usedGeometries_ = 0, nonMesh_ = 0, skipped_ = 0, lineElements_ = 0, holes_ = 0,
                ignoredTransforms_ = 0, skins_ = 0, morphs_ = 0, longArrays_ = 0, duplicateIds_ = 0;
    QStringList otherKinds_;
    std::uint64_t triangles_ = 0;
    bool anyNormals_ = false, anyUv_ = false;
    ColladaMesh out_;
};

} // namespace

std::optional<ColladaMesh> parseCollada(const char* data, std::size_t size,
                                        std::uint64_t maxTriangles, QString* error) {
    try {
        return Reader(data, size, maxTriangles).read();
    } catch (const Failure& failure) {
        if (error)
            *error = failure.line > 0
                         ? QStringLiteral("line %1: %2").arg(failure.line).arg(failure.message)
                         : failure.message;
        return std::nullopt;
    }
}

bool looksLikeCollada(const char* data, std::size_t size) {
    const std::string_view head(data, std::min<std::size_t>(size, 1024));
    for (std::size_t at = head.find("COLLADA"); at != std::string_view::npos;
         at = head.find("COLLADA", at + 1)) {
        const char before = at > 0 ? head[at - 1] : '\0';
        const char after = at + 7 < head.size() ? head[at + 7] : '\0';
        if ((before == '<' || before == ':') && (after == ' ' || after == '>' || after == '\t' ||
                                                 after == '\n' || after == '\r' || after == '/'))
            return true;
    }
    return false;
}

} // namespace interchange::detail
