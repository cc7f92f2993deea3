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

#include <optional>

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
    /// The inverse of applyToPoint: the tracking-space point that lands on `sceneMm`.
    Eigen::Vector3d toTracking(const Eigen::Vector3d& sceneMm) const;

    /// "Set origin here": the same scale, axes and tip, with the scene origin moved to the
    /// tracking point `trackingPoint` (a tip position, e.g. toTracking of the cursor's position).
    CursorCalibration withOrigin(const Eigen::Vector3d& trackingPoint) const;
    /// Three-point alignment: tip positions in tracking space at the scene origin, somewhere on
    /// the scene's +x axis and somewhere on the +y side of the x axis in the z = 0 plane. Axes:
    /// x along origin→onX, z = x × (origin→onY) normalised, y = z × x; the origin is `origin`;
    /// the scale and the tip offset are kept from `base` (Motive: 1000 mm per metre). Nothing
    /// when points coincide, are collinear (less than 1 % of the shorter arm off the line) or
    /// not finite; `error` says why.
    static std::optional<CursorCalibration> fromThreePoints(const Eigen::Vector3d& origin,
                                                            const Eigen::Vector3d& onX,
                                                            const Eigen::Vector3d& onY,
                                                            const CursorCalibration& base,
                                                            QString* error = nullptr);

    QJsonObject toJson() const;
    /// Returns false (and leaves *this unchanged) when fields are missing, not finite, the scale is
    /// not positive or the axes are not a right-handed rotation; `error` says why.
    bool fromJson(const QJsonObject& json, QString* error = nullptr);

    bool operator==(const CursorCalibration& other) const;
};

} // namespace input
