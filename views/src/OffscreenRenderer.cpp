// Offscreen PNG rendering through VTK's X render window (see OffscreenRenderer.h).
#include "views/OffscreenRenderer.h"

#include "SceneDecorations.h"
#include "model/Document.h"
#include "views/DocumentScene.h"

#include <memory>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>
#include <vtkWindowToImageFilter.h>

#include <QImage>
#include <QSaveFile>

#include <cstdlib>
#include <cstring>

namespace views {

bool renderToPng(const OffscreenRenderRequest& request, QString* error) {
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        return fail(QStringLiteral("no X display to render with (DISPLAY is not set); run under "
                                   "xvfb-run or from a desktop session"));
    if (request.size.width() < 16 || request.size.height() < 16 || request.size.width() > 8192 ||
        request.size.height() > 8192)
        return fail(QStringLiteral("image size %1x%2 is out of range (16..8192 per side)")
                        .arg(request.size.width())
                        .arg(request.size.height()));

    // Open the output first so an unwritable path fails before any rendering work.
    QSaveFile out(request.outputPng);
    if (!out.open(QIODevice::WriteOnly))
        return fail(QStringLiteral("cannot write '%1': %2").arg(request.outputPng, out.errorString()));

    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(request.multiSamples);
    window->SetSize(request.size.width(), request.size.height());
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    std::unique_ptr<DocumentScene> scene;
    double bounds[6];
    bool haveBounds = false;
    if (request.document) {
        detail::addSceneDecorations(renderer, request.document->scene().groundHeightMm);
        scene = std::make_unique<DocumentScene>(*request.document, renderer);
        haveBounds = scene->bounds(bounds);
    } else {
        detail::addSceneDecorations(renderer);
    }
    detail::applyCameraPreset(renderer, request.view, haveBounds ? bounds : nullptr);
    window->Render();

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkImageData* image = grab->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    if (!pixels || dims[0] != request.size.width() || dims[1] != request.size.height())
        return fail(QStringLiteral("rendering failed: the render window returned no image"));

    QImage result(dims[0], dims[1], QImage::Format_RGB888);
    const int rowBytes = dims[0] * 3;
    for (int y = 0; y < dims[1]; ++y) // VTK's rows run bottom-up
        std::memcpy(result.scanLine(dims[1] - 1 - y), pixels->GetPointer(y * rowBytes), rowBytes);
    window->Finalize();

    if (!result.save(&out, "PNG"))
        return fail(QStringLiteral("cannot encode PNG for '%1'").arg(request.outputPng));
    if (!out.commit())
        return fail(QStringLiteral("cannot write '%1': %2").arg(request.outputPng, out.errorString()));
    return true;
}

} // namespace views
