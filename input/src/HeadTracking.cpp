// HeadTracking: Kooima's generalised perspective projection (see HeadTracking.h).
#include "input/HeadTracking.h"

#include <cmath>

namespace input::headtracking {

bool PhysicalScreen::isValid() const {
    if (!lowerLeft.allFinite() || !lowerRight.allFinite() || !upperLeft.allFinite())
        return false;
    const double w = width(), h = height();
    if (!(w > 1e-9) || !(h > 1e-9))
        return false;
    return std::abs(right().dot(up())) < 1e-3;
}

Eigen::Matrix4d frustumMatrix(const Frustum& f) {
    const double l = f.left, r = f.right, b = f.bottom, t = f.top, n = f.nearPlane, fa = f.farPlane;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = 2.0 * n / (r - l);
    m(0, 2) = (r + l) / (r - l);
    m(1, 1) = 2.0 * n / (t - b);
    m(1, 2) = (t + b) / (t - b);
    m(2, 2) = -(fa + n) / (fa - n);
    m(2, 3) = -2.0 * fa * n / (fa - n);
    m(3, 2) = -1.0;
    return m;
}

std::optional<EyeView> offAxisView(const PhysicalScreen& screen, const Eigen::Vector3d& eye,
                                   double nearPlane, double farPlane) {
    if (!screen.isValid() || !eye.allFinite() || !std::isfinite(nearPlane) ||
        !std::isfinite(farPlane) || !(nearPlane > 0.0) || !(farPlane > nearPlane))
        return std::nullopt;
    const Eigen::Vector3d vr = screen.right(), vu = screen.up(), vn = screen.normal();
    // From the eye to the corners.
    const Eigen::Vector3d va = screen.lowerLeft - eye, vb = screen.lowerRight - eye,
                          vc = screen.upperLeft - eye;
    const double d = -va.dot(vn); // the eye's distance from the screen's plane
    if (!(d > 1e-9))
        return std::nullopt; // on or behind the screen
    EyeView v;
    v.eye = eye;
    const double s = nearPlane / d;
    v.frustum = {vr.dot(va) * s, vr.dot(vb) * s, vu.dot(va) * s,
                 vu.dot(vc) * s, nearPlane,      farPlane};
    v.projection = frustumMatrix(v.frustum);
    Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity(); // M^T: rows vr, vu, vn
    rotation.block<1, 3>(0, 0) = vr.transpose();
    rotation.block<1, 3>(1, 0) = vu.transpose();
    rotation.block<1, 3>(2, 0) = vn.transpose();
    Eigen::Matrix4d translation = Eigen::Matrix4d::Identity();
    translation.block<3, 1>(0, 3) = -eye;
    v.view = rotation * translation;
    return v;
}

std::optional<StereoView> stereoView(const PhysicalScreen& screen, const Eigen::Isometry3d& head,
                                     double eyeDistance, double nearPlane, double farPlane) {
    if (!std::isfinite(eyeDistance) || eyeDistance < 0.0 || !head.matrix().allFinite())
        return std::nullopt;
    const Eigen::Vector3d half = head.linear() * Eigen::Vector3d(0.5 * eyeDistance, 0.0, 0.0);
    const Eigen::Vector3d center = head.translation();
    auto left = offAxisView(screen, center - half, nearPlane, farPlane);
    auto right = offAxisView(screen, center + half, nearPlane, farPlane);
    if (!left || !right)
        return std::nullopt;
    return StereoView{*left, *right};
}

} // namespace input::headtracking
