// GroundSupport.cpp — the ground as unilateral supports for the static analysis. A contact point p
// gets one tension-only strut per edge of its friction cone, from p to the world point
// p + arm · (up + μ·d_k)/|…|: a unit "tension" in it pushes p along that edge. Any reaction inside
// the (8-sided, inscribed) cone is a non-negative combination of the edges, so the NNLS, the
// elastic solve and the tangent stiffness treat the ground exactly like hook strings; a point that
// lifts off slackens every strut, and a reaction outside the cone (slipping) is out of reach.
#include "StaticKernels.h"

#include <cmath>
#include <numbers>

namespace physics::detail {

std::vector<Cable> groundSupports(const Scene& scene, const StaticOptions& options) {
    std::vector<Cable> out;
    if (!scene.hasGround)
        return out;
    const Eigen::Vector3d up = upDirection(scene);
    const Eigen::Vector3d t1 = up.unitOrthogonal();
    const Eigen::Vector3d t2 = up.cross(t1);
    const double mu = std::max(0.0, scene.groundFriction);
    for (size_t i = 0; i < scene.bodies.size(); ++i) {
        std::vector<Eigen::Vector3d> points;
        for (const Capsule& c : scene.bodies[i].collision)
            for (const Eigen::Vector3d& end : {c.a, c.b}) {
                const double height = up.dot(end) - c.radius - scene.groundHeight;
                if (height > options.groundContactDistance)
                    continue;
                const Eigen::Vector3d p = end - c.radius * up;
                bool seen = false;
                for (const Eigen::Vector3d& q : points)
                    seen = seen || (q - p).norm() < 1e-6;
                if (!seen)
                    points.push_back(p);
            }
        for (const Eigen::Vector3d& p : points) {
            const int edges = mu > 0.0 ? kFrictionEdges : 1;
            for (int k = 0; k < edges; ++k) {
                const double phi = 2.0 * std::numbers::pi * k / edges;
                const Eigen::Vector3d edge =
                    (up + (mu > 0.0 ? mu : 0.0) * (std::cos(phi) * t1 + std::sin(phi) * t2))
                        .normalized();
                Cable cable;
                cable.name = "ground";
                cable.bodyA = static_cast<int>(i);
                cable.anchorA = p;
                cable.bodyB = kWorld;
                cable.anchorB = p + kGroundArm * edge;
                cable.restLength = kGroundArm;
                cable.EA = options.groundStiffnessEaN;
                cable.breakingLoad = 0.0; // the ground does not break
                out.push_back(cable);
            }
        }
    }
    return out;
}

} // namespace physics::detail
