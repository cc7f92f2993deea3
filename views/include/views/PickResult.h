// PickResult: what lies under a point of a viewport — which hoop, sector, stringing or hook, the
// world point hit, and for hoops where on the surface (arc length along the centreline, profile
// angle), which the Selector and Hook tools need.
#pragma once

#include "views/Selection.h"

#include <Eigen/Core>

namespace views {

struct PickResult {
    bool hit = false;
    SelectionItem item;                              // valid when hit
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // mm
    double arcLength = 0.0;    // hoops: mm along the centreline of the hit point
    double profileAngle = 0.0; // hoops: radians around the profile
    int stringIndex = -1;      // stringings: which string
    int gizmoAxis = -1;        // rotation rings: 0, 1, 2 = the hoop's local x, y, z axis
};

} // namespace views
