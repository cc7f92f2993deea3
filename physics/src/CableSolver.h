// CableSolver.h (internal) — implicit tension-only cables for the simulation, free of Bullet
// types. Once per substep of length h the cables' impulses and the bodies' new velocities v⁺
// satisfy backward Euler exactly:
//     M (v⁺ − v*) = −Σ J_cᵀ λ_c,   λ_c = [h·k·C_c + h·(h·k + c)·J_c v⁺]₊
// (v* = velocity with this substep's gravity, C = length − rest length, J v = d length / dt).
// For the taut set this is one sparse SPD system (M + Σ h(hk + c) J_cᵀJ_c) v⁺ = M v* − Σ h k C J_cᵀ
// in the 6·bodies velocities; the taut set is found by re-solving until every taut cable pulls
// and no slack one would be stretched (a semi-smooth Newton on the complementarity, usually one
// or two solves). Implicit ⇒ stable for any stiffness and step and dissipative (energy cannot
// grow); at rest λ/h = k·C exactly, so the settled pose does not depend on the substep.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

namespace physics::detail {

struct SolverBody {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< COM, world
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity(); ///< body frame → world
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
    double mass = 0.0;
    Eigen::Matrix3d inertiaWorld = Eigen::Matrix3d::Identity();
    double inverseMass = 0.0;
    Eigen::Matrix3d inverseInertiaWorld = Eigen::Matrix3d::Zero();
};

struct SolverCable {
    int bodyA = 0;
    int bodyB = -1;                                   ///< −1: fixed world point
    Eigen::Vector3d localA = Eigen::Vector3d::Zero(); ///< body frame of A
    Eigen::Vector3d localB = Eigen::Vector3d::Zero(); ///< body frame of B, or world point
    double stiffness = 0.0;                           ///< k = EA / L0, N/m
    double restLength = 0.0;                          ///< m
    double dampingRatio = 0.0;
    // Results of the last substep:
    bool taut = false;    ///< carried a tension (also the first guess for the next substep)
    double tension = 0.0; ///< N
    double length = 0.0;  ///< m, at the start of the substep
};

class CableSolver {
public:
    /// Fixes the sparsity pattern for these bodies and cables (call again if they change).
    void initialise(int bodies, const std::vector<SolverCable>& cables);
    /// Replaces the bodies' velocities with v⁺. The velocities passed in must already contain this
    /// substep's gravity (v* = v + h·g). Returns the number of linear solves it needed.
    int solve(std::vector<SolverBody>& bodies, std::vector<SolverCable>& cables, double h);

private:
    using Matrix6d = Eigen::Matrix<double, 6, 6>;
    using Vector6d = Eigen::Matrix<double, 6, 1>;
    struct Row {
        Vector6d jA, jB;     // J for body A and B (d length / dt = jA·vA + jB·vB)
        double weight = 0.0; // h (h k + c)
        double bias = 0.0;   // h k C
        int blockAA = -1, blockBB = -1, blockAB = -1;
        bool bIsLower = false; // the off-diagonal block is (B, A) rather than (A, B)
    };
    int blockIndex(int i, int j) const;

    int bodies_ = 0;
    std::vector<Row> rows_;
    std::vector<std::pair<int, int>> blockOf_; // (row body, column body), row ≥ column
    std::vector<Matrix6d> blocks_;
    std::vector<int> valueIndex_; // 36 per block: index into H's values (−1: upper)
    Eigen::SparseMatrix<double> H_;
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
    bool analysed_ = false;
    Eigen::VectorXd rhs_;         // M v* − Σ h k C Jᵀ over the assembled cables
    std::vector<char> assembled_; // per cable: its terms are in blocks_ and rhs_
};

} // namespace physics::detail
