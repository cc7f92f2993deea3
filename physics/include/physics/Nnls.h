// physics/Nnls.h — non-negative least squares, min ‖A x − b‖ subject to x ≥ 0, by the
// Lawson–Hanson active-set method (Eigen 3.4 has none). A is sparse (a cable touches at most
// two bodies, so its column has at most 12 non-zeros); the passive-set least-squares
// subproblems are solved through the normal equations A_Pᵀ A_P z = A_Pᵀ b, whose Cholesky factor
// is updated (never recomputed) as columns enter and leave: dense (O(p²) per change, p passive
// columns) or sparse (CHOLMOD's row add / row delete on an LDLᵀ factor, proportional to the
// factor's entries that change).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace physics {

struct NnlsOptions {
    int maxIterations = -1; ///< outer iterations; < 0: 3 × columns + 30
    double relativeTolerance = 1e-10; ///< stop when ‖A x − b‖ ≤ tol·‖b‖ or max gradient ≤ tol·‖Aᵀb‖
    /// The passive-set factor. Dense: a row-major p × p Cholesky factor (O(p²) per column that
    /// enters or leaves). Sparse: CHOLMOD's simplicial LDLᵀ of the passive Gram matrix with
    /// cholmod_rowadd / cholmod_rowdel, columns in a fill-reducing order of the bodies (blocks of
    /// 6 rows). Automatic: Sparse when A has at least sparseFromRows rows (the passive set can then
    /// hold that many columns), else Dense. Both take the same steps (the same entering and leaving
    /// decisions); the answers agree to rounding.
    enum class Factor { Automatic, Dense, Sparse };
    Factor factor = Factor::Automatic;
    int sparseFromRows = 600;
};

struct NnlsResult {
    Eigen::VectorXd x;         ///< the solution, every entry ≥ 0
    double residualNorm = 0.0; ///< ‖A x − b‖
    int iterations = 0;
    bool converged = false;    ///< false: hit the iteration cap (x is still feasible)
    bool sparseFactor = false; ///< the sparse (CHOLMOD) passive-set factor was used
};

NnlsResult solveNnls(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                     const NnlsOptions& options = {});

} // namespace physics
