// Private to views/: the ground grid, the world axes, lights, background and camera presets shared
// by the interactive viewports and the offscreen renderer, so both show the same scene.
#pragma once

#include "views/CameraPreset.h"

class vtkRenderer;

namespace views::detail {

/// Adds the background gradient, and unless gridAndAxes is false the ground grid (Z = groundZ) and
/// the world axes.
void addSceneDecorations(vtkRenderer* renderer, double groundZ = 0.0, bool gridAndAxes = true);

/// The renderer's active camera as plain numbers, and back.
CameraState cameraState(vtkRenderer* renderer);
void applyCameraState(vtkRenderer* renderer, const CameraState& state);

/// Points the active camera along the preset's direction and fits `bounds` (xmin,xmax,...,zmax,
/// world mm), or all visible props when bounds is null.
void applyCameraPreset(vtkRenderer* renderer, CameraPreset preset, const double* bounds = nullptr);

/// Fits the camera to `bounds`, or to all visible props when bounds is null, keeping its direction.
void fitCamera(vtkRenderer* renderer, const double* bounds);

} // namespace views::detail
