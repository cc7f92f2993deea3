// physics/StaticAnalysis.h — the instant analysis of a design, no time stepping:
//  1. can it hang as drawn? Equilibrium of every body at the design pose with tensions t ≥ 0
//     (A t = −w solved as non-negative least squares); residual per body, slack cables;
//  2. self-stress and mechanism counts from the rank of the equilibrium matrix A;
//  3. the elastic equilibrium: the sagged pose and the real tensions that the cables' stiffness
//     produces (Newton iteration on the bodies' poses, slack cables dropped);
//  4. stability of that loaded state from the tangent stiffness (elastic + geometric + load terms).
#pragma once

#include "physics/Scene.h"

#include <string>
#include <vector>

namespace physics {

struct StaticOptions {
    /// A body "hangs as designed" when its NNLS residual force ≤ tol · its weight and its residual
    /// torque ≤ tol · weight · characteristic length.
    double residualTolerance = 1e-6;
    /// Relative singular-value tolerance for the rank of A (applied to the Gram matrix A·Aᵀ as tol²).
    double rankTolerance = 1e-6;
    /// How the rank of A is found. Dense: a pivoted LDLᵀ of the dense Gram matrix G = A·Aᵀ (6·bodies
    /// square), cubic in the bodies of one connected group. Sparse: Sylvester's inertia of the
    /// sparse, Jacobi-scaled G − tol²·I (eigenvalues below tol² count as zero), near-linear for a
    /// sculpture's sparsely joined hoops. Automatic: dense up to denseRankLimit rows of A (the same
    /// answers as always for sculptures of up to 100 hoops in one piece), sparse above.
    enum class RankMethod { Automatic, Dense, Sparse };
    RankMethod rankMethod = RankMethod::Automatic;
    int denseRankLimit = 600;
    /// Relative eigenvalue tolerance that separates zero modes from positive/negative stiffness.
    double stiffnessTolerance = 1e-9;
    bool solveElastic = true;
    int maxElasticIterations = 60;
    /// The elastic solve has converged when every body's unbalanced force ≤ tol · max(total weight,
    /// largest tension).
    double elasticTolerance = 1e-9;
};

struct BodyStatic {
    bool connectedToWorld = false;   ///< some cable path leads from this body to a hook
    bool hangsAsDesigned = false;    ///< the NNLS residual of this body is below tolerance
    double weight = 0.0;             ///< N
    double residualForce = 0.0;      ///< N, ‖force imbalance‖ at the best tensions t ≥ 0
    double residualTorque = 0.0;     ///< N·m, about the COM
    double residualFraction = 0.0;   ///< residualForce / weight (0 when weightless)
    // Elastic equilibrium (zero when not solved):
    Eigen::Vector3d displacement = Eigen::Vector3d::Zero();   ///< m, COM from design
    double displacementNorm = 0.0;   ///< m
    double rotationAngle = 0.0;      ///< rad, from design
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   ///< design → sagged (world)
};

struct CableStatic {
    double designTension = 0.0;      ///< N, NNLS tension at the design pose (0 = slack there)
    double elasticTension = 0.0;     ///< N, at the elastic equilibrium (the real one)
    bool slackInDesign = false;      ///< NNLS gives it zero tension
    bool slackElastic = false;       ///< slack at the elastic equilibrium
    double utilisation = 0.0;        ///< elasticTension / breakingLoad (designTension if no elastic solve)
};

struct ElasticResult {
    bool solved = false;             ///< the solve ran
    bool converged = false;
    int iterations = 0;
    double maxDisplacement = 0.0;    ///< m
    double maxRotation = 0.0;        ///< rad
    double residualForce = 0.0;      ///< N, largest unbalanced body force at the end
    int slackCables = 0;
};

struct StabilityResult {
    bool evaluated = false;
    bool stable = false;             ///< no negative stiffness direction (tangent K ⪰ 0)
    int negativeModes = 0;           ///< directions of negative stiffness (unstable)
    int zeroModes = 0;               ///< directions of zero stiffness (free spins, mechanisms)
};

struct StaticAnalysis {
    std::vector<std::string> errors;     ///< non-empty: the scene was invalid, nothing else is set
    std::vector<BodyStatic> bodies;
    std::vector<CableStatic> cables;
    bool canHangAsDesigned = false;      ///< every body balances at the design pose with t ≥ 0
    double residualForce = 0.0;          ///< N, ‖all force imbalances‖
    double residualTorque = 0.0;         ///< N·m
    double totalWeight = 0.0;            ///< N
    int rank = 0;                        ///< rank of the equilibrium matrix A (6·bodies × cables)
    int selfStressStates = 0;            ///< cables − rank
    int mechanisms = 0;                  ///< 6·bodies − rank (includes free spins)
    int slackCablesInDesign = 0;
    int nnlsIterations = 0;
    bool nnlsConverged = false;
    std::vector<int> unsupportedBodies;  ///< not hanging as designed, or not connected to the world
    ElasticResult elastic;
    StabilityResult stability;           ///< of the elastic equilibrium (the design if not solved)
    double peakTension = 0.0;            ///< N, max elastic (or design) tension
    int peakTensionCable = -1;
    std::vector<int> overloadedCables;   ///< tension ≥ breaking load
    double solveMilliseconds = 0.0;      ///< wall time of analyse()
};

StaticAnalysis analyse(const Scene& scene, const StaticOptions& options = {});

/// A short multi-line human-readable summary (units: N, mm, degrees).
std::string summarise(const StaticAnalysis& analysis);

}  // namespace physics
