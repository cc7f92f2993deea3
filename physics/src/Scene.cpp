// Scene.cpp — small queries on the problem description and its validation.
#include "physics/Scene.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace physics {

double designLength(const Cable& cable) {
    return (cable.anchorB - cable.anchorA).norm();
}

double restLength(const Cable& cable) {
    return cable.restLength > 0.0 ? cable.restLength : designLength(cable);
}

double restLengthForTension(double length, double tension, double EA) {
    if (!(tension > 0.0) || !(EA > 0.0))
        return length;
    return length / (1.0 + tension / EA);
}

Eigen::Vector3d upDirection(const Scene& scene) {
    const double g = scene.gravity.norm();
    return g > 0.0 ? Eigen::Vector3d(-scene.gravity / g) : Eigen::Vector3d::UnitZ();
}

double characteristicLength(const Scene& scene) {
    double sum = 0.0;
    int count = 0;
    auto add = [&](int body, const Eigen::Vector3d& p) {
        if (body >= 0 && body < static_cast<int>(scene.bodies.size())) {
            sum += (p - scene.bodies[static_cast<size_t>(body)].com).squaredNorm();
            ++count;
        }
    };
    for (const Cable& c : scene.cables) {
        add(c.bodyA, c.anchorA);
        add(c.bodyB, c.anchorB);
    }
    const double rms = count > 0 ? std::sqrt(sum / count) : 0.0;
    return std::max(rms, 1e-3);
}

namespace {
bool finite(const Eigen::Vector3d& v) {
    return v.allFinite();
}
} // namespace

std::vector<std::string> validate(const Scene& scene) {
    std::vector<std::string> errors;
    auto fail = [&](const std::string& what) { errors.push_back(what); };
    const int n = static_cast<int>(scene.bodies.size());
    if (!scene.gravity.allFinite())
        fail("gravity is not finite");
    if (!std::isfinite(scene.groundHeight))
        fail("ground height is not finite");
    if (!std::isfinite(scene.groundFriction) || scene.groundFriction < 0.0)
        fail("ground friction must be >= 0");
    if (!std::isfinite(scene.fabricationTolerance) || scene.fabricationTolerance < 0.0)
        fail("fabrication tolerance must be >= 0");
    for (int i = 0; i < n; ++i) {
        const Body& b = scene.bodies[static_cast<size_t>(i)];
        // The name is put together only for a message: most scenes have none to give.
        const auto who = [&] {
            std::ostringstream text;
            text << "body " << i << (b.name.empty() ? "" : " (" + b.name + ")");
            return text;
        };
        if (!(b.mass > 0.0) || !std::isfinite(b.mass))
            fail(who().str() + ": mass must be positive");
        if (!finite(b.com))
            fail(who().str() + ": centre of mass is not finite");
        if (!b.inertiaWorld.allFinite()) {
            fail(who().str() + ": inertia is not finite");
        } else {
            const Eigen::Matrix3d sym = 0.5 * (b.inertiaWorld + b.inertiaWorld.transpose());
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym, Eigen::EigenvaluesOnly);
            if (!(es.eigenvalues().minCoeff() > 0.0))
                fail(who().str() + ": inertia must be positive definite");
        }
        for (const Capsule& c : b.collision)
            if (!finite(c.a) || !finite(c.b) || !(c.radius > 0.0))
                fail(who().str() + ": a collision capsule is not finite or has no radius");
    }
    for (size_t i = 0; i < scene.cables.size(); ++i) {
        const Cable& c = scene.cables[i];
        const auto who = [&] {
            std::ostringstream text;
            text << "cable " << i << (c.name.empty() ? "" : " (" + c.name + ")");
            return text;
        };
        if (c.bodyA < 0 || c.bodyA >= n)
            fail(who().str() + ": bodyA out of range");
        if (c.bodyB < kWorld || c.bodyB >= n)
            fail(who().str() + ": bodyB out of range");
        if (c.bodyA == c.bodyB)
            fail(who().str() + ": both ends on the same body");
        if (!finite(c.anchorA) || !finite(c.anchorB))
            fail(who().str() + ": anchor is not finite");
        else if (designLength(c) < 1e-9)
            fail(who().str() + ": zero length");
        if (!(c.EA > 0.0) || !std::isfinite(c.EA))
            fail(who().str() + ": EA must be positive");
        if (!std::isfinite(c.restLength))
            fail(who().str() + ": rest length is not finite");
        if (!(c.dampingRatio >= 0.0))
            fail(who().str() + ": damping ratio must be ≥ 0");
    }
    return errors;
}

} // namespace physics
