// physics/Nnls.h — non-negative least squares, min ‖A x − b‖ subject to x ≥ 0, by the
// Lawson–Hanson active-set method (Eigen 3.4 has none). A is sparse (a cable touches at most
// two bodies, so its column has at most 12 non-zeros); the passive-set least-squares
// subproblems are solved through sparse normal equations.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace physics {

struct NnlsOptions {
    int maxIterations = -1; ///< outer iterations; < 0: 3 × columns + 30
    double relativeTolerance = 1e-10; ///< stop when ‖A x − b‖ ≤ tol·‖b‖ or max gradient ≤ tol·‖Aᵀb‖
};

struct NnlsResult {
    Eigen::VectorXd x;         ///< the solution, every entry ≥ 0
    double residualNorm = 0.0; ///< ‖A x − b‖
    int iterations = 0;
    bool converged = false; ///< false: hit the iteration cap (x is still feasible)
};

NnlsResult solveNnls(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                     const NnlsOptions& options = {});

} // namespace physics
