// SelfStressSweep.cpp — σ_min / σ_max of the equilibrium matrix along one pose parameter (see
// physics/SelfStressSweep.h), with the rank method and tolerance the static analysis uses.
#include "physics/SelfStressSweep.h"

#include "StaticKernels.h"
#include "physics/DocumentPhysics.h"
#include "physics/SceneBuilders.h"

#include <cmath>
#include <numbers>

namespace physics {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SweepPoint pointOf(const Scene& scene, double parameter, double* tolerance) {
    const double Lc = characteristicLength(scene);
    *tolerance = scene.fabricationTolerance > 0.0 ? scene.fabricationTolerance / Lc
                                                  : StaticOptions{}.rankTolerance;
    const Eigen::SparseMatrix<double> A =
        detail::equilibriumMatrix(scene, detail::PoseState::design(scene), Lc);
    const detail::RankInfo rank = detail::equilibriumRank(A, *tolerance, StaticOptions{});
    return {parameter, rank.smallestRelative, static_cast<int>(A.cols()) - rank.rank};
}

// The bodies joined to `body` by cables between bodies, and the cables among them.
Scene groupOf(const Scene& scene, int body, int* local) {
    std::vector<int> index(scene.bodies.size(), -1);
    std::vector<int> queue{body};
    Scene group;
    group.gravity = scene.gravity;
    group.fabricationTolerance = scene.fabricationTolerance;
    index[static_cast<size_t>(body)] = 0;
    group.bodies.push_back(scene.bodies[static_cast<size_t>(body)]);
    for (size_t q = 0; q < queue.size(); ++q)
        for (const Cable& c : scene.cables) {
            if (c.bodyB == kWorld)
                continue;
            const int other = c.bodyA == queue[q] ? c.bodyB : c.bodyB == queue[q] ? c.bodyA : -1;
            if (other < 0 || index[static_cast<size_t>(other)] >= 0)
                continue;
            index[static_cast<size_t>(other)] = static_cast<int>(group.bodies.size());
            group.bodies.push_back(scene.bodies[static_cast<size_t>(other)]);
            queue.push_back(other);
        }
    for (Cable c : scene.cables) {
        if (index[static_cast<size_t>(c.bodyA)] < 0)
            continue;
        c.bodyA = index[static_cast<size_t>(c.bodyA)];
        if (c.bodyB != kWorld)
            c.bodyB = index[static_cast<size_t>(c.bodyB)];
        group.cables.push_back(c);
    }
    *local = 0;
    return group;
}

} // namespace

SelfStressSweep sweepPartPose(const model::Document& document, model::HoopId part,
                              PoseParameter parameter, double from, double to, int samples) {
    SelfStressSweep out;
    AdapterOptions adapter;
    adapter.collisions = false;
    adapter.ground = false;
    AdapterMap map;
    const Scene scene = sceneFromDocument(document, adapter, &map);
    const int body = map.bodyOf(part);
    if (body < 0 || samples < 2)
        return out;
    int local = 0;
    const Scene group = groupOf(scene, body, &local);
    if (group.cables.empty())
        return out;
    const Eigen::Vector3d com = group.bodies[static_cast<size_t>(local)].com;
    for (int k = 0; k < samples; ++k) {
        const double value = from + (to - from) * k / (samples - 1);
        Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
        switch (parameter) {
        case PoseParameter::TurnZ:
        case PoseParameter::TurnX:
        case PoseParameter::TurnY: {
            const int axis = parameter == PoseParameter::TurnX   ? 0
                             : parameter == PoseParameter::TurnY ? 1
                                                                 : 2;
            move.linear() =
                Eigen::AngleAxisd(value * kDeg, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
            move.translation() = com - move.linear() * com;
            break;
        }
        case PoseParameter::MoveX:
            move.translation() = Eigen::Vector3d(value * kMetresPerMm, 0, 0);
            break;
        case PoseParameter::MoveY:
            move.translation() = Eigen::Vector3d(0, value * kMetresPerMm, 0);
            break;
        case PoseParameter::MoveZ:
            move.translation() = Eigen::Vector3d(0, 0, value * kMetresPerMm);
            break;
        }
        Scene moved = group;
        Body& b = moved.bodies[static_cast<size_t>(local)];
        b.com = move * b.com;
        for (Cable& c : moved.cables) {
            if (c.bodyA == local)
                c.anchorA = move * c.anchorA;
            if (c.bodyB == local)
                c.anchorB = move * c.anchorB;
        }
        out.points.push_back(pointOf(moved, value, &out.tolerance));
    }
    return out;
}

SelfStressSweep sweepPrismTwist(int struts, double fromDeg, double toDeg, int samples) {
    SelfStressSweep out;
    if (struts < 3 || samples < 2)
        return out;
    const double radius = 0.1, height = 0.15;
    for (int k = 0; k < samples; ++k) {
        const double twistDeg = fromDeg + (toDeg - fromDeg) * k / (samples - 1);
        Scene s;
        s.gravity.setZero();
        auto node = [&](int i, bool top) {
            const double a = 2.0 * std::numbers::pi * ((i + struts) % struts) / struts +
                             (top ? twistDeg * kDeg : 0.0);
            return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), top ? height : 0.0);
        };
        for (int i = 0; i < struts; ++i)
            s.bodies.push_back(makeRod("strut", 0.05, node(i, false), node(i, true), 0.003));
        for (int i = 0; i < struts; ++i) {
            const int j = (i + 1) % struts, k2 = (i + struts - 1) % struts;
            s.cables.push_back(makeCable(i, node(i, false), j, node(j, false), 2000.0));
            s.cables.push_back(makeCable(i, node(i, true), j, node(j, true), 2000.0));
            s.cables.push_back(makeCable(i, node(i, false), k2, node(k2, true), 2000.0));
        }
        out.points.push_back(pointOf(s, twistDeg, &out.tolerance));
    }
    return out;
}

} // namespace physics
