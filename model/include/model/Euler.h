// Euler angles as the editor shows them: fixed axes, about X, then Y, then Z (R = Rz · Ry · Rx), in
// degrees. One definition for the Properties fields and the Rotation tool's exact-angles dialog.
#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace model {

/// x and z in (−180°, 180°], y in [−90°, 90°]; at gimbal lock (y = ±90°) only x ∓ z is defined
/// and all of it is put in z.
inline Eigen::Vector3d eulerDegrees(const Eigen::Quaterniond& rotation) {
    const Eigen::Matrix3d r = rotation.normalized().toRotationMatrix();
    const double y = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    double x = 0.0;
    double z = 0.0;
    if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
        x = std::atan2(r(2, 1), r(2, 2));
        z = std::atan2(r(1, 0), r(0, 0));
    } else {
        z = std::atan2(-r(0, 1), r(1, 1));
    }
    return Eigen::Vector3d(x, y, z) * (180.0 / std::numbers::pi);
}

inline Eigen::Quaterniond fromEulerDegrees(const Eigen::Vector3d& degrees) {
    const Eigen::Vector3d r = degrees * std::numbers::pi / 180.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
        .normalized();
}

} // namespace model
