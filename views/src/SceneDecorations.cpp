// Ground grid, axes, background and camera presets (see SceneDecorations.h).
#include "SceneDecorations.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <QHash>

namespace views {

QString cameraPresetName(CameraPreset preset) {
    switch (preset) {
    case CameraPreset::Iso:
        return QStringLiteral("iso");
    case CameraPreset::Front:
        return QStringLiteral("front");
    case CameraPreset::Top:
        return QStringLiteral("top");
    case CameraPreset::Side:
        return QStringLiteral("side");
    }
    return QStringLiteral("iso");
}

std::optional<CameraPreset> cameraPresetFromName(const QString& name) {
    static const QHash<QString, CameraPreset> byName = {
        {QStringLiteral("iso"), CameraPreset::Iso},
        {QStringLiteral("front"), CameraPreset::Front},
        {QStringLiteral("top"), CameraPreset::Top},
        {QStringLiteral("side"), CameraPreset::Side},
    };
    auto it = byName.find(name.toLower());
    if (it == byName.end())
        return std::nullopt;
    return *it;
}

namespace detail {

namespace {

// A square grid of lines on the ground, 100 mm apart, 2 m across, with a stronger line every metre
// is not needed at this size; the grid gives scale and shows where the ground is.
vtkSmartPointer<vtkActor> makeGroundGrid(double groundZ) {
    constexpr double halfExtent = 1000.0; // mm
    constexpr double spacing = 100.0;     // mm
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    const int n = static_cast<int>(2 * halfExtent / spacing);
    for (int i = 0; i <= n; ++i) {
        const double c = -halfExtent + i * spacing;
        vtkIdType a = points->InsertNextPoint(c, -halfExtent, groundZ);
        vtkIdType b = points->InsertNextPoint(c, halfExtent, groundZ);
        lines->InsertNextCell({a, b});
        a = points->InsertNextPoint(-halfExtent, c, groundZ);
        b = points->InsertNextPoint(halfExtent, c, groundZ);
        lines->InsertNextCell({a, b});
    }
    vtkNew<vtkPolyData> grid;
    grid->SetPoints(points);
    grid->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(grid);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.55, 0.58, 0.62);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    return actor;
}

vtkSmartPointer<vtkAxesActor> makeAxes() {
    auto axes = vtkSmartPointer<vtkAxesActor>::New();
    axes->SetTotalLength(200.0, 200.0, 200.0);
    axes->SetShaftTypeToCylinder();
    axes->SetCylinderRadius(0.02);
    axes->SetConeRadius(0.08);
    for (vtkCaptionActor2D* caption :
         {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
          axes->GetZAxisCaptionActor2D()}) {
        caption->GetTextActor()->SetTextScaleModeToNone();
        caption->GetCaptionTextProperty()->SetFontSize(14);
        caption->GetCaptionTextProperty()->BoldOff();
        caption->GetCaptionTextProperty()->ShadowOff();
        caption->GetCaptionTextProperty()->ItalicOff();
        caption->GetCaptionTextProperty()->SetColor(0.15, 0.15, 0.2);
    }
    axes->PickableOff();
    return axes;
}

} // namespace

void addSceneDecorations(vtkRenderer* renderer, double groundZ, bool gridAndAxes) {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.93, 0.94, 0.96);  // bottom
    renderer->SetBackground2(0.72, 0.78, 0.86); // top
    if (gridAndAxes) {
        renderer->AddActor(makeGroundGrid(groundZ));
        renderer->AddActor(makeAxes());
    }
    renderer->SetUseFXAA(false);
    // Nothing in the scene is translucent: no depth peeling passes.
    renderer->SetUseDepthPeeling(false);
}

CameraState cameraState(vtkRenderer* renderer) {
    vtkCamera* camera = renderer->GetActiveCamera();
    CameraState state;
    camera->GetPosition(state.position.data());
    camera->GetFocalPoint(state.focalPoint.data());
    camera->GetViewUp(state.viewUp.data());
    state.viewAngleDeg = camera->GetViewAngle();
    state.parallel = camera->GetParallelProjection() != 0;
    state.parallelScale = camera->GetParallelScale();
    return state;
}

void applyCameraState(vtkRenderer* renderer, const CameraState& state) {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(state.position.data());
    camera->SetFocalPoint(state.focalPoint.data());
    camera->SetViewUp(state.viewUp.data());
    camera->SetViewAngle(state.viewAngleDeg);
    camera->SetParallelProjection(state.parallel ? 1 : 0);
    camera->SetParallelScale(state.parallelScale);
    renderer->ResetCameraClippingRange();
}

void fitCamera(vtkRenderer* renderer, const double* bounds) {
    if (bounds) {
        // A little margin so the sculpture does not touch the border.
        double padded[6];
        for (int i = 0; i < 3; ++i) {
            const double margin = 0.08 * (bounds[2 * i + 1] - bounds[2 * i]) + 1.0;
            padded[2 * i] = bounds[2 * i] - margin;
            padded[2 * i + 1] = bounds[2 * i + 1] + margin;
        }
        renderer->ResetCamera(padded);
    } else {
        renderer->ResetCamera();
    }
    renderer->ResetCameraClippingRange();
}

void applyCameraPreset(vtkRenderer* renderer, CameraPreset preset, const double* bounds) {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    switch (preset) {
    case CameraPreset::Iso:
        camera->SetPosition(1, -1.4, 0.9);
        camera->SetViewUp(0, 0, 1);
        break;
    case CameraPreset::Front:
        camera->SetPosition(0, -1, 0);
        camera->SetViewUp(0, 0, 1);
        break;
    case CameraPreset::Top:
        camera->SetPosition(0, 0, 1);
        camera->SetViewUp(0, 1, 0);
        break;
    case CameraPreset::Side:
        camera->SetPosition(1, 0, 0);
        camera->SetViewUp(0, 0, 1);
        break;
    }
    fitCamera(renderer, bounds);
}

} // namespace detail
} // namespace views
