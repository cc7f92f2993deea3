// Nnls.cpp — Lawson–Hanson active-set NNLS (Lawson & Hanson, "Solving Least Squares Problems",
// 1974, ch. 23) for a sparse A, with block entry: each outer iteration lets in several columns
// with positive gradient (at most one per row block, so they are unlikely to be dependent); the
// inner loop restores feasibility exactly as in the classic method, so the objective still
// decreases strictly and the method terminates. When a block entry makes no progress the next
// iteration falls back to the classic single entry. The passive-set subproblem is solved
// through the normal equations A_Pᵀ A_P z = A_Pᵀ b with a Cholesky factor that is updated, not
// recomputed, as columns enter and leave.
#include "physics/Nnls.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace physics {

namespace {

// Cholesky factor L·Lᵀ = A_Pᵀ A_P of the passive columns, updated column by column: adding a
// column is one forward substitution (O(p²)), removing one is a sweep of Givens rotations
// (O(p²)), so no subproblem is ever factorised from scratch.
class PassiveCholesky {
public:
    PassiveCholesky(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& Atb)
        : A_(A), Atb_(Atb), work_(Eigen::VectorXd::Zero(A.rows())) {}

    const std::vector<int>& columns() const { return cols_; }

    /// Appends column j; false (nothing changes) when it is numerically dependent on the others.
    bool add(int j) {
        const int p = static_cast<int>(cols_.size());
        ensureCapacity(p + 1);
        double ajaj = 0.0;
        for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it) {
            work_[it.row()] = it.value();
            ajaj += it.value() * it.value();
        }
        Eigen::VectorXd g(p);
        for (int k = 0; k < p; ++k) {
            double dot = 0.0;
            for (Eigen::SparseMatrix<double>::InnerIterator it(A_, cols_[static_cast<size_t>(k)]);
                 it; ++it)
                dot += work_[it.row()] * it.value();
            g[k] = dot;
        }
        for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it)
            work_[it.row()] = 0.0;
        if (p > 0)
            L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(g);
        const double d2 = ajaj - g.squaredNorm();
        if (!(d2 > 1e-12 * ajaj))
            return false;
        L_.row(p).head(p) = g.transpose();
        L_(p, p) = std::sqrt(d2);
        cols_.push_back(j);
        return true;
    }

    /// Removes the column at position q of the passive list.
    void removeAt(int q) {
        const int p = static_cast<int>(cols_.size());
        // Drop row q; rows q..p−2 then reach one column past the diagonal, and Givens rotations of
        // the column pairs (i, i+1), i = q..p−2, make the factor triangular again. L is row-major
        // and both steps go row by row: row k gets rotations q..k−1 (computed from the rows above)
        // and then yields rotation k — the same operations in the same order per entry as
        // rotating whole columns, but on contiguous memory.
        for (int i = q; i + 1 < p; ++i)
            L_.row(i).head(p) = L_.row(i + 1).head(p);
        const size_t pairs = static_cast<size_t>(std::max(0, p - 1));
        rotC_.assign(pairs, 1.0);
        rotS_.assign(pairs, 0.0);
        rotUsed_.assign(pairs, 0);
        for (int k = q; k + 1 < p; ++k) {
            double* row = L_.row(k).data();
            for (int i = q; i < k; ++i) {
                const size_t r = static_cast<size_t>(i);
                if (!rotUsed_[r])
                    continue;
                const double x = row[i], y = row[i + 1];
                row[i] = rotC_[r] * x + rotS_[r] * y;
                row[i + 1] = -rotS_[r] * x + rotC_[r] * y;
            }
            const double a = row[k], b = row[k + 1];
            const double h = std::hypot(a, b);
            if (h == 0.0)
                continue;
            const size_t r = static_cast<size_t>(k);
            rotUsed_[r] = 1;
            rotC_[r] = a / h;
            rotS_[r] = b / h;
            row[k] = rotC_[r] * a + rotS_[r] * b;
            row[k + 1] = -rotS_[r] * a + rotC_[r] * b;
        }
        for (int i = 0; i < p; ++i)
            L_(i, p - 1) = 0.0;
        cols_.erase(cols_.begin() + q);
    }

    /// z over the whole column range (zero outside the passive set): argmin ‖A_P z − b‖.
    Eigen::VectorXd solve() const {
        const int p = static_cast<int>(cols_.size());
        Eigen::VectorXd y(p);
        for (int k = 0; k < p; ++k)
            y[k] = Atb_[cols_[static_cast<size_t>(k)]];
        if (p > 0) {
            L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(y);
            L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
        }
        Eigen::VectorXd z = Eigen::VectorXd::Zero(A_.cols());
        for (int k = 0; k < p; ++k)
            z[cols_[static_cast<size_t>(k)]] = y[k];
        return z;
    }

private:
    void ensureCapacity(int n) {
        if (L_.rows() >= n)
            return;
        const Eigen::Index grown = std::max<Eigen::Index>(n, 2 * L_.rows() + 8);
        RowMajorMatrix bigger = RowMajorMatrix::Zero(grown, grown);
        bigger.topLeftCorner(L_.rows(), L_.cols()) = L_;
        L_.swap(bigger);
    }

    // Row-major: removeAt shifts and rotates rows, which are then contiguous.
    using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::SparseMatrix<double>& A_;
    const Eigen::VectorXd& Atb_;
    Eigen::VectorXd work_;
    RowMajorMatrix L_;
    std::vector<int> cols_;
    std::vector<double> rotC_, rotS_; // removeAt's rotations, kept to reuse their memory
    std::vector<char> rotUsed_;
};

} // namespace

NnlsResult solveNnls(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                     const NnlsOptions& options) {
    const int n = static_cast<int>(A.cols());
    constexpr int kBlockRows = 6;
    NnlsResult result;
    result.x = Eigen::VectorXd::Zero(n);
    const Eigen::SparseMatrix<double> At = A.transpose();
    const double bNorm = b.norm();
    const Eigen::VectorXd Atb = At * b;
    const double gScale = n > 0 ? Atb.cwiseAbs().maxCoeff() : 0.0;
    result.residualNorm = bNorm;
    if (n == 0 || bNorm == 0.0 || gScale == 0.0) {
        result.converged = true;
        return result;
    }
    const double tolResidual = options.relativeTolerance * bNorm;
    const double tolGradient = options.relativeTolerance * gScale;
    const int maxIterations = options.maxIterations >= 0 ? options.maxIterations : 3 * n + 30;
    const int blocks = static_cast<int>((A.rows() + kBlockRows - 1) / kBlockRows);
    const int maxEntering = std::max(1, blocks / 2);

    Eigen::VectorXd& x = result.x;
    std::vector<char> isPassive(static_cast<size_t>(n), 0), blocked(static_cast<size_t>(n), 0);
    PassiveCholesky chol(A, Atb);
    Eigen::VectorXd r = b;
    bool singleEntry = false;
    std::vector<int> order(static_cast<size_t>(n));
    std::vector<char> blockTaken(static_cast<size_t>(blocks));

    for (int it = 0; it < maxIterations; ++it) {
        result.iterations = it + 1;
        if (r.norm() <= tolResidual) {
            result.converged = true;
            break;
        }
        const Eigen::VectorXd g = At * r; // −∇(½‖Ax − b‖²)
        // Candidates: non-passive, not blocked, positive gradient, best first.
        order.clear();
        for (int j = 0; j < n; ++j)
            if (!isPassive[static_cast<size_t>(j)] && !blocked[static_cast<size_t>(j)] &&
                g[j] > tolGradient)
                order.push_back(j);
        if (order.empty()) {
            result.converged = true;
            break;
        }
        std::sort(order.begin(), order.end(), [&](int a, int c) { return g[a] > g[c]; });
        std::vector<int> entering;
        std::fill(blockTaken.begin(), blockTaken.end(), 0);
        for (int j : order) {
            if (static_cast<int>(entering.size()) >= (singleEntry ? 1 : maxEntering))
                break;
            bool free = true;
            for (Eigen::SparseMatrix<double>::InnerIterator e(A, j); e; ++e)
                if (blockTaken[static_cast<size_t>(e.row() / kBlockRows)])
                    free = false;
            if (!free)
                continue;
            for (Eigen::SparseMatrix<double>::InnerIterator e(A, j); e; ++e)
                blockTaken[static_cast<size_t>(e.row() / kBlockRows)] = 1;
            entering.push_back(j);
        }
        std::vector<int> added;
        for (int j : entering) {
            if (chol.add(j)) {
                isPassive[static_cast<size_t>(j)] = 1;
                added.push_back(j);
            } else {
                blocked[static_cast<size_t>(j)] = 1; // dependent on the passive columns
            }
        }
        const Eigen::VectorXd xBefore = x;

        for (int inner = 0; inner <= n && !chol.columns().empty(); ++inner) {
            const std::vector<int>& passive = chol.columns();
            const Eigen::VectorXd z = chol.solve();
            if (std::all_of(passive.begin(), passive.end(), [&](int j) { return z[j] > 0.0; })) {
                x = z;
                break;
            }
            // Move from x towards z until the first passive variable reaches zero; it leaves,
            // with every other one that is at zero and still pulled negative.
            double alpha = 1.0;
            int limiting = -1;
            for (int j : passive)
                if (z[j] <= 0.0) {
                    const double a = x[j] / (x[j] - z[j]);
                    if (limiting < 0 || a < alpha) {
                        alpha = a;
                        limiting = j;
                    }
                }
            for (int j : passive)
                x[j] += alpha * (z[j] - x[j]);
            const double eps = 1e-14 * std::max(1.0, x.cwiseAbs().maxCoeff());
            for (int q = static_cast<int>(passive.size()) - 1; q >= 0; --q) {
                const int j = passive[static_cast<size_t>(q)];
                if (j == limiting || (x[j] <= eps && z[j] <= 0.0)) {
                    x[j] = 0.0;
                    isPassive[static_cast<size_t>(j)] = 0;
                    chol.removeAt(q);
                }
            }
        }
        x = x.cwiseMax(0.0);
        for (int q = static_cast<int>(chol.columns().size()) - 1; q >= 0; --q) {
            const int j = chol.columns()[static_cast<size_t>(q)];
            if (x[j] <= 0.0) { // entered but never moved: leave the passive set again
                isPassive[static_cast<size_t>(j)] = 0;
                chol.removeAt(q);
            }
        }
        const bool progress = x != xBefore;
        if (progress) {
            std::fill(blocked.begin(), blocked.end(), 0);
            singleEntry = false;
        } else if (singleEntry || added.size() <= 1) {
            for (int j : added)
                blocked[static_cast<size_t>(j)] = 1; // cannot enter now: skip it
        } else {
            singleEntry = true;
        }
        r = b - A * x;
    }
    result.residualNorm = (b - A * x).norm();
    return result;
}

} // namespace physics
