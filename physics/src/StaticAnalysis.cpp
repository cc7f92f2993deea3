// StaticAnalysis.cpp — analyse(): connectivity to the hooks, NNLS equilibrium at the design pose,
// rank counts, elastic equilibrium and stability; summarise() for people.
#include "physics/StaticAnalysis.h"

#include "StaticKernels.h"
#include "physics/Nnls.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

namespace physics {

namespace {

// Bodies joined to a hook through some chain of cables.
std::vector<char> connectedToWorld(const Scene& scene) {
    const int n = static_cast<int>(scene.bodies.size());
    std::vector<int> parent(static_cast<size_t>(n + 1)); // index n stands for the world
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
        while (parent[static_cast<size_t>(i)] != i) {
            parent[static_cast<size_t>(i)] =
                parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
            i = parent[static_cast<size_t>(i)];
        }
        return i;
    };
    for (const Cable& c : scene.cables) {
        const int a = find(c.bodyA), b = find(c.bodyB == kWorld ? n : c.bodyB);
        if (a != b)
            parent[static_cast<size_t>(a)] = b;
    }
    std::vector<char> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        out[static_cast<size_t>(i)] = find(i) == find(n);
    return out;
}

} // namespace

namespace {

// Bodies joined by cables between them (hooks do not join: the world is fixed). Component index
// per body, and the number of components.
std::vector<int> bodyComponents(const Scene& scene, int* count) {
    const int n = static_cast<int>(scene.bodies.size());
    std::vector<int> parent(static_cast<size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int i) {
        while (parent[static_cast<size_t>(i)] != i) {
            parent[static_cast<size_t>(i)] =
                parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
            i = parent[static_cast<size_t>(i)];
        }
        return i;
    };
    for (const Cable& c : scene.cables)
        if (c.bodyB != kWorld) {
            const int a = find(c.bodyA), b = find(c.bodyB);
            if (a != b)
                parent[static_cast<size_t>(a)] = b;
        }
    std::vector<int> component(static_cast<size_t>(n), -1), label(static_cast<size_t>(n), -1);
    *count = 0;
    for (int i = 0; i < n; ++i) {
        int& l = label[static_cast<size_t>(find(i))];
        if (l < 0)
            l = (*count)++;
        component[static_cast<size_t>(i)] = l;
    }
    return component;
}

StaticAnalysis analyseConnected(const Scene& scene, const StaticOptions& options);

} // namespace

// Separate groups of bodies (joined to each other by no cable) are independent problems: the
// equilibrium matrix and the stiffness are block-diagonal. Each is analysed on its own and the
// results are merged, which keeps the dense rank step (cubic in 6·bodies) and the NNLS factor
// (quadratic in the passive set) at the size of one group — a 1,000-hoop sculpture of 100 towers
// costs 100 small analyses, not one of 6,000 unknowns.
StaticAnalysis analyse(const Scene& scene, const StaticOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    StaticAnalysis out;
    out.errors = validate(scene);
    if (!out.errors.empty())
        return out;
    int groups = 0;
    const std::vector<int> component = bodyComponents(scene, &groups);
    if (groups <= 1)
        return analyseConnected(scene, options);

    const int nb = static_cast<int>(scene.bodies.size());
    const int nc = static_cast<int>(scene.cables.size());
    std::vector<Scene> parts(static_cast<size_t>(groups));
    std::vector<std::vector<int>> bodyOf(static_cast<size_t>(groups)),
        cableOf(static_cast<size_t>(groups));
    std::vector<int> localIndex(static_cast<size_t>(nb));
    for (Scene& part : parts) {
        part.gravity = scene.gravity;
        part.hasGround = scene.hasGround;
        part.groundHeight = scene.groundHeight;
        part.groundFriction = scene.groundFriction;
        part.fabricationTolerance = scene.fabricationTolerance;
    }
    for (int i = 0; i < nb; ++i) {
        const size_t g = static_cast<size_t>(component[static_cast<size_t>(i)]);
        localIndex[static_cast<size_t>(i)] = static_cast<int>(parts[g].bodies.size());
        parts[g].bodies.push_back(scene.bodies[static_cast<size_t>(i)]);
        bodyOf[g].push_back(i);
    }
    for (int j = 0; j < nc; ++j) {
        Cable c = scene.cables[static_cast<size_t>(j)];
        const size_t g = static_cast<size_t>(component[static_cast<size_t>(c.bodyA)]);
        c.bodyA = localIndex[static_cast<size_t>(c.bodyA)];
        if (c.bodyB != kWorld)
            c.bodyB = localIndex[static_cast<size_t>(c.bodyB)];
        parts[g].cables.push_back(std::move(c));
        cableOf[g].push_back(j);
    }
    // The whole scene skips the elastic solve when anything falls freely; so does every part.
    StaticOptions partOptions = options;
    if (scene.gravity.norm() != 0.0) {
        Scene supported = scene; // the ground holds what stands on it
        for (Cable& c : detail::groundSupports(scene, options))
            supported.cables.push_back(std::move(c));
        const std::vector<char> connected = connectedToWorld(supported);
        if (!std::all_of(connected.begin(), connected.end(), [](char c) { return c != 0; }))
            partOptions.solveElastic = false;
    }

    out.bodies.resize(static_cast<size_t>(nb));
    out.cables.resize(static_cast<size_t>(nc));
    out.canHangAsDesigned = true;
    out.heldAsDesigned = true;
    out.nnlsConverged = true;
    out.elastic.solved = partOptions.solveElastic;
    out.elastic.converged = true;
    out.stability.evaluated = true;
    out.stability.stable = true;
    out.smallestSingularValue = 1.0;
    double force2 = 0.0, torque2 = 0.0;
    for (size_t g = 0; g < parts.size(); ++g) {
        const StaticAnalysis a = analyseConnected(parts[g], partOptions);
        if (!a.errors.empty()) { // cannot happen for parts of a valid scene; report it anyway
            out = StaticAnalysis{};
            out.errors = a.errors;
            return out;
        }
        for (size_t i = 0; i < a.bodies.size(); ++i)
            out.bodies[static_cast<size_t>(bodyOf[g][i])] = a.bodies[i];
        for (size_t j = 0; j < a.cables.size(); ++j)
            out.cables[static_cast<size_t>(cableOf[g][j])] = a.cables[j];
        out.canHangAsDesigned = out.canHangAsDesigned && a.canHangAsDesigned;
        out.heldAsDesigned = out.heldAsDesigned && a.heldAsDesigned;
        out.prestressed = out.prestressed || a.prestressed;
        force2 += a.residualForce * a.residualForce;
        torque2 += a.residualTorque * a.residualTorque;
        out.totalWeight += a.totalWeight;
        out.rank += a.rank;
        out.selfStressStates += a.selfStressStates;
        out.mechanisms += a.mechanisms;
        out.smallestSingularValue = std::min(out.smallestSingularValue, a.smallestSingularValue);
        out.smallestSingularValueExact =
            out.smallestSingularValueExact && a.smallestSingularValueExact;
        out.rankToleranceUsed = std::max(out.rankToleranceUsed, a.rankToleranceUsed);
        if (a.selfStressStates > 0) {
            // Some group with a self-stress: a tensegrity prestress exists when one group has one.
            out.tensegrityPrestressEvaluated =
                out.tensegrityPrestressEvaluated || a.tensegrityPrestressEvaluated;
            out.tensegrityPrestress = out.tensegrityPrestress || a.tensegrityPrestress;
        }
        for (int i : a.standingBodies)
            out.standingBodies.push_back(bodyOf[g][static_cast<size_t>(i)]);
        out.slackCablesInDesign += a.slackCablesInDesign;
        out.nnlsIterations += a.nnlsIterations;
        out.nnlsConverged = out.nnlsConverged && a.nnlsConverged;
        for (int i : a.unsupportedBodies)
            out.unsupportedBodies.push_back(bodyOf[g][static_cast<size_t>(i)]);
        out.elastic.solved = out.elastic.solved && a.elastic.solved;
        out.elastic.converged = out.elastic.converged && a.elastic.converged;
        out.elastic.iterations = std::max(out.elastic.iterations, a.elastic.iterations);
        out.elastic.maxDisplacement =
            std::max(out.elastic.maxDisplacement, a.elastic.maxDisplacement);
        out.elastic.maxRotation = std::max(out.elastic.maxRotation, a.elastic.maxRotation);
        out.elastic.residualForce = std::max(out.elastic.residualForce, a.elastic.residualForce);
        out.elastic.slackCables += a.elastic.slackCables;
        out.stability.evaluated = out.stability.evaluated && a.stability.evaluated;
        out.stability.stable = out.stability.stable && a.stability.stable;
        out.stability.negativeModes += a.stability.negativeModes;
        out.stability.zeroModes += a.stability.zeroModes;
        if (a.peakTensionCable >= 0 && a.peakTension > out.peakTension) {
            out.peakTension = a.peakTension;
            out.peakTensionCable = cableOf[g][static_cast<size_t>(a.peakTensionCable)];
        }
        for (int j : a.overloadedCables)
            out.overloadedCables.push_back(cableOf[g][static_cast<size_t>(j)]);
    }
    if (!out.elastic.solved)
        out.elastic = ElasticResult{};
    out.residualForce = std::sqrt(force2);
    out.residualTorque = std::sqrt(torque2);
    std::sort(out.unsupportedBodies.begin(), out.unsupportedBodies.end());
    std::sort(out.standingBodies.begin(), out.standingBodies.end());
    std::sort(out.overloadedCables.begin(), out.overloadedCables.end());
    out.solveMilliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

namespace {

StaticAnalysis analyseConnected(const Scene& scene, const StaticOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    StaticAnalysis out;

    const int nb = static_cast<int>(scene.bodies.size());
    const int nc = static_cast<int>(scene.cables.size());
    const double Lc = characteristicLength(scene);
    const double g = scene.gravity.norm();
    out.bodies.resize(static_cast<size_t>(nb));
    out.cables.resize(static_cast<size_t>(nc));

    // The scene with the ground's supports appended after the cables (cables keep their indices):
    // used for everything that carries load; the rank and self-stress count are of the cables
    // alone.
    // (Without supports the scene itself: no copy of its cables, and one equilibrium matrix.)
    const std::vector<Cable> supports = detail::groundSupports(scene, options);
    Scene withSupports;
    if (!supports.empty()) {
        withSupports = scene;
        withSupports.cables.insert(withSupports.cables.end(), supports.begin(), supports.end());
    }
    const Scene& full = supports.empty() ? scene : withSupports;
    const int ns = static_cast<int>(supports.size());
    for (const Cable& c : supports) {
        auto& points = out.bodies[static_cast<size_t>(c.bodyA)].groundPoints;
        if (points.empty() || (points.back() - c.anchorA).norm() > 1e-9)
            points.push_back(c.anchorA);
    }
    for (int i = 0; i < nb; ++i)
        if (!out.bodies[static_cast<size_t>(i)].groundPoints.empty())
            out.standingBodies.push_back(i);

    const std::vector<char> connected = connectedToWorld(full);
    for (int i = 0; i < nb; ++i) {
        auto& b = out.bodies[static_cast<size_t>(i)];
        b.connectedToWorld = connected[static_cast<size_t>(i)];
        b.weight = scene.bodies[static_cast<size_t>(i)].mass * g;
        out.totalWeight += b.weight;
    }

    // 1. Can it hang (or stand) as drawn: A t = −w, t ≥ 0 (ground reactions among the t).
    const detail::PoseState design = detail::PoseState::design(scene);
    const Eigen::SparseMatrix<double> Afull = detail::equilibriumMatrix(full, design, Lc);
    const Eigen::VectorXd w = detail::gravityWrench(scene);
    NnlsOptions nnlsOptions;
    nnlsOptions.relativeTolerance = std::min(1e-10, 1e-3 * options.residualTolerance);
    nnlsOptions.factor = options.nnlsFactor;
    const NnlsResult nnls = solveNnls(Afull, -w, nnlsOptions);
    out.nnlsIterations = nnls.iterations;
    out.nnlsConverged = nnls.converged;
    const Eigen::VectorXd r = Afull * nnls.x + w;
    out.canHangAsDesigned = true;
    for (int i = 0; i < nb; ++i) {
        auto& b = out.bodies[static_cast<size_t>(i)];
        b.residualForce = r.segment<3>(6 * i).norm();
        b.residualTorque = r.segment<3>(6 * i + 3).norm() * Lc;
        b.residualFraction = b.weight > 0.0 ? b.residualForce / b.weight : 0.0;
        const double scale = std::max(b.weight, 1e-12 * std::max(out.totalWeight, 1.0));
        b.hangsAsDesigned = b.connectedToWorld || g == 0.0
                                ? (b.residualForce <= options.residualTolerance * scale &&
                                   b.residualTorque <= options.residualTolerance * scale * Lc)
                                : false;
        if (!b.hangsAsDesigned) {
            out.canHangAsDesigned = false;
            out.unsupportedBodies.push_back(i);
        }
    }
    out.residualForce = 0.0;
    out.residualTorque = 0.0;
    for (int i = 0; i < nb; ++i) {
        out.residualForce += r.segment<3>(6 * i).squaredNorm();
        out.residualTorque += r.segment<3>(6 * i + 3).squaredNorm() * Lc * Lc;
    }
    out.residualForce = std::sqrt(out.residualForce);
    out.residualTorque = std::sqrt(out.residualTorque);
    const double tensionFloor = 1e-9 * std::max(out.totalWeight, 1e-9);
    for (int j = 0; j < nc; ++j) {
        auto& c = out.cables[static_cast<size_t>(j)];
        c.designTension = nnls.x[j];
        c.slackInDesign = nnls.x[j] <= tensionFloor;
        if (c.slackInDesign)
            ++out.slackCablesInDesign;
    }
    // The ground's force on each body: the vector sum of its support struts' pushes.
    auto groundReactions = [&](auto tensionOf) {
        std::vector<Eigen::Vector3d> sum(static_cast<size_t>(nb), Eigen::Vector3d::Zero());
        for (int k = 0; k < ns; ++k) {
            const Cable& c = supports[static_cast<size_t>(k)];
            sum[static_cast<size_t>(c.bodyA)] +=
                tensionOf(nc + k) * (c.anchorB - c.anchorA).normalized();
        }
        for (int i = 0; i < nb; ++i)
            out.bodies[static_cast<size_t>(i)].groundReaction = sum[static_cast<size_t>(i)].norm();
    };
    groundReactions([&](int j) { return nnls.x[j]; });

    // 2. Self-stress states and mechanisms, of the cables (strings and hooks) alone.
    const Eigen::SparseMatrix<double> Acables = supports.empty()
                                                    ? Eigen::SparseMatrix<double>()
                                                    : detail::equilibriumMatrix(scene, design, Lc);
    const Eigen::SparseMatrix<double>& A = supports.empty() ? Afull : Acables;
    out.rankToleranceUsed =
        scene.fabricationTolerance > 0.0 ? scene.fabricationTolerance / Lc : options.rankTolerance;
    const detail::RankInfo rank = detail::equilibriumRank(A, out.rankToleranceUsed, options);
    out.rank = std::clamp(rank.rank, 0, std::min(nc, 6 * nb));
    out.selfStressStates = nc - out.rank;
    out.mechanisms = 6 * nb - out.rank;
    out.smallestSingularValue = rank.smallestRelative;
    out.smallestSingularValueExact = rank.exact;
    if (out.selfStressStates > 0 && nc <= options.prestressCheckLimit) {
        out.tensegrityPrestressEvaluated = true;
        out.tensegrityPrestress =
            detail::hasPositiveSelfStress(scene, A, out.rankToleranceUsed * rank.largest);
    }

    // 3. Elastic equilibrium (only meaningful when nothing falls freely).
    const bool everythingHeld =
        g == 0.0 || std::all_of(connected.begin(), connected.end(), [](char c) { return c != 0; });
    detail::PoseState finalPose = design;
    std::vector<detail::CableState> finalCables; // of the elastic pose, or of the design
    if (options.solveElastic && everythingHeld) {
        detail::ElasticSolution sol = detail::solveElastic(full, Lc, options);
        out.elastic.solved = true;
        out.elastic.converged = sol.converged;
        out.elastic.iterations = sol.iterations;
        out.elastic.residualForce = sol.residualForce;
        finalPose = sol.pose;
        for (int i = 0; i < nb; ++i) {
            auto& b = out.bodies[static_cast<size_t>(i)];
            const Eigen::Matrix3d& Rm = sol.pose.rotation[static_cast<size_t>(i)];
            const Eigen::Vector3d c0 = scene.bodies[static_cast<size_t>(i)].com;
            b.displacement = sol.pose.com[static_cast<size_t>(i)] - c0;
            b.displacementNorm = b.displacement.norm();
            b.rotationAngle = Eigen::AngleAxisd(Rm).angle();
            b.pose.linear() = Rm;
            b.pose.translation() = sol.pose.com[static_cast<size_t>(i)] - Rm * c0;
            out.elastic.maxDisplacement = std::max(out.elastic.maxDisplacement, b.displacementNorm);
            out.elastic.maxRotation = std::max(out.elastic.maxRotation, b.rotationAngle);
        }
        for (int j = 0; j < nc; ++j) {
            auto& c = out.cables[static_cast<size_t>(j)];
            c.elasticTension = sol.cables[static_cast<size_t>(j)].tension;
            c.slackElastic = c.elasticTension <= 0.0;
            if (c.slackElastic)
                ++out.elastic.slackCables;
        }
        groundReactions([&](int j) { return sol.cables[static_cast<size_t>(j)].tension; });
        finalCables = std::move(sol.cables);
    } else {
        // Without the elastic solve: the design's geometry with the NNLS tensions.
        detail::evaluateCables(full, design, finalCables);
        for (size_t j = 0; j < finalCables.size(); ++j)
            finalCables[j].tension = nnls.x[static_cast<Eigen::Index>(j)];
    }

    // 4. Stability of that state: tangent stiffness of the taut cables and ground supports.
    {
        std::vector<char> active(finalCables.size());
        for (size_t j = 0; j < finalCables.size(); ++j)
            active[j] = out.elastic.solved ? finalCables[j].tension > 0.0
                                           : nnls.x[static_cast<Eigen::Index>(j)] > tensionFloor;
        const Eigen::SparseMatrix<double> K =
            detail::tangentStiffness(full, finalCables, active, finalPose, Lc);
        out.stability = detail::stiffnessInertia(K, options.stiffnessTolerance);
    }

    // 5. Held by prestress: a pretensioned group that the elastic solve finds balanced and stable.
    for (const Cable& c : scene.cables)
        if (c.restLength > 0.0 && c.restLength < designLength(c) * (1.0 - 1e-12))
            out.prestressed = true;
    const bool prestressHolds = out.prestressed && out.elastic.solved && out.elastic.converged &&
                                out.stability.evaluated && out.stability.stable;
    out.heldAsDesigned = true;
    for (int i = 0; i < nb; ++i) {
        auto& b = out.bodies[static_cast<size_t>(i)];
        b.heldByPrestress = !b.hangsAsDesigned && b.connectedToWorld && prestressHolds;
        out.heldAsDesigned = out.heldAsDesigned && (b.hangsAsDesigned || b.heldByPrestress);
    }

    for (int j = 0; j < nc; ++j) {
        auto& c = out.cables[static_cast<size_t>(j)];
        const double t = out.elastic.solved ? c.elasticTension : c.designTension;
        const double breaking = scene.cables[static_cast<size_t>(j)].breakingLoad;
        c.utilisation = breaking > 0.0 ? t / breaking : 0.0;
        if (t > out.peakTension) {
            out.peakTension = t;
            out.peakTensionCable = j;
        }
        if (breaking > 0.0 && t >= breaking)
            out.overloadedCables.push_back(j);
    }
    out.solveMilliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

} // namespace

std::string summarise(const StaticAnalysis& a) {
    std::ostringstream s;
    if (!a.errors.empty()) {
        s << "invalid scene:\n";
        for (const std::string& e : a.errors)
            s << "  " << e << "\n";
        return s.str();
    }
    s << (a.canHangAsDesigned ? "can hang as designed" : "cannot hang as designed") << " (residual "
      << a.residualForce << " N, " << a.residualTorque << " N·m; weight " << a.totalWeight
      << " N)\n";
    s << "rank " << a.rank << ", self-stress states " << a.selfStressStates << ", mechanisms "
      << a.mechanisms << ", slack in design " << a.slackCablesInDesign
      << "; smallest singular value " << a.smallestSingularValue << " of the largest (tolerance "
      << a.rankToleranceUsed << ")\n";
    if (a.tensegrityPrestressEvaluated)
        s << (a.tensegrityPrestress
                  ? "a self-stress has every string in tension (a tensegrity prestress)\n"
                  : "no self-stress has every string in tension\n");
    for (int i : a.standingBodies) {
        const BodyStatic& b = a.bodies[static_cast<size_t>(i)];
        s << "  body " << i << " stands on the ground at " << b.groundPoints.size()
          << " points, reaction " << b.groundReaction << " N\n";
    }
    for (int i : a.unsupportedBodies) {
        const BodyStatic& b = a.bodies[static_cast<size_t>(i)];
        s << "  body " << i << (b.connectedToWorld ? "" : " not connected to any hook;")
          << " unbalanced " << b.residualForce << " N (" << 100.0 * b.residualFraction
          << " % of its weight)\n";
    }
    if (a.elastic.solved)
        s << "elastic equilibrium " << (a.elastic.converged ? "found" : "NOT converged") << " in "
          << a.elastic.iterations << " iterations: max sag " << 1000.0 * a.elastic.maxDisplacement
          << " mm, max rotation " << a.elastic.maxRotation * 180.0 / std::numbers::pi
          << " deg, slack " << a.elastic.slackCables << "\n";
    s << "stability: "
      << (a.stability.evaluated ? (a.stability.stable ? "stable" : "UNSTABLE") : "not evaluated")
      << " (negative modes " << a.stability.negativeModes << ", zero modes "
      << a.stability.zeroModes << ")\n";
    s << "peak tension " << a.peakTension << " N (cable " << a.peakTensionCable << "), overloaded "
      << a.overloadedCables.size() << "\n";
    return s.str();
}

} // namespace physics
