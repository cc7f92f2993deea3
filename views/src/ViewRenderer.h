// Private to views/: the renderer of every interactive view (ViewportWidget).
//
// It is VTK's OpenGL renderer with one change: a frame without FXAA first frees the FXAA filter
// that an earlier frame used. On Mesa's llvmpipe an idle vtkOpenGLFXAAFilter (its frame-sized
// input texture, quad and timer queries) about doubled the cost of drawing the strings in every
// later frame: an orbit after a frame at rest at edit quality took 16-17 ms of rendering instead
// of 8.5 (bench_views, large.sculpt, strings only). Freeing it costs one texture allocation when
// the view comes to rest again; VTK's shader cache keeps the filter's program.
#pragma once

#include <vtkOpenGLRenderer.h>

namespace views::detail {

class ViewRenderer : public vtkOpenGLRenderer {
public:
    static ViewRenderer* New();
    vtkTypeMacro(ViewRenderer, vtkOpenGLRenderer);

    void DeviceRender() override;

    /// Whether an FXAA filter is held now (tests: none after a frame without FXAA).
    bool holdsFxaaFilter() const { return FXAAFilter != nullptr; }

protected:
    ViewRenderer() = default;
    ~ViewRenderer() override = default;

private:
    ViewRenderer(const ViewRenderer&) = delete;
    void operator=(const ViewRenderer&) = delete;
};

} // namespace views::detail
