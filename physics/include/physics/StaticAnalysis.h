// physics/StaticAnalysis.h — the instant analysis of a design, no time stepping:
//  1. can it hang (or stand) as drawn? Equilibrium of every body at the design pose with tensions
//     t ≥ 0 and ground reactions inside their friction cones (A t = −w solved as non-negative least
//     squares); residual per body, slack cables;
//  2. self-stress and mechanism counts from the rank of the equilibrium matrix A (SVD or sparse
//     rank-revealing QR of A, with a tolerance from the fabrication tolerance);
//  3. the elastic equilibrium: the sagged pose and the real tensions that the cables' stiffness
//     produces (Newton iteration on the bodies' poses, slack cables dropped);
//  4. stability of that loaded state from the tangent stiffness (elastic + geometric + load terms).
#pragma once

#include "physics/Nnls.h"
#include "physics/Scene.h"

#include <string>
#include <vector>

namespace physics {

struct StaticOptions {
    /// A body "hangs as designed" when its NNLS residual force ≤ tol · its weight and its residual
    /// torque ≤ tol · weight · characteristic length.
    double residualTolerance = 1e-6;
    /// Relative singular-value tolerance for the rank of A when the scene gives no fabrication
    /// tolerance (Scene::fabricationTolerance == 0). Otherwise the tolerance is physical: a
    /// singular value σ counts as zero when σ ≤ (fabricationTolerance / Lc) · σ_max, Lc the
    /// characteristic length (an anchor moved by δ changes A's entries by about δ / Lc).
    double rankTolerance = 1e-6;
    /// How the rank of A is found — always from A itself, never from A·Aᵀ (which squares the
    /// condition number). Dense: the singular values of A (Eigen's BDCSVD; for a wide A those of
    /// the R factor of a sparse QR of Aᵀ, which are the same), exact, cubic in the rows of one
    /// group. Sparse: SuiteSparseQR's rank-revealing sparse QR of Aᵀ with the same tolerance
    /// (Heath's dead-column test), near-linear for sparsely joined hoops. GramDense / GramSparse:
    /// the earlier methods on G = A·Aᵀ (pivoted LDLᵀ; Sylvester inertia), kept only for comparison
    /// (bench_physics). Automatic: Dense up to denseRankLimit rows of A, Sparse above.
    enum class RankMethod { Automatic, Dense, Sparse, GramDense, GramSparse };
    RankMethod rankMethod = RankMethod::Automatic;
    int denseRankLimit = 600;
    /// Ground support: the points of a body within this distance (m) of the ground plane at the
    /// design pose get unilateral ground reactions with Coulomb friction (Scene::groundFriction),
    /// the friction cone approximated by 8 edges.
    double groundContactDistance = 1e-4;
    /// Stiffness of a ground contact in the elastic solve (E·A of its support struts, N; arm 5 cm).
    double groundStiffnessEaN = 2.0e5;
    /// Whether to look for a self-stress with every string in tension (a tensegrity prestress),
    /// done for groups of up to this many strings that have a self-stress.
    int prestressCheckLimit = 2000;
    /// Relative eigenvalue tolerance that separates zero modes from positive/negative stiffness.
    double stiffnessTolerance = 1e-9;
    /// The NNLS's passive-set factor (physics/Nnls.h): Automatic is sparse (CHOLMOD) for groups of
    /// at least 100 bodies, dense below.
    NnlsOptions::Factor nnlsFactor = NnlsOptions::Factor::Automatic;
    bool solveElastic = true;
    int maxElasticIterations = 60;
    /// The elastic solve has converged when every body's unbalanced force ≤ tol · max(total weight,
    /// largest tension).
    double elasticTolerance = 1e-9;
};

struct BodyStatic {
    bool connectedToWorld = false; ///< some cable path leads from this body to a hook
    bool hangsAsDesigned = false;  ///< the NNLS residual of this body is below tolerance
    /// Not balanced by rigid strings at the design, but held there by prestress: its group carries
    /// pretension and the elastic equilibrium converged and is stable (a tensegrity takes a load
    /// through its prestress stiffness, with a small sag the elastic figures give).
    bool heldByPrestress = false;
    double weight = 0.0;           ///< N
    double residualForce = 0.0;    ///< N, ‖force imbalance‖ at the best tensions t ≥ 0
    double residualTorque = 0.0;   ///< N·m, about the COM
    double residualFraction = 0.0; ///< residualForce / weight (0 when weightless)
    // Elastic equilibrium (zero when not solved):
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero(); ///< m, COM from design
    double displacementNorm = 0.0;                          ///< m
    double rotationAngle = 0.0;                             ///< rad, from design
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< design → sagged (world)
    // Ground support (empty / zero when the body does not touch the ground):
    std::vector<Eigen::Vector3d> groundPoints; ///< m, world, design pose: where it touches
    double groundReaction =
        0.0; ///< N, total ground force at the elastic equilibrium (design if not solved)
};

struct CableStatic {
    double designTension = 0.0;  ///< N, NNLS tension at the design pose (0 = slack there)
    double elasticTension = 0.0; ///< N, at the elastic equilibrium (the real one)
    bool slackInDesign = false;  ///< NNLS gives it zero tension
    bool slackElastic = false;   ///< slack at the elastic equilibrium
    double utilisation = 0.0; ///< elasticTension / breakingLoad (designTension if no elastic solve)
};

struct ElasticResult {
    bool solved = false; ///< the solve ran
    bool converged = false;
    int iterations = 0;
    double maxDisplacement = 0.0; ///< m
    double maxRotation = 0.0;     ///< rad
    double residualForce = 0.0;   ///< N, largest unbalanced body force at the end
    int slackCables = 0;
};

struct StabilityResult {
    bool evaluated = false;
    bool stable = false;   ///< no negative stiffness direction (tangent K ⪰ 0)
    int negativeModes = 0; ///< directions of negative stiffness (unstable)
    int zeroModes = 0;     ///< directions of zero stiffness (free spins, mechanisms)
};

struct StaticAnalysis {
    std::vector<std::string> errors; ///< non-empty: the scene was invalid, nothing else is set
    std::vector<BodyStatic> bodies;
    std::vector<CableStatic> cables;
    bool canHangAsDesigned = false; ///< every body balances at the design pose with t ≥ 0
    bool prestressed = false;       ///< some string or hook carries pretension
    /// Every body hangs (or stands) as designed or is held there by prestress.
    bool heldAsDesigned = false;
    double residualForce = 0.0;  ///< N, ‖all force imbalances‖
    double residualTorque = 0.0; ///< N·m
    double totalWeight = 0.0;    ///< N
    int rank = 0;                ///< rank of the equilibrium matrix A (6·bodies × cables)
    int selfStressStates = 0;    ///< cables − rank, 0 ≤ … ≤ cables
    int mechanisms = 0; ///< 6·bodies − rank (includes free spins), 0 ≤ … ≤ 6·bodies
    /// σ_min / σ_max of A (σ_min the min(rows, cols)-th singular value; the smallest over groups):
    /// how near the design is to one more self-stress or mechanism. Exact for Dense, an estimate
    /// from the R factor's diagonal for Sparse (smallestSingularValueExact false).
    double smallestSingularValue = 0.0;
    bool smallestSingularValueExact = true;
    double rankToleranceUsed = 0.0; ///< the relative tolerance the rank was counted with
    /// When a self-stress exists: whether one has every string (body–body cable) in tension, the
    /// condition for a tensegrity. Not evaluated for groups above
    /// StaticOptions::prestressCheckLimit.
    bool tensegrityPrestressEvaluated = false;
    bool tensegrityPrestress = false;
    std::vector<int> standingBodies; ///< bodies that touch the ground (have ground points)
    int slackCablesInDesign = 0;
    int nnlsIterations = 0;
    bool nnlsConverged = false;
    std::vector<int> unsupportedBodies; ///< not hanging as designed, or not connected to the world
    ElasticResult elastic;
    StabilityResult stability; ///< of the elastic equilibrium (the design if not solved)
    double peakTension = 0.0;  ///< N, max elastic (or design) tension
    int peakTensionCable = -1;
    std::vector<int> overloadedCables; ///< tension ≥ breaking load
    double solveMilliseconds = 0.0;    ///< wall time of analyse()
};

StaticAnalysis analyse(const Scene& scene, const StaticOptions& options = {});

/// A short multi-line human-readable summary (units: N, mm, degrees).
std::string summarise(const StaticAnalysis& analysis);

} // namespace physics
