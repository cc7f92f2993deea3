// The Qt 6 <-> VTK adapter (see ViewportWidget.h). Why it is built this way is recorded in
// docs/ARCHITECTURE.md: VTK renders into its own framebuffer in the view's own offscreen OpenGL
// context (made current through QOpenGLContext on VTK's request), alpha is forced to 1, and the
// frame is read back into a QImage that paintEvent copies. A window without QOpenGLWidgets is
// flushed by damaged rectangles, not composed as a whole by OpenGL at every repaint.
#include "views/ViewportWidget.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "SceneDecorations.h"
#include "ViewRenderer.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QPaintEvent>
#include <QPainter>
#include <QWheelEvent>

namespace views {

namespace {

Eigen::Vector3d toEigen(const double v[3]) {
    return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// VTK's trackball camera, with the turntable orbit for perspective views and a pivot.
class OrbitInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
    static OrbitInteractorStyle* New();
    vtkTypeMacro(OrbitInteractorStyle, vtkInteractorStyleTrackballCamera);

    OrbitStyle orbitStyle = OrbitStyle::Turntable;
    std::optional<Eigen::Vector3d> pivot; // for the current drag; nullopt: the focal point
    /// Clamp of the turntable's tilt: the view direction stays this many degrees off the pole.
    static constexpr double kPoleMarginDeg = 2.0;

    void Rotate() override {
        if (!CurrentRenderer)
            return;
        vtkRenderWindowInteractor* rwi = Interactor;
        const int dx = rwi->GetEventPosition()[0] - rwi->GetLastEventPosition()[0];
        const int dy = rwi->GetEventPosition()[1] - rwi->GetLastEventPosition()[1];
        const int* size = CurrentRenderer->GetRenderWindow()->GetSize();
        // The same speeds as VTK's trackball: degrees per pixel.
        const double azimuthDeg = dx * (-20.0 / std::max(1, size[0])) * MotionFactor;
        double elevationDeg = dy * (-20.0 / std::max(1, size[1])) * MotionFactor;
        vtkCamera* camera = CurrentRenderer->GetActiveCamera();
        const Eigen::Vector3d position = toEigen(camera->GetPosition());
        const Eigen::Vector3d focal = toEigen(camera->GetFocalPoint());
        const Eigen::Vector3d up = toEigen(camera->GetViewUp()).normalized();
        const Eigen::Vector3d forward = (focal - position).normalized();
        const Eigen::Vector3d centre = pivot.value_or(focal);
        const double deg = std::numbers::pi / 180.0;
        const bool turntable =
            orbitStyle == OrbitStyle::Turntable && !camera->GetParallelProjection();
        Eigen::Matrix3d rotation;
        if (turntable) {
            const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
            // Tilt: the camera's elevation above the horizon stays within the poles' margins.
            const double elevation = std::asin(std::clamp(-forward.z(), -1.0, 1.0)) / deg;
            const double limit = 90.0 - kPoleMarginDeg;
            elevationDeg = std::clamp(elevation + elevationDeg, -limit, limit) -
                           std::clamp(elevation, -limit, limit);
            const Eigen::Matrix3d yaw = Eigen::AngleAxisd(azimuthDeg * deg, z).toRotationMatrix();
            Eigen::Vector3d axis = (-(yaw * forward)).cross(z);
            if (axis.norm() < 1e-9) // looking straight down or up: the camera's own right axis
                axis = (-(yaw * forward)).cross(yaw * up);
            rotation = Eigen::AngleAxisd(elevationDeg * deg, axis.normalized()) * yaw;
        } else {
            const Eigen::Matrix3d yaw = Eigen::AngleAxisd(azimuthDeg * deg, up).toRotationMatrix();
            const Eigen::Vector3d axis = (-forward).cross(up).normalized();
            rotation = Eigen::AngleAxisd(elevationDeg * deg, yaw * axis) * yaw;
        }
        const Eigen::Vector3d newPosition = centre + rotation * (position - centre);
        const Eigen::Vector3d newFocal = centre + rotation * (focal - centre);
        camera->SetPosition(newPosition.data());
        camera->SetFocalPoint(newFocal.data());
        const Eigen::Vector3d newForward = (newFocal - newPosition).normalized();
        // Turntable: no roll, world Z stays vertical on screen. Trackball: the up turns along.
        const Eigen::Vector3d newUp =
            turntable && newForward.cross(Eigen::Vector3d::UnitZ()).norm() > 1e-6
                ? Eigen::Vector3d::UnitZ()
                : Eigen::Vector3d(rotation * up);
        camera->SetViewUp(newUp.data());
        camera->OrthogonalizeViewUp();
        if (AutoAdjustCameraClippingRange)
            CurrentRenderer->ResetCameraClippingRange();
        if (rwi->GetLightFollowCamera())
            CurrentRenderer->UpdateLightsGeometryToFollowCamera();
        rwi->Render();
    }
};
vtkStandardNewMacro(OrbitInteractorStyle);

} // namespace

struct ViewportWidget::Private {
    // The view's own OpenGL context (sharing with the application's, as every view's does) on an
    // offscreen surface: VTK renders into its own framebuffer object there. Declared first, so
    // that it outlives the VTK objects below (their destructors may still reach for it).
    std::unique_ptr<QOpenGLContext> context;
    std::unique_ptr<QOffscreenSurface> surface;
    vtkNew<vtkGenericOpenGLRenderWindow> renderWindow;
    vtkNew<detail::ViewRenderer> renderer; // VTK's, freeing an idle FXAA filter
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<OrbitInteractorStyle> style;
    PivotProvider pivotProvider;
    std::optional<Eigen::Vector3d> lastPivot;
    vtkNew<vtkCallbackCommand> makeCurrentCallback;
    vtkNew<vtkCallbackCommand> isCurrentCallback;
    vtkNew<vtkCallbackCommand> renderRequestCallback;
    CameraPreset preset = CameraPreset::Iso;
    StereoMode stereo = StereoMode::Off;
    FitBoundsProvider fitBounds;
    bool initialized = false;
    bool contextFailed = false;
    QString problem;   ///< why no context could be made or used
    QImage frame;      ///< the last rendered frame, device pixels
    bool stale = true; ///< what VTK draws changed since `frame` was rendered
    quint64 frames = 0;

    bool makeCurrent() {
        return context && (QOpenGLContext::currentContext() == context.get() ||
                           context->makeCurrent(surface.get()));
    }

    // Head-tracked viewing (setHeadTrackedFrustum): applied before every pass the renderer draws.
    struct Frustum {
        Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
        Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
        double focalDistance = 1.0;
    };
    std::optional<Frustum> head;
    std::optional<std::pair<Frustum, Frustum>> eyes; ///< left, right
    std::optional<CameraState> beforeHead;           ///< the camera to go back to
    vtkNew<vtkCallbackCommand> headCallback;
    std::pair<Eigen::Matrix4d, Eigen::Matrix4d> renderedEyes[2] = {
        {Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()},
        {Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()}};
};

namespace {

Eigen::Matrix4d toEigen(vtkMatrix4x4* m) {
    Eigen::Matrix4d out;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out(r, c) = m->GetElement(r, c);
    return out;
}

// Sets the camera to render with `view` and `projection`: its position, focal point and view-up
// from the view matrix (VTK builds its own, orthonormal, view matrix from them), and an explicit
// projection that makes up the difference, so that projection · view is the requested one.
void applyFrustum(vtkCamera* camera, const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                  double focalDistance) {
    const Eigen::Matrix3d rotation = view.topLeftCorner<3, 3>();
    const Eigen::Vector3d eye = -rotation.inverse() * view.topRightCorner<3, 1>();
    const Eigen::Vector3d back = rotation.row(2).transpose().normalized();
    const Eigen::Vector3d up = rotation.row(1).transpose().normalized();
    const Eigen::Vector3d focal = eye - back * focalDistance;
    camera->SetPosition(eye.data());
    camera->SetFocalPoint(focal.data());
    camera->SetViewUp(up.data());
    const Eigen::Matrix4d vtkView = toEigen(camera->GetViewTransformMatrix());
    const Eigen::Matrix4d explicitProjection = projection * view * vtkView.inverse();
    vtkNew<vtkMatrix4x4> matrix;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            matrix->SetElement(r, c, explicitProjection(r, c));
    camera->SetExplicitProjectionTransformMatrix(matrix);
    camera->UseExplicitProjectionTransformMatrixOn();
    // The clipping range the projection implies (VTK's pickers and depth read-back use it).
    const double a = projection(2, 2), b = projection(2, 3);
    const double nearPlane = b / (a - 1.0), farPlane = b / (a + 1.0);
    if (std::isfinite(nearPlane) && std::isfinite(farPlane) && nearPlane > 0 &&
        farPlane > nearPlane)
        camera->SetClippingRange(nearPlane, farPlane);
}

// The interactor's Render() is disabled: it only marks the frame stale, and paintEvent renders.
void requestRender(vtkObject*, unsigned long, void* clientData, void*) {
    static_cast<ViewportWidget*>(clientData)->requestRender();
}

} // namespace

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent), d_(new Private) {
    // paintEvent covers every pixel with the frame: Qt need not clear what is beneath.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(160, 120);

    d_->renderWindow->SetMultiSamples(0);
    d_->renderWindow->AddRenderer(d_->renderer);
    d_->renderWindow->SetInteractor(d_->interactor);
    d_->interactor->SetRenderWindow(d_->renderWindow);
    d_->interactor->SetInteractorStyle(d_->style);
    d_->interactor->EnableRenderOff();

    // VTK asks for its context through these: the view's own context on its offscreen surface.
    d_->makeCurrentCallback->SetCallback([](vtkObject*, unsigned long, void* clientData, void*) {
        static_cast<Private*>(clientData)->makeCurrent();
    });
    d_->makeCurrentCallback->SetClientData(d_.get());
    d_->renderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, d_->makeCurrentCallback);
    d_->isCurrentCallback->SetCallback(
        [](vtkObject*, unsigned long, void* clientData, void* callData) {
            auto* d = static_cast<Private*>(clientData);
            *static_cast<bool*>(callData) =
                d->context && QOpenGLContext::currentContext() == d->context.get();
        });
    d_->isCurrentCallback->SetClientData(d_.get());
    d_->renderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, d_->isCurrentCallback);
    d_->renderRequestCallback->SetCallback(&views::requestRender);
    d_->renderRequestCallback->SetClientData(this);
    d_->interactor->AddObserver(vtkCommand::RenderEvent, d_->renderRequestCallback);
    // Before each pass of the renderer (both eyes in stereo): the head-tracked frustum of that eye.
    d_->headCallback->SetCallback([](vtkObject*, unsigned long, void* clientData, void*) {
        auto* d = static_cast<Private*>(clientData);
        if (!d->head)
            return;
        vtkCamera* camera = d->renderer->GetActiveCamera();
        const bool stereo = d->renderWindow->GetStereoRender() && d->eyes;
        const bool left = camera->GetLeftEye() != 0;
        const auto& frustum = !stereo ? *d->head : (left ? d->eyes->first : d->eyes->second);
        applyFrustum(camera, frustum.view, frustum.projection, frustum.focalDistance);
        if (stereo)
            d->renderedEyes[left ? 0 : 1] = {toEigen(camera->GetModelViewTransformMatrix()),
                                             toEigen(camera->GetProjectionTransformMatrix(
                                                 d->renderer->GetTiledAspectRatio(), -1, 1))};
    });
    d_->headCallback->SetClientData(d_.get());
    d_->renderer->AddObserver(vtkCommand::StartEvent, d_->headCallback);

    detail::addSceneDecorations(d_->renderer);
    detail::applyCameraPreset(d_->renderer, d_->preset);
}

ViewportWidget::~ViewportWidget() {
    // Release VTK's GL resources while the context still exists.
    if (d_->initialized && d_->makeCurrent()) {
        d_->renderWindow->Finalize();
        d_->context->doneCurrent();
    }
    d_->renderWindow->RemoveObserver(d_->makeCurrentCallback);
    d_->renderWindow->RemoveObserver(d_->isCurrentCallback);
    d_->interactor->RemoveObserver(d_->renderRequestCallback);
    d_->renderer->RemoveObserver(d_->headCallback);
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
    requestRender();
}

CameraPreset ViewportWidget::cameraPreset() const {
    return d_->preset;
}

void ViewportWidget::zoomToFit() {
    double bounds[6];
    const bool haveBounds = d_->fitBounds && d_->fitBounds(bounds);
    detail::fitCamera(d_->renderer, haveBounds ? bounds : nullptr);
    requestRender();
}

void ViewportWidget::zoomToBounds(const double bounds[6]) {
    double copy[6];
    std::copy(bounds, bounds + 6, copy);
    detail::fitCamera(d_->renderer, copy);
    requestRender();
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
    requestRender();
}

int ViewportWidget::multiSamples() const {
    return d_->renderWindow->GetMultiSamples();
}

CameraState ViewportWidget::cameraState() const {
    return detail::cameraState(d_->renderer);
}

void ViewportWidget::setCameraState(const CameraState& state) {
    detail::applyCameraState(d_->renderer, state);
    d_->renderer->ResetCameraClippingRange();
    requestRender();
}

void ViewportWidget::setOrbitStyle(OrbitStyle style) {
    d_->style->orbitStyle = style;
}

OrbitStyle ViewportWidget::orbitStyle() const {
    return d_->style->orbitStyle;
}

void ViewportWidget::setOrbitPivotProvider(PivotProvider provider) {
    d_->pivotProvider = std::move(provider);
}

std::optional<Eigen::Vector3d> ViewportWidget::orbitPivot() const {
    return d_->lastPivot;
}

void ViewportWidget::orbit(double degrees) {
    vtkCamera* camera = d_->renderer->GetActiveCamera();
    camera->Azimuth(degrees);
    camera->OrthogonalizeViewUp();
    d_->renderer->ResetCameraClippingRange();
    requestRender();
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
        // The views render offscreen and are shown as images (so that a window repaint copies
        // pixels instead of composing every view with OpenGL): no stereo visual is behind them.
        if (problem)
            *problem = tr("Quad-buffer stereo needs a full-screen window on a stereo OpenGL "
                          "visual (shutter glasses or a 3D projector), which the editor's views "
                          "do not use. Anaglyph and side-by-side work everywhere.");
        return false;
    }
    d_->stereo = mode;
    requestRender();
    return true;
}

StereoMode ViewportWidget::stereoMode() const {
    return d_->stereo;
}

void ViewportWidget::setHeadTrackedFrustum(const Eigen::Matrix4d& view,
                                           const Eigen::Matrix4d& projection,
                                           double focalDistance) {
    if (!view.allFinite() || !projection.allFinite() ||
        std::abs(view.topLeftCorner<3, 3>().determinant()) < 1e-12)
        return; // nothing sensible to show: keep the last frustum
    if (!d_->head)
        d_->beforeHead = cameraState();
    d_->head = Private::Frustum{view, projection, focalDistance > 0 ? focalDistance : 1.0};
    applyFrustum(d_->renderer->GetActiveCamera(), view, projection, d_->head->focalDistance);
    requestRender();
}

void ViewportWidget::setHeadTrackedEyes(const Eigen::Matrix4d& leftView,
                                        const Eigen::Matrix4d& leftProjection,
                                        const Eigen::Matrix4d& rightView,
                                        const Eigen::Matrix4d& rightProjection) {
    const double focal = d_->head ? d_->head->focalDistance : 1.0;
    d_->eyes = std::make_pair(Private::Frustum{leftView, leftProjection, focal},
                              Private::Frustum{rightView, rightProjection, focal});
    requestRender();
}

void ViewportWidget::clearHeadTrackedFrustum() {
    if (!d_->head)
        return;
    d_->head.reset();
    d_->eyes.reset();
    vtkCamera* camera = d_->renderer->GetActiveCamera();
    camera->UseExplicitProjectionTransformMatrixOff();
    if (d_->beforeHead)
        detail::applyCameraState(d_->renderer, *d_->beforeHead);
    d_->beforeHead.reset();
    d_->renderer->ResetCameraClippingRange();
    requestRender();
}

bool ViewportWidget::headTracked() const {
    return d_->head.has_value();
}

Eigen::Matrix4d ViewportWidget::viewMatrix() const {
    return toEigen(d_->renderer->GetActiveCamera()->GetModelViewTransformMatrix());
}

Eigen::Matrix4d ViewportWidget::projectionMatrix() const {
    return toEigen(d_->renderer->GetActiveCamera()->GetProjectionTransformMatrix(
        d_->renderer->GetTiledAspectRatio(), -1, 1));
}

std::pair<Eigen::Matrix4d, Eigen::Matrix4d>
ViewportWidget::renderedEyeMatrices(bool leftEye) const {
    return d_->renderedEyes[leftEye ? 0 : 1];
}

void ViewportWidget::requestRender() {
    d_->stale = true;
    update();
}

void ViewportWidget::renderNow() {
    renderFrame();
    update();
}

QImage ViewportWidget::grabFramebuffer() {
    renderFrame();
    return d_->frame;
}

quint64 ViewportWidget::frameCount() const {
    return d_->frames;
}

bool ViewportWidget::ensureContext() {
    if (d_->initialized)
        return true;
    if (d_->contextFailed)
        return false;
    auto context = std::make_unique<QOpenGLContext>();
    context->setFormat(QSurfaceFormat::defaultFormat());
    context->setShareContext(QOpenGLContext::globalShareContext());
    auto surface = std::make_unique<QOffscreenSurface>(screen());
    if (context->create()) {
        surface->setFormat(context->format());
        surface->create();
    }
    if (!context->isValid() || !surface->isValid() || !context->makeCurrent(surface.get())) {
        d_->contextFailed = true;
        d_->problem = tr("This view cannot draw: no OpenGL 3.2 context could be made or used on "
                         "this display. Run on a desktop (X11 or Wayland) with OpenGL drivers "
                         "(Mesa's llvmpipe will do).");
        return false;
    }
    d_->context = std::move(context);
    d_->surface = std::move(surface);
    vtkGenericOpenGLRenderWindow* rw = d_->renderWindow;
    rw->SetOwnContext(false);
    rw->SetFrameBlitModeToNoBlit();
    rw->SetReadyForRendering(true);
    rw->SetMapped(true);
    rw->SetIsCurrent(true);
    rw->OpenGLInitContext();
    const QSize pixels = devicePixels();
    rw->SetSize(pixels.width(), pixels.height());
    d_->interactor->SetSize(rw->GetSize());
    d_->interactor->Initialize();
    d_->initialized = true;
    return true;
}

QSize ViewportWidget::devicePixels() const {
    // One rounding everywhere (render window, read-back, the paint's staleness test): with a
    // fractional scale two roundings would differ by a pixel and every repaint would render.
    const qreal dpr = devicePixelRatio();
    return QSize(std::max(1, int(width() * dpr)), std::max(1, int(height() * dpr)));
}

void ViewportWidget::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    // The render window takes the new size at the next frame (renderFrame), as with
    // QOpenGLWidget's resizeGL: until then projecting and picking agree with the frame on screen
    // and with what was drawn for it (a gizmo sized in pixels, say).
    d_->stale = true;
}

void ViewportWidget::renderFrame() {
    if (!ensureContext() || !d_->makeCurrent())
        return;
    vtkGenericOpenGLRenderWindow* rw = d_->renderWindow;
    // The size follows the widget's device pixels (a move to a screen of another scale, too).
    const qreal dpr = devicePixelRatio();
    const QSize pixels = devicePixels();
    const int pw = pixels.width(), ph = pixels.height();
    if (rw->GetSize()[0] != pw || rw->GetSize()[1] != ph) {
        rw->SetSize(pw, ph);
        d_->interactor->SetSize(pw, ph);
    }
    vtkOpenGLState* state = rw->GetState();
    state->Reset();
    state->ResetFramebufferBindings();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    prepareFrame();
    d_->renderer->ResetCameraClippingRange();
    rw->Render();
    state->Pop();

    // Read VTK's frame back with alpha forced to 1 (VTK leaves 0): BGRA bytes are QImage's RGB32
    // on a little-endian machine, which the raster backing store copies without conversion.
    QOpenGLExtraFunctions* f = d_->context->extraFunctions();
    const int* size = rw->GetSize();
    vtkOpenGLFramebufferObject* source = rw->GetDisplayFramebuffer();
    if (!source || source->GetFBOIndex() == 0)
        source = rw->GetRenderFramebuffer();
    f->glBindFramebuffer(GL_FRAMEBUFFER, source->GetFBOIndex());
    f->glDisable(GL_SCISSOR_TEST);
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0.f, 0.f, 0.f, 1.f);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    f->glReadBuffer(GL_COLOR_ATTACHMENT0);
    if (d_->frame.width() != size[0] || d_->frame.height() != size[1] || !d_->frame.isDetached())
        d_->frame = QImage(size[0], size[1], QImage::Format_RGB32);
    f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    f->glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    f->glReadPixels(0, 0, size[0], size[1], GL_BGRA, GL_UNSIGNED_BYTE, d_->frame.bits());
    f->glBindFramebuffer(GL_FRAMEBUFFER, 0);
    d_->frame.mirror(false, true); // GL's rows run bottom-up
    d_->frame.setDevicePixelRatio(dpr);
    // Qt's and VTK's views of the GL state differ now; VTK re-reads it at the next Reset().
    d_->stale = false;
    ++d_->frames;
    emit frameRendered();
}

void ViewportWidget::paintEvent(QPaintEvent* event) {
    if (d_->stale || d_->frame.isNull() || d_->frame.size() != devicePixels())
        renderFrame();
    QPainter painter(this);
    if (d_->frame.isNull()) {
        painter.fillRect(rect(), QColor(60, 60, 66));
        painter.setPen(Qt::white);
        painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                         d_->problem.isEmpty() ? tr("No OpenGL: this view cannot draw.")
                                               : d_->problem);
        return;
    }
    // Only the damaged rectangles are copied (a moving cursor marker repaints a few of them).
    painter.setCompositionMode(QPainter::CompositionMode_Source);
    for (const QRect& r : event->region()) {
        const qreal dpr = d_->frame.devicePixelRatio();
        const QRectF source(r.x() * dpr, r.y() * dpr, r.width() * dpr, r.height() * dpr);
        painter.drawImage(QRectF(r), d_->frame, source);
    }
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
    if (!events || !d_->initialized || d_->head)
        return QWidget::mousePressEvent(event);
    if (event->button() == Qt::LeftButton) {
        // The pivot of this drag: asked for once, at the press, and remembered for the view.
        std::optional<Eigen::Vector3d> pivot;
        if (d_->pivotProvider)
            pivot = d_->pivotProvider(event->position().toPoint());
        if (!pivot) {
            double focal[3];
            d_->renderer->GetActiveCamera()->GetFocalPoint(focal);
            d_->style->pivot.reset();
            d_->lastPivot = toEigen(focal);
        } else {
            d_->style->pivot = pivot;
            d_->lastPivot = pivot;
        }
    }
    setEventInformation(d_->interactor, event->position(), event->modifiers(), devicePixelRatio(),
                        event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
    d_->interactor->InvokeEvent(events->press, nullptr);
    event->accept();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    auto events = buttonEvents(event->button());
    if (!events || !d_->initialized || d_->head)
        return QWidget::mouseReleaseEvent(event);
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
    if (!d_->initialized || d_->head)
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
    QWidget::enterEvent(event);
}

void ViewportWidget::leaveEvent(QEvent* event) {
    if (d_->initialized)
        d_->interactor->InvokeEvent(vtkCommand::LeaveEvent, nullptr);
    QWidget::leaveEvent(event);
}

} // namespace views
