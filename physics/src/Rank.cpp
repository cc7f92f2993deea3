// Rank.cpp — the rank of the equilibrium matrix A from a rank-revealing factorisation of A itself:
// the singular values of A (dense, exact) or SuiteSparseQR's sparse rank-revealing QR of Aᵀ.
// Never from the Gram matrix A·Aᵀ, whose condition number is the square of A's: a relative
// singular-value tolerance of 1e-6 becomes 1e-12 there, at the level of rounding, and rounding
// then decides the count (a 4-strut prism once came out with −1 self-stress states).
#include "StaticKernels.h"

#include "physics/Nnls.h"

#include <Eigen/SPQRSupport>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace physics::detail {

namespace {

RankInfo fromSingularValues(const Eigen::VectorXd& sv, double tol) {
    RankInfo info;
    if (sv.size() == 0)
        return info;
    info.largest = sv.maxCoeff();
    if (!(info.largest > 0.0))
        return info;
    for (Eigen::Index i = 0; i < sv.size(); ++i)
        if (sv[i] > tol * info.largest)
            ++info.rank;
    info.smallestRelative = sv.minCoeff() / info.largest;
    return info;
}

// σ_max of A by power iteration on AᵀA (sparse products only), to a few per cent.
double largestSingularValue(const Eigen::SparseMatrix<double>& A) {
    Eigen::VectorXd x = Eigen::VectorXd::Ones(A.cols());
    double sigma = 0.0;
    for (int it = 0; it < 40; ++it) {
        const double n = x.norm();
        if (!(n > 0.0))
            return 0.0;
        x /= n;
        const Eigen::VectorXd y = A * x;
        const double next = y.norm();
        x = A.transpose() * y;
        if (it > 5 && std::abs(next - sigma) <= 1e-6 * next)
            return next;
        sigma = next;
    }
    return sigma;
}

} // namespace

RankInfo rankBySvd(const Eigen::SparseMatrix<double>& A, double tol) {
    if (A.rows() == 0 || A.cols() == 0)
        return {};
    // A wide A (more cables than body unknowns, as in any heavily strung sculpture) is first
    // reduced to its R factor (rows × rows): QR is orthogonal, so the singular values are A's own,
    // and the dense SVD is then of rows × rows instead of rows × cables.
    if (A.cols() > 2 * A.rows()) {
        const Eigen::SparseMatrix<double> At = A.transpose();
        Eigen::SPQR<Eigen::SparseMatrix<double>> qr;
        qr.setPivotThreshold(0.0); // drop nothing: all singular values are wanted
        qr.compute(At);
        if (qr.info() == Eigen::Success) {
            const Eigen::MatrixXd R = Eigen::MatrixXd(qr.matrixR());
            Eigen::BDCSVD<Eigen::MatrixXd> svd(R);
            Eigen::VectorXd sv = svd.singularValues();
            // R has min(cables, rows) rows; A has min(rows, cables) singular values: the same
            // count.
            return fromSingularValues(sv, tol);
        }
    }
    Eigen::BDCSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(A), 0);
    return fromSingularValues(svd.singularValues(), tol);
}

RankInfo rankBySparseQr(const Eigen::SparseMatrix<double>& A, double tol) {
    RankInfo info;
    info.exact = false;
    if (A.rows() == 0 || A.cols() == 0)
        return info;
    info.largest = largestSingularValue(A);
    if (!(info.largest > 0.0))
        return info;
    const Eigen::SparseMatrix<double> At = A.transpose();
    Eigen::SPQR<Eigen::SparseMatrix<double>> qr;
    qr.setPivotThreshold(tol * info.largest);
    qr.compute(At);
    if (qr.info() != Eigen::Success)
        return rankBySvd(A, tol);
    info.rank = static_cast<int>(qr.rank());
    // An estimate of the smallest singular value: the smallest |R_ii| of the factor (exact for a
    // diagonal R; within a modest factor for the well-separated gaps of real designs).
    const Eigen::SparseMatrix<double> R = qr.matrixR();
    const Eigen::Index k = std::min(R.rows(), R.cols());
    double smallest = info.largest;
    for (Eigen::Index i = 0; i < k; ++i)
        smallest = std::min(smallest, std::abs(R.coeff(i, i)));
    if (k < std::min(A.rows(), A.cols()))
        smallest = 0.0;
    info.smallestRelative = smallest / info.largest;
    return info;
}

RankInfo equilibriumRank(const Eigen::SparseMatrix<double>& A, double tol,
                         const StaticOptions& options) {
    using Method = StaticOptions::RankMethod;
    switch (options.rankMethod) {
    case Method::Dense:
        return rankBySvd(A, tol);
    case Method::Sparse:
        return rankBySparseQr(A, tol);
    case Method::GramDense: {
        RankInfo info = rankBySvd(A, tol);
        info.rank = numericalRankDense(A, tol);
        return info;
    }
    case Method::GramSparse: {
        RankInfo info;
        info.exact = false;
        info.rank = numericalRankSparse(A, tol);
        return info;
    }
    case Method::Automatic:
        break;
    }
    return A.rows() <= options.denseRankLimit ? rankBySvd(A, tol) : rankBySparseQr(A, tol);
}

bool hasPositiveSelfStress(const Scene& scene, const Eigen::SparseMatrix<double>& A, double tol) {
    Eigen::VectorXd strings = Eigen::VectorXd::Zero(A.cols());
    for (Eigen::Index j = 0; j < A.cols(); ++j)
        if (scene.cables[static_cast<size_t>(j)].bodyB != kWorld)
            strings[j] = 1.0;
    if (strings.sum() == 0.0)
        return false;
    NnlsOptions options;
    options.relativeTolerance = 1e-12;
    const NnlsResult z = solveNnls(A, -(A * strings), options);
    const Eigen::VectorXd t = strings + z.x;
    return (A * t).norm() <= tol * t.norm();
}

} // namespace physics::detail
