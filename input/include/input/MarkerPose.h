// MarkerPose: a rigid pose from three marker positions (e.g. three OptiTrack markers glued on a
// WiiMote): an orthonormal frame built from the triangle. Origin = centroid; x along a->b; z the
// triangle normal (a->b x a->c); y = z x x. Returns nothing for degenerate (collinear, coincident
// or non-finite) triangles.
#pragma once

#include <Eigen/Geometry>

#include <optional>

namespace input {

struct MarkerTrianglePose {
    Eigen::Vector3d position;
    Eigen::Quaterniond orientation;
};

std::optional<MarkerTrianglePose> poseFromThreeMarkers(const Eigen::Vector3d& a,
                                                       const Eigen::Vector3d& b,
                                                       const Eigen::Vector3d& c,
                                                       double minEdge = 1e-6);

} // namespace input
