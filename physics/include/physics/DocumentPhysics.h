// physics/DocumentPhysics.h — the adapter between the document model (mm, grams, g/cm³, hoops
// as swept solids, stringings, hooks) and the physics core's SI problem description
// (physics/Scene.h), plus the way back: results of the static analysis and the simulation mapped
// to document ids and names (hoops, stringings and their string indices, hooks) for display.
//
// One Body per hoop (in the document's order), one Cable per string of each stringing (stringing
// order, then string index), then one Cable per hook (hook order). AdapterMap records where every
// body and cable came from. Strings with both ends on the same hoop and zero-length strings or
// hook strings cannot be modelled; they are left out and listed in AdapterMap::warnings.
#pragma once

#include "physics/Scene.h"
#include "physics/StaticAnalysis.h"
#include "physics/Verdict.h"

#include <model/Document.h>

#include <QString>
#include <QStringList>
#include <vector>

namespace physics {

struct AdapterOptions {
    /// Largest distance (mm) of the capsule chain from the swept solid.
    double collisionDeviationMm = 1.0;
    bool collisions = true; ///< false: bodies get no capsules
    /// Ground plane at scene().groundHeightMm. It is left out (with a warning) when a hoop already
    /// reaches below it at the design.
    bool ground = true;
    /// Hook strings: rest length = the hook's lengthMm (true) or the design distance (false).
    bool hookRestLengthFromDocument = true;
    /// Hook strings carry no material in the document; these stand in (a strong cord).
    double hookStiffnessEaN = model::kHookStringEaN;
    double hookBreakingLoadN = 500.0;
    /// Pin hooks: the stiffness and strength of their six short cables (a rigid post, in effect).
    double pinStiffnessEaN = 2.0e5;
    double pinBreakingLoadN = 1.0e5;
    double dampingRatio = 0.05;
};

/// Where a physics cable came from.
struct CableSource {
    enum class Kind { String, Hook };
    Kind kind = Kind::String;
    model::StringingId stringing; ///< Kind::String
    int stringIndex = -1;         ///< index into Document::strings(stringing)
    model::HookId hook;           ///< Kind::Hook
};

struct AdapterMap {
    std::vector<model::HoopId> bodies; ///< physics body i ↔ hoop bodies[i]
    std::vector<CableSource> cables;   ///< physics cable j ↔ its source
    /// The design pose (hoop-local mm → world mm) of every body, for turning simulated poses into
    /// hoop poses.
    std::vector<Eigen::Isometry3d> designTransforms;
    QStringList warnings; ///< what the adapter had to leave out, and why

    int bodyOf(model::HoopId id) const;                        ///< -1 when absent
    int cableOf(model::StringingId id, int stringIndex) const; ///< -1 when absent
    int cableOf(model::HookId id) const;                       ///< -1 when absent
};

/// Builds the physics scene of a document (see the file comment for the order).
Scene sceneFromDocument(const model::Document& document, const AdapterOptions& options = {},
                        AdapterMap* map = nullptr);

/// Length (m) of the six short cables that make a pin hook (see AdapterOptions).
inline constexpr double kPinArmMetres = 0.05;
/// How far (m) a part may reach below the ground at the design and still stand on it (more: the
/// ground is left out with a warning).
inline constexpr double kGroundPenetrationMetres = 1e-4;

/// Conversions the adapter uses (document units → SI).
inline constexpr double kMetresPerMm = 1e-3;
inline constexpr double kKgPerGram = 1e-3;
inline constexpr double kKgM2PerGMm2 = 1e-9;

/// A simulated/elastic body pose (design → current, world, metres) as a hoop pose: the design
/// → current transform in mm, and the hoop's current local → world transform in mm.
Eigen::Isometry3d deltaToMillimetres(const Eigen::Isometry3d& deltaMetres);
Eigen::Isometry3d currentHoopTransform(const Eigen::Isometry3d& designTransformMm,
                                       const Eigen::Isometry3d& deltaMetres);

// --- Results mapped back to the document ---------------------------------------------------------

struct HoopReport {
    model::HoopId id;
    QString name; ///< the hoop's name, or "hoop <id>" when it has none
    double massG = 0.0;
    double weightN = 0.0;
    bool connectedToWorld = false; ///< some chain of strings leads to a hook
    bool hangsAsDesigned = false;  ///< static: balanced at the design pose with tensions ≥ 0
    bool heldByPrestress = false;  ///< static: not balanced by rigid strings, held by the prestress
    double residualN = 0.0;        ///< static: unbalanced force at the best tensions
    double residualFraction = 0.0; ///< residualN / weight
    double residualTorqueNm = 0.0;
    double staticDisplacementMm = 0.0; ///< elastic equilibrium: sag of the COM
    double staticRotationDeg = 0.0;
    Eigen::Vector3d staticDisplacementVectorMm = Eigen::Vector3d::Zero();
    bool standsOnGround = false; ///< static: touches the ground (within 0.1 mm) at the design
    std::vector<Eigen::Vector3d> groundPointsMm; ///< world, where it touches the ground
    double groundReactionN = 0.0;                ///< static: the ground's force on it
    bool simulated = false;
    double displacementMm = 0.0; ///< settled simulation (static figures when not simulated)
    double rotationDeg = 0.0;
    bool withinTolerance = false;
};

struct StringingReport {
    model::StringingId id;
    QString name;        ///< the stringing's name, or "stringing <id>"
    int stringCount = 0; ///< strings in the physics scene
    int slackCount = 0;
    double peakTensionN = 0.0;
    int peakStringIndex = -1; ///< index into Document::strings(id)
    double breakingLoadN = 0.0;
    double utilisation = 0.0; ///< peak / breaking load
    int overloadedCount = 0;
    std::vector<double> tensionsN; ///< per string index (Document::strings order), for colouring
};

struct HookReport {
    model::HookId id;
    QString name;
    model::HoopId hoop;
    double tensionN = 0.0;
    double peakTensionN = 0.0;
    double breakingLoadN = 0.0;
    bool slack = false;
};

struct ContactReport {
    model::HoopId a;
    model::HoopId b;      ///< invalid (0): the ground
    QString aName, bName; ///< bName "ground" for the ground
};

/// The answer for one document, by ids and names.
struct DocumentVerdict {
    bool valid = true; ///< false: the scene was rejected (reasons say why)
    /// No parts: nothing to check. Not stable either (stable false, one reason saying so).
    bool empty = false;
    /// The elastic solve ran and converged: its sag, turn and tension figures are results. When it
    /// did not converge the tensions reported are the NNLS ones at the drawn pose and no hoop is
    /// reported as moving too far on the strength of the unconverged poses.
    bool elasticConverged = false;
    bool stable = false;
    QStringList reasons;  ///< why not (empty when stable)
    QStringList warnings; ///< from the adapter
    QStringList standing; ///< which parts stand on the ground and where, one line each
    bool canHangAsDesigned = false;
    bool staticStable = false; ///< the static part of the verdict alone
    std::vector<HoopReport> hoops;
    std::vector<StringingReport> stringings;
    std::vector<HookReport> hooks;
    std::vector<ContactReport> contacts;
    int stringCount = 0;
    int slackStrings = 0;
    double peakTensionN = 0.0;
    double maxDisplacementMm = 0.0;
    double maxRotationDeg = 0.0;
    // Simulation part (when simulated):
    bool simulated = false;
    bool settled = false;
    bool diverged = false;
    double timeToSettle = 0.0; ///< s
    double simulatedSeconds = 0.0;
    double wallSeconds = 0.0;
    double staticMilliseconds = 0.0;
    // The raw results (physics indices; map them with AdapterMap):
    StaticAnalysis statics;
    Verdict verdict; ///< set when simulated
};

/// The tolerances of the static verdict (same defaults as physics::VerdictOptions).
struct StaticVerdictOptions {
    double maxDisplacementMm = 5.0;
    double maxRotationDeg = 2.0;
    double safetyFactor = 1.0;
};

/// The static verdict: stable when every hoop hangs as drawn, the elastic equilibrium converged,
/// is stable, stays within the tolerances, and no string reaches its breaking load.
DocumentVerdict reportStatic(const model::Document& document, const AdapterMap& map,
                             const Scene& scene, const StaticAnalysis& statics,
                             const StaticVerdictOptions& options = {});

/// The combined verdict (static + settled simulation) of physics::judge, mapped to the document.
DocumentVerdict reportVerdict(const model::Document& document, const AdapterMap& map,
                              const Scene& scene, const Verdict& verdict);

/// A snapshot of the names of a document, so that results computed later (on another thread, after
/// more edits) can still be labelled. Cheap to copy.
struct DocumentNames {
    struct HoopName {
        model::HoopId id;
        QString name;
    };
    struct StringingName {
        model::StringingId id;
        QString name;
        int stringCount = 0;
    };
    struct HookName {
        model::HookId id;
        QString name;
        model::HoopId hoop;
    };
    std::vector<HoopName> hoops;
    std::vector<StringingName> stringings;
    std::vector<HookName> hooks;
    static DocumentNames of(const model::Document& document);
    QString hoopName(model::HoopId id) const; ///< "hoop <id>" when unnamed or unknown
};

/// The same two reports from a names snapshot (what the runner uses off the GUI thread).
DocumentVerdict reportStatic(const DocumentNames& names, const AdapterMap& map, const Scene& scene,
                             const StaticAnalysis& statics,
                             const StaticVerdictOptions& options = {});
DocumentVerdict reportVerdict(const DocumentNames& names, const AdapterMap& map, const Scene& scene,
                              const Verdict& verdict);

/// Static analysis of a document, start to end (adapter + analyse + reportStatic).
DocumentVerdict analyseDocument(const model::Document& document, const AdapterOptions& adapter = {},
                                const StaticOptions& statics = {},
                                const StaticVerdictOptions& verdict = {});

/// Static analysis and a simulation settled for up to settle.maxSeconds; stable when both are.
DocumentVerdict checkDocument(const model::Document& document, const AdapterOptions& adapter = {},
                              const VerdictOptions& options = {});

} // namespace physics
