// physics/SelfStressSweep.h — the teaching view's numbers: how near a design is to a self-stress
// (σ_min / σ_max of its equilibrium matrix) as one pose parameter changes. A class watches the
// self-stress of a Kenner prism appear at a twist of 90° + 180°/n, or the smallest singular value
// of a selected part dip to zero at the pose where its strings balance.
#pragma once

#include <model/Document.h>

#include <vector>

namespace physics {

struct SweepPoint {
    double parameter = 0.0;             ///< degrees or mm, as asked
    double smallestSingularValue = 0.0; ///< σ_min / σ_max of A
    int selfStressStates = 0;
};

struct SelfStressSweep {
    std::vector<SweepPoint> points;
    double tolerance = 0.0; ///< the relative tolerance a self-stress is counted below
};

/// Which pose parameter of a part is varied: a turn about the world axis through its centre of
/// mass (degrees), or a move along a world axis (mm), from where it is.
enum class PoseParameter { TurnZ, TurnX, TurnY, MoveX, MoveY, MoveZ };

/// The part's group (the parts joined to it by strings) with that parameter from `from` to `to`
/// in `samples` steps. Empty when the part is not in the document or joined to nothing.
SelfStressSweep sweepPartPose(const model::Document& document, model::HoopId part,
                              PoseParameter parameter, double from, double to, int samples);

/// A pin-jointed n-strut prism (radius 100 mm, height 150 mm, thin struts) at twists from `fromDeg`
/// to `toDeg`: the classic demonstration, independent of any document.
SelfStressSweep sweepPrismTwist(int struts, double fromDeg, double toDeg, int samples);

} // namespace physics
