// The Qt 6 <-> VTK adapter (see ViewportWidget.h). The pitfalls it avoids are recorded in
// docs/ARCHITECTURE.md: VTK renders into its own framebuffer inside paintGL, the context is made
// current through QOpenGLContext (not QOpenGLWidget::makeCurrent, which rebinds Qt's FBO behind
// VTK's cached state), and the result is blitted into Qt's FBO with alpha forced to 1.
#include "views/ViewportWidget.h"

#include <algorithm>

#include "SceneDecorations.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QWheelEvent>

namespace views {

struct ViewportWidget::Private {
    vtkNew<vtkGenericOpenGLRenderWindow> renderWindow;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    vtkNew<vtkCallbackCommand> makeCurrentCallback;
    vtkNew<vtkCallbackCommand> isCurrentCallback;
    vtkNew<vtkCallbackCommand> renderRequestCallback;
    CameraPreset preset = CameraPreset::Iso;
    StereoMode stereo = StereoMode::Off;
    FitBoundsProvider fitBounds;
    bool initialized = false;
    quint64 frames = 0;
};

namespace {

void makeCurrent(vtkObject*, unsigned long, void* clientData, void*) {
    auto* widget = static_cast<ViewportWidget*>(clientData);
    QOpenGLContext* context = widget->context();
    if (context && QOpenGLContext::currentContext() != context)
        context->makeCurrent(context->surface());
}

void isCurrent(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* widget = static_cast<ViewportWidget*>(clientData);
    auto* result = static_cast<bool*>(callData);
    *result = widget->context() && QOpenGLContext::currentContext() == widget->context();
}

// The interactor's Render() is disabled: it only asks Qt to repaint, and paintGL renders.
void requestRender(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<ViewportWidget*>(clientData)->update();
}

} // namespace

ViewportWidget::ViewportWidget(QWidget* parent) : QOpenGLWidget(parent), d_(new Private) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(160, 120);

    d_->renderWindow->SetMultiSamples(0);
    d_->renderWindow->AddRenderer(d_->renderer);
    d_->renderWindow->SetInteractor(d_->interactor);
    d_->interactor->SetRenderWindow(d_->renderWindow);
    d_->interactor->SetInteractorStyle(d_->style);
    d_->interactor->EnableRenderOff();

    d_->makeCurrentCallback->SetCallback(&views::makeCurrent);
    d_->makeCurrentCallback->SetClientData(this);
    d_->renderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, d_->makeCurrentCallback);
    d_->isCurrentCallback->SetCallback(&views::isCurrent);
    d_->isCurrentCallback->SetClientData(this);
    d_->renderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, d_->isCurrentCallback);
    d_->renderRequestCallback->SetCallback(&views::requestRender);
    d_->renderRequestCallback->SetClientData(this);
    d_->interactor->AddObserver(vtkCommand::RenderEvent, d_->renderRequestCallback);

    detail::addSceneDecorations(d_->renderer);
    detail::applyCameraPreset(d_->renderer, d_->preset);
}

ViewportWidget::~ViewportWidget() {
    // Release VTK's GL resources while the context still exists.
    if (d_->initialized && context()) {
        QOpenGLWidget::makeCurrent();
        d_->renderWindow->Finalize();
        doneCurrent();
    }
    d_->renderWindow->RemoveObserver(d_->makeCurrentCallback);
    d_->renderWindow->RemoveObserver(d_->isCurrentCallback);
    d_->interactor->RemoveObserver(d_->renderRequestCallback);
}

vtkRenderer* ViewportWidget::renderer() const {
    return d_->renderer;
}
vtkGenericOpenGLRenderWindow* ViewportWidget::renderWindow() const {
    return d_->renderWindow;
}

void ViewportWidget::setFitBoundsProvider(FitBoundsProvider provider) {
    d_->fitBounds = std::move(provider);
}

void ViewportWidget::setCameraPreset(CameraPreset preset) {
    d_->preset = preset;
    double bounds[6];
    const bool haveBounds = d_->fitBounds && d_->fitBounds(bounds);
    detail::applyCameraPreset(d_->renderer, preset, haveBounds ? bounds : nullptr);
    update();
}

CameraPreset ViewportWidget::cameraPreset() const {
    return d_->preset;
}

void ViewportWidget::zoomToFit() {
    double bounds[6];
    const bool haveBounds = d_->fitBounds && d_->fitBounds(bounds);
    detail::fitCamera(d_->renderer, haveBounds ? bounds : nullptr);
    update();
}

void ViewportWidget::zoomToBounds(const double bounds[6]) {
    double copy[6];
    std::copy(bounds, bounds + 6, copy);
    detail::fitCamera(d_->renderer, copy);
    update();
}

void ViewportWidget::setParallelProjection(bool parallel) {
    d_->renderer->GetActiveCamera()->SetParallelProjection(parallel);
    zoomToFit();
}

bool ViewportWidget::parallelProjection() const {
    return d_->renderer->GetActiveCamera()->GetParallelProjection();
}

void ViewportWidget::setMultiSamples(int samples) {
    d_->renderWindow->SetMultiSamples(samples);
    update();
}

int ViewportWidget::multiSamples() const {
    return d_->renderWindow->GetMultiSamples();
}

CameraState ViewportWidget::cameraState() const {
    return detail::cameraState(d_->renderer);
}

void ViewportWidget::orbit(double degrees) {
    vtkCamera* camera = d_->renderer->GetActiveCamera();
    camera->Azimuth(degrees);
    camera->OrthogonalizeViewUp();
    d_->renderer->ResetCameraClippingRange();
    update();
}

bool ViewportWidget::setStereoMode(StereoMode mode, QString* problem) {
    vtkGenericOpenGLRenderWindow* rw = d_->renderWindow;
    switch (mode) {
    case StereoMode::Off:
        rw->StereoRenderOff();
        break;
    case StereoMode::Anaglyph:
        rw->SetStereoTypeToAnaglyph();
        rw->SetAnaglyphColorMask(4, 3); // red left, cyan right
        rw->StereoRenderOn();
        break;
    case StereoMode::SideBySide:
        rw->SetStereoTypeToSplitViewportHorizontal();
        rw->StereoRenderOn();
        break;
    case StereoMode::QuadBuffer:
        if (!context() || !context()->format().stereo()) {
            if (problem)
                *problem = tr("Quad-buffer stereo needs a display and graphics driver with a "
                              "stereo OpenGL visual (shutter glasses or a 3D projector); this "
                              "display has none. Anaglyph and side-by-side work everywhere.");
            return false;
        }
        rw->SetStereoTypeToCrystalEyes();
        rw->StereoRenderOn();
        break;
    }
    d_->stereo = mode;
    update();
    return true;
}

StereoMode ViewportWidget::stereoMode() const {
    return d_->stereo;
}

void ViewportWidget::renderNow() {
    if (!d_->initialized || !context())
        return;
    QOpenGLWidget::makeCurrent();
    paintGL();
    context()->functions()->glFinish();
    doneCurrent();
    update();
}

quint64 ViewportWidget::frameCount() const {
    return d_->frames;
}

void ViewportWidget::initializeGL() {
    vtkGenericOpenGLRenderWindow* rw = d_->renderWindow;
    rw->SetOwnContext(false);
    rw->SetFrameBlitModeToNoBlit();
    rw->SetReadyForRendering(true);
    rw->SetMapped(true);
    rw->SetIsCurrent(true);
    rw->OpenGLInitContext();
    const qreal dpr = devicePixelRatio();
    rw->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    d_->interactor->SetSize(rw->GetSize());
    d_->interactor->Initialize();
    d_->initialized = true;
}

void ViewportWidget::resizeGL(int w, int h) {
    const qreal dpr = devicePixelRatio();
    const int pw = static_cast<int>(w * dpr);
    const int ph = static_cast<int>(h * dpr);
    d_->renderWindow->SetSize(pw, ph);
    d_->interactor->SetSize(pw, ph);
    d_->renderer->ResetCameraClippingRange();
}

void ViewportWidget::paintGL() {
    vtkGenericOpenGLRenderWindow* rw = d_->renderWindow;
    vtkOpenGLState* state = rw->GetState();
    state->Reset();
    state->ResetFramebufferBindings();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    d_->renderer->ResetCameraClippingRange();
    rw->Render();
    state->Pop();

    // Blit VTK's frame into Qt's framebuffer, then force alpha to 1 (VTK leaves 0, and a grabbed
    // premultiplied image would be black).
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    const int* size = rw->GetSize();
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
    f->glDrawBuffers(1, &drawBuffer);
    vtkOpenGLFramebufferObject* source = rw->GetDisplayFramebuffer();
    if (!source || source->GetFBOIndex() == 0)
        source = rw->GetRenderFramebuffer();
    f->glBindFramebuffer(GL_READ_FRAMEBUFFER, source->GetFBOIndex());
    f->glReadBuffer(GL_COLOR_ATTACHMENT0);
    f->glDisable(GL_SCISSOR_TEST);
    f->glBlitFramebuffer(0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
    f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0.f, 0.f, 0.f, 1.f);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // Qt's and VTK's views of the GL state differ now; VTK re-reads it at the next Reset().
    ++d_->frames;
    emit frameRendered();
}

namespace {

struct VtkButtonEvents {
    unsigned long press;
    unsigned long release;
};

std::optional<VtkButtonEvents> buttonEvents(Qt::MouseButton button) {
    switch (button) {
    case Qt::LeftButton:
        return VtkButtonEvents{vtkCommand::LeftButtonPressEvent,
                               vtkCommand::LeftButtonReleaseEvent};
    case Qt::MiddleButton:
        return VtkButtonEvents{vtkCommand::MiddleButtonPressEvent,
                               vtkCommand::MiddleButtonReleaseEvent};
    // The right button opens context menus; zoom is the wheel (or Ctrl+Shift+drag).
    default:
        return std::nullopt;
    }
}

void setEventInformation(vtkRenderWindowInteractor* interactor, const QPointF& position,
                         Qt::KeyboardModifiers modifiers, qreal dpr, int repeat = 0) {
    const int x = static_cast<int>(position.x() * dpr);
    const int y = static_cast<int>(position.y() * dpr);
    interactor->SetEventInformationFlipY(x, y, (modifiers & Qt::ControlModifier) ? 1 : 0,
                                         (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

} // namespace

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    auto events = buttonEvents(event->button());
    if (!events || !d_->initialized)
        return QOpenGLWidget::mousePressEvent(event);
    setEventInformation(d_->interactor, event->position(), event->modifiers(), devicePixelRatio(),
                        event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
    d_->interactor->InvokeEvent(events->press, nullptr);
    event->accept();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    auto events = buttonEvents(event->button());
    if (!events || !d_->initialized)
        return QOpenGLWidget::mouseReleaseEvent(event);
    setEventInformation(d_->interactor, event->position(), event->modifiers(), devicePixelRatio());
    d_->interactor->InvokeEvent(events->release, nullptr);
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!d_->initialized)
        return;
    setEventInformation(d_->interactor, event->position(), event->modifiers(), devicePixelRatio());
    d_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
    event->accept();
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    if (!d_->initialized)
        return;
    setEventInformation(d_->interactor, event->position(), event->modifiers(), devicePixelRatio());
    const int delta = event->angleDelta().y();
    if (delta > 0)
        d_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
    else if (delta < 0)
        d_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, nullptr);
    event->accept();
}

void ViewportWidget::enterEvent(QEnterEvent* event) {
    if (d_->initialized)
        d_->interactor->InvokeEvent(vtkCommand::EnterEvent, nullptr);
    QOpenGLWidget::enterEvent(event);
}

void ViewportWidget::leaveEvent(QEvent* event) {
    if (d_->initialized)
        d_->interactor->InvokeEvent(vtkCommand::LeaveEvent, nullptr);
    QOpenGLWidget::leaveEvent(event);
}

} // namespace views
