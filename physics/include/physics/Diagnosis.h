// physics/Diagnosis.h — a verdict a designer can act on: from a document and its DocumentVerdict
// (static, or static + simulation), a one-line headline, the problems sorted by importance — each
// with its cause (an enum and a stable string id for JSON), a plain-words text, the parts, strings
// and hooks involved, and a suggested fix — and a table of the parts sorted by how far each is from
// holding. Figures of an elastic solve that did not converge are never presented as results: the
// problem list says that it did not converge and what was tried instead.
//
// Causes recognised: nothing to check (empty scene); a part not held (no chain of strings to a hook
// or the ground); twist (a part that would hang as drawn if only the torque about the gravity axis
// did not have to balance — the NNLS again without those rows — typically stringings that all lean
// one way; the suggestion names the crossing pattern for each leaning stringing); a part that must
// turn or tip to hang (its centre of mass is off the line its strings and hooks can balance — the
// suggestion says where a hook above it would hold it); strings or hooks at or over their breaking
// load; an unstable balance (negative stiffness); parts that sag or turn past the tolerance; an
// elastic solve that did not converge; a simulation that did not settle or diverged; parts touching
// (simulation contacts); strings that go slack.
#pragma once

#include "physics/DocumentPhysics.h"

#include <model/Document.h>

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace physics {

/// In order of importance (a lower value is more important).
enum class ProblemCause {
    EmptyScene,
    NotHeld,
    Twist,
    MustTurn,
    Overloaded,
    UnstableBalance,
    MovesTooFar,
    SimulationNotSettled,
    ElasticNotConverged,
    Touching,
    SlackStrings,
    Other, ///< a reason of the verdict none of the above explains
};

/// Stable ids for files and scripts: "empty_scene", "not_held", "twist", "must_turn",
/// "overloaded", "unstable_balance", "moves_too_far", "simulation_not_settled",
/// "elastic_not_converged", "touching", "slack_strings", "other".
QString causeId(ProblemCause cause);

/// Some strings of one stringing (indices into Document::strings(stringing)).
struct StringGroup {
    model::StringingId stringing;
    QString name;
    int count = 0;            ///< how many strings of it are involved
    std::vector<int> indices; ///< the first kMaxListedStrings of them
};
inline constexpr int kMaxListedStrings = 50;

struct Problem {
    ProblemCause cause = ProblemCause::NotHeld;
    /// true: this is why the design is judged unstable; false: advice (the design may still hold).
    bool blocking = true;
    QString summary;    ///< short, for the headline ("the tower untwists — …")
    QString text;       ///< the problem in plain words, with its figures (N, mm, °)
    QString suggestion; ///< what to change
    std::vector<model::HoopId> parts;
    QStringList partNames;
    std::vector<StringGroup> strings; ///< strings (and so stringings) involved
    std::vector<model::HookId> hooks;
    QStringList hookNames;
    double weight = 0.0; ///< orders problems of the same cause (larger first)
};

/// One row of the parts table: how far a part is from holding as drawn.
struct PartDistance {
    model::HoopId id;
    QString name;
    bool holds = false; ///< hangs (or stands) as drawn, or held by its prestress
    bool connected = false;
    double residualN = 0.0;        ///< NNLS force residual at the drawn pose
    double residualFraction = 0.0; ///< of its weight
    double residualTorqueNm = 0.0;
    /// Sag and turn (mm, °): from the simulation when simulated, else from the elastic solve —
    /// and only when that converged (std::nullopt otherwise: no figure is better than a wrong one).
    std::optional<double> displacementMm;
    std::optional<double> rotationDeg;
    QString status; ///< "holds", "not held", "cannot hang as drawn", "moves too far"
};

struct Diagnosis {
    bool empty = false;  ///< no parts: nothing to check
    bool stable = false; ///< the verdict's answer (false when empty)
    QString headline;    ///< one line: "Stable: …", "Unstable: …", "Nothing to check: …"
    std::vector<Problem> problems; ///< blocking problems first, then advice, by importance
    std::vector<PartDistance> partsByDistance; ///< farthest from holding first
    /// Whether the elastic (static sag, tension) figures are results: solved and converged.
    bool elasticFiguresValid = false;
};

struct DiagnosisOptions {
    /// A stringing "leans one way" when the torque of its strings about the vertical through the
    /// part's centre of mass all has one sign: |Σ τ| ≥ leanCoherence · Σ |τ|.
    double leanCoherence = 0.9;
    /// A hook suggested above a part ends this far (mm) above the top of the sculpture.
    double hookClearanceMm = 100.0;
    StaticVerdictOptions tolerances;
};

/// The diagnosis of a document from its verdict (reportStatic or reportVerdict) and the scene and
/// map the verdict was computed from.
Diagnosis diagnose(const model::Document& document, const AdapterMap& map, const Scene& scene,
                   const DocumentVerdict& verdict, const DiagnosisOptions& options = {});

/// The world point (mm) of a part's surface nearest the vertical line through `comMm` (the
/// highest of the points within 0.5 mm of the nearest); its horizontal distance from that line
/// in *offAxisMm. For choosing where a vertical hook string is tied.
Eigen::Vector3d surfacePointNearestVertical(const model::Document& document, model::HoopId hoop,
                                            const Eigen::Vector3d& comMm, const Eigen::Vector3d& up,
                                            double* offAxisMm = nullptr);

/// The lean of a stringing: Σ τ / Σ |τ| over its strings, τ the torque about the vertical through
/// the `from` part's centre of mass of a unit pull towards the `to` part (+1 or −1: every string
/// leans the same way; about 0: crossing strings cancel). 0 when it has no modelled string.
double stringingLean(const AdapterMap& map, const Scene& scene, model::StringingId stringing);

} // namespace physics
