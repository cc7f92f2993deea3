// Standard camera directions offered by every viewport and by `stringsculpt-cli render --view`.
#pragma once

#include <QString>
#include <optional>

namespace views {

/// Standard views. The world is Z-up (gravity along -Z); "front" looks along +Y.
enum class CameraPreset { Iso, Front, Top, Side };

QString cameraPresetName(CameraPreset preset);
std::optional<CameraPreset> cameraPresetFromName(const QString& name);

} // namespace views
