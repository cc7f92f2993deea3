// ViewLayout: the CAD layout of four viewports — perspective plus top, front and side
// orthographic — or one of them alone. It tracks the active view (the last one clicked), which the
// View menu's camera actions apply to.
#pragma once

#include "model/Ids.h"
#include "views/CameraPreset.h"
#include "views/ViewportWidget.h"

#include <Eigen/Geometry>
#include <QSet>
#include <vector>

#include <QList>
#include <QWidget>

class QGridLayout;

namespace model {
class Document;
}

namespace views {

class SceneView;
class HoopMeshCache;
class SelectionModel;

class ViewLayout : public QWidget {
    Q_OBJECT
public:
    ViewLayout(const model::Document& document, SelectionModel* selection,
               QWidget* parent = nullptr);

    const QList<SceneView*>& views() const { return views_; }
    /// The hoop meshes the four views share.
    HoopMeshCache& meshes() const { return *meshes_; }
    SceneView* activeView() const { return active_; }
    void setActiveView(SceneView* view);

    bool isSingleView() const { return single_; }
    /// Shows only the active view (true) or all four (false).
    void setSingleView(bool single);

    /// Zoom to fit in every view.
    void zoomAllToFit();
    /// Frame a part (or any box, world mm) in every view, keeping each view's direction.
    void frameBox(const Eigen::AlignedBox3d& box);
    void setMultiSamples(int samples);
    void setShadowsVisible(bool visible);
    void setTubesAtRest(bool enabled);
    /// Large view titles for presentations in class.
    void setLargeLabels(bool large);
    /// Strings at least kThickStringPixels wide in every view (classroom mode), or 1 px.
    void setThickStrings(bool thick);
    static constexpr float kThickStringPixels = 4.0f;
    /// Physics results shown in every view (see DocumentScene).
    void setStringTensions(model::StringingId stringing, const std::vector<double>& tensionsN);
    void clearStringTensions();
    void setPoseOverrides(const std::vector<std::pair<model::HoopId, Eigen::Isometry3d>>& deltas);

    /// Frames `box` (world mm) in the active view when its projected size there is smaller than
    /// `fraction` of the view (width and height both); returns whether it framed. E.g. after
    /// selecting a part in the outliner that is a speck in the view.
    bool frameIfSmall(const Eigen::AlignedBox3d& box, double fraction = 0.1);
    /// The four views' cameras (in views() order), e.g. saved on entering presentation mode and
    /// given back to setCameraStates() on leaving it; a list of another length is ignored.
    std::vector<CameraState> cameraStates() const;
    void setCameraStates(const std::vector<CameraState>& states);
    /// Turntable (default) or trackball orbit in every perspective view (see OrbitStyle).
    void setOrbitStyle(OrbitStyle style);
    OrbitStyle orbitStyle() const { return orbitStyle_; }
    /// The Paint and Tongs tools' working plane at height `heightMm`, in every view that does
    /// not see it edge-on (SceneView::showWorkingPlane).
    void showWorkingPlane(double heightMm);
    void hideWorkingPlane();
    /// Highlights one rotation ring in every view (DocumentScene::setGizmoHover).
    void setGizmoHover(model::HoopId hoop, int axis);

    /// Hides or shows a hoop (with its holes) in every view; not saved, not undone.
    void setHoopVisible(model::HoopId hoop, bool visible);
    bool isHoopVisible(model::HoopId hoop) const;

signals:
    void activeViewChanged(views::SceneView* view);
    void layoutChanged(bool single);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void relayout();

    QList<SceneView*> views_;
    SceneView* active_ = nullptr;
    bool single_ = false;
    QSet<quint64> hidden_;
    QGridLayout* grid_ = nullptr;
    HoopMeshCache* meshes_ = nullptr;
    OrbitStyle orbitStyle_ = OrbitStyle::Turntable;
};

} // namespace views
