// EquilibriumMatrix.cpp — poses, cable geometry, the equilibrium matrix A, its rank, the
// tangent stiffness of the taut cables and its inertia (signs of eigenvalues).
#include "StaticKernels.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace physics::detail {

Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-300)
        return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

PoseState PoseState::design(const Scene& scene) {
    PoseState s;
    for (const Body& b : scene.bodies) {
        s.com.push_back(b.com);
        s.rotation.push_back(Eigen::Matrix3d::Identity());
    }
    return s;
}

Eigen::Vector3d PoseState::point(const Scene& scene, int body,
                                 const Eigen::Vector3d& designPoint) const {
    if (body == kWorld)
        return designPoint;
    const auto i = static_cast<size_t>(body);
    return com[i] + rotation[i] * (designPoint - scene.bodies[i].com);
}

std::vector<CableState> evaluateCables(const Scene& scene, const PoseState& pose) {
    std::vector<CableState> out;
    evaluateCables(scene, pose, out);
    return out;
}

void evaluateCables(const Scene& scene, const PoseState& pose, std::vector<CableState>& out) {
    out.resize(scene.cables.size());
    for (size_t j = 0; j < scene.cables.size(); ++j) {
        const Cable& c = scene.cables[j];
        CableState& s = out[j];
        s.pA = pose.point(scene, c.bodyA, c.anchorA);
        s.pB = pose.point(scene, c.bodyB, c.anchorB);
        const Eigen::Vector3d d = s.pB - s.pA;
        s.length = d.norm();
        s.n = s.length > 0.0 ? Eigen::Vector3d(d / s.length) : Eigen::Vector3d::UnitZ();
        const double L0 = restLength(c);
        s.stretch = s.length - L0;
        s.stiffness = c.EA / L0;
        s.tension = s.stretch > 0.0 ? s.stiffness * s.stretch : 0.0;
    }
}

Eigen::SparseMatrix<double> equilibriumMatrix(const Scene& scene, const PoseState& pose,
                                              double Lc) {
    const int rows = 6 * static_cast<int>(scene.bodies.size());
    const int cols = static_cast<int>(scene.cables.size());
    Eigen::SparseMatrix<double> A(rows, cols);
    if (rows == 0 || cols == 0)
        return A;
    // Written straight into the compressed columns: 6 rows per body, the lower body first, so
    // every column is sorted.
    size_t nnz = 0;
    for (const Cable& c : scene.cables)
        nnz += c.bodyB == kWorld ? 6 : 12;
    A.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* values = A.valuePtr();
    int at = 0;
    for (int j = 0; j < cols; ++j) {
        const Cable& c = scene.cables[static_cast<size_t>(j)];
        // The cable's direction as evaluateCables computes it (no state vector kept).
        const Eigen::Vector3d pA = pose.point(scene, c.bodyA, c.anchorA);
        const Eigen::Vector3d pB = pose.point(scene, c.bodyB, c.anchorB);
        const Eigen::Vector3d d = pB - pA;
        const double length = d.norm();
        const Eigen::Vector3d n =
            length > 0.0 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::UnitZ();
        outer[j] = at;
        auto put = [&](int body, const Eigen::Vector3d& p, double sign) {
            if (body == kWorld)
                return;
            const Eigen::Vector3d f = sign * n;
            const Eigen::Vector3d tq = (p - pose.com[static_cast<size_t>(body)]).cross(f) / Lc;
            for (int k = 0; k < 3; ++k) {
                inner[at] = 6 * body + k;
                values[at++] = f[k];
            }
            for (int k = 0; k < 3; ++k) {
                inner[at] = 6 * body + 3 + k;
                values[at++] = tq[k];
            }
        };
        if (c.bodyB != kWorld && c.bodyB < c.bodyA) {
            put(c.bodyB, pB, -1.0);
            put(c.bodyA, pA, +1.0);
        } else {
            put(c.bodyA, pA, +1.0);
            put(c.bodyB, pB, -1.0);
        }
    }
    outer[cols] = at;
    return A;
}

Eigen::VectorXd gravityWrench(const Scene& scene) {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(scene.bodies.size()));
    for (size_t i = 0; i < scene.bodies.size(); ++i)
        w.segment<3>(6 * static_cast<Eigen::Index>(i)) = scene.bodies[i].mass * scene.gravity;
    return w;
}

int numericalRankDense(const Eigen::SparseMatrix<double>& A, double tol) {
    if (A.rows() == 0 || A.cols() == 0)
        return 0;
    const Eigen::MatrixXd G = Eigen::MatrixXd(A * A.transpose());
    Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
    const Eigen::VectorXd D = ldlt.vectorD();
    const double maxD = D.cwiseAbs().maxCoeff();
    if (maxD <= 0.0)
        return 0;
    int rank = 0;
    for (Eigen::Index i = 0; i < D.size(); ++i)
        if (D[i] > tol * tol * maxD)
            ++rank;
    return rank;
}

namespace {

/// Sylvester's law of inertia: the negative pivots of L·D·Lᵀ = M − shift·I count the eigenvalues of
/// the symmetric M below `shift`; −1 when the sparse factorisation fails.
int eigenvaluesBelow(const Eigen::SparseMatrix<double>& M, double shift) {
    Eigen::SparseMatrix<double> I(M.rows(), M.cols());
    I.setIdentity();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M - shift * I);
    if (ldlt.info() != Eigen::Success)
        return -1;
    const Eigen::VectorXd D = ldlt.vectorD();
    if (!D.allFinite())
        return -1;
    return static_cast<int>((D.array() < 0.0).count());
}

} // namespace

int numericalRankSparse(const Eigen::SparseMatrix<double>& A, double tol) {
    if (A.rows() == 0 || A.cols() == 0)
        return 0;
    const Eigen::SparseMatrix<double> G = A * A.transpose();
    const Eigen::VectorXd diag = G.diagonal();
    const double maxDiag = diag.maxCoeff();
    if (maxDiag <= 0.0)
        return 0;
    // A row of A that is zero (to rounding) has no scale: its row of S·G·S is zero, its pivot
    // −tol².
    const Eigen::VectorXd scale = diag.unaryExpr(
        [maxDiag](double d) { return d > 1e-300 * maxDiag ? 1.0 / std::sqrt(d) : 0.0; });
    const Eigen::SparseMatrix<double> S = Eigen::SparseMatrix<double>(scale.asDiagonal());
    // S·G·S is positive semi-definite with unit diagonal, so its rounding errors (≈ 1e-16 times the
    // few dozen non-zeros of a row) stay far below τ = tol² (1e-12 by default): the eigenvalues
    // below τ are the dependent rows.
    const int dependent = eigenvaluesBelow(S * G * S, tol * tol);
    if (dependent < 0)
        return numericalRankDense(A, tol);
    return static_cast<int>(A.rows()) - dependent;
}

Eigen::SparseMatrix<double> tangentStiffness(const Scene& scene,
                                             const std::vector<CableState>& cables,
                                             const std::vector<char>& active, const PoseState& pose,
                                             double Lc) {
    using Matrix6d = Eigen::Matrix<double, 6, 6>;
    const int nb = static_cast<int>(scene.bodies.size());
    std::unordered_map<long long, size_t> index;
    std::vector<Matrix6d> blocks;
    std::vector<std::pair<int, int>> where;
    // The position of block (i, j) in `blocks`, made (zero) when new.
    auto blockIndex = [&](int i, int j) -> size_t {
        const long long key = static_cast<long long>(i) * nb + j;
        auto [it, inserted] = index.try_emplace(key, blocks.size());
        if (inserted) {
            blocks.push_back(Matrix6d::Zero());
            where.emplace_back(i, j);
        }
        return it->second;
    };
    for (int i = 0; i < nb; ++i)
        blockIndex(i, i);

    const double invLc = 1.0 / Lc;
    int lastA = -2, lastB = -2;
    size_t lastAB = 0, lastBA = 0;
    for (size_t j = 0; j < cables.size(); ++j) {
        if (!active[j])
            continue;
        const Cable& c = scene.cables[j];
        const CableState& s = cables[j];
        const Eigen::Matrix3d nn = s.n * s.n.transpose();
        const Eigen::Matrix3d Kc = s.stiffness * nn + (s.tension / std::max(s.length, 1e-12)) *
                                                          (Eigen::Matrix3d::Identity() - nn);
        // Scaled anchor Jacobians J = [I | −S], S = [r/Lc]×: δp = δx − [r]× δθ = δx − S (Lc δθ).
        // With Sᵀ = −S and Kc symmetric, Jᵢᵀ Kc Jⱼ = [[Kc, −Kc Sⱼ], [Sᵢ Kc, −Sᵢ Kc Sⱼ]] and
        // Sᵢ Kc = −(Kc Sᵢ)ᵀ: the blocks come from M = Kc S per end (27 products each) and one
        // S M each, not from 6 × 3 × 6 products.
        const bool hasB = c.bodyB != kWorld;
        const Eigen::Vector3d rA = s.pA - pose.com[static_cast<size_t>(c.bodyA)];
        const Eigen::Matrix3d SA = skew(rA * invLc);
        const Eigen::Matrix3d MA = Kc * SA;
        // The off-diagonal blocks of this cable's pair of bodies: looked up once for a run of
        // cables between the same two bodies (a stringing's cables come together). The
        // diagonal block of body i is blocks[i].
        if (hasB && (c.bodyA != lastA || c.bodyB != lastB)) {
            lastA = c.bodyA;
            lastB = c.bodyB;
            lastAB = blockIndex(c.bodyA, c.bodyB);
            lastBA = blockIndex(c.bodyB, c.bodyA);
        }
        const double loadScale = invLc * invLc;
        {
            Matrix6d& kaa = blocks[static_cast<size_t>(c.bodyA)];
            const Eigen::Vector3d f = s.tension * s.n;
            kaa.topLeftCorner<3, 3>() += Kc;
            kaa.topRightCorner<3, 3>() -= MA;
            kaa.bottomLeftCorner<3, 3>() -= MA.transpose();
            kaa.bottomRightCorner<3, 3>() -= SA * MA + skew(f) * skew(rA) * loadScale;
        }
        if (hasB) {
            const Eigen::Vector3d rB = s.pB - pose.com[static_cast<size_t>(c.bodyB)];
            const Eigen::Matrix3d SB = skew(rB * invLc);
            const Eigen::Matrix3d MB = Kc * SB;
            Matrix6d& kbb = blocks[static_cast<size_t>(c.bodyB)];
            const Eigen::Vector3d f = -s.tension * s.n;
            kbb.topLeftCorner<3, 3>() += Kc;
            kbb.topRightCorner<3, 3>() -= MB;
            kbb.bottomLeftCorner<3, 3>() -= MB.transpose();
            kbb.bottomRightCorner<3, 3>() -= SB * MB + skew(f) * skew(rB) * loadScale;
            // k_ab = −J_Aᵀ Kc J_B = [[−Kc, M_B], [M_Aᵀ, S_A M_B]]; k_ba = k_abᵀ.
            const Eigen::Matrix3d SAMB = SA * MB;
            Matrix6d& kab = blocks[lastAB];
            kab.topLeftCorner<3, 3>() -= Kc;
            kab.topRightCorner<3, 3>() += MB;
            kab.bottomLeftCorner<3, 3>() += MA.transpose();
            kab.bottomRightCorner<3, 3>() += SAMB;
            Matrix6d& kba = blocks[lastBA];
            kba.topLeftCorner<3, 3>() -= Kc;
            kba.topRightCorner<3, 3>() += MA;
            kba.bottomLeftCorner<3, 3>() += MB.transpose();
            kba.bottomRightCorner<3, 3>() += SAMB.transpose();
        }
    }
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(blocks.size() * 36);
    for (size_t k = 0; k < blocks.size(); ++k) {
        const auto [bi, bj] = where[k];
        // Symmetrise: the load terms are symmetric only at equilibrium.
        const Matrix6d m =
            bi == bj ? Matrix6d(0.5 * (blocks[k] + blocks[k].transpose())) : blocks[k];
        for (int r = 0; r < 6; ++r)
            for (int q = 0; q < 6; ++q)
                if (m(r, q) != 0.0 || r == q)
                    triplets.emplace_back(6 * bi + r, 6 * bj + q, m(r, q));
    }
    Eigen::SparseMatrix<double> K(6 * nb, 6 * nb);
    K.setFromTriplets(triplets.begin(), triplets.end());
    return K;
}

StabilityResult stiffnessInertia(const Eigen::SparseMatrix<double>& K, double relativeTolerance) {
    StabilityResult result;
    result.evaluated = true;
    const Eigen::Index n = K.rows();
    if (n == 0) {
        result.stable = true;
        return result;
    }
    double maxDiag = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
        maxDiag = std::max(maxDiag, std::abs(K.coeff(i, i)));
    const double eps = relativeTolerance * std::max(maxDiag, 1e-300);
    const int belowMinusEps = eigenvaluesBelow(K, -eps);
    const int belowPlusEps = eigenvaluesBelow(K, +eps);
    if (belowMinusEps < 0 || belowPlusEps < 0) {
        result.evaluated = false;
        return result;
    }
    result.negativeModes = belowMinusEps;
    result.zeroModes = std::max(0, belowPlusEps - belowMinusEps);
    result.stable = result.negativeModes == 0;
    return result;
}

} // namespace physics::detail
