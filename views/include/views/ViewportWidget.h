// ViewportWidget: a Qt 6 widget that hosts a VTK render window (Debian's VTK Qt widget is Qt 5
// only, so this is the project's own adapter). VTK renders into its own framebuffer in an offscreen
// OpenGL context when the frame is stale; the widget paints the frame it read back as an image, so
// a repaint that is not a new frame (a moving 3D cursor over it, an expose) costs a copy of the
// damaged pixels only. It forwards mouse and wheel input to VTK's camera interaction and offers the
// standard camera presets.
#pragma once

#include "views/CameraPreset.h"

#include <Eigen/Core>
#include <QImage>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

class vtkRenderer;
class vtkGenericOpenGLRenderWindow;

namespace views {

/// Stereo viewing for projection walls and 3D displays, as the original virtual environment had.
enum class StereoMode { Off, Anaglyph, SideBySide, QuadBuffer };

/// How a left-button drag orbits a perspective view. Turntable (the default): a sideways drag
/// turns about the world Z axis, a vertical drag tilts about the camera's right axis, world Z
/// stays vertical on screen and the view never flips over the pole. Trackball: VTK's free
/// rotation (it rolls). Orthographic views always orbit as a trackball.
enum class OrbitStyle { Turntable, Trackball };

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    explicit ViewportWidget(QWidget* parent = nullptr);
    ~ViewportWidget() override;

    /// The renderer scene content is added to (ground grid and axes are already there).
    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;

    /// Where "fit" should look: fills xmin,xmax,ymin,ymax,zmin,zmax (world mm) and returns true, or
    /// returns false to fit everything visible (the ground grid included).
    using FitBoundsProvider = std::function<bool(double bounds[6])>;
    void setFitBoundsProvider(FitBoundsProvider provider);

    void setCameraPreset(CameraPreset preset);
    CameraPreset cameraPreset() const;
    /// Fits the camera to the visible content, keeping the view direction.
    void zoomToFit();
    /// Fits the camera to the box xmin,xmax,ymin,ymax,zmin,zmax (world mm), keeping the direction.
    void zoomToBounds(const double bounds[6]);
    /// Orthographic (CAD top/front/side views) or perspective projection.
    void setParallelProjection(bool parallel);
    bool parallelProjection() const;

    /// Multisampling samples for anti-aliasing (0 = off). Costs about 4x in software GL.
    void setMultiSamples(int samples);
    int multiSamples() const;

    /// The current camera (to export this view at another resolution).
    CameraState cameraState() const;

    /// Sets the camera (position, focal point, up, projection), e.g. to restore one saved with
    /// cameraState() when leaving presentation mode.
    void setCameraState(const CameraState& state);

    /// Turns the camera about the scene's vertical axis (degrees), e.g. for a turntable.
    void orbit(double degrees);

    void setOrbitStyle(OrbitStyle style);
    OrbitStyle orbitStyle() const;
    /// Where a drag pressed at a widget position (logical pixels) orbits about; nullopt: the
    /// camera's focal point. SceneView sets one (the selection's centre, or the point under the
    /// cursor).
    using PivotProvider = std::function<std::optional<Eigen::Vector3d>(const QPoint& widgetPos)>;
    void setOrbitPivotProvider(PivotProvider provider);
    /// The pivot of the last orbit drag in this view (world mm); nullopt before the first.
    std::optional<Eigen::Vector3d> orbitPivot() const;

    /// Returns false with a reason when the display cannot show the mode (quad-buffer stereo needs
    /// a stereo-capable OpenGL visual).
    bool setStereoMode(StereoMode mode, QString* problem = nullptr);
    StereoMode stereoMode() const;

    /// Head-tracked (fish-tank VR) viewing: the camera renders with this view matrix (world mm →
    /// eye space, right-handed, looking down -z) and projection (eye → clip, OpenGL conventions,
    /// e.g. input::headtracking::offAxisView's) instead of its own, re-applied at every frame,
    /// until clearHeadTrackedFrustum(). The camera's position, focal point (`focalDistance` mm
    /// ahead) and view-up follow the view matrix, so picking, lights and project() agree. Mouse
    /// orbit and zoom are off meanwhile (the head moves the camera).
    void setHeadTrackedFrustum(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                               double focalDistance = 1.0);
    /// Per-eye matrices for the stereo modes: VTK's left and right passes take these (its own eye
    /// shear is off with an explicit projection); without them, or with stereo off, both passes
    /// use setHeadTrackedFrustum's. Side-by-side squeezes each eye's full frustum into half the
    /// width (as side-by-side 3D displays expect).
    void setHeadTrackedEyes(const Eigen::Matrix4d& leftView, const Eigen::Matrix4d& leftProjection,
                            const Eigen::Matrix4d& rightView,
                            const Eigen::Matrix4d& rightProjection);
    /// Back to the normal camera, as it was before head tracking began.
    void clearHeadTrackedFrustum();
    bool headTracked() const;
    /// The camera's matrices as VTK renders with them: world → eye (its model-view matrix) and
    /// eye → clip at this viewport's aspect. Their product is the head-tracked frustum's exactly.
    Eigen::Matrix4d viewMatrix() const;
    Eigen::Matrix4d projectionMatrix() const;
    /// What the last rendered stereo pass of an eye used (view, projection); identity before one.
    std::pair<Eigen::Matrix4d, Eigen::Matrix4d> renderedEyeMatrices(bool leftEye) const;

    /// Marks the frame stale and schedules a repaint, which renders it. Every change to what VTK
    /// draws (camera, actors, quality) ends with this; a plain QWidget::update() repaints the last
    /// frame without rendering.
    void requestRender();

    /// Renders one frame now, synchronously, and reads it back (benchmarks, tests); the widget
    /// shows it at its next repaint.
    void renderNow();

    /// Renders a frame now and returns it (device pixels, the widget's device pixel ratio set);
    /// a null image when OpenGL is unavailable (the view then paints why).
    QImage grabFramebuffer();

    /// Number of frames rendered so far (for tests and benchmarks).
    quint64 frameCount() const;

signals:
    void frameRendered();

protected:
    /// Called in paintGL before VTK renders (e.g. to show what depends on the camera).
    virtual void prepareFrame() {}
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    bool ensureContext();
    void renderFrame();
    /// The widget's size in device pixels, as the frame is rendered.
    QSize devicePixels() const;

    struct Private;
    std::unique_ptr<Private> d_;
};

} // namespace views
