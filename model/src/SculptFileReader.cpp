// SculptFileReader: `.sculpt` JSON -> DocumentData. First the envelope (format name, version —
// newer versions are refused), then every object with JsonObjectReader (types, missing and unknown
// fields), then model::checkDocument (ranges, duplicate and dangling ids). Any problem makes the
// read fail with the full list of "json.path: problem" lines.
#include "JsonObjectReader.h"
#include "PatternJson.h"
#include "SculptFileNames.h"
#include "model/Finishes.h"
#include "model/Patterns.h"
#include "model/SculptFile.h"
#include "model/Validation.h"

#include <QFile>
#include <QJsonDocument>
#include <QtEndian>

#include <sweep/MeshSolid.h>

#include <cstring>

namespace model {
namespace {

template <class Enum, size_t N>
Enum readEnum(JsonObjectReader& object, const QString& key,
              const std::pair<Enum, const char*> (&table)[N], Enum fallback, bool required,
              JsonErrors& errors) {
    const QJsonValue v = object.value(key, required);
    if (v.isUndefined())
        return fallback;
    Enum value = fallback;
    if (!v.isString() || !file_names::valueOf(table, v.toString(), &value))
        errors.add(object.pathOf(key),
                   QStringLiteral("expected one of %1, got %2")
                       .arg(file_names::allNames(table),
                            v.isString() ? "\"" + v.toString() + "\"" : jsonTypeName(v)));
    return value;
}

/// The "points" array of a curve or profile: at most `limit` points of Point's dimension.
template <class Point>
void readPoints(JsonObjectReader& o, JsonErrors& errors, int limit, std::vector<Point>& out) {
    const QJsonArray points = o.array("points");
    if (points.size() > limit) {
        errors.add(
            o.pathOf("points"),
            QStringLiteral("too many points (%1, at most %2)").arg(points.size()).arg(limit));
        return;
    }
    for (int i = 0; i < points.size(); ++i) {
        Point p;
        if (readNumbers(errors, points[i], QStringLiteral("%1[%2]").arg(o.pathOf("points")).arg(i),
                        int(Point::RowsAtCompileTime), p.data()))
            out.push_back(p);
    }
}

sweep::CurveSpec readCurve(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    sweep::CurveSpec c;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return c;
    c.kind = readEnum(o, "kind", file_names::curveKinds, c.kind, true, errors);
    c.width = o.number("width", c.width);
    c.height = o.number("height", c.height);
    c.cornerRadius = o.number("corner_radius", c.cornerRadius);
    c.sides = o.integer("sides", c.sides);
    c.exponent = o.number("exponent", c.exponent);
    c.closed = o.boolean("closed", c.closed);
    c.smoothingIterations = o.integer("smoothing_iterations", c.smoothingIterations);
    readPoints(o, errors, limits::maxCurvePoints, c.points);
    return c;
}

sweep::ProfileSpec readProfile(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    sweep::ProfileSpec p;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return p;
    p.kind = readEnum(o, "kind", file_names::profileKinds, p.kind, true, errors);
    p.width = o.number("width", p.width);
    p.height = o.number("height", p.height);
    p.segments = o.integer("segments", p.segments);
    p.scaleStart = o.number("scale_start", p.scaleStart);
    p.scaleEnd = o.number("scale_end", p.scaleEnd);
    p.twistStartDeg = o.number("twist_start_deg", p.twistStartDeg);
    p.twistEndDeg = o.number("twist_end_deg", p.twistEndDeg);
    readPoints(o, errors, limits::maxProfilePoints, p.points);
    return p;
}

/// One base64 array of `count` little-endian 4-byte values ("positions": float32, "indices":
/// uint32). Reports bad base64 and a byte count that does not match.
template <class T>
bool readBinaryArray(JsonObjectReader& o, JsonErrors& errors, const QString& key, qint64 count,
                     std::vector<T>& out) {
    static_assert(sizeof(T) == 4);
    const QJsonValue v = o.value(key, true);
    if (v.isUndefined())
        return false;
    if (!v.isString()) {
        errors.add(o.pathOf(key),
                   QStringLiteral("expected a base64 string, got %1").arg(jsonTypeName(v)));
        return false;
    }
    const QByteArray text = v.toString().toLatin1();
    const qint64 expectedBytes = 4 * count;
    // base64 is 4 characters per 3 bytes (padded): refuse a wrong length before decoding.
    const qint64 expectedChars = (expectedBytes + 2) / 3 * 4;
    if (text.size() != expectedChars) {
        errors.add(o.pathOf(key),
                   QStringLiteral("holds %1 base64 characters, but %2 values need %3 "
                                  "(the count does not match the data)")
                       .arg(text.size())
                       .arg(count)
                       .arg(expectedChars));
        return false;
    }
    const auto decoded =
        QByteArray::fromBase64Encoding(text, QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded) {
        errors.add(o.pathOf(key), QStringLiteral("is not valid base64"));
        return false;
    }
    if (decoded.decoded.size() != expectedBytes) {
        errors.add(o.pathOf(key),
                   QStringLiteral("decodes to %1 bytes, but %2 values need %3 (the count does not "
                                  "match the data)")
                       .arg(decoded.decoded.size())
                       .arg(count)
                       .arg(expectedBytes));
        return false;
    }
    out.resize(std::size_t(count));
    const uchar* bytes = reinterpret_cast<const uchar*>(decoded.decoded.constData());
    for (qint64 i = 0; i < count; ++i) {
        const quint32 word = qFromLittleEndian<quint32>(bytes + 4 * i);
        std::memcpy(&out[std::size_t(i)], &word, 4);
    }
    return true;
}

/// The "mesh" block of a mesh part: counts first (bounded, so a huge claim allocates nothing),
/// then the two arrays. Values (finite, indices in range, closed) are checked by checkShape.
std::shared_ptr<const sweep::TriangleMesh> readMesh(JsonErrors& errors, const QJsonValue& value,
                                                    const QString& path, HoopShape& shape) {
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return nullptr;
    shape.meshSource = o.string("source", {});
    shape.meshUnits = o.string("source_units", QStringLiteral("mm"));
    const QJsonValue vc = o.value("vertex_count", true), tc = o.value("triangle_count", true);
    auto count = [&](const QJsonValue& v, const char* key, std::size_t limit) -> qint64 {
        if (v.isUndefined())
            return -1;
        const double d = v.toDouble(-1.0);
        if (!v.isDouble() || d != std::floor(d) || d < 4 || d > double(limit)) {
            errors.add(o.pathOf(key),
                       QStringLiteral("must be an integer in [4, %1] (got %2)")
                           .arg(limit)
                           .arg(v.isDouble() ? QString::number(d, 'g', 17) : jsonTypeName(v)));
            return -1;
        }
        return qint64(d);
    };
    const qint64 vertices = count(vc, "vertex_count", sweep::kMaxMeshVertices);
    const qint64 triangles = count(tc, "triangle_count", sweep::kMaxMeshTriangles);
    if (vertices < 0 || triangles < 0) {
        o.value("positions", false);
        o.value("indices", false);
        return nullptr;
    }
    auto mesh = std::make_shared<sweep::TriangleMesh>();
    const bool positionsOk = readBinaryArray(o, errors, "positions", 3 * vertices, mesh->positions);
    const bool indicesOk = readBinaryArray(o, errors, "indices", 3 * triangles, mesh->indices);
    if (!positionsOk || !indicesOk)
        return nullptr;
    return mesh;
}

/// The optional "finish" of a hoop or stringing (version 5): an id of the finish library that
/// suits the object; anything else is an error at its JSON path.
QString readFinish(JsonErrors& errors, JsonObjectReader& o, FinishTarget target) {
    const QJsonValue v = o.value("finish", false);
    if (v.isUndefined())
        return {};
    if (!v.isString() || v.toString().isEmpty()) {
        errors.add(o.pathOf("finish"),
                   QStringLiteral("expected a finish id (%1), got %2")
                       .arg(finishIds(target).join(", "),
                            v.isString() ? QStringLiteral("\"\"") : jsonTypeName(v)));
        return {};
    }
    const QString problem = finishProblem(v.toString(), target);
    if (!problem.isEmpty()) {
        errors.add(o.pathOf("finish"), problem);
        return {};
    }
    return v.toString();
}

Hoop readHoop(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    Hoop h;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return h;
    h.id = HoopId(o.id("id"));
    h.name = o.string("name", {});
    h.fromFreehand = o.boolean("freehand", false);
    h.colour = o.colour("colour", h.colour);
    h.densityGPerCm3 = o.number("density_g_cm3", h.densityGPerCm3);
    h.finish = readFinish(errors, o, FinishTarget::Hoop); // version 5
    if (const QJsonValue pose = o.value("pose", false); !pose.isUndefined()) {
        JsonObjectReader p(errors, pose, o.pathOf("pose"));
        h.pose.position = p.vec3("position", Vec3::Zero());
        if (const QJsonValue rotation = p.value("rotation", false); !rotation.isUndefined()) {
            JsonObjectReader r(errors, rotation, p.pathOf("rotation"));
            h.pose.rotation =
                Eigen::Quaterniond(r.number("w", 1.0, true), r.number("x", 0.0, true),
                                   r.number("y", 0.0, true), r.number("z", 0.0, true));
        }
    }
    // A mesh part (format version 2) has a "mesh" block instead of a curve and profile.
    const QJsonValue mesh = o.value("mesh", false);
    if (!mesh.isUndefined())
        h.shape.mesh = readMesh(errors, mesh, o.pathOf("mesh"), h.shape);
    const bool needsCurve = mesh.isUndefined();
    if (const QJsonValue curve = o.value("curve", needsCurve); !curve.isUndefined())
        h.shape.curve = readCurve(errors, curve, o.pathOf("curve"));
    if (const QJsonValue profile = o.value("profile", needsCurve); !profile.isUndefined())
        h.shape.profile = readProfile(errors, profile, o.pathOf("profile"));
    if (const QJsonValue options = o.value("sweep", false); !options.isUndefined()) {
        JsonObjectReader s(errors, options, o.pathOf("sweep"));
        h.shape.sweep.chordTolerance = s.number("chord_tolerance", h.shape.sweep.chordTolerance);
        h.shape.sweep.minSamples = s.integer("min_samples", h.shape.sweep.minSamples);
        h.shape.sweep.maxSamples = s.integer("max_samples", h.shape.sweep.maxSamples);
        h.shape.sweep.caps =
            readEnum(s, "caps", file_names::capStyles, h.shape.sweep.caps, false, errors);
        h.shape.sweep.up = s.vec3("up", h.shape.sweep.up);
    }
    return h;
}

Sector readSector(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    Sector s;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return s;
    s.id = SectorId(o.id("id"));
    s.name = o.string("name", {});
    s.hoop = HoopId(o.id("hoop"));
    s.start = o.number("start", s.start, true);
    s.end = o.number("end", s.end, true);
    s.anchorCount = o.integer("anchors", s.anchorCount, true);
    s.sideDeg = o.number("side_deg", s.sideDeg);
    s.direction = readEnum(o, "direction", file_names::directions, s.direction, false, errors);
    return s;
}

Stringing readStringing(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    Stringing s;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return s;
    s.id = StringingId(o.id("id"));
    s.name = o.string("name", {});
    s.from = SectorId(o.id("from"));
    s.to = SectorId(o.id("to"));
    s.colour = o.colour("colour", s.colour);
    s.finish = readFinish(errors, o, FinishTarget::Stringing); // version 5
    {
        JsonObjectReader p(errors, o.value("pattern", true), o.pathOf("pattern"));
        s.pattern.name = p.string("name", s.pattern.name, true);
        // "parameters", and "formula" or "pairs" (version 4) for a pattern of the artist's own.
        readPatternRule(errors, p, s.pattern);
        // A built-in's missing parameters take their defaults (and are written out); a
        // formula's stay as written, so its file reads and writes back byte for byte.
        if (s.pattern.kind == PatternKind::BuiltIn &&
            PatternRegistry::instance().find(s.pattern.name))
            s.pattern = PatternRegistry::instance().withDefaults(s.pattern);
    }
    if (const QJsonValue material = o.value("material", false); !material.isUndefined()) {
        JsonObjectReader m(errors, material, o.pathOf("material"));
        s.material.diameterMm = m.number("diameter_mm", s.material.diameterMm);
        s.material.stiffnessEaN = m.number("stiffness_ea_n", s.material.stiffnessEaN);
        s.material.breakingLoadN = m.number("breaking_load_n", s.material.breakingLoadN);
        s.material.pretensionN = m.number("pretension_n", s.material.pretensionN); // version 3
    }
    return s;
}

Hook readHook(JsonErrors& errors, const QJsonValue& value, const QString& path) {
    Hook h;
    JsonObjectReader o(errors, value, path);
    if (!o.valid())
        return h;
    h.id = HookId(o.id("id"));
    h.name = o.string("name", {});
    h.position = o.vec3("position", h.position, true);
    h.hoop = HoopId(o.id("hoop"));
    h.localPoint = o.vec3("local_point", h.localPoint, true);
    h.lengthMm = o.number("length_mm", h.lengthMm, true);
    h.pretensionN = o.number("pretension_n", h.pretensionN); // version 3
    const QString kind = o.string("kind", QStringLiteral("rope"));
    if (kind == QLatin1String("pin"))
        h.kind = HookKind::Pin;
    else if (kind != QLatin1String("rope"))
        errors.add(path + ".kind",
                   QStringLiteral("must be \"rope\" or \"pin\", not \"%1\"").arg(kind));
    return h;
}

template <class T, class F>
std::vector<T> readList(JsonErrors& errors, JsonObjectReader& root, const QString& key,
                        F readItem) {
    std::vector<T> items;
    const QJsonArray array = root.array(key);
    items.reserve(array.size());
    for (int i = 0; i < array.size(); ++i)
        items.push_back(readItem(errors, array[i], QStringLiteral("%1[%2]").arg(key).arg(i)));
    return items;
}

QString lineAndColumn(const QByteArray& bytes, int offset) {
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < bytes.size(); ++i) {
        if (bytes[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QStringLiteral("line %1, column %2").arg(line).arg(column);
}

} // namespace

SculptFile::ReadResult SculptFile::read(const QByteArray& bytes) {
    ReadResult result;
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        result.errors << QStringLiteral("malformed JSON at %1: %2")
                             .arg(lineAndColumn(bytes, parseError.offset),
                                  parseError.errorString());
        return result;
    }
    JsonErrors errors(maxErrors);
    {
        JsonObjectReader root(
            errors, json.isObject() ? QJsonValue(json.object()) : QJsonValue(json.array()), "");
        if (!root.valid()) {
            result.errors = errors.list();
            return result;
        }
        const QString format = root.string("format", {}, true);
        if (errors.empty() && format != QLatin1String(formatName))
            errors.add("format",
                       QStringLiteral("expected \"%1\", got \"%2\" (not a StringSculpt file)")
                           .arg(formatName, format));
        const QJsonValue version = root.value("version", true);
        if (errors.empty() &&
            (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) ||
             version.toDouble() < 1))
            errors.add(
                "version",
                QStringLiteral("expected a positive integer, got %1").arg(jsonTypeName(version)));
        if (errors.empty() && version.toDouble() > formatVersion)
            errors.add(
                "version",
                QStringLiteral("this file is format version %1, written by a newer StringSculpt; "
                               "this version reads format version %2 and older — please update")
                    .arg(version.toDouble())
                    .arg(formatVersion));
        if (!errors.empty()) {
            root.finish();
            result.errors =
                errors.list().mid(0, 1); // the envelope is wrong: the rest means nothing
            return result;
        }
        if (const QJsonValue scene = root.value("scene", false); !scene.isUndefined()) {
            JsonObjectReader s(errors, scene, "scene");
            const QString units = s.string("units", "mm");
            if (units != "mm")
                errors.add("scene.units", QStringLiteral("expected \"mm\", got \"%1\"").arg(units));
            result.data.scene.gravityMmPerS2 =
                s.vec3("gravity_mm_s2", result.data.scene.gravityMmPerS2);
            result.data.scene.groundHeightMm =
                s.number("ground_height_mm", result.data.scene.groundHeightMm);
            result.data.scene.fabricationToleranceMm = s.number(
                "fabrication_tolerance_mm", result.data.scene.fabricationToleranceMm); // version 3
            result.data.scene.groundFriction =
                s.number("ground_friction", result.data.scene.groundFriction);
        }
        result.data.hoops = readList<Hoop>(errors, root, "hoops", readHoop);
        result.data.sectors = readList<Sector>(errors, root, "sectors", readSector);
        result.data.stringings = readList<Stringing>(errors, root, "stringings", readStringing);
        result.data.hooks = readList<Hook>(errors, root, "hooks", readHook);
    }
    QStringList problems = errors.list();
    if (problems.isEmpty())
        problems = checkDocument(result.data).mid(0, maxErrors);
    result.errors = problems;
    result.ok = problems.isEmpty();
    if (!result.ok)
        result.data = {};
    return result;
}

SculptFile::ReadResult SculptFile::readFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        ReadResult result;
        result.errors << QStringLiteral("cannot open: %1").arg(file.errorString());
        return result;
    }
    return read(file.readAll());
}

} // namespace model
