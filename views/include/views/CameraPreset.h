// Standard camera directions offered by every viewport and by `stringsculpt-cli render --view`.
#pragma once

#include <Eigen/Core>
#include <QString>
#include <optional>

namespace views {

/// Standard views. The world is Z-up (gravity along -Z); "front" looks along +Y.
enum class CameraPreset { Iso, Front, Top, Side };

/// A camera as plain numbers (world mm), to hand one view's camera to another renderer, e.g. when
/// the current view is exported at another resolution.
struct CameraState {
    Eigen::Vector3d position{1.0, -1.4, 0.9};
    Eigen::Vector3d focalPoint{0.0, 0.0, 0.0};
    Eigen::Vector3d viewUp{0.0, 0.0, 1.0};
    double viewAngleDeg = 30.0; // perspective: vertical field of view
    bool parallel = false;      // orthographic projection
    double parallelScale = 1.0; // orthographic: half the view's height, mm
};

QString cameraPresetName(CameraPreset preset);
std::optional<CameraPreset> cameraPresetFromName(const QString& name);

} // namespace views
