// DocumentPhysics.cpp — document → physics::Scene (mm/g → SI) and results → document ids/names.
#include "physics/DocumentPhysics.h"

#include "physics/Simulation.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace physics {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QString fallbackName(const QString& name, const char* kind, quint64 id) {
    return name.isEmpty() ? QStringLiteral("%1 %2").arg(QLatin1String(kind)).arg(id) : name;
}

QString fmt(double value, int decimals = 2) {
    return QString::number(value, 'f', decimals);
}

} // namespace

int AdapterMap::bodyOf(model::HoopId id) const {
    const auto it = std::find(bodies.begin(), bodies.end(), id);
    return it == bodies.end() ? -1 : static_cast<int>(it - bodies.begin());
}

int AdapterMap::cableOf(model::StringingId id, int stringIndex) const {
    for (size_t j = 0; j < cables.size(); ++j)
        if (cables[j].kind == CableSource::Kind::String && cables[j].stringing == id &&
            cables[j].stringIndex == stringIndex)
            return static_cast<int>(j);
    return -1;
}

int AdapterMap::cableOf(model::HookId id) const {
    for (size_t j = 0; j < cables.size(); ++j)
        if (cables[j].kind == CableSource::Kind::Hook && cables[j].hook == id)
            return static_cast<int>(j);
    return -1;
}

Eigen::Isometry3d deltaToMillimetres(const Eigen::Isometry3d& deltaMetres) {
    Eigen::Isometry3d mm = deltaMetres;
    mm.translation() = deltaMetres.translation() / kMetresPerMm;
    return mm;
}

Eigen::Isometry3d currentHoopTransform(const Eigen::Isometry3d& designTransformMm,
                                       const Eigen::Isometry3d& deltaMetres) {
    return deltaToMillimetres(deltaMetres) * designTransformMm;
}

namespace {

/// sceneFromDocument step by step: the scene and the map as they are built up.
struct SceneAssembly {
    const model::Document& document;
    const AdapterOptions& options;
    Scene scene;
    AdapterMap map;
    std::unordered_map<quint64, int> bodyOfHoop;
    double lowest = std::numeric_limits<double>::infinity(); // along "up", over all capsules

    SceneAssembly(const model::Document& d, const AdapterOptions& o) : document(d), options(o) {
        scene.gravity = document.scene().gravityMmPerS2 * kMetresPerMm;
        scene.groundFriction = document.scene().groundFriction;
        scene.fabricationTolerance = document.scene().fabricationToleranceMm * kMetresPerMm;
    }

    /// One rigid body per hoop: mass, centre of mass and inertia in SI, world frame.
    void addHoop(const model::Hoop& hoop) {
        const sweep::HoopSolid& solid = document.solid(hoop.id);
        if (!document.solidError(hoop.id).isEmpty())
            map.warnings
                << QStringLiteral(
                       "%1: its shape cannot be swept (%2); a small stand-in solid is used")
                       .arg(fallbackName(hoop.name, "hoop", hoop.id.value),
                            document.solidError(hoop.id));
        const Eigen::Isometry3d t = document.hoopTransform(hoop.id);
        const Eigen::Matrix3d r = t.linear();
        const sweep::MassProperties mp = solid.massProperties(hoop.densityGPerCm3 / 1000.0);
        Body body;
        body.name = fallbackName(hoop.name, "hoop", hoop.id.value).toStdString();
        body.mass = mp.mass * kKgPerGram;
        body.com = (t * mp.centerOfMass) * kMetresPerMm;
        body.inertiaWorld = r * mp.inertia * r.transpose() * kKgM2PerGMm2;
        body.inertiaWorld = 0.5 * (body.inertiaWorld + body.inertiaWorld.transpose());
        if (options.collisions)
            addCollisionShape(body, hoop, solid, t);
        bodyOfHoop[hoop.id.value] = static_cast<int>(scene.bodies.size());
        scene.bodies.push_back(std::move(body));
        map.bodies.push_back(hoop.id);
        map.designTransforms.push_back(t);
    }

    /// The hoop's spheres and capsules (sweep's collision approximation) in world metres; keeps
    /// track of the lowest point for the ground check.
    void addCollisionShape(Body& body, const model::Hoop& hoop, const sweep::HoopSolid& solid,
                           const Eigen::Isometry3d& t) {
        const Eigen::Vector3d up = upDirection(scene);
        double achieved = 0.0;
        const std::vector<sweep::Capsule> cover =
            solid.collisionApproximation(options.collisionDeviationMm, &achieved);
        if (solid.isMesh() && achieved > options.collisionDeviationMm)
            map.warnings << QStringLiteral(
                                "%1: a mesh part of %2 triangles; its collision shape (%3 spheres "
                                "and capsules, the most allowed) deviates up to %4 mm, more than "
                                "the %5 mm asked")
                                .arg(fallbackName(hoop.name, "hoop", hoop.id.value))
                                .arg(solid.mesh().triangleCount())
                                .arg(cover.size())
                                .arg(fmt(achieved), fmt(options.collisionDeviationMm));
        for (const sweep::Capsule& c : cover) {
            Capsule capsule;
            capsule.a = (t * c.a) * kMetresPerMm;
            capsule.b = (t * c.b) * kMetresPerMm;
            capsule.radius = c.radius * kMetresPerMm;
            lowest = std::min(
                {lowest, up.dot(capsule.a) - capsule.radius, up.dot(capsule.b) - capsule.radius});
            body.collision.push_back(capsule);
        }
    }

    void placeGround() {
        if (!options.ground)
            return;
        const double ground = document.scene().groundHeightMm * kMetresPerMm;
        // Touching the ground (within the static analysis' contact distance, 0.1 mm) is standing
        // on it; reaching further below is a design that passes through the floor.
        if (options.collisions && lowest < ground - kGroundPenetrationMetres) {
            map.warnings << QStringLiteral(
                                "ground left out: a hoop reaches below it at the design (%1 mm)")
                                .arg(fmt(lowest / kMetresPerMm, 1));
        } else {
            scene.hasGround = true;
            scene.groundHeight = ground;
        }
    }

    /// The body of the hoop carrying a sector; -2 when the sector or its hoop is missing.
    int bodyFor(model::SectorId sectorId) const {
        const model::Sector* sector = document.sector(sectorId);
        if (!sector)
            return -2;
        const auto it = bodyOfHoop.find(sector->hoop.value);
        return it == bodyOfHoop.end() ? -2 : it->second;
    }

    /// One cable per string of non-zero length, cut short by the stringing's pretension.
    void addStringing(const model::Stringing& stringing) {
        const int a = bodyFor(stringing.from);
        const int b = bodyFor(stringing.to);
        const QString name = fallbackName(stringing.name, "stringing", stringing.id.value);
        if (a < 0 || b < 0) {
            map.warnings << QStringLiteral("%1: a sector or hoop is missing, left out").arg(name);
            return;
        }
        if (a == b) {
            map.warnings
                << QStringLiteral(
                       "%1: both ends on the same hoop, left out (it cannot hold anything)")
                       .arg(name);
            return;
        }
        const std::vector<model::StringSegment>& strings = document.strings(stringing.id);
        int zeroLength = 0;
        for (size_t k = 0; k < strings.size(); ++k) {
            const model::StringSegment& s = strings[k];
            if (!(s.length > 1e-6)) {
                ++zeroLength;
                continue;
            }
            Cable cable;
            cable.name = QStringLiteral("%1 #%2").arg(name).arg(k).toStdString();
            cable.bodyA = a;
            cable.anchorA = s.a * kMetresPerMm;
            cable.bodyB = b;
            cable.anchorB = s.b * kMetresPerMm;
            // Prestress: the string is cut shorter, so that it carries the pretension at the
            // design.
            cable.restLength =
                stringing.material.pretensionN > 0.0
                    ? restLengthForTension(s.length * kMetresPerMm, stringing.material.pretensionN,
                                           stringing.material.stiffnessEaN)
                    : -1.0;
            cable.EA = stringing.material.stiffnessEaN;
            cable.breakingLoad = stringing.material.breakingLoadN;
            cable.dampingRatio = options.dampingRatio;
            scene.cables.push_back(std::move(cable));
            map.cables.push_back(
                {CableSource::Kind::String, stringing.id, static_cast<int>(k), model::HookId()});
        }
        if (zeroLength > 0)
            map.warnings
                << QStringLiteral("%1: %2 zero-length strings left out").arg(name).arg(zeroLength);
    }

    void addHook(const model::Hook& hook) {
        const QString name = fallbackName(hook.name, "hook", hook.id.value);
        const auto it = bodyOfHoop.find(hook.hoop.value);
        if (it == bodyOfHoop.end()) {
            map.warnings << QStringLiteral("%1: its hoop is missing, left out").arg(name);
            return;
        }
        const Eigen::Vector3d attachment = document.hookAttachmentPoint(hook.id) * kMetresPerMm;
        if (hook.kind == model::HookKind::Pin)
            addPin(hook, name, it->second, attachment);
        else
            addRope(hook, name, it->second, attachment);
    }

    /// A pin holds the point in every direction: three opposed pairs of short, very stiff
    /// tension-only cables along the axes. Whichever way the point is pushed, one cable of a pair
    /// stretches; together they act as a stiff bilateral support (static and Bullet).
    void addPin(const model::Hook& hook, const QString& name, int body,
                const Eigen::Vector3d& attachment) {
        for (int axis = 0; axis < 3; ++axis) {
            for (double side : {-1.0, 1.0}) {
                Cable cable;
                cable.name = (name + QStringLiteral(" (pin)")).toStdString();
                cable.bodyA = body;
                cable.anchorA = attachment;
                cable.bodyB = kWorld;
                cable.anchorB = attachment + side * kPinArmMetres * Eigen::Vector3d::Unit(axis);
                cable.restLength = kPinArmMetres;
                cable.EA = options.pinStiffnessEaN;
                cable.breakingLoad = options.pinBreakingLoadN;
                cable.dampingRatio = options.dampingRatio;
                scene.cables.push_back(std::move(cable));
                map.cables.push_back({CableSource::Kind::Hook, model::StringingId(), -1, hook.id});
            }
        }
    }

    /// A rope: one cable from the hoop's point to the fixed hook point.
    void addRope(const model::Hook& hook, const QString& name, int body,
                 const Eigen::Vector3d& attachment) {
        const Eigen::Vector3d point = hook.position * kMetresPerMm;
        if ((attachment - point).norm() < 1e-6) {
            map.warnings << QStringLiteral(
                                "%1: tied at the hook point itself (zero length), left out")
                                .arg(name);
            return;
        }
        Cable cable;
        cable.name = name.toStdString();
        cable.bodyA = body;
        cable.anchorA = attachment;
        cable.bodyB = kWorld;
        cable.anchorB = point;
        if (options.hookRestLengthFromDocument)
            cable.restLength = restLengthForTension(hook.lengthMm * kMetresPerMm, hook.pretensionN,
                                                    options.hookStiffnessEaN);
        else // the design distance (−1), shortened by a pretension
            cable.restLength =
                hook.pretensionN > 0.0
                    ? restLengthForTension((attachment - point).norm(), hook.pretensionN,
                                           options.hookStiffnessEaN)
                    : -1.0;
        cable.EA = options.hookStiffnessEaN;
        cable.breakingLoad = options.hookBreakingLoadN;
        cable.dampingRatio = options.dampingRatio;
        scene.cables.push_back(std::move(cable));
        map.cables.push_back({CableSource::Kind::Hook, model::StringingId(), -1, hook.id});
    }
};

} // namespace

Scene sceneFromDocument(const model::Document& document, const AdapterOptions& options,
                        AdapterMap* mapOut) {
    SceneAssembly assembly(document, options);
    for (const model::Hoop& hoop : document.hoops())
        assembly.addHoop(hoop);
    assembly.placeGround();
    for (const model::Stringing& stringing : document.stringings())
        assembly.addStringing(stringing);
    for (const model::Hook& hook : document.hooks())
        assembly.addHook(hook);
    if (mapOut)
        *mapOut = std::move(assembly.map);
    return std::move(assembly.scene);
}

// --- Names --------------------------------------------------------------------------------------

DocumentNames DocumentNames::of(const model::Document& document) {
    DocumentNames n;
    for (const model::Hoop& h : document.hoops())
        n.hoops.push_back({h.id, fallbackName(h.name, "hoop", h.id.value)});
    for (const model::Stringing& s : document.stringings())
        n.stringings.push_back({s.id, fallbackName(s.name, "stringing", s.id.value),
                                static_cast<int>(document.strings(s.id).size())});
    for (const model::Hook& h : document.hooks())
        n.hooks.push_back({h.id, fallbackName(h.name, "hook", h.id.value), h.hoop});
    return n;
}

QString DocumentNames::hoopName(model::HoopId id) const {
    for (const HoopName& h : hoops)
        if (h.id == id)
            return h.name;
    return QStringLiteral("hoop %1").arg(id.value);
}

// --- Reports ------------------------------------------------------------------------------------

namespace {

/// Fills everything but the verdict: hoops, stringings, hooks from per-body / per-cable figures.
struct CableFigures {
    double tension = 0.0;
    double peak = 0.0;
    bool slack = false;
    bool overloaded = false;
};

void fillCables(DocumentVerdict& v, const DocumentNames& names, const AdapterMap& map,
                const Scene& scene, const std::vector<CableFigures>& figures) {
    v.stringings.clear();
    v.hooks.clear();
    std::unordered_map<quint64, size_t> stringingIndex;
    for (const DocumentNames::StringingName& s : names.stringings) {
        StringingReport r;
        r.id = s.id;
        r.name = s.name;
        r.tensionsN.assign(static_cast<size_t>(std::max(0, s.stringCount)), 0.0);
        stringingIndex[s.id.value] = v.stringings.size();
        v.stringings.push_back(std::move(r));
    }
    std::unordered_map<quint64, size_t> hookIndex;
    for (const DocumentNames::HookName& h : names.hooks) {
        HookReport r;
        r.id = h.id;
        r.name = h.name;
        r.hoop = h.hoop;
        r.slack = true;
        hookIndex[h.id.value] = v.hooks.size();
        v.hooks.push_back(std::move(r));
    }
    v.stringCount = 0;
    v.slackStrings = 0;
    v.peakTensionN = 0.0;
    for (size_t j = 0; j < map.cables.size() && j < figures.size(); ++j) {
        const CableSource& src = map.cables[j];
        const CableFigures& f = figures[j];
        const double breaking = j < scene.cables.size() ? scene.cables[j].breakingLoad : 0.0;
        v.peakTensionN = std::max(v.peakTensionN, f.peak);
        if (src.kind == CableSource::Kind::String) {
            const auto it = stringingIndex.find(src.stringing.value);
            if (it == stringingIndex.end())
                continue;
            StringingReport& r = v.stringings[it->second];
            ++r.stringCount;
            ++v.stringCount;
            if (f.slack) {
                ++r.slackCount;
                ++v.slackStrings;
            }
            if (f.overloaded)
                ++r.overloadedCount;
            r.breakingLoadN = breaking;
            if (src.stringIndex >= 0) {
                if (static_cast<size_t>(src.stringIndex) >= r.tensionsN.size())
                    r.tensionsN.resize(static_cast<size_t>(src.stringIndex) + 1, 0.0);
                r.tensionsN[static_cast<size_t>(src.stringIndex)] = f.tension;
            }
            if (f.peak > r.peakTensionN || r.peakStringIndex < 0) {
                r.peakTensionN = std::max(r.peakTensionN, f.peak);
                r.peakStringIndex = src.stringIndex;
            }
            r.utilisation = r.breakingLoadN > 0.0 ? r.peakTensionN / r.breakingLoadN : 0.0;
        } else {
            const auto it = hookIndex.find(src.hook.value);
            if (it == hookIndex.end())
                continue;
            HookReport& r = v.hooks[it->second];
            // A pin has six cables along ±x, ±y, ±z: of each pair at most one pulls, so the
            // reaction's size is the root of the sum of squares (a rope hook has one cable).
            r.tensionN = std::hypot(r.tensionN, f.tension);
            r.peakTensionN = std::hypot(r.peakTensionN, f.peak);
            r.breakingLoadN = breaking;
            r.slack = r.tensionN <= 1e-9;
        }
    }
}

} // namespace

DocumentVerdict reportStatic(const DocumentNames& names, const AdapterMap& map, const Scene& scene,
                             const StaticAnalysis& statics, const StaticVerdictOptions& options) {
    DocumentVerdict v;
    v.statics = statics;
    v.warnings = map.warnings;
    v.staticMilliseconds = statics.solveMilliseconds;
    if (!statics.errors.empty()) {
        v.valid = false;
        v.stable = false;
        v.reasons << QStringLiteral("invalid scene");
        for (const std::string& e : statics.errors)
            v.reasons << QString::fromStdString(e);
        return v;
    }
    if (map.bodies.empty()) {
        // Nothing to hang: not "stable" (an empty verdict would read as "it hangs as drawn").
        v.empty = true;
        v.stable = v.staticStable = v.canHangAsDesigned = false;
        v.reasons << QStringLiteral("nothing to check: the scene is empty");
        return v;
    }
    // Figures of an elastic solve that did not converge are not results: tensions then come from
    // the NNLS solution at the drawn pose, and sag is not judged on the unconverged poses.
    const bool elastic = statics.elastic.solved && statics.elastic.converged;
    v.elasticConverged = elastic;
    const double g = scene.gravity.norm();
    v.canHangAsDesigned = statics.canHangAsDesigned;

    // Hoops.
    QStringList sagging;
    for (size_t i = 0; i < map.bodies.size() && i < statics.bodies.size(); ++i) {
        const BodyStatic& b = statics.bodies[i];
        HoopReport h;
        h.id = map.bodies[i];
        h.name = names.hoopName(h.id);
        h.massG = scene.bodies[i].mass / kKgPerGram;
        h.weightN = scene.bodies[i].mass * g;
        h.connectedToWorld = b.connectedToWorld;
        h.hangsAsDesigned = b.hangsAsDesigned;
        h.heldByPrestress = b.heldByPrestress;
        h.residualN = b.residualForce;
        h.residualFraction = b.residualFraction;
        h.residualTorqueNm = b.residualTorque;
        if (elastic || !statics.elastic.solved) { // unconverged poses are not results: left at 0
            h.staticDisplacementMm = b.displacementNorm / kMetresPerMm;
            h.staticRotationDeg = b.rotationAngle * kDegPerRad;
            h.staticDisplacementVectorMm = b.displacement / kMetresPerMm;
        }
        h.displacementMm = h.staticDisplacementMm;
        h.rotationDeg = h.staticRotationDeg;
        h.standsOnGround = !b.groundPoints.empty();
        h.groundReactionN = b.groundReaction;
        QStringList where;
        for (const Eigen::Vector3d& p : b.groundPoints) {
            h.groundPointsMm.push_back(p / kMetresPerMm);
            where << QStringLiteral("(%1, %2)")
                         .arg(fmt(p.x() / kMetresPerMm, 1), fmt(p.y() / kMetresPerMm, 1));
        }
        if (h.standsOnGround)
            v.standing << QStringLiteral("%1 stands on the ground at %2 mm (%3 N)")
                              .arg(h.name, where.join(QStringLiteral(", ")),
                                   fmt(h.groundReactionN, 3));
        h.withinTolerance = (h.hangsAsDesigned || h.heldByPrestress) &&
                            (elastic || !statics.elastic.solved) &&
                            h.displacementMm <= options.maxDisplacementMm &&
                            h.rotationDeg <= options.maxRotationDeg;
        v.maxDisplacementMm = std::max(v.maxDisplacementMm, h.displacementMm);
        v.maxRotationDeg = std::max(v.maxRotationDeg, h.rotationDeg);
        if (elastic && (h.displacementMm > options.maxDisplacementMm ||
                        h.rotationDeg > options.maxRotationDeg))
            sagging << QStringLiteral("%1 (%2 mm, %3°)")
                           .arg(h.name, fmt(h.displacementMm), fmt(h.rotationDeg));
        v.hoops.push_back(std::move(h));
    }

    // Cables.
    std::vector<CableFigures> figures(statics.cables.size());
    int overloaded = 0;
    for (size_t j = 0; j < statics.cables.size(); ++j) {
        const CableStatic& c = statics.cables[j];
        CableFigures& f = figures[j];
        f.tension = elastic ? c.elasticTension : c.designTension;
        f.peak = f.tension;
        f.slack = elastic ? c.slackElastic : c.slackInDesign;
        const double breaking = scene.cables[j].breakingLoad;
        f.overloaded = breaking > 0.0 && f.tension * options.safetyFactor >= breaking;
        if (f.overloaded)
            ++overloaded;
    }
    fillCables(v, names, map, scene, figures);

    // Reasons.
    for (const HoopReport& h : v.hoops) {
        if (!h.connectedToWorld)
            v.reasons
                << QStringLiteral(
                       "%1 is not held: no string or hook leads from it to a hook or the ground "
                       "(residual %2 N, %3 % of its weight)")
                       .arg(h.name, fmt(h.residualN, 3), fmt(100.0 * h.residualFraction, 1));
        else if (!h.hangsAsDesigned && !h.heldByPrestress)
            v.reasons << QStringLiteral("%1 cannot hang as drawn (residual %2 N, %3 % of its "
                                        "weight; torque %4 N·mm)")
                             .arg(h.name, fmt(h.residualN, 3), fmt(100.0 * h.residualFraction, 1),
                                  fmt(h.residualTorqueNm * 1000.0, 2));
    }
    if (statics.stability.evaluated && !statics.stability.stable)
        v.reasons << QStringLiteral(
                         "the static equilibrium is unstable (%1 negative stiffness modes)")
                         .arg(statics.stability.negativeModes);
    if (statics.elastic.solved && !statics.elastic.converged)
        v.reasons << QStringLiteral("the elastic equilibrium did not converge (%1 iterations)")
                         .arg(statics.elastic.iterations);
    if (!sagging.isEmpty())
        v.reasons << QStringLiteral("moves too far from the design (allowed %1 mm, %2°): %3")
                         .arg(fmt(options.maxDisplacementMm, 1), fmt(options.maxRotationDeg, 1),
                              sagging.join(QStringLiteral(", ")));
    if (overloaded > 0) {
        QStringList which;
        for (const StringingReport& s : v.stringings)
            if (s.overloadedCount > 0)
                which << s.name;
        for (const HookReport& h : v.hooks)
            if (h.breakingLoadN > 0.0 && h.tensionN * options.safetyFactor >= h.breakingLoadN)
                which << h.name;
        v.reasons << QStringLiteral("%1 strings reach their breaking load (%2)")
                         .arg(overloaded)
                         .arg(which.join(QStringLiteral(", ")));
    }
    v.staticStable = v.reasons.isEmpty();
    v.stable = v.staticStable;
    return v;
}

DocumentVerdict reportVerdict(const DocumentNames& names, const AdapterMap& map, const Scene& scene,
                              const Verdict& verdict) {
    StaticVerdictOptions so;
    DocumentVerdict v = reportStatic(names, map, scene, verdict.statics, so);
    v.verdict = verdict;
    if (!v.valid)
        return v;
    v.simulated = true;
    v.settled = verdict.settled;
    v.diverged = verdict.diverged;
    v.timeToSettle = verdict.timeToSettle;
    v.simulatedSeconds = verdict.settle.simulatedSeconds;
    v.wallSeconds = verdict.settle.wallSeconds;

    QStringList moved;
    v.maxDisplacementMm = 0.0;
    v.maxRotationDeg = 0.0;
    for (size_t i = 0; i < v.hoops.size() && i < verdict.bodies.size(); ++i) {
        HoopReport& h = v.hoops[i];
        const BodyVerdict& b = verdict.bodies[i];
        h.simulated = true;
        h.displacementMm = b.displacement / kMetresPerMm;
        h.rotationDeg = b.rotation * kDegPerRad;
        h.withinTolerance = h.withinTolerance && b.withinTolerance;
        v.maxDisplacementMm = std::max(v.maxDisplacementMm, h.displacementMm);
        v.maxRotationDeg = std::max(v.maxRotationDeg, h.rotationDeg);
        if (!b.withinTolerance)
            moved << QStringLiteral("%1 (%2 mm, %3°)")
                         .arg(h.name, fmt(h.displacementMm), fmt(h.rotationDeg));
    }
    std::vector<CableFigures> figures(verdict.cables.size());
    int overloaded = 0;
    for (size_t j = 0; j < verdict.cables.size(); ++j) {
        const CableVerdict& c = verdict.cables[j];
        figures[j] = {c.tension, c.peakTension, c.slack, c.overloaded};
        if (c.overloaded)
            ++overloaded;
    }
    fillCables(v, names, map, scene, figures);
    v.contacts.clear();
    for (const Contact& c : verdict.contacts) {
        ContactReport r;
        if (c.bodyA >= 0 && static_cast<size_t>(c.bodyA) < map.bodies.size())
            r.a = map.bodies[static_cast<size_t>(c.bodyA)];
        if (c.bodyB >= 0 && static_cast<size_t>(c.bodyB) < map.bodies.size())
            r.b = map.bodies[static_cast<size_t>(c.bodyB)];
        r.aName = names.hoopName(r.a);
        r.bName = c.bodyB == kWorld ? QStringLiteral("ground") : names.hoopName(r.b);
        v.contacts.push_back(r);
    }

    if (verdict.diverged)
        v.reasons << QString::fromStdString(verdict.settle.reason.empty()
                                                ? std::string("simulation diverged")
                                                : verdict.settle.reason);
    else if (!verdict.settled) {
        QString why = QString::fromStdString(verdict.settle.reason);
        why.replace(QRegularExpression(QStringLiteral("(\\d+\\.\\d*?)0+( s)")),
                    QStringLiteral("\\1\\2")); // 2.000000 s → 2. s
        why.replace(QRegularExpression(QStringLiteral("(\\d+)\\.( s)")),
                    QStringLiteral("\\1\\2")); // → 2 s
        v.reasons << QStringLiteral("the simulation did not settle: %1").arg(why);
    }
    if (!moved.isEmpty())
        v.reasons << QStringLiteral("in the simulation, moves too far from the design: %1")
                         .arg(moved.join(QStringLiteral(", ")));
    if (overloaded > 0)
        v.reasons << QStringLiteral("in the simulation, %1 strings reach their breaking load")
                         .arg(overloaded);
    v.stable = v.reasons.isEmpty();
    return v;
}

DocumentVerdict reportStatic(const model::Document& document, const AdapterMap& map,
                             const Scene& scene, const StaticAnalysis& statics,
                             const StaticVerdictOptions& options) {
    return reportStatic(DocumentNames::of(document), map, scene, statics, options);
}

DocumentVerdict reportVerdict(const model::Document& document, const AdapterMap& map,
                              const Scene& scene, const Verdict& verdict) {
    return reportVerdict(DocumentNames::of(document), map, scene, verdict);
}

DocumentVerdict analyseDocument(const model::Document& document, const AdapterOptions& adapter,
                                const StaticOptions& statics, const StaticVerdictOptions& verdict) {
    AdapterMap map;
    const Scene scene = sceneFromDocument(document, adapter, &map);
    return reportStatic(document, map, scene, analyse(scene, statics), verdict);
}

DocumentVerdict checkDocument(const model::Document& document, const AdapterOptions& adapter,
                              const VerdictOptions& options) {
    AdapterMap map;
    const Scene scene = sceneFromDocument(document, adapter, &map);
    return reportVerdict(document, map, scene, checkStability(scene, options));
}

} // namespace physics
