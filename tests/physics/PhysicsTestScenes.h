// PhysicsTestScenes.h — small scenes with known answers shared by the physics tests.
#pragma once

#include "physics/Scene.h"
#include "physics/SceneBuilders.h"

#include <cmath>
#include <numbers>

namespace physics::testscenes {

inline constexpr double kG = 9.81;

/// A vertical rod (mass m, length 0.2 m, top end at z = 0) hanging from one hook cable of
/// length L straight above its top end.
inline Scene singleHook(double mass = 0.5, double L = 0.5, double EA = 5000.0) {
    Scene s;
    s.bodies.push_back(makeRod("rod", mass, {0, 0, -0.2}, {0, 0, 0}, 0.004));
    s.cables.push_back(makeCable(0, {0, 0, 0}, kWorld, {0, 0, L}, EA, 200.0));
    return s;
}

/// A horizontal rod between (±a, 0, 0) hanging from two hook cables of length L, each at angle
/// theta (rad) from the vertical, leaning outwards.
inline Scene symmetricV(double theta, double mass = 0.4, double a = 0.1, double L = 0.3,
                        double EA = 5000.0) {
    Scene s;
    s.bodies.push_back(makeRod("bar", mass, {-a, 0, 0}, {a, 0, 0}, 0.004));
    const double dx = L * std::sin(theta), dz = L * std::cos(theta);
    s.cables.push_back(makeCable(0, {-a, 0, 0}, kWorld, {-a - dx, 0, dz}, EA, 200.0));
    s.cables.push_back(makeCable(0, {a, 0, 0}, kWorld, {a + dx, 0, dz}, EA, 200.0));
    return s;
}

/// A prism of three rigid struts and nine cables (no gravity), top triangle twisted by `twist`
/// (rad) against the bottom one; strut i joins bottom node i to top node i, the side cables join
/// bottom node i to top node i − 1.
inline Scene tensegrityPrism(double twist, double radius = 0.1, double height = 0.15) {
    Scene s;
    s.gravity = Eigen::Vector3d::Zero();
    auto bottom = [&](int i) {
        const double a = 2.0 * std::numbers::pi * i / 3.0;
        return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 0.0);
    };
    auto top = [&](int i) {
        const double a = 2.0 * std::numbers::pi * i / 3.0 + twist;
        return Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), height);
    };
    for (int i = 0; i < 3; ++i)
        s.bodies.push_back(makeRod("strut", 0.05, bottom(i), top(i), 0.003));
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        s.cables.push_back(makeCable(i, bottom(i), j, bottom(j), 2000.0));
        s.cables.push_back(makeCable(i, top(i), j, top(j), 2000.0));
        const int k = (i + 2) % 3;
        s.cables.push_back(makeCable(i, bottom(i), k, top(k), 2000.0));
    }
    return s;
}

/// A horizontal ring (mass m, radius R) hanging from `hooks` vertical hook cables at equal angles
/// around its rim.
inline Scene ringOnHooks(int hooks = 3, double mass = 0.05, double R = 0.1, double L = 0.3,
                         double EA = 300.0) {
    Scene s;
    const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    s.bodies.push_back(makeRing("ring", mass, Eigen::Vector3d::Zero(), axis, R, 0.002));
    for (int k = 0; k < hooks; ++k) {
        const Eigen::Vector3d p =
            ringPoint(Eigen::Vector3d::Zero(), axis, R, 2.0 * std::numbers::pi * k / hooks);
        s.cables.push_back(makeCable(0, p, kWorld, p + Eigen::Vector3d(0, 0, L), EA, 50.0));
    }
    return s;
}

} // namespace physics::testscenes
