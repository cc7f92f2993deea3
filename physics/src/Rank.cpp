// Rank.cpp — the rank of the equilibrium matrix A from a rank-revealing factorisation of A itself:
// the singular values of A (dense, exact) or SuiteSparseQR's sparse rank-revealing QR of Aᵀ.
// Never from the Gram matrix A·Aᵀ, whose condition number is the square of A's: a relative
// singular-value tolerance of 1e-6 becomes 1e-12 there, at the level of rounding, and rounding
// then decides the count (a 4-strut prism once came out with −1 self-stress states).
#include "StaticKernels.h"

#include "physics/Nnls.h"

#include <Eigen/QR>
#include <Eigen/SPQRSupport>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <vector>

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

// A·Q with Q orthogonal and block-diagonal over the groups of columns that touch the same bodies
// (the strings between one pair of hoops, or one hoop's hooks): each group of k columns on r rows
// (r = 6 or 12) with k > r becomes the r columns of Rᵀ, where Mᵀ = Q·R is the Householder QR of
// the group's dense r × k block M (M·Q = [Rᵀ 0]). Orthogonal transforms keep every singular value,
// so the rank, σ_max and the non-zero singular values are A's own; the matrix is only narrower —
// 100 strings between two hoops become 12 columns.
Eigen::SparseMatrix<double> compressColumns(const Eigen::SparseMatrix<double>& A) {
    const Eigen::Index n = A.cols();
    std::vector<std::pair<std::pair<int, int>, int>> keyed; // ((first block, second block), column)
    keyed.reserve(static_cast<size_t>(n));
    for (Eigen::Index j = 0; j < n; ++j) {
        int first = -1, second = -1;
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            const int b = static_cast<int>(it.row() / 6);
            if (first < 0)
                first = b;
            else if (b != first)
                second = b;
        }
        keyed.push_back({{first, second}, static_cast<int>(j)});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<Eigen::Triplet<double>> out;
    out.reserve(static_cast<size_t>(A.nonZeros()));
    Eigen::Index column = 0;
    for (size_t g = 0; g < keyed.size();) {
        size_t e = g;
        while (e < keyed.size() && keyed[e].first == keyed[g].first)
            ++e;
        // Plain variables, not structured bindings: the lambda below captures them (clang 14,
        // which builds the fuzz targets, cannot capture a structured binding).
        const int first = keyed[g].first.first;
        const int second = keyed[g].first.second;
        const int k = static_cast<int>(e - g);
        const int r = first < 0 ? 0 : (second < 0 ? 6 : 12);
        if (r == 0) { // empty columns: nothing to keep
            g = e;
            continue;
        }
        auto rowOf = [&](int local) { // local row (0 … r−1) → row of A
            return local < 6 ? 6 * first + local : 6 * second + local - 6;
        };
        if (k <= r) {
            for (size_t q = g; q < e; ++q) {
                for (Eigen::SparseMatrix<double>::InnerIterator it(A, keyed[q].second); it; ++it)
                    out.emplace_back(it.row(), column, it.value());
                ++column;
            }
        } else {
            Eigen::MatrixXd Mt = Eigen::MatrixXd::Zero(k, r); // Mᵀ: one column of A per row
            for (int q = 0; q < k; ++q)
                for (Eigen::SparseMatrix<double>::InnerIterator it(
                         A, keyed[g + static_cast<size_t>(q)].second);
                     it; ++it) {
                    const int b = static_cast<int>(it.row() / 6);
                    const int local = static_cast<int>(it.row() % 6) + (b == first ? 0 : 6);
                    Mt(q, local) = it.value();
                }
            Eigen::HouseholderQR<Eigen::MatrixXd> qr(Mt);
            const Eigen::MatrixXd R = qr.matrixQR().topRows(r).triangularView<Eigen::Upper>();
            for (int c = 0; c < r; ++c) { // column c of Rᵀ = row c of R
                for (int local = c; local < r; ++local)
                    if (R(c, local) != 0.0)
                        out.emplace_back(rowOf(local), column, R(c, local));
                ++column;
            }
        }
        g = e;
    }
    Eigen::SparseMatrix<double> C(A.rows(), column);
    C.setFromTriplets(out.begin(), out.end());
    C.makeCompressed();
    return C;
}

} // namespace

RankInfo rankBySvd(const Eigen::SparseMatrix<double>& A, double tol) {
    if (A.rows() == 0 || A.cols() == 0)
        return {};
    // A wide A (more columns than body unknowns, as in any strung sculpture) is first
    // reduced to its R factor (rows × rows): QR is orthogonal, so the singular values are A's own,
    // and the dense SVD is then of rows × rows instead of rows × cables.
    if (A.cols() > A.rows()) {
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
    case Method::Sparse:
    case Method::Automatic:
        break;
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
    }
    // The rank-revealing factorisations work on the narrower A·Q (compressColumns: the same
    // singular values). Should it have fewer columns than A had singular values, the ones it
    // dropped were zero.
    const Eigen::SparseMatrix<double> C = compressColumns(A);
    const bool dense =
        options.rankMethod == Method::Dense ||
        (options.rankMethod == Method::Automatic && A.rows() <= options.denseRankLimit);
    RankInfo info = dense ? rankBySvd(C, tol) : rankBySparseQr(C, tol);
    if (C.cols() < std::min(A.rows(), A.cols()))
        info.smallestRelative = 0.0;
    return info;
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
