// Validation: range checks for every document value and the reference checks (no dangling or
// duplicate ids). Used by the file reader and by commands before they touch the document.
#include "model/Validation.h"

#include "model/Patterns.h"

#include <sweep/MeshSolid.h>

#include <QHash>
#include <QSet>
#include <cmath>

namespace model {
namespace {

QString number(double value) {
    return QString::number(value, 'g', 17);
}

void checkRange(double value, double low, double high, bool lowOpen, const QString& path,
                QStringList& problems) {
    if (std::isfinite(value) && (lowOpen ? value > low : value >= low) && value <= high)
        return;
    problems << QStringLiteral("%1: must be a number in %2%3, %4] (got %5)")
                    .arg(path, lowOpen ? "(" : "[", number(low), number(high), number(value));
}

void checkInteger(int value, int low, int high, const QString& path, QStringList& problems) {
    if (value >= low && value <= high)
        return;
    problems << QStringLiteral("%1: must be an integer in [%2, %3] (got %4)")
                    .arg(path)
                    .arg(low)
                    .arg(high)
                    .arg(value);
}

void checkPoint(const Vec3& p, const QString& path, QStringList& problems) {
    for (int axis = 0; axis < 3; ++axis)
        checkRange(p[axis], -limits::maxCoordinateMm, limits::maxCoordinateMm, false,
                   QStringLiteral("%1[%2]").arg(path).arg(axis), problems);
}

bool needsPoints(sweep::CurveSpec::Kind kind) {
    using K = sweep::CurveSpec::Kind;
    return kind == K::Polyline || kind == K::CatmullRom || kind == K::BSpline ||
           kind == K::Freehand;
}

} // namespace

QString meshPartHasNoHolesMessage() {
    return QStringLiteral(
        "imported mesh parts carry no holes: strings can be tied to swept hoops only");
}

void checkShape(const HoopShape& shape, const QString& path, QStringList& problems) {
    if (shape.mesh) {
        const std::string problem = sweep::meshProblem(*shape.mesh);
        if (!problem.empty())
            problems << QStringLiteral("%1.mesh: %2").arg(path, QString::fromStdString(problem));
        if (shape.meshSource.size() > limits::maxMeshNameLength)
            problems << QStringLiteral("%1.mesh.source: longer than %2 characters")
                            .arg(path)
                            .arg(limits::maxMeshNameLength);
        if (shape.meshUnits.size() > limits::maxMeshNameLength)
            problems << QStringLiteral("%1.mesh.source_units: longer than %2 characters")
                            .arg(path)
                            .arg(limits::maxMeshNameLength);
        return;
    }
    const sweep::CurveSpec& c = shape.curve;
    const QString curve = path + ".curve";
    if (needsPoints(c.kind)) {
        if (c.points.size() < 2 || c.points.size() > size_t(limits::maxCurvePoints))
            problems << QStringLiteral("%1.points: needs 2 to %2 points (got %3)")
                            .arg(curve)
                            .arg(limits::maxCurvePoints)
                            .arg(c.points.size());
        else
            for (size_t i = 0; i < c.points.size(); ++i)
                checkPoint(c.points[i], QStringLiteral("%1.points[%2]").arg(curve).arg(i),
                           problems);
    } else if (c.points.size() > size_t(limits::maxCurvePoints)) {
        problems
            << QStringLiteral("%1.points: too many points (%2)").arg(curve).arg(c.points.size());
    }
    checkRange(c.width, 0.0, 100000.0, true, curve + ".width", problems);
    checkRange(c.height, 0.0, 100000.0, true, curve + ".height", problems);
    checkRange(c.cornerRadius, 0.0, 100000.0, false, curve + ".corner_radius", problems);
    checkInteger(c.sides, 3, 1000, curve + ".sides", problems);
    checkRange(c.exponent, 0.1, 100.0, false, curve + ".exponent", problems);
    checkInteger(c.smoothingIterations, 0, 100, curve + ".smoothing_iterations", problems);

    const sweep::ProfileSpec& p = shape.profile;
    const QString profile = path + ".profile";
    checkRange(p.width, 0.0, 1000.0, true, profile + ".width", problems);
    checkRange(p.height, 0.0, 1000.0, true, profile + ".height", problems);
    checkInteger(p.segments, 3, 256, profile + ".segments", problems);
    if (p.kind == sweep::ProfileSpec::Kind::Polyline &&
        (p.points.size() < 3 || p.points.size() > size_t(limits::maxProfilePoints)))
        problems << QStringLiteral("%1.points: needs 3 to %2 points (got %3)")
                        .arg(profile)
                        .arg(limits::maxProfilePoints)
                        .arg(p.points.size());
    for (size_t i = 0; i < p.points.size() && i < size_t(limits::maxProfilePoints); ++i)
        for (int axis = 0; axis < 2; ++axis)
            checkRange(p.points[i][axis], -1000.0, 1000.0, false,
                       QStringLiteral("%1.points[%2][%3]").arg(profile).arg(i).arg(axis), problems);
    checkRange(p.scaleStart, 0.0, 100.0, true, profile + ".scale_start", problems);
    checkRange(p.scaleEnd, 0.0, 100.0, true, profile + ".scale_end", problems);
    checkRange(p.twistStartDeg, -36000.0, 36000.0, false, profile + ".twist_start_deg", problems);
    checkRange(p.twistEndDeg, -36000.0, 36000.0, false, profile + ".twist_end_deg", problems);

    const sweep::SweepOptions& o = shape.sweep;
    const QString options = path + ".sweep";
    checkRange(o.chordTolerance, 0.0001, 100.0, false, options + ".chord_tolerance", problems);
    checkInteger(o.minSamples, 2, 100000, options + ".min_samples", problems);
    checkInteger(o.maxSamples, std::max(2, o.minSamples), 200000, options + ".max_samples",
                 problems);
    for (int axis = 0; axis < 3; ++axis)
        checkRange(o.up[axis], -1e6, 1e6, false, QStringLiteral("%1.up[%2]").arg(options).arg(axis),
                   problems);
}

void checkHoop(const Hoop& hoop, const QString& path, QStringList& problems) {
    checkShape(hoop.shape, path, problems);
    checkPose(hoop.pose, path, problems);
    if (!hoop.colour.isValid())
        problems << path + ".colour: not a colour";
    checkRange(hoop.densityGPerCm3, 0.0, 100.0, true, path + ".density_g_cm3", problems);
}

void checkPose(const Pose& pose, const QString& path, QStringList& problems) {
    checkPoint(pose.position, path + ".pose.position", problems);
    const double norm = pose.rotation.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3)
        problems << QStringLiteral("%1.pose.rotation: must be a unit quaternion (norm %2)")
                        .arg(path, number(norm));
}

void checkSector(const Sector& sector, const QString& path, QStringList& problems) {
    checkRange(sector.start, 0.0, 1.0, false, path + ".start", problems);
    checkRange(sector.end, 0.0, 1.0, false, path + ".end", problems);
    checkInteger(sector.anchorCount, 1, limits::maxAnchorsPerSector, path + ".anchors", problems);
    checkRange(sector.sideDeg, -360.0, 360.0, false, path + ".side_deg", problems);
}

void checkStringing(const Stringing& stringing, const QString& path, QStringList& problems) {
    if (stringing.from == stringing.to)
        problems << path + ".to: must differ from \"from\"";
    const QString patternProblem = PatternRegistry::instance().check(stringing.pattern);
    if (!patternProblem.isEmpty())
        problems << path +
                        (stringing.pattern.kind == PatternKind::Formula ? ".pattern.formula: "
                         : stringing.pattern.kind == PatternKind::Drawn ? ".pattern.pairs: "
                                                                        : ".pattern: ") +
                        patternProblem;
    if (!stringing.colour.isValid())
        problems << path + ".colour: not a colour";
    checkRange(stringing.material.diameterMm, 0.0, 100.0, true, path + ".material.diameter_mm",
               problems);
    checkRange(stringing.material.stiffnessEaN, 0.0, 1e9, true, path + ".material.stiffness_ea_n",
               problems);
    checkRange(stringing.material.breakingLoadN, 0.0, 1e9, true, path + ".material.breaking_load_n",
               problems);
    checkRange(stringing.material.pretensionN, 0.0, 1e9, false, path + ".material.pretension_n",
               problems);
}

void checkHook(const Hook& hook, const QString& path, QStringList& problems) {
    checkPoint(hook.position, path + ".position", problems);
    checkPoint(hook.localPoint, path + ".local_point", problems);
    checkRange(hook.lengthMm, 0.0, 1e6, true, path + ".length_mm", problems);
    checkRange(hook.pretensionN, 0.0, 1e9, false, path + ".pretension_n", problems);
}

void checkScene(const Scene& scene, const QString& path, QStringList& problems) {
    for (int axis = 0; axis < 3; ++axis)
        checkRange(scene.gravityMmPerS2[axis], -1e6, 1e6, false,
                   QStringLiteral("%1.gravity_mm_s2[%2]").arg(path).arg(axis), problems);
    checkRange(scene.groundHeightMm, -limits::maxCoordinateMm, limits::maxCoordinateMm, false,
               path + ".ground_height_mm", problems);
    checkRange(scene.fabricationToleranceMm, 0.0, 100.0, false, path + ".fabrication_tolerance_mm",
               problems);
    checkRange(scene.groundFriction, 0.0, 10.0, false, path + ".ground_friction", problems);
}

QStringList checkDocument(const DocumentData& data) {
    QStringList problems;
    QSet<quint64> ids, hoopIds, sectorIds, meshHoopIds;
    QHash<quint64, int> holes; // sector id -> anchor count
    auto claim = [&](quint64 id, const QString& path) {
        if (id == 0)
            problems << path + ".id: must be a positive integer";
        else if (ids.contains(id))
            problems << QStringLiteral("%1.id: duplicate id %2").arg(path).arg(id);
        ids.insert(id);
    };
    checkScene(data.scene, "scene", problems);
    for (size_t i = 0; i < data.hoops.size(); ++i) {
        const QString path = QStringLiteral("hoops[%1]").arg(i);
        claim(data.hoops[i].id.value, path);
        hoopIds.insert(data.hoops[i].id.value);
        if (data.hoops[i].shape.isMesh())
            meshHoopIds.insert(data.hoops[i].id.value);
        checkHoop(data.hoops[i], path, problems);
    }
    for (size_t i = 0; i < data.sectors.size(); ++i) {
        const QString path = QStringLiteral("sectors[%1]").arg(i);
        const Sector& s = data.sectors[i];
        claim(s.id.value, path);
        sectorIds.insert(s.id.value);
        holes.insert(s.id.value, s.anchorCount);
        if (!hoopIds.contains(s.hoop.value))
            problems << QStringLiteral("%1.hoop: no hoop with id %2").arg(path).arg(s.hoop.value);
        else if (meshHoopIds.contains(s.hoop.value))
            problems << QStringLiteral("%1.hoop: %2").arg(path, meshPartHasNoHolesMessage());
        checkSector(s, path, problems);
    }
    for (size_t i = 0; i < data.stringings.size(); ++i) {
        const QString path = QStringLiteral("stringings[%1]").arg(i);
        const Stringing& s = data.stringings[i];
        claim(s.id.value, path);
        if (!sectorIds.contains(s.from.value))
            problems << QStringLiteral("%1.from: no sector with id %2").arg(path).arg(s.from.value);
        if (!sectorIds.contains(s.to.value))
            problems << QStringLiteral("%1.to: no sector with id %2").arg(path).arg(s.to.value);
        const int problemsBefore = int(problems.size());
        checkStringing(s, path, problems);
        // A formula must work for the sectors it strings (its syntax and parameters are checked
        // above). Drawn pairs beyond the hole counts are kept and skipped (not a problem).
        if (s.pattern.kind == PatternKind::Formula && problems.size() == problemsBefore &&
            holes.contains(s.from.value) && holes.contains(s.to.value)) {
            const int n = holes.value(s.from.value), m = holes.value(s.to.value);
            if (n >= 1 && m >= 1) {
                const PatternEvaluation evaluation = evaluatePattern(s.pattern, n, m);
                if (evaluation.error.isError())
                    problems << QStringLiteral("%1.pattern.formula: for %2 and %3 holes: %4")
                                    .arg(path)
                                    .arg(n)
                                    .arg(m)
                                    .arg(evaluation.error.toString());
            }
        }
    }
    for (size_t i = 0; i < data.hooks.size(); ++i) {
        const QString path = QStringLiteral("hooks[%1]").arg(i);
        claim(data.hooks[i].id.value, path);
        if (!hoopIds.contains(data.hooks[i].hoop.value))
            problems << QStringLiteral("%1.hoop: no hoop with id %2")
                            .arg(path)
                            .arg(data.hooks[i].hoop.value);
        checkHook(data.hooks[i], path, problems);
    }
    return problems;
}

} // namespace model
