// Euler angles as the editor shows them: fixed axes, about X, then Y, then Z (R = Rz · Ry · Rx), in
// degrees. One definition for the Properties fields and the Rotation tool's exact-angles dialog.
#pragma once

#include <Eigen/Geometry>

#include <numbers>

namespace model {

inline Eigen::Vector3d eulerDegrees(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d zyx = q.normalized().toRotationMatrix().eulerAngles(2, 1, 0);
    return Eigen::Vector3d(zyx[2], zyx[1], zyx[0]) * 180.0 / std::numbers::pi;
}

inline Eigen::Quaterniond fromEulerDegrees(const Eigen::Vector3d& degrees) {
    const Eigen::Vector3d r = degrees * std::numbers::pi / 180.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()));
}

} // namespace model
