// SceneBuilders.cpp — rings, rods and cables with consistent mass properties and collision.
#include "physics/SceneBuilders.h"

#include <cmath>
#include <numbers>

namespace physics {

namespace {
// Two unit vectors spanning the plane perpendicular to `axis` (a fixed, deterministic choice).
void planeBasis(const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
    const Eigen::Vector3d n = axis.normalized();
    const Eigen::Vector3d helper =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    u = (helper - helper.dot(n) * n).normalized();
    v = n.cross(u);
}
} // namespace

Eigen::Vector3d ringPoint(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                          double majorRadius, double angle) {
    Eigen::Vector3d u, v;
    planeBasis(axis, u, v);
    return centre + majorRadius * (std::cos(angle) * u + std::sin(angle) * v);
}

Body makeRing(const std::string& name, double mass, const Eigen::Vector3d& centre,
              const Eigen::Vector3d& axis, double majorRadius, double tubeRadius, int segments) {
    Body body;
    body.name = name;
    body.mass = mass;
    body.com = centre;
    const Eigen::Vector3d n = axis.normalized();
    const double R2 = majorRadius * majorRadius, a2 = tubeRadius * tubeRadius;
    const double iAxis = mass * (R2 + 0.75 * a2);
    const double iDiameter = mass * (0.5 * R2 + 0.625 * a2);
    body.inertiaWorld =
        iDiameter * Eigen::Matrix3d::Identity() + (iAxis - iDiameter) * n * n.transpose();
    segments = std::max(segments, 3);
    for (int i = 0; i < segments; ++i) {
        const double t0 = 2.0 * std::numbers::pi * i / segments;
        const double t1 = 2.0 * std::numbers::pi * (i + 1) / segments;
        body.collision.push_back({ringPoint(centre, n, majorRadius, t0),
                                  ringPoint(centre, n, majorRadius, t1), tubeRadius});
    }
    return body;
}

Body makeRod(const std::string& name, double mass, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, double radius) {
    Body body;
    body.name = name;
    body.mass = mass;
    body.com = 0.5 * (a + b);
    const Eigen::Vector3d d = b - a;
    const double L = d.norm();
    const Eigen::Vector3d n = L > 0.0 ? Eigen::Vector3d(d / L) : Eigen::Vector3d::UnitZ();
    const double iAxis = 0.5 * mass * radius * radius;
    const double iCross = mass * (3.0 * radius * radius + L * L) / 12.0;
    body.inertiaWorld = iCross * Eigen::Matrix3d::Identity() + (iAxis - iCross) * n * n.transpose();
    body.collision.push_back({a, b, radius});
    return body;
}

Cable makeCable(int bodyA, const Eigen::Vector3d& anchorA, int bodyB,
                const Eigen::Vector3d& anchorB, double EA, double breakingLoad) {
    Cable c;
    c.bodyA = bodyA;
    c.anchorA = anchorA;
    c.bodyB = bodyB;
    c.anchorB = anchorB;
    c.EA = EA;
    c.breakingLoad = breakingLoad;
    return c;
}

Scene makeHoopStack(int hoops, int cables, double EA) {
    Scene s;
    const double R = 0.15, spacing = 0.08, hookLength = 0.3;
    const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    auto centre = [&](int i) { return Eigen::Vector3d(0.0, 0.0, -spacing * i); };
    for (int i = 0; i < hoops; ++i)
        s.bodies.push_back(
            makeRing("hoop " + std::to_string(i), 0.05, centre(i), axis, R, 0.002, 24));
    constexpr int kHooks = 6;
    for (int k = 0; k < kHooks; ++k) {
        const Eigen::Vector3d p =
            ringPoint(centre(0), axis, R, 2.0 * std::numbers::pi * k / kHooks);
        s.cables.push_back(
            makeCable(0, p, kWorld, p + Eigen::Vector3d(0, 0, hookLength), EA, 100.0));
    }
    if (hoops > 1) {
        const int perPair = std::max(1, (cables - kHooks + hoops - 2) / (hoops - 1));
        const double slant = 10.0 * std::numbers::pi / 180.0;
        for (int i = 0; i + 1 < hoops; ++i)
            for (int k = 0; k < perPair; ++k) {
                const double a = 2.0 * std::numbers::pi * (k + 0.5 * (i % 2)) / perPair;
                const double b = a + (k % 2 ? slant : -slant);
                s.cables.push_back(makeCable(i, ringPoint(centre(i), axis, R, a), i + 1,
                                             ringPoint(centre(i + 1), axis, R, b), EA, 50.0));
            }
    }
    return s;
}

} // namespace physics
