// Private to views/: the ground grid, the world axes, lights, background and camera presets shared
// by the interactive viewports and the offscreen renderer, so both show the same scene.
#pragma once

#include "views/CameraPreset.h"

class vtkRenderer;

namespace views::detail {

/// Adds the background gradient, the ground grid (Z = groundZ) and the world axes.
void addSceneDecorations(vtkRenderer* renderer, double groundZ = 0.0);

/// Points the active camera along the preset's direction and fits the visible props.
void applyCameraPreset(vtkRenderer* renderer, CameraPreset preset);

} // namespace views::detail
