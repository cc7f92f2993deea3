// SceneView: one viewport of the editor — a ViewportWidget showing the document through its own
// DocumentScene, with a title in the corner ("Perspective", "Top", ...), the shared selection
// highlighted, picking, and strings drawn as lines while the user interacts and as tubes at rest.
#pragma once

#include "views/PickResult.h"
#include "views/RenderQuality.h"
#include "views/ViewportWidget.h"

#include <QColor>
#include <QElapsedTimer>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

class QPainter;
class QPicture;
class QResizeEvent;
class QTimer;
class vtkTextActor;

namespace model {
class Document;
}

namespace views {

class DocumentScene;
class HoopMeshCache;
namespace detail {
class RenderPipeline;
}
class SelectionModel;

class SceneView : public ViewportWidget {
    Q_OBJECT
public:
    SceneView(const model::Document& document, SelectionModel* selection, const QString& title,
              CameraPreset preset, bool orthographic, QWidget* parent = nullptr,
              HoopMeshCache* meshes = nullptr);
    ~SceneView() override;

    QString title() const { return title_; }
    DocumentScene& scene() const { return *scene_; }
    /// What is under a widget position (logical pixels, origin top-left). While the rotation
    /// rings are shown, the nearest ring within a few pixels comes first (DocumentScene::pick).
    PickResult pickAt(const QPoint& widgetPos) const;
    /// The rotation ring nearest to a widget position within `tolerancePx` logical pixels, picked
    /// in screen space (DocumentScene::pickGizmo); no hit while the rings are hidden.
    PickResult pickGizmoAt(const QPoint& widgetPos, double tolerancePx = 8.0) const;
    /// The centre of what is selected (world mm), nullopt when nothing is. A drag that orbits
    /// turns about it; without a selection about the point under the cursor at the press.
    std::optional<Eigen::Vector3d> selectionCentre() const;

    /// The working plane of the Paint and Tongs tools: a gridded square around the sculpture at
    /// height `heightMm` (world z), drawn unless the view sees it edge-on.
    void showWorkingPlane(double heightMm);
    void hideWorkingPlane();
    bool workingPlaneShown() const { return workingPlane_.has_value(); }
    double workingPlaneHeight() const { return workingPlane_.value_or(0.0); }
    /// Shown and not edge-on in this view's camera (what the last frame drew).
    bool workingPlaneDrawn() const;
    /// Half the side (mm) and centre of the working plane's square.
    double workingPlaneHalfSize() const { return planeHalfSize_; }
    /// The world point under a widget position on the plane through `origin` with `normal`.
    bool pointOnPlane(const QPoint& widgetPos, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& normal, Eigen::Vector3d* world) const;
    /// The camera's view direction (unit, world).
    Eigen::Vector3d viewDirection() const;
    /// Widget position (logical pixels) of a world point.
    QPointF project(const Eigen::Vector3d& world) const;

    /// A 3D cursor as the views draw it: a ball at `point` (world mm) labelled `label`, with a
    /// drop line straight down to the ground and a round shadow on the ground beneath it.
    struct CursorMarker {
        Eigen::Vector3d point = Eigen::Vector3d::Zero();
        QString label;
        QColor colour = QColor(25, 190, 230);
    };
    /// 3D cursors (tracked hands, a 3D mouse); non-finite points are left out.
    void setCursorMarkers(const std::vector<CursorMarker>& markers);
    /// Unlabelled markers in the default colour at these world points.
    void setCursorMarkers(const std::vector<Eigen::Vector3d>& points);
    int cursorMarkerCount() const { return cursorMarkers_; }
    /// What the markers show now (for tests): labels in order, the ground height their drop
    /// lines and shadows reach.
    QStringList cursorMarkerLabels() const { return cursorLabels_; }
    double cursorMarkerGroundZ() const { return cursorGroundZ_; }

    /// A temporary polyline drawn over the scene (e.g. the Paint tool's stroke); empty clears it.
    void setOverlayPolyline(const std::vector<Eigen::Vector3d>& points);

    /// While interacting, strings are thin lines and hoops coarse meshes (fast); at rest strings
    /// become tubes (when enabled) and hoops full detail. endInteraction() returns to rest after a
    /// short pause, so a drag's frames stay fast.
    void setInteracting(bool interacting);
    void beginInteraction() { setInteracting(true); }
    void endInteraction();
    bool isInteracting() const { return interacting_; }
    void setTubesAtRest(bool enabled);
    /// Font size of the view's title (larger in presentation mode).
    void setLabelSize(int points);

    /// How the view renders (views/RenderQuality.h); edit (FXAA) unless set. Presentation draws a
    /// lit floor with shadow-mapped shadows and ambient occlusion instead of the projected shadow.
    void setRenderQuality(RenderQuality quality);
    RenderQuality renderQuality() const { return quality_; }
    /// Milliseconds the last frame took to render (0 before the first), and the median of the
    /// last few (what classroom mode compares with its frame budget).
    double lastFrameMs() const { return lastFrameMs_; }
    double recentFrameMs() const;

signals:
    /// Interaction started or ended in this view (the layout makes all views follow).
    void interactingChanged(bool interacting);

protected:
    void prepareFrame() override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void rebuildWorkingPlane();
    void applyRenderQuality();
    /// The cursors over the rendered view: shadow, drop line, ball and label.
    void paintCursorMarkers(QPainter& painter);
    /// Records the markers again and repaints the rectangles they left and now cover.
    void refreshCursorMarkers();
    /// Widget position of a world point; false when it is behind the camera or clipped.
    bool projectVisible(const Eigen::Vector3d& world, QPointF* widget) const;

    const model::Document& document_;
    SelectionModel* selection_ = nullptr;
    std::optional<double> workingPlane_;
    double planeHalfSize_ = 0.0;
    QString title_;
    DocumentScene* scene_ = nullptr;
    QTimer* restTimer_ = nullptr;
    struct Overlay;
    vtkTextActor* label_ = nullptr;
    std::unique_ptr<Overlay> overlay_;
    bool tubesAtRest_ = true;
    bool interacting_ = false;
    std::vector<CursorMarker> markers_;
    QWidget* cursorOverlay_ = nullptr;
    /// The markers as last drawn (recorded once per change, replayed by every overlay repaint)
    /// and the rectangle they cover: a move repaints the old and the new rectangle only.
    std::unique_ptr<QPicture> cursorPicture_;
    QRect cursorBounds_;
    unsigned long cursorCameraTime_ = 0; ///< camera MTime when the markers were painted
    int cursorMarkers_ = 0;
    QStringList cursorLabels_;
    double cursorGroundZ_ = 0.0;
    RenderQuality quality_ = RenderQuality::Edit;
    std::unique_ptr<detail::RenderPipeline> pipeline_;
    bool pipelineDirty_ = true; ///< the document changed: re-place the floor and the key light
    QElapsedTimer frameTimer_;
    double lastFrameMs_ = 0.0;
    std::vector<double> recentFrames_; ///< the last few frame times, ms (a ring)
    size_t recentNext_ = 0;
};

} // namespace views
