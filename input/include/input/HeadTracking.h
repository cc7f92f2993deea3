// HeadTracking: head-tracked (fish-tank VR) viewing, the math only (Eigen; no Qt, no VTK). A
// calibrated physical screen, its corners measured in tracking space, and a tracked eye give
// Kooima's generalised perspective projection ("Generalized Perspective Projection", 2008): the
// asymmetric off-axis frustum through the screen's edges, and a view matrix that looks along the
// screen's normal from the eye. Per eye of a tracked head with an eye distance for stereo. Units
// are the tracking system's; matrices follow OpenGL's conventions (column vectors, right-handed
// eye space looking down -z, clip z in [-1, 1]), as VTK's camera takes them.
#pragma once

#include <Eigen/Geometry>

#include <optional>

namespace input::headtracking {

/// The screen's visible rectangle by three corners in tracking space (the fourth is implied).
struct PhysicalScreen {
    Eigen::Vector3d lowerLeft = Eigen::Vector3d::Zero();
    Eigen::Vector3d lowerRight = Eigen::Vector3d::UnitX();
    Eigen::Vector3d upperLeft = Eigen::Vector3d::UnitY();

    Eigen::Vector3d right() const { return (lowerRight - lowerLeft).normalized(); } ///< vr
    Eigen::Vector3d up() const { return (upperLeft - lowerLeft).normalized(); }     ///< vu
    /// vn, toward the viewer.
    Eigen::Vector3d normal() const { return right().cross(up()).normalized(); }
    double width() const { return (lowerRight - lowerLeft).norm(); }
    double height() const { return (upperLeft - lowerLeft).norm(); }
    Eigen::Vector3d center() const { return 0.5 * (lowerRight + upperLeft); }
    /// Finite, not degenerate, and its two edges at a right angle (within 1e-3 rad).
    bool isValid() const;
};

/// glFrustum's parameters: the near plane's edges in eye space.
struct Frustum {
    double left = -1, right = 1, bottom = -1, top = 1, nearPlane = 0.1, farPlane = 100;
};

struct EyeView {
    Eigen::Vector3d eye = Eigen::Vector3d::Zero(); ///< tracking space
    Frustum frustum;
    Eigen::Matrix4d projection = Eigen::Matrix4d::Identity(); ///< frustumMatrix(frustum)
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity(); ///< tracking space -> eye space (M^T T)
};

struct StereoView {
    EyeView left, right;
};

/// glFrustum(l, r, b, t, n, f).
Eigen::Matrix4d frustumMatrix(const Frustum& f);

/// The off-axis view of `screen` from `eye`. nullopt for an invalid screen, an eye on or behind
/// the screen's plane, non-finite input, or not 0 < nearPlane < farPlane.
std::optional<EyeView> offAxisView(const PhysicalScreen& screen, const Eigen::Vector3d& eye,
                                   double nearPlane, double farPlane);

/// Both eyes of a tracked head: at the head's origin -/+ eyeDistance / 2 along its x axis (the
/// head pose in tracking space, x to the viewer's right). nullopt as offAxisView, or for a
/// negative or non-finite eye distance.
std::optional<StereoView> stereoView(const PhysicalScreen& screen, const Eigen::Isometry3d& head,
                                     double eyeDistance, double nearPlane, double farPlane);

} // namespace input::headtracking
