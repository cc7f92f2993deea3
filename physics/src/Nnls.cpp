// Nnls.cpp — Lawson–Hanson active-set NNLS (Lawson & Hanson, "Solving Least Squares Problems",
// 1974, ch. 23) for a sparse A, with block entry: each outer iteration lets in several columns
// with positive gradient (at most one per row block, so they are unlikely to be dependent); the
// inner loop restores feasibility exactly as in the classic method, so the objective still
// decreases strictly and the method terminates. When a block entry makes no progress the next
// iteration falls back to the classic single entry. The passive-set subproblem is solved
// through the normal equations A_Pᵀ A_P z = A_Pᵀ b with a Cholesky factor that is updated, not
// recomputed, as columns enter and leave: DenseCholesky (row-major p × p, O(p²) per change) or
// SparseCholesky (CHOLMOD's simplicial LDLᵀ with cholmod_rowadd / cholmod_rowdel). The outer
// method is one template over the factor, so both take the same steps.
#include "physics/Nnls.h"

#include <Eigen/Cholesky>

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace physics {

namespace {

// aᵀv for column j of A (in A's order of entries, as Aᵀ·v computes it).
double columnDot(const Eigen::SparseMatrix<double>& A, int j, const Eigen::VectorXd& v) {
    double dot = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
        dot += it.value() * v[it.row()];
    return dot;
}

// Cholesky factor L·Lᵀ = A_Pᵀ A_P of the passive columns, updated column by column: adding a
// column is one forward substitution (O(p²)), removing one is a sweep of Givens rotations
// (O(p²)), so no subproblem is ever factorised from scratch.
class DenseCholesky {
public:
    DenseCholesky(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& Atb)
        : A_(A), Atb_(Atb), work_(Eigen::VectorXd::Zero(A.rows())) {}

    bool failed() const { return false; }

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

    /// z over the whole column range (zero outside the passive set): argmin ‖A_P z − b‖. z is
    /// the caller's buffer of A.cols() entries, zero but where the previous solve wrote.
    void solve(Eigen::VectorXd& z) {
        for (int j : written_)
            z[j] = 0.0;
        const int p = static_cast<int>(cols_.size());
        Eigen::VectorXd y(p);
        for (int k = 0; k < p; ++k)
            y[k] = Atb_[cols_[static_cast<size_t>(k)]];
        if (p > 0) {
            L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(y);
            L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
        }
        for (int k = 0; k < p; ++k)
            z[cols_[static_cast<size_t>(k)]] = y[k];
        written_ = cols_;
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
    std::vector<int> written_; // the entries of z the last solve() set
};

// The same factor held sparse: CHOLMOD's simplicial LDLᵀ of the n × n matrix that is A_Pᵀ A_P on
// the passive columns and the identity elsewhere, in a fixed fill-reducing order of the columns
// (grouped by the earlier of their bodies in an AMD order of the body graph, blocks of 6 rows).
// A column enters with cholmod_rowadd and leaves with cholmod_rowdel; both change only the columns
// of L on the elimination-tree path from the column's position, so their cost is that of the
// entries that change, not O(p²). The dependency test of DenseCholesky (the new column's Schur
// complement d² ≤ 1e-12 ‖a_j‖²) reads here as det ratio: d² = Π D_new / D_old over that path.
class SparseCholesky {
public:
    SparseCholesky(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& Atb)
        : A_(A), Atb_(Atb), work_(Eigen::VectorXd::Zero(A.rows())) {
        const int n = static_cast<int>(A.cols());
        cholmod_start(&c_);
        c_.print = 0;
        c_.error_handler = nullptr;
        // No spare room per column up front (CHOLMOD's default is 5 entries a column): most of
        // the n columns stay the identity for the whole run, and the room for 100,000 of them was
        // 7 MB of fresh memory. A column that grows is moved to the end and given room then
        // (grow1, grow2 of the new size); the whole grows by grow0 (1.2) when the end is reached.
        c_.grow2 = 1;
        started_ = true;
        order();
        L_ = cholmod_allocate_factor(static_cast<size_t>(n), &c_);
        if (!L_ || !cholmod_change_factor(CHOLMOD_REAL, false, false, false, false, L_, &c_) ||
            L_->is_ll || L_->is_super) {
            failed_ = true;
            return;
        }
        d_.assign(static_cast<size_t>(n), 1.0);
        passive_.assign(static_cast<size_t>(n), 0);
        stamp_.assign(static_cast<size_t>(n), 0);
        B_ = cholmod_zeros(static_cast<size_t>(n), 1, CHOLMOD_REAL, &c_);
        failed_ = failed_ || !B_;
    }
    ~SparseCholesky() {
        if (X_)
            cholmod_free_dense(&X_, &c_);
        if (Y_)
            cholmod_free_dense(&Y_, &c_);
        if (E_)
            cholmod_free_dense(&E_, &c_);
        if (R_)
            cholmod_free_sparse(&R_, &c_);
        if (B_)
            cholmod_free_dense(&B_, &c_);
        if (L_)
            cholmod_free_factor(&L_, &c_);
        if (started_)
            cholmod_finish(&c_);
    }
    SparseCholesky(const SparseCholesky&) = delete;
    SparseCholesky& operator=(const SparseCholesky&) = delete;

    /// CHOLMOD failed (out of memory, a factor that lost definiteness): the run must be redone
    /// with the dense factor.
    bool failed() const { return failed_; }
    const std::vector<int>& columns() const { return cols_; }

    bool add(int j) {
        if (failed_)
            return false;
        const int k = pos_[static_cast<size_t>(j)];
        // Column k of the Gram matrix: a_iᵀ a_j for every passive i sharing a row with a_j.
        double ajaj = 0.0;
        for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it) {
            work_[it.row()] = it.value();
            ajaj += it.value() * it.value();
        }
        ++stampId_;
        entries_.clear();
        entries_.emplace_back(k, ajaj);
        // The columns sharing a row with a_j are among those sharing a body (a block of 6 rows)
        // with it; one that shares the body but no row has a dot of exactly 0 and is skipped.
        for (const int block :
             {firstBlock_[static_cast<size_t>(j)], secondBlock_[static_cast<size_t>(j)]}) {
            if (block < 0)
                continue;
            for (int e = blockStart_[static_cast<size_t>(block)];
                 e < blockStart_[static_cast<size_t>(block) + 1]; ++e) {
                const auto i = static_cast<size_t>(blockColumns_[static_cast<size_t>(e)]);
                if (!passive_[i] || stamp_[i] == stampId_)
                    continue;
                stamp_[i] = stampId_;
                double dot = 0.0;
                for (Eigen::SparseMatrix<double>::InnerIterator a(A_, static_cast<int>(i)); a; ++a)
                    dot += work_[a.row()] * a.value();
                if (dot != 0.0)
                    entries_.emplace_back(pos_[i], dot);
            }
        }
        for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it)
            work_[it.row()] = 0.0;
        std::sort(entries_.begin(), entries_.end());
        if (!R_ || R_->nzmax < entries_.size()) {
            if (R_)
                cholmod_free_sparse(&R_, &c_);
            R_ = cholmod_allocate_sparse(static_cast<size_t>(A_.cols()), 1,
                                         std::max<size_t>(64, 2 * entries_.size()), true, true, 0,
                                         CHOLMOD_REAL, &c_);
            if (!R_) {
                failed_ = true;
                return false;
            }
        }
        int* Rp = static_cast<int*>(R_->p);
        int* Ri = static_cast<int*>(R_->i);
        double* Rx = static_cast<double*>(R_->x);
        Rp[0] = 0;
        Rp[1] = static_cast<int>(entries_.size());
        for (size_t e = 0; e < entries_.size(); ++e) {
            Ri[e] = entries_[e].first;
            Rx[e] = entries_[e].second;
        }
        if (!cholmod_rowadd(static_cast<size_t>(k), R_, L_, &c_) || c_.status < CHOLMOD_OK) {
            failed_ = true;
            return false;
        }
        // d² = det(new) / det(old) = Π over the changed pivots (the path from k) of D_new / D_old.
        path(k);
        double logRatio = 0.0;
        bool positive = true;
        const double* Lx = static_cast<const double*>(L_->x);
        const int* Lp = static_cast<const int*>(L_->p);
        for (int q : path_) {
            const double dNew = Lx[Lp[q]];
            if (!(dNew > 0.0))
                positive = false;
            else
                logRatio += std::log(dNew) - std::log(d_[static_cast<size_t>(q)]);
            d_[static_cast<size_t>(q)] = dNew;
        }
        if (!positive || !(logRatio > std::log(1e-12 * ajaj))) {
            // Dependent on the passive columns: take it out again.
            remove(k);
            return false;
        }
        passive_[static_cast<size_t>(j)] = 1;
        cols_.push_back(j);
        return true;
    }

    void removeAt(int q) {
        const int j = cols_[static_cast<size_t>(q)];
        cols_.erase(cols_.begin() + q);
        passive_[static_cast<size_t>(j)] = 0;
        if (!failed_)
            remove(pos_[static_cast<size_t>(j)]);
    }

    /// As DenseCholesky::solve. CHOLMOD's solution and workspaces are kept between calls.
    void solve(Eigen::VectorXd& z) {
        for (int j : written_)
            z[j] = 0.0;
        written_.clear();
        if (failed_ || cols_.empty())
            return;
        double* b = static_cast<double*>(B_->x);
        for (int j : cols_)
            b[pos_[static_cast<size_t>(j)]] = Atb_[j];
        const bool solved = cholmod_solve2(CHOLMOD_A, L_, B_, nullptr, &X_, nullptr, &Y_, &E_, &c_);
        for (int j : cols_)
            b[pos_[static_cast<size_t>(j)]] = 0.0;
        if (!solved || !X_) {
            failed_ = true;
            return;
        }
        const double* x = static_cast<const double*>(X_->x);
        for (int j : cols_) {
            const double v = x[pos_[static_cast<size_t>(j)]];
            if (!std::isfinite(v))
                failed_ = true;
            z[j] = v;
        }
        written_ = cols_;
    }

private:
    // Positions of the columns in the factor: bodies (row blocks of 6) in an AMD order of the body
    // graph (two bodies joined when a column touches both), each column with the earlier of its
    // bodies — the columns of one body then come together, as its elimination would have them.
    void order() {
        const int n = static_cast<int>(A_.cols());
        const int bodies = static_cast<int>((A_.rows() + 5) / 6);
        std::vector<int> first(static_cast<size_t>(n), -1), second(static_cast<size_t>(n), -1);
        std::vector<std::vector<int>> above(static_cast<size_t>(bodies)); // upper pattern
        for (int j = 0; j < n; ++j) {
            for (Eigen::SparseMatrix<double>::InnerIterator it(A_, j); it; ++it) {
                const int b = static_cast<int>(it.row() / 6);
                if (first[static_cast<size_t>(j)] < 0)
                    first[static_cast<size_t>(j)] = b;
                else if (b != first[static_cast<size_t>(j)])
                    second[static_cast<size_t>(j)] = b;
            }
            const int u = first[static_cast<size_t>(j)], v = second[static_cast<size_t>(j)];
            if (u >= 0 && v >= 0)
                above[static_cast<size_t>(std::max(u, v))].push_back(std::min(u, v));
        }
        std::vector<int> rank(static_cast<size_t>(bodies));
        std::iota(rank.begin(), rank.end(), 0);
        size_t nnz = 0;
        for (int v = 0; v < bodies; ++v) {
            auto& list = above[static_cast<size_t>(v)];
            list.push_back(v);
            std::sort(list.begin(), list.end());
            list.erase(std::unique(list.begin(), list.end()), list.end());
            nnz += list.size();
        }
        if (bodies > 1) {
            cholmod_sparse* G =
                cholmod_allocate_sparse(static_cast<size_t>(bodies), static_cast<size_t>(bodies),
                                        nnz, true, true, 1, CHOLMOD_PATTERN, &c_);
            std::vector<int> perm(static_cast<size_t>(bodies));
            if (G) {
                int* Gp = static_cast<int*>(G->p);
                int* Gi = static_cast<int*>(G->i);
                int at = 0;
                for (int v = 0; v < bodies; ++v) {
                    Gp[v] = at;
                    for (int u : above[static_cast<size_t>(v)])
                        Gi[at++] = u;
                }
                Gp[bodies] = at;
                if (cholmod_amd(G, nullptr, 0, perm.data(), &c_))
                    for (int r = 0; r < bodies; ++r)
                        rank[static_cast<size_t>(perm[static_cast<size_t>(r)])] = r;
                cholmod_free_sparse(&G, &c_);
            }
        }
        auto key = [&](int j) {
            const int u = first[static_cast<size_t>(j)], v = second[static_cast<size_t>(j)];
            if (u < 0)
                return -1;
            const int ru = rank[static_cast<size_t>(u)];
            return v < 0 ? ru : std::min(ru, rank[static_cast<size_t>(v)]);
        };
        // Positions by key, columns of one key in index order (a counting sort: keys are −1 and
        // the body ranks).
        std::vector<int> start(static_cast<size_t>(bodies) + 2, 0);
        for (int j = 0; j < n; ++j)
            ++start[static_cast<size_t>(key(j) + 2)];
        for (size_t k = 1; k < start.size(); ++k)
            start[k] += start[k - 1];
        pos_.assign(static_cast<size_t>(n), 0);
        for (int j = 0; j < n; ++j)
            pos_[static_cast<size_t>(j)] = start[static_cast<size_t>(key(j) + 1)]++;

        // Each body's columns (a column with the one or two bodies it touches), for add().
        firstBlock_ = std::move(first);
        secondBlock_ = std::move(second);
        blockStart_.assign(static_cast<size_t>(bodies) + 1, 0);
        for (int j = 0; j < n; ++j)
            for (const int block :
                 {firstBlock_[static_cast<size_t>(j)], secondBlock_[static_cast<size_t>(j)]})
                if (block >= 0)
                    ++blockStart_[static_cast<size_t>(block) + 1];
        for (size_t k = 1; k < blockStart_.size(); ++k)
            blockStart_[k] += blockStart_[k - 1];
        blockColumns_.resize(static_cast<size_t>(blockStart_.back()));
        std::vector<int> fill(blockStart_.begin(), blockStart_.end() - 1);
        for (int j = 0; j < n; ++j)
            for (const int block :
                 {firstBlock_[static_cast<size_t>(j)], secondBlock_[static_cast<size_t>(j)]})
                if (block >= 0)
                    blockColumns_[static_cast<size_t>(fill[static_cast<size_t>(block)]++)] = j;
    }

    // The elimination-tree path of L from position k to its root (the parent of a column is its
    // smallest row index below the diagonal), into path_.
    void path(int k) {
        path_.clear();
        const int* Lp = static_cast<const int*>(L_->p);
        const int* Li = static_cast<const int*>(L_->i);
        const int* Lnz = static_cast<const int*>(L_->nz);
        for (int q = k; q >= 0;) {
            path_.push_back(q);
            int parent = -1;
            for (int e = Lp[q] + 1; e < Lp[q] + Lnz[q]; ++e)
                if (parent < 0 || Li[e] < parent)
                    parent = Li[e];
            q = parent;
        }
    }

    // Position k back to the identity; the pivots on its path are read back into d_.
    void remove(int k) {
        path(k);
        if (!cholmod_rowdel(static_cast<size_t>(k), nullptr, L_, &c_) || c_.status < CHOLMOD_OK) {
            failed_ = true;
            return;
        }
        const double* Lx = static_cast<const double*>(L_->x);
        const int* Lp = static_cast<const int*>(L_->p);
        for (int q : path_)
            d_[static_cast<size_t>(q)] = Lx[Lp[q]];
    }

    const Eigen::SparseMatrix<double>& A_;
    const Eigen::VectorXd& Atb_;
    Eigen::VectorXd work_;
    cholmod_common c_{};
    bool started_ = false;
    bool failed_ = false;
    cholmod_factor* L_ = nullptr;
    cholmod_sparse* R_ = nullptr;
    cholmod_dense* B_ = nullptr;
    cholmod_dense* X_ = nullptr; // solve()'s solution and workspaces, reused
    cholmod_dense* Y_ = nullptr;
    cholmod_dense* E_ = nullptr;
    std::vector<int> firstBlock_, secondBlock_;  // by column: the bodies it touches (or −1)
    std::vector<int> blockStart_, blockColumns_; // by body: the columns touching it
    std::vector<int> written_;                   // the entries of z the last solve() set
    std::vector<int> pos_;                       // column → position in the factor
    std::vector<double> d_;       // D of the factor, by position (1 where not passive)
    std::vector<char> passive_;   // by column
    std::vector<unsigned> stamp_; // by column: seen while forming a Gram column
    unsigned stampId_ = 0;
    std::vector<std::pair<int, double>> entries_;
    std::vector<int> path_;
    std::vector<int> cols_; // the passive columns, in the order they entered (as DenseCholesky)
};

// Orders candidates best first: larger key, then smaller column. Keys (⌊g/quantum⌋ ≥ 0) and
// columns are packed into one 64-bit word and radix-sorted, 11 bits a pass, when they fit; else
// std::sort. Either way the order is the same.
struct Candidate {
    double key; // ⌊g_j / quantum⌋: larger first
    int column;
};

void sortCandidates(std::vector<Candidate>& candidates, int columns,
                    std::vector<std::uint64_t>& packed, std::vector<std::uint64_t>& spare) {
    const auto better = [](const Candidate& a, const Candidate& c) {
        return a.key != c.key ? a.key > c.key : a.column < c.column;
    };
    if (candidates.size() < 256) {
        std::sort(candidates.begin(), candidates.end(), better);
        return;
    }
    int columnBits = 1;
    while ((std::uint64_t(1) << columnBits) < static_cast<std::uint64_t>(columns))
        ++columnBits;
    double top = 0.0;
    for (const Candidate& c : candidates)
        top = std::max(top, c.key);
    if (!(top < std::ldexp(1.0, 63 - columnBits))) {
        std::sort(candidates.begin(), candidates.end(), better);
        return;
    }
    const auto topKey = static_cast<std::uint64_t>(top);
    packed.resize(candidates.size());
    spare.resize(candidates.size());
    for (size_t k = 0; k < candidates.size(); ++k)
        packed[k] = ((topKey - static_cast<std::uint64_t>(candidates[k].key)) << columnBits) |
                    static_cast<std::uint64_t>(candidates[k].column);
    int bits = columnBits;
    while (bits < 64 && (topKey >> (bits - columnBits)) != 0)
        ++bits;
    constexpr int kDigitBits = 11;
    constexpr size_t kBuckets = size_t(1) << kDigitBits;
    std::vector<size_t> count(kBuckets);
    for (int shift = 0; shift < bits; shift += kDigitBits) {
        std::fill(count.begin(), count.end(), 0);
        for (const std::uint64_t v : packed)
            ++count[(v >> shift) & (kBuckets - 1)];
        size_t at = 0;
        for (size_t& c : count) {
            const size_t here = c;
            c = at;
            at += here;
        }
        for (const std::uint64_t v : packed)
            spare[count[(v >> shift) & (kBuckets - 1)]++] = v;
        packed.swap(spare);
    }
    const std::uint64_t columnMask = (std::uint64_t(1) << columnBits) - 1;
    for (size_t k = 0; k < candidates.size(); ++k)
        candidates[k] = {static_cast<double>(topKey - (packed[k] >> columnBits)),
                         static_cast<int>(packed[k] & columnMask)};
}

// The Lawson–Hanson iteration over either factor. False when the factor failed (the sparse one
// only): the caller then solves again with the dense one. Every n-long vector is allocated once;
// the residual and the passive-set updates touch only the passive columns.
template <class Factor>
bool lawsonHanson(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                  const NnlsOptions& options, NnlsResult& result) {
    const int n = static_cast<int>(A.cols());
    constexpr int kBlockRows = 6;
    result.x = Eigen::VectorXd::Zero(n);
    const double bNorm = b.norm();
    Eigen::VectorXd Atb(n);
    for (int j = 0; j < n; ++j)
        Atb[j] = columnDot(A, j, b);
    const double gScale = n > 0 ? Atb.cwiseAbs().maxCoeff() : 0.0;
    result.residualNorm = bNorm;
    if (n == 0 || bNorm == 0.0 || gScale == 0.0) {
        result.converged = true;
        return true;
    }
    const double tolResidual = options.relativeTolerance * bNorm;
    const double tolGradient = options.relativeTolerance * gScale;
    const int maxIterations = options.maxIterations >= 0 ? options.maxIterations : 3 * n + 30;
    const int blocks = static_cast<int>((A.rows() + kBlockRows - 1) / kBlockRows);
    const int maxEntering = std::max(1, blocks / 2);

    Eigen::VectorXd& x = result.x;
    std::vector<char> isPassive(static_cast<size_t>(n), 0), blocked(static_cast<size_t>(n), 0);
    Factor chol(A, Atb);
    Eigen::VectorXd r = b;
    Eigen::VectorXd Ax(A.rows());
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    std::vector<double> before; // x on the passive set before an iteration's changes
    std::vector<int> beforeColumns;
    bool singleEntry = false;
    std::vector<Candidate> candidates;
    std::vector<std::uint64_t> packed, spare;
    std::vector<int> entering, added;
    std::vector<char> blockTaken(static_cast<size_t>(blocks));

    for (int it = 0; it < maxIterations; ++it) {
        result.iterations = it + 1;
        if (r.norm() <= tolResidual) {
            result.converged = true;
            break;
        }
        // Candidates: non-passive, not blocked, positive gradient g = Aᵀr = −∇(½‖Ax − b‖²),
        // best first. Gradients equal to 1e-9 of the largest count as equal and go by column
        // index: a symmetric design has many exact ties, and which of them enters first must not
        // depend on the rounding of one factor or the other.
        const double quantum = 1e-9 * gScale;
        candidates.clear();
        for (int j = 0; j < n; ++j) {
            if (isPassive[static_cast<size_t>(j)] || blocked[static_cast<size_t>(j)])
                continue;
            const double g = columnDot(A, j, r);
            if (g > tolGradient)
                candidates.push_back({std::floor(g / quantum), j});
        }
        if (candidates.empty()) {
            result.converged = true;
            break;
        }
        sortCandidates(candidates, n, packed, spare);
        const int wanted = singleEntry ? 1 : maxEntering;
        entering.clear();
        std::fill(blockTaken.begin(), blockTaken.end(), 0);
        for (const Candidate& c : candidates) {
            if (static_cast<int>(entering.size()) >= wanted)
                break;
            const int j = c.column;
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
        added.clear();
        for (int j : entering) {
            if (chol.add(j)) {
                isPassive[static_cast<size_t>(j)] = 1;
                added.push_back(j);
            } else {
                blocked[static_cast<size_t>(j)] = 1; // dependent on the passive columns
            }
        }
        // x is zero outside the passive set; what it was there, to see whether anything moved.
        beforeColumns = chol.columns();
        std::sort(beforeColumns.begin(), beforeColumns.end());
        before.resize(beforeColumns.size());
        for (size_t k = 0; k < beforeColumns.size(); ++k)
            before[k] = x[beforeColumns[k]];

        for (int inner = 0; inner <= n && !chol.columns().empty(); ++inner) {
            const std::vector<int>& passive = chol.columns();
            chol.solve(z);
            if (std::all_of(passive.begin(), passive.end(), [&](int j) { return z[j] > 0.0; })) {
                for (int j : passive)
                    x[j] = z[j];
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
            double largest = 0.0;
            for (int j : passive) {
                x[j] += alpha * (z[j] - x[j]);
                largest = std::max(largest, std::abs(x[j]));
            }
            const double eps = 1e-14 * std::max(1.0, largest);
            for (int q = static_cast<int>(passive.size()) - 1; q >= 0; --q) {
                const int j = passive[static_cast<size_t>(q)];
                if (j == limiting || (x[j] <= eps && z[j] <= 0.0)) {
                    x[j] = 0.0;
                    isPassive[static_cast<size_t>(j)] = 0;
                    chol.removeAt(q);
                }
            }
        }
        for (int q = static_cast<int>(chol.columns().size()) - 1; q >= 0; --q) {
            const int j = chol.columns()[static_cast<size_t>(q)];
            if (x[j] <= 0.0) { // entered but never moved: leave the passive set again
                x[j] = 0.0;
                isPassive[static_cast<size_t>(j)] = 0;
                chol.removeAt(q);
            }
        }
        // Progress: x changed somewhere — on the passive set of before or of now (x is zero
        // outside both).
        bool progress = false;
        for (size_t k = 0; k < beforeColumns.size() && !progress; ++k)
            progress = x[beforeColumns[k]] != before[k];
        for (int j : chol.columns())
            if (!progress && !std::binary_search(beforeColumns.begin(), beforeColumns.end(), j))
                progress = x[j] != 0.0;
        if (progress) {
            std::fill(blocked.begin(), blocked.end(), 0);
            singleEntry = false;
        } else if (singleEntry || added.size() <= 1) {
            for (int j : added)
                blocked[static_cast<size_t>(j)] = 1; // cannot enter now: skip it
        } else {
            singleEntry = true;
        }
        if (chol.failed())
            return false;
        // r = b − A·x over the columns where x is not zero, in column order, as A·x sums.
        Ax.setZero();
        for (int j = 0; j < n; ++j)
            if (x[j] != 0.0)
                for (Eigen::SparseMatrix<double>::InnerIterator e(A, j); e; ++e)
                    Ax[e.row()] += x[j] * e.value();
        r = b - Ax;
    }
    if (chol.failed())
        return false;
    result.residualNorm = (b - A * x).norm();
    return true;
}

} // namespace

NnlsResult solveNnls(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                     const NnlsOptions& options) {
    using F = NnlsOptions::Factor;
    const bool sparse = options.factor == F::Sparse ||
                        (options.factor == F::Automatic && A.rows() >= options.sparseFromRows);
    NnlsResult result;
    if (sparse) {
        result.sparseFactor = true;
        if (lawsonHanson<SparseCholesky>(A, b, options, result))
            return result;
        result = NnlsResult{}; // CHOLMOD failed: the dense factor always works
    }
    lawsonHanson<DenseCholesky>(A, b, options, result);
    return result;
}

} // namespace physics
