// CursorCalibration: the map from a tracking system's space to the scene — origin, scale, axes and
// a tip offset on the tracked body — as a value type with JSON load/save and an apply function.
//   tip_tracking = p + q * tipOffset                     (tracking units, body frame offset)
//   scene_mm     = scale * axes * (tip_tracking - origin)
//   q_scene      = Quaternion(axes) * q
// `axes` is a rotation whose rows are the tracking-space directions of the scene X, Y and Z axes.
#pragma once

#include "input/CursorState.h"

#include <Eigen/Geometry>
#include <QJsonObject>
#include <QString>

namespace input {

struct CursorCalibration {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();   ///< tracking point that becomes scene 0
    double scale = 1.0;                                 ///< scene mm per tracking unit
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< rows: scene axes in tracking space
    Eigen::Vector3d tipOffset =
        Eigen::Vector3d::Zero(); ///< tool tip in the body frame (tracking units)

    /// Motive's default: metres, Y up. Scene: millimetres, Z up (x -> x, -z -> y, y -> z).
    static CursorCalibration optiTrackYUpMetres();

    void apply(CursorState& state) const; ///< in place; only the pose fields
    Eigen::Vector3d applyToPoint(const Eigen::Vector3d& trackingPoint) const;

    QJsonObject toJson() const;
    /// Returns false (and leaves *this unchanged) when fields are missing, not finite, the scale is
    /// not positive or the axes are not a right-handed rotation; `error` says why.
    bool fromJson(const QJsonObject& json, QString* error = nullptr);

    bool operator==(const CursorCalibration& other) const;
};

} // namespace input
