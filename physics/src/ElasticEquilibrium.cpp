// ElasticEquilibrium.cpp — the pose the design actually takes under gravity: Newton iteration
// on every body's COM position and rotation (large rotations through the exponential map), with
// tension-only cables (a cable that shortens below its rest length carries nothing and adds no
// stiffness: the taut set is re-evaluated every iteration until it is consistent).
#include "StaticKernels.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

namespace physics::detail {

namespace {

// Scaled unbalanced wrench per body: [force; torque / Lc].
Eigen::VectorXd unbalance(const Scene& scene, const PoseState& pose,
                          const std::vector<CableState>& cs, double Lc) {
    Eigen::VectorXd R = gravityWrench(scene);
    for (size_t j = 0; j < cs.size(); ++j) {
        const Cable& c = scene.cables[j];
        const CableState& s = cs[j];
        if (s.tension <= 0.0)
            continue;
        const Eigen::Vector3d f = s.tension * s.n;
        const auto a = static_cast<Eigen::Index>(c.bodyA);
        R.segment<3>(6 * a) += f;
        R.segment<3>(6 * a + 3) += (s.pA - pose.com[static_cast<size_t>(c.bodyA)]).cross(f) / Lc;
        if (c.bodyB != kWorld) {
            const auto b = static_cast<Eigen::Index>(c.bodyB);
            R.segment<3>(6 * b) -= f;
            R.segment<3>(6 * b + 3) -=
                (s.pB - pose.com[static_cast<size_t>(c.bodyB)]).cross(f) / Lc;
        }
    }
    return R;
}

double largestBodyImbalance(const Eigen::VectorXd& R) {
    double worst = 0.0;
    for (Eigen::Index i = 0; i + 5 < R.size(); i += 6)
        worst = std::max({worst, R.segment<3>(i).norm(), R.segment<3>(i + 3).norm()});
    return worst;
}

} // namespace

ElasticSolution solveElastic(const Scene& scene, double Lc, const StaticOptions& options) {
    ElasticSolution sol;
    sol.pose = PoseState::design(scene);
    const size_t nb = scene.bodies.size();
    double weight = 0.0;
    for (const Body& b : scene.bodies)
        weight += b.mass * scene.gravity.norm();
    // Force scale: the weight, or (without gravity, e.g. a prestressed tensegrity) the largest
    // tension.
    auto tolerance = [&](const std::vector<CableState>& cs) {
        double scale = std::max(weight, 1e-9);
        for (const CableState& c : cs)
            scale = std::max(scale, c.tension);
        return options.elasticTolerance * scale;
    };
    const double maxStepTranslation = 0.1 * Lc;
    const double maxStepRotation = 0.25;

    std::vector<char> active;
    for (int it = 0; it <= options.maxElasticIterations; ++it) {
        evaluateCables(scene, sol.pose, sol.cables);
        const Eigen::VectorXd R = unbalance(scene, sol.pose, sol.cables, Lc);
        sol.residualForce = largestBodyImbalance(R);
        sol.iterations = it;
        if (sol.residualForce <= tolerance(sol.cables)) {
            sol.converged = true;
            break;
        }
        if (it == options.maxElasticIterations)
            break;
        // Taut set: cables stretched (or exactly at rest length, as at the design pose).
        active.resize(sol.cables.size());
        for (size_t j = 0; j < sol.cables.size(); ++j)
            active[j] = sol.cables[j].stretch >= -1e-12 * restLength(scene.cables[j]);
        Eigen::SparseMatrix<double> K = tangentStiffness(scene, sol.cables, active, sol.pose, Lc);
        double maxDiag = 0.0;
        for (Eigen::Index i = 0; i < K.rows(); ++i)
            maxDiag = std::max(maxDiag, K.coeff(i, i));
        const double ridge = 1e-10 * std::max(maxDiag, 1e-12);
        for (Eigen::Index i = 0; i < K.rows(); ++i)
            K.coeffRef(i, i) += ridge;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K);
        if (ldlt.info() != Eigen::Success)
            break;
        Eigen::VectorXd du = ldlt.solve(R);
        if (!du.allFinite())
            break;
        // Trust region: limit the largest translation and rotation of the step.
        double scale = 1.0;
        for (size_t i = 0; i < nb; ++i) {
            const double dx = du.segment<3>(static_cast<Eigen::Index>(6 * i)).norm();
            const double dth = du.segment<3>(static_cast<Eigen::Index>(6 * i + 3)).norm() / Lc;
            if (dx * scale > maxStepTranslation)
                scale = maxStepTranslation / dx;
            if (dth * scale > maxStepRotation)
                scale = maxStepRotation / dth;
        }
        for (size_t i = 0; i < nb; ++i) {
            const auto o = static_cast<Eigen::Index>(6 * i);
            sol.pose.com[i] += scale * du.segment<3>(o);
            const Eigen::Matrix3d dR = rotationFromVector(scale * du.segment<3>(o + 3) / Lc);
            sol.pose.rotation[i] = dR * sol.pose.rotation[i];
        }
    }
    // Re-orthonormalise the rotations (accumulated products drift slightly).
    for (Eigen::Matrix3d& Rm : sol.pose.rotation)
        Rm = Eigen::Quaterniond(Rm).normalized().toRotationMatrix();
    evaluateCables(scene, sol.pose, sol.cables);
    return sol;
}

} // namespace physics::detail
