// SculptFileWriter: DocumentData -> `.sculpt` JSON. Every field is always written (no defaults left
// out), QJsonObject sorts keys and Qt writes doubles in their shortest round-trip form, so the
// bytes depend only on the data: save -> load -> save is byte-identical. writeFile uses QSaveFile.
#include "PatternJson.h"
#include "SculptFileNames.h"
#include "model/SculptFile.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QtEndian>

#include <algorithm>
#include <cstring>

#include <cerrno>
#include <cstring>

#include <unistd.h>

namespace model {
namespace {

QJsonArray vec3(const Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

QJsonObject curveJson(const sweep::CurveSpec& c) {
    QJsonArray points;
    for (const auto& p : c.points)
        points.append(vec3(p));
    return QJsonObject{
        {"kind", file_names::nameOf(file_names::curveKinds, c.kind)},
        {"width", c.width},
        {"height", c.height},
        {"corner_radius", c.cornerRadius},
        {"sides", c.sides},
        {"exponent", c.exponent},
        {"points", points},
        {"closed", c.closed},
        {"smoothing_iterations", c.smoothingIterations},
    };
}

QJsonObject profileJson(const sweep::ProfileSpec& p) {
    QJsonArray points;
    for (const auto& q : p.points)
        points.append(QJsonArray{q.x(), q.y()});
    return QJsonObject{
        {"kind", file_names::nameOf(file_names::profileKinds, p.kind)},
        {"width", p.width},
        {"height", p.height},
        {"points", points},
        {"segments", p.segments},
        {"scale_start", p.scaleStart},
        {"scale_end", p.scaleEnd},
        {"twist_start_deg", p.twistStartDeg},
        {"twist_end_deg", p.twistEndDeg},
    };
}

/// Little-endian 4-byte values (float32 or uint32) as base64.
template <class T> QString base64Of(const std::vector<T>& values) {
    static_assert(sizeof(T) == 4);
    QByteArray bytes(qsizetype(4 * values.size()), Qt::Uninitialized);
    uchar* out = reinterpret_cast<uchar*>(bytes.data());
    for (std::size_t i = 0; i < values.size(); ++i) {
        quint32 word;
        std::memcpy(&word, &values[i], 4);
        qToLittleEndian<quint32>(word, out + 4 * i);
    }
    return QString::fromLatin1(bytes.toBase64());
}

/// Adds "finish" (version 5) when the object has one: a file without finishes keeps its bytes.
QJsonObject withFinish(const QString& finish, QJsonObject object) {
    if (!finish.isEmpty())
        object.insert("finish", finish);
    return object;
}

QJsonObject hoopJson(const Hoop& h) {
    const auto& q = h.pose.rotation;
    QJsonObject o{
        {"id", double(h.id.value)},
        {"name", h.name},
        {"freehand", h.fromFreehand},
        {"colour", h.colour.name(QColor::HexRgb)},
        {"density_g_cm3", h.densityGPerCm3},
        {"pose",
         QJsonObject{
             {"position", vec3(h.pose.position)},
             {"rotation", QJsonObject{{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}}}},
    };
    if (h.shape.mesh) { // a mesh part: its triangles instead of curve, profile and sweep
        const sweep::TriangleMesh& m = *h.shape.mesh;
        o.insert("mesh", QJsonObject{{"source", h.shape.meshSource},
                                     {"source_units", h.shape.meshUnits},
                                     {"vertex_count", double(m.vertexCount())},
                                     {"triangle_count", double(m.triangleCount())},
                                     {"positions", base64Of(m.positions)},
                                     {"indices", base64Of(m.indices)}});
    } else {
        o.insert("curve", curveJson(h.shape.curve));
        o.insert("profile", profileJson(h.shape.profile));
        o.insert("sweep", QJsonObject{{"chord_tolerance", h.shape.sweep.chordTolerance},
                                      {"min_samples", h.shape.sweep.minSamples},
                                      {"max_samples", h.shape.sweep.maxSamples},
                                      {"caps", file_names::nameOf(file_names::capStyles,
                                                                  h.shape.sweep.caps)},
                                      {"up", vec3(h.shape.sweep.up)}});
    }
    return withFinish(h.finish, std::move(o));
}

QJsonObject sectorJson(const Sector& s) {
    return QJsonObject{
        {"id", double(s.id.value)},
        {"name", s.name},
        {"hoop", double(s.hoop.value)},
        {"start", s.start},
        {"end", s.end},
        {"anchors", s.anchorCount},
        {"side_deg", s.sideDeg},
        {"direction", file_names::nameOf(file_names::directions, s.direction)},
    };
}

QJsonObject stringingJson(const Stringing& s) {
    QJsonObject pattern{{"name", s.pattern.name}};
    writePatternRule(s.pattern, pattern); // parameters; formula or pairs (version 4)
    QJsonObject material{{"diameter_mm", s.material.diameterMm},
                         {"stiffness_ea_n", s.material.stiffnessEaN},
                         {"breaking_load_n", s.material.breakingLoadN}};
    if (s.material.pretensionN != 0.0)
        material.insert("pretension_n", s.material.pretensionN); // version 3
    return withFinish(s.finish, QJsonObject{
                                    {"id", double(s.id.value)},
                                    {"name", s.name},
                                    {"from", double(s.from.value)},
                                    {"to", double(s.to.value)},
                                    {"pattern", pattern},
                                    {"colour", s.colour.name(QColor::HexRgb)},
                                    {"material", material},
                                });
}

QJsonObject hookJson(const Hook& h) {
    QJsonObject o{
        {"id", double(h.id.value)},          {"name", h.name},
        {"position", vec3(h.position)},      {"hoop", double(h.hoop.value)},
        {"local_point", vec3(h.localPoint)}, {"length_mm", h.lengthMm},
    };
    if (h.kind == HookKind::Pin)
        o.insert("kind", "pin"); // absent = "rope" (files before pins)
    if (h.pretensionN != 0.0)
        o.insert("pretension_n", h.pretensionN); // version 3
    return o;
}

template <class T, class F> QJsonArray arrayOf(const std::vector<T>& items, F toJson) {
    QJsonArray array;
    for (const T& item : items)
        array.append(toJson(item));
    return array;
}

} // namespace

int SculptFile::requiredVersion(const DocumentData& data) {
    if (std::any_of(data.hoops.begin(), data.hoops.end(),
                    [](const Hoop& h) { return !h.finish.isEmpty(); }) ||
        std::any_of(data.stringings.begin(), data.stringings.end(),
                    [](const Stringing& s) { return !s.finish.isEmpty(); }))
        return 5; // a hoop or stringing with a finish (model/Finishes.h)
    if (std::any_of(data.stringings.begin(), data.stringings.end(),
                    [](const Stringing& s) { return s.pattern.kind != PatternKind::BuiltIn; }))
        return 4; // a formula or drawn pattern
    const bool prestress =
        std::any_of(data.stringings.begin(), data.stringings.end(),
                    [](const Stringing& s) { return s.material.pretensionN != 0.0; }) ||
        std::any_of(data.hooks.begin(), data.hooks.end(),
                    [](const Hook& h) { return h.pretensionN != 0.0; }) ||
        data.scene.fabricationToleranceMm != Scene::defaultFabricationToleranceMm ||
        data.scene.groundFriction != Scene::defaultGroundFriction;
    if (prestress)
        return 3;
    if (std::any_of(data.hoops.begin(), data.hoops.end(),
                    [](const Hoop& h) { return h.shape.isMesh(); }))
        return 2;
    return 1;
}

QByteArray SculptFile::write(const DocumentData& data) {
    QJsonObject scene{{"units", "mm"},
                      {"gravity_mm_s2", vec3(data.scene.gravityMmPerS2)},
                      {"ground_height_mm", data.scene.groundHeightMm}};
    if (data.scene.fabricationToleranceMm != Scene::defaultFabricationToleranceMm)
        scene.insert("fabrication_tolerance_mm", data.scene.fabricationToleranceMm);
    if (data.scene.groundFriction != Scene::defaultGroundFriction)
        scene.insert("ground_friction", data.scene.groundFriction);
    const QJsonObject root{
        {"format", QString::fromLatin1(formatName)},
        // Each version only when the file needs it: a file without a mesh part and without the
        // prestress/scene fields of version 3 stays version 1, byte for byte.
        {"version", requiredVersion(data)},
        {"scene", scene},
        {"hoops", arrayOf(data.hoops, hoopJson)},
        {"sectors", arrayOf(data.sectors, sectorJson)},
        {"stringings", arrayOf(data.stringings, stringingJson)},
        {"hooks", arrayOf(data.hooks, hookJson)},
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

namespace {

// Why a file cannot be written, in the system's words where Qt has none better ("Existing file ...
// is not writable" on a read-only file system, "Unknown error" on a full disk).
QString writeProblem(const QString& path, const QSaveFile& file, int savedErrno) {
    const QFileInfo info(path);
    const QByteArray target =
        QFile::encodeName(info.exists() ? info.absoluteFilePath() : info.absolutePath());
    if (::access(target.constData(), W_OK) != 0)
        return QString::fromLocal8Bit(std::strerror(errno));
    const QString qt = file.errorString();
    if (savedErrno != 0 && (qt.isEmpty() || qt == QLatin1String("Unknown error")))
        return QString::fromLocal8Bit(std::strerror(savedErrno));
    return qt;
}

} // namespace

bool SculptFile::writeFile(const QString& path, const DocumentData& data, QString* error) {
    QSaveFile file(path);
    // Unbuffered: a write that fails (disk full) fails here, with the system's reason.
    errno = 0;
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        if (error)
            *error =
                QStringLiteral("%1: cannot write: %2").arg(path, writeProblem(path, file, errno));
        return false;
    }
    const QByteArray bytes = write(data);
    errno = 0;
    if (file.write(bytes) != bytes.size()) { // the old file stays as it was
        const int e = errno;
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, writeProblem(path, file, e));
        file.cancelWriting();
        return false;
    }
    errno = 0;
    if (!file.commit()) {
        const int e = errno;
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, writeProblem(path, file, e));
        return false;
    }
    return true;
}

} // namespace model
