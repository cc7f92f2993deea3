// CableSolver.cpp — the implicit cable step (see CableSolver.h): block assembly into a fixed
// sparse pattern, Cholesky solve, taut-set update.
#include "CableSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace physics::detail {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// block += u·vᵀ, only the lower triangle (diagonal blocks are symmetric and read as Lower).
inline void addLowerOuter(Matrix6d& block, const Vector6d& u, const Vector6d& v) {
    for (int q = 0; q < 6; ++q)
        for (int r = q; r < 6; ++r)
            block(r, q) += u[r] * v[q];
}

// block += u·vᵀ.
inline void addOuter(Matrix6d& block, const Vector6d& u, const Vector6d& v) {
    for (int q = 0; q < 6; ++q)
        block.col(q) += u * v[q];
}

} // namespace

int CableSolver::blockIndex(int i, int j) const {
    const auto it = std::lower_bound(blockOf_.begin(), blockOf_.end(), std::make_pair(i, j));
    return it != blockOf_.end() && *it == std::make_pair(i, j)
               ? static_cast<int>(it - blockOf_.begin())
               : -1;
}

void CableSolver::initialise(int bodies, const std::vector<SolverCable>& cables) {
    bodies_ = bodies;
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < bodies; ++i)
        pairs.emplace_back(i, i);
    for (const SolverCable& c : cables)
        if (c.bodyB >= 0)
            pairs.emplace_back(std::max(c.bodyA, c.bodyB), std::min(c.bodyA, c.bodyB));
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    blockOf_ = pairs;
    blocks_.assign(blockOf_.size(), Matrix6d::Zero());

    std::vector<Eigen::Triplet<double>> pattern;
    for (auto [bi, bj] : blockOf_)
        for (int r = 0; r < 6; ++r)
            for (int q = 0; q < 6; ++q)
                if (bi != bj || r >= q)
                    pattern.emplace_back(6 * bi + r, 6 * bj + q, 1.0);
    H_.resize(6 * bodies, 6 * bodies);
    H_.setFromTriplets(pattern.begin(), pattern.end());
    H_.makeCompressed();
    valueIndex_.assign(36 * blockOf_.size(), -1);
    for (size_t k = 0; k < blockOf_.size(); ++k) {
        const auto [bi, bj] = blockOf_[k];
        for (int r = 0; r < 6; ++r)
            for (int q = 0; q < 6; ++q) {
                if (bi == bj && r < q)
                    continue;
                const int row = 6 * bi + r, col = 6 * bj + q;
                const int* begin = H_.innerIndexPtr() + H_.outerIndexPtr()[col];
                const int* end = H_.innerIndexPtr() + H_.outerIndexPtr()[col + 1];
                valueIndex_[36 * k + 6 * r + q] =
                    static_cast<int>(std::lower_bound(begin, end, row) - H_.innerIndexPtr());
            }
    }
    rows_.assign(cables.size(), {});
    for (size_t j = 0; j < cables.size(); ++j) {
        const SolverCable& c = cables[j];
        Row& row = rows_[j];
        row.blockAA = blockIndex(c.bodyA, c.bodyA);
        if (c.bodyB >= 0) {
            row.blockBB = blockIndex(c.bodyB, c.bodyB);
            row.bIsLower = c.bodyB > c.bodyA;
            row.blockAB = blockIndex(std::max(c.bodyA, c.bodyB), std::min(c.bodyA, c.bodyB));
        }
    }
    analysed_ = false;
}

int CableSolver::solve(std::vector<SolverBody>& bodies, std::vector<SolverCable>& cables,
                       double h) {
    if (bodies.empty())
        return 0;
    if (static_cast<int>(bodies.size()) != bodies_ || rows_.size() != cables.size())
        initialise(static_cast<int>(bodies.size()), cables);
    const Eigen::Index n = 6 * static_cast<Eigen::Index>(bodies.size());

    // Cable geometry at the start of the substep and the implicit coefficients.
    for (size_t j = 0; j < cables.size(); ++j) {
        SolverCable& c = cables[j];
        Row& row = rows_[j];
        const SolverBody& A = bodies[static_cast<size_t>(c.bodyA)];
        const Eigen::Vector3d rA = A.orientation * c.localA;
        const Eigen::Vector3d pA = A.position + rA;
        Eigen::Vector3d pB, rB = Eigen::Vector3d::Zero();
        const SolverBody* B = c.bodyB >= 0 ? &bodies[static_cast<size_t>(c.bodyB)] : nullptr;
        if (B) {
            rB = B->orientation * c.localB;
            pB = B->position + rB;
        } else {
            pB = c.localB;
        }
        const Eigen::Vector3d d = pB - pA;
        c.length = d.norm();
        const Eigen::Vector3d nvec =
            c.length > 1e-12 ? Eigen::Vector3d(d / c.length) : Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d aXn = rA.cross(nvec);
        row.jA << -nvec, -aXn;
        double wInv = A.inverseMass + aXn.dot(A.inverseInertiaWorld * aXn);
        if (B) {
            const Eigen::Vector3d bXn = rB.cross(nvec);
            row.jB << nvec, bXn;
            wInv += B->inverseMass + bXn.dot(B->inverseInertiaWorld * bXn);
        } else {
            row.jB.setZero();
        }
        const double k = c.stiffness;
        const double damping = wInv > 0.0 ? 2.0 * c.dampingRatio * std::sqrt(k / wInv) : 0.0;
        row.weight = h * (h * k + damping);
        row.bias = h * k * (c.length - c.restLength);
        if (!c.taut && row.bias > 0.0)
            c.taut = true; // stretched now: start it taut
    }

    // M v* (the velocities passed in already hold this substep's gravity).
    Eigen::VectorXd Mv(n), v(n);
    for (size_t i = 0; i < bodies.size(); ++i) {
        const SolverBody& b = bodies[i];
        const auto o = static_cast<Eigen::Index>(6 * i);
        Mv.segment<3>(o) = b.mass * b.linearVelocity;
        Mv.segment<3>(o + 3) = b.inertiaWorld * b.angularVelocity;
    }

    // H and the right-hand side of the taut set: assembled once, then changed only by the cables
    // whose state flips between solves (usually a handful of thousands).
    auto addCable = [&](size_t j, double sign) {
        const SolverCable& c = cables[j];
        const Row& row = rows_[j];
        const Vector6d uA = sign * row.weight * row.jA;
        addLowerOuter(blocks_[static_cast<size_t>(row.blockAA)], uA, row.jA);
        rhs_.segment<6>(6 * c.bodyA) -= sign * row.bias * row.jA;
        if (c.bodyB >= 0) {
            const Vector6d uB = sign * row.weight * row.jB;
            addLowerOuter(blocks_[static_cast<size_t>(row.blockBB)], uB, row.jB);
            if (row.bIsLower)
                addOuter(blocks_[static_cast<size_t>(row.blockAB)], uB, row.jA);
            else
                addOuter(blocks_[static_cast<size_t>(row.blockAB)], uA, row.jB);
            rhs_.segment<6>(6 * c.bodyB) -= sign * row.bias * row.jB;
        }
    };
    for (Matrix6d& blk : blocks_)
        blk.setZero();
    for (size_t i = 0; i < bodies.size(); ++i) {
        Matrix6d& blk =
            blocks_[static_cast<size_t>(blockIndex(static_cast<int>(i), static_cast<int>(i)))];
        blk.topLeftCorner<3, 3>() = bodies[i].mass * Eigen::Matrix3d::Identity();
        blk.bottomRightCorner<3, 3>() = bodies[i].inertiaWorld;
    }
    rhs_ = Mv;
    assembled_.assign(cables.size(), 0);
    for (size_t j = 0; j < cables.size(); ++j)
        if (cables[j].taut) {
            addCable(j, 1.0);
            assembled_[j] = 1;
        }

    int solves = 0;
    constexpr int kMaxSolves = 6;
    for (; solves < kMaxSolves;) {
        for (size_t j = 0; j < cables.size(); ++j)
            if ((cables[j].taut ? 1 : 0) != assembled_[j]) {
                addCable(j, cables[j].taut ? 1.0 : -1.0);
                assembled_[j] = cables[j].taut ? 1 : 0;
            }
        const Eigen::VectorXd& rhs = rhs_;
        double* values = H_.valuePtr();
        for (size_t k = 0; k < blocks_.size(); ++k)
            for (int r = 0; r < 6; ++r)
                for (int q = 0; q < 6; ++q) {
                    const int idx =
                        valueIndex_[36 * k + 6 * static_cast<size_t>(r) + static_cast<size_t>(q)];
                    if (idx >= 0)
                        values[idx] = blocks_[k](r, q);
                }
        if (!analysed_) {
            llt_.analyzePattern(H_);
            analysed_ = true;
        }
        llt_.factorize(H_);
        ++solves;
        if (llt_.info() != Eigen::Success)
            break;
        v = llt_.solve(rhs);
        // Update the taut set: taut cables must pull, slack ones must not end up stretched.
        bool changed = false;
        for (size_t j = 0; j < cables.size(); ++j) {
            SolverCable& c = cables[j];
            const Row& row = rows_[j];
            double Jv = row.jA.dot(v.segment<6>(6 * c.bodyA));
            if (c.bodyB >= 0)
                Jv += row.jB.dot(v.segment<6>(6 * c.bodyB));
            const double impulse = row.bias + row.weight * Jv;
            const bool taut = impulse > 0.0;
            if (taut != c.taut)
                changed = true;
            c.taut = taut;
            c.tension = taut ? impulse / h : 0.0;
        }
        if (!changed)
            break;
    }
    if (llt_.info() == Eigen::Success && v.allFinite()) {
        for (size_t i = 0; i < bodies.size(); ++i) {
            const auto o = static_cast<Eigen::Index>(6 * i);
            bodies[i].linearVelocity = v.segment<3>(o);
            bodies[i].angularVelocity = v.segment<3>(o + 3);
        }
    } else {
        for (SolverBody& b : bodies)
            b.linearVelocity.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    return solves;
}

} // namespace physics::detail
