// physics/FormFinding.h — form-finding for prestressed designs (tensegrity): move the rigid parts,
// their shapes and holes unchanged, to the nearest poses where the strings' prestress is in
// equilibrium with every string taut.
//
// Unknowns: every body's pose (translation and rotation from where it is) and one tension per
// tension group (all strings of one stringing carry one tension; every hook string is a group of
// its own), the tension kept positive as t = t₀·exp(η). Equations: every body's wrench balance, Σ
// t_j [n_j; r_j × n_j] (+ gravity) = 0, scaled by the prestress scale, and — when gravity does not
// set the scale — the geometric mean of the string tensions held at its starting value. There are
// more unknowns than equations; a Levenberg–Marquardt iteration with minimum-norm steps converges
// to a solution near the start (the nearest, to first order), at which the wrench balance holds to
// rounding. Central finite differences give the Jacobian (cheap: a few hundred unknowns).
#pragma once

#include "physics/Scene.h"

#include <model/Document.h>

#include <QString>
#include <string>
#include <vector>

namespace physics {

struct FormFindOptions {
    int maxIterations = 200;
    /// Converged when every body's unbalanced force and torque/Lc ≤ tolerance · prestress scale.
    double tolerance = 1e-11;
    /// Include gravity (a hanging design: hooks take the weight). false: the prestress alone.
    bool gravity = true;
    /// "Nearby": a solution that turns a part further than this or moves it more than
    /// maxTranslation · Lc (characteristic length) is refused as not near the design.
    double maxRotation = 1.2; ///< rad (≈ 69°)
    double maxTranslation = 0.5;
    /// Every string taut: its tension at least this fraction of the prestress scale.
    double minTensionFraction = 1e-3;
};

/// Which tension each cable carries: cable j carries the tension of group cableGroup[j]. Groups
/// with scaled[g] set make up the prestress (their geometric mean is held when gravity is off).
struct TensionGroups {
    std::vector<int> cableGroup;
    std::vector<double> initialTension; ///< N, > 0, per group
    std::vector<char> scaled;           ///< per group
};

struct FormFindResult {
    bool converged = false;
    std::string problem; ///< why it failed (empty on success)
    int iterations = 0;
    double residual = 0.0;       ///< largest body wrench imbalance / prestress scale
    double prestressScale = 0.0; ///< N
    double milliseconds = 0.0;
    std::vector<Eigen::Isometry3d> poses; ///< per body: design → found (world, m)
    std::vector<double> groupTensions;    ///< N, per group
};

FormFindResult findForm(const Scene& scene, const TensionGroups& groups,
                        const FormFindOptions& options = {});

// --- On a document ------------------------------------------------------------------------------

struct DocumentFormFind {
    bool ok = false;
    QString message; ///< one line: what it did, or why it changed nothing
    int iterations = 0;
    double residual = 0.0; ///< relative to the prestress scale
    double prestressScaleN = 0.0;
    double milliseconds = 0.0;
    struct Part {
        model::HoopId id;
        QString name;
        model::Pose pose; ///< the found pose
        double translationMm = 0.0;
        double rotationDeg = 0.0;
    };
    std::vector<Part> parts;
    struct StringingTension {
        model::StringingId id;
        QString name;
        double pretensionN = 0.0;
    };
    std::vector<StringingTension> stringings;
    std::vector<model::Hook> hooks; ///< rope hooks with their new length
};

/// Form-finding of a document: the balance of the strings' prestress alone (a self-stress), as a
/// tensegrity is designed — the weight is then carried through the prestress stiffness, which the
/// static check judges. Stringings without a pretension start at the mean of those with one; when
/// none has one, there is no prestress to balance and nothing is changed. The result is put back
/// where it was: fitted rigidly to the start (the centres of mass, by weight) and, when it stood on
/// the ground, on the same points of the ground. Rope hooks keep their world point and get the
/// length they then span.
DocumentFormFind findForm(const model::Document& document, const FormFindOptions& options = {});

/// Pushes the result onto the document's undo stack as one step ("Find form").
void applyForm(model::Document& document, const DocumentFormFind& form);

} // namespace physics
