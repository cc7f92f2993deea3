// The interactive views' renderer (see ViewRenderer.h).
#include "ViewRenderer.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFXAAFilter.h>

namespace views::detail {

vtkStandardNewMacro(ViewRenderer);

void ViewRenderer::DeviceRender() {
    // The context is current here: the filter's texture and buffers can be freed.
    if (!GetUseFXAA() && FXAAFilter) {
        FXAAFilter->ReleaseGraphicsResources();
        FXAAFilter->Delete();
        FXAAFilter = nullptr; // VTK makes a new one when a frame uses FXAA again
    }
    Superclass::DeviceRender();
}

} // namespace views::detail
