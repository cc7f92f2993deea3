// MarkerPose: orthonormal frame from a marker triangle.
#include "input/MarkerPose.h"

namespace input {

std::optional<MarkerTrianglePose> poseFromThreeMarkers(const Eigen::Vector3d& a,
                                                       const Eigen::Vector3d& b,
                                                       const Eigen::Vector3d& c, double minEdge) {
    if (!a.allFinite() || !b.allFinite() || !c.allFinite())
        return std::nullopt;
    const Eigen::Vector3d ab = b - a, ac = c - a;
    if (ab.norm() < minEdge || ac.norm() < minEdge)
        return std::nullopt;
    const Eigen::Vector3d normal = ab.cross(ac);
    if (normal.norm() < minEdge * std::max(ab.norm(), ac.norm()))
        return std::nullopt;
    Eigen::Matrix3d frame;
    frame.col(0) = ab.normalized();
    frame.col(2) = normal.normalized();
    frame.col(1) = frame.col(2).cross(frame.col(0));
    return MarkerTrianglePose{(a + b + c) / 3.0, Eigen::Quaterniond(frame).normalized()};
}

} // namespace input
