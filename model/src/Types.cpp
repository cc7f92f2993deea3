// Types: the little behaviour the plain document types have (pose <-> isometry).
#include "model/Types.h"

#include <cmath>

namespace model {

Eigen::Isometry3d Pose::isometry() const {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    const double norm = rotation.norm();
    if (norm > 0.0 && std::isfinite(norm))
        transform.linear() = rotation.normalized().toRotationMatrix();
    transform.translation() = position;
    return transform;
}

Pose Pose::fromIsometry(const Eigen::Isometry3d& transform) {
    Pose pose;
    pose.position = transform.translation();
    pose.rotation = Eigen::Quaterniond(transform.rotation()).normalized();
    return pose;
}

} // namespace model
