// StaticKernels.h (internal) — the building blocks of the static analysis: body poses and
// anchors, the equilibrium matrix, its numerical rank, the tangent stiffness and the elastic
// (Newton) equilibrium. Rotational unknowns are scaled by the characteristic length Lc
// (u' = [δx; Lc·δθ], torques divided by Lc) so that all entries share the units N and N/m.
#pragma once

#include "physics/Scene.h"
#include "physics/StaticAnalysis.h"

#include <Eigen/SparseCore>

#include <vector>

namespace physics::detail {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

/// Rotation matrix of the rotation vector w (exponential map).
Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& w);

/// Current pose of every body: COM position and rotation relative to the design.
struct PoseState {
    std::vector<Eigen::Vector3d> com;
    std::vector<Eigen::Matrix3d> rotation;
    static PoseState design(const Scene& scene);
    /// Current position of a point given at the design pose (world when body == kWorld).
    Eigen::Vector3d point(const Scene& scene, int body, const Eigen::Vector3d& designPoint) const;
};

/// Geometry and force of one cable at a pose.
struct CableState {
    Eigen::Vector3d pA, pB; ///< anchors
    Eigen::Vector3d n;      ///< unit vector from A towards B
    double length = 0.0;
    double stretch = 0.0;   ///< length − rest length
    double stiffness = 0.0; ///< EA / rest length
    double tension = 0.0;   ///< ≥ 0
};
std::vector<CableState> evaluateCables(const Scene& scene, const PoseState& pose);
/// The same into `out` (resized; its memory reused when it already has the size).
void evaluateCables(const Scene& scene, const PoseState& pose, std::vector<CableState>& out);

/// Equilibrium matrix A (6·bodies × cables) at a pose: column j holds the wrench a unit tension
/// in cable j exerts on its bodies (force rows, then torque rows about the COM divided by Lc).
Eigen::SparseMatrix<double> equilibriumMatrix(const Scene& scene, const PoseState& pose, double Lc);
/// Gravity wrench per body in the same layout.
Eigen::VectorXd gravityWrench(const Scene& scene);

/// Rank of A and how near it is to losing one more: the result of a rank-revealing factorisation
/// of A itself.
struct RankInfo {
    int rank = 0;
    double largest = 0.0;          ///< σ_max (an estimate for the sparse QR)
    double smallestRelative = 0.0; ///< σ_min(m,n) / σ_max
    bool exact = true;             ///< false: smallestRelative is the sparse QR's estimate
};
/// Singular values of A (BDCSVD of A, or of the R factor of a sparse QR of Aᵀ when A is wide):
/// σ counts when σ > tol · σ_max.
RankInfo rankBySvd(const Eigen::SparseMatrix<double>& A, double tol);
/// SuiteSparseQR on Aᵀ with the absolute tolerance tol · σ_max (σ_max by power iteration).
RankInfo rankBySparseQr(const Eigen::SparseMatrix<double>& A, double tol);
/// The method StaticOptions asks for (Automatic: SVD up to options.denseRankLimit rows).
RankInfo equilibriumRank(const Eigen::SparseMatrix<double>& A, double tol,
                         const StaticOptions& options);

/// Whether A t = 0 has a solution with every string (a cable between two bodies) in tension and
/// every hook string ≥ 0, to within ‖A t‖ ≤ tol · ‖t‖: NNLS on t = 1_strings + z, z ≥ 0.
bool hasPositiveSelfStress(const Scene& scene, const Eigen::SparseMatrix<double>& A, double tol);

/// Ground supports of the scene at the design pose: for every point of a body's collision capsules
/// within options.groundContactDistance of the ground, 8 stiff tension-only struts to world points
/// along the edges of the friction cone (unit tension = a ground reaction along that edge). Empty
/// without a ground. The cables' names are "ground".
std::vector<Cable> groundSupports(const Scene& scene, const StaticOptions& options);
/// Length (m) of a ground support strut.
inline constexpr double kGroundArm = 0.05;
inline constexpr int kFrictionEdges = 8;

/// Numerical rank of A from a pivoted LDLᵀ of the dense A·Aᵀ: pivots above tol² · largest pivot.
/// (Squares the condition number: kept for comparison only.)
int numericalRankDense(const Eigen::SparseMatrix<double>& A, double tol);
/// Numerical rank of A from the inertia of the sparse S·A·Aᵀ·S − tol²·I, S = diag(G)^-½ (Jacobi
/// scaling; a zero row of A counts as dependent): rows minus the negative pivots of its LDLᵀ.
/// Falls back to the dense method if the sparse factorisation fails.
int numericalRankSparse(const Eigen::SparseMatrix<double>& A, double tol);

/// Scaled tangent stiffness K' (6N × 6N) of the cables flagged in `active`, at the given pose.
Eigen::SparseMatrix<double> tangentStiffness(const Scene& scene,
                                             const std::vector<CableState>& cables,
                                             const std::vector<char>& active, const PoseState& pose,
                                             double Lc);

/// Inertia (negative / zero eigenvalue counts) of the scaled tangent stiffness.
StabilityResult stiffnessInertia(const Eigen::SparseMatrix<double>& K, double relativeTolerance);

struct ElasticSolution {
    PoseState pose;
    std::vector<CableState> cables;
    bool converged = false;
    int iterations = 0;
    double residualForce = 0.0; ///< N, largest body force imbalance
};
ElasticSolution solveElastic(const Scene& scene, double Lc, const StaticOptions& options);

} // namespace physics::detail
