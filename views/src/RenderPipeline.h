// Private to views/: what a RenderQuality does to a VTK renderer (see views/RenderQuality.h).
//   draft: no render passes, the projected shadows;
//   edit: the same with FXAA;
//   presentation: a lit floor under the sculpture, a key light casting shadow-mapped shadows
//   (vtkShadowMapBakerPass/vtkShadowMapPass) with a headlight to fill, ambient occlusion
//   (vtkSSAOPass) and FXAA (vtkOpenGLFXAAPass); the projected shadows are not drawn.
// Works on llvmpipe under Xvfb. Two things VTK 9.1 needs help with there: the shadow map is baked
// with the window's aspect ratio but read with 1:1 (so the bake runs with a square viewport), and
// its shadow shader fails to compile for line and unlit actors (so only lit polygon actors receive
// shadows; every visible prop still casts them).
#pragma once

#include "views/RenderQuality.h"

#include <memory>

class vtkProp;
class vtkRenderer;

namespace views::detail {

/// Marks a prop as a projected shadow (ShadowRepresentation): presentation quality, which casts
/// real shadows, does not draw it.
void markProjectedShadow(vtkProp* prop);
bool isProjectedShadow(vtkProp* prop);

/// Draft quality draws strings with hard edges (a pixel is the string's or not, at least one pixel
/// wide), as plain lines would; the other qualities draw their coverage (StringLineMapper).
void setHardStringEdges(vtkRenderer* renderer, bool hard);
bool hardStringEdges(vtkRenderer* renderer);

struct PipelineOptions {
    double groundZ = 0.0;
    /// The sculpture's bounds (xmin, xmax, …, zmax; world mm), to size the floor, place the key
    /// light and scale the ambient occlusion; without them a 1 m scene about the origin.
    bool haveBounds = false;
    double bounds[6] = {-500, 500, -500, 500, 0, 1000};
    /// Presentation: the FXAA pass (off when the caller supersamples instead).
    bool fxaa = true;
    /// Presentation: SSAO samples per pixel (the kernel size).
    int occlusionSamples = 16;
    /// Presentation: the floor under the sculpture (off for a transparent background).
    bool floor = true;
};

/// One renderer's render quality: its passes, lights and floor. The renderer must outlive it.
class RenderPipeline {
public:
    explicit RenderPipeline(vtkRenderer* renderer);
    ~RenderPipeline();
    RenderPipeline(const RenderPipeline&) = delete;
    RenderPipeline& operator=(const RenderPipeline&) = delete;

    void setQuality(RenderQuality quality, const PipelineOptions& options = {});
    RenderQuality quality() const;
    /// While the camera or an object moves, edit quality draws without FXAA (it would double an
    /// orbit frame's cost on llvmpipe); the frame at rest has it again. Strings keep their
    /// coverage either way, so only hoop silhouettes change.
    void setInteracting(bool interacting);

private:
    struct Private;
    std::unique_ptr<Private> d_;
};

} // namespace views::detail
