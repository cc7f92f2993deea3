// DocumentScene: the VTK picture of a model::Document — hoops as shaded swept solids, strings as
// lines coloured per stringing, sector holes, hooks with their strings, and the sculpture's shadow
// on the ground. It observes the document's change signals and rebuilds only what changed: a moved
// hoop only gets a new transform, its strings new end points; a reshaped hoop a new mesh.
// The drawing itself is done by one private representation per kind (views/src/Representation.h:
// hoops, strings, shadows, holes, hooks, rotation rings, selection outline); this class only hands
// them the document's signals, the view settings and the picks.
#pragma once

#include "model/Ids.h"
#include "views/PickResult.h"

#include <Eigen/Geometry>
#include <QColor>
#include <QObject>
#include <memory>
#include <vector>

class vtkRenderer;

namespace model {
class Document;
}

namespace views {

class HoopMeshCache;

class DocumentScene : public QObject {
    Q_OBJECT
public:
    /// Shows `document` in `renderer` (more renderers may be added; they share the actors).
    /// `meshes`, when given, is shared with other views of the same document (it must be created
    /// before this scene); without it the scene keeps its own.
    DocumentScene(const model::Document& document, vtkRenderer* renderer, QObject* parent = nullptr,
                  HoopMeshCache* meshes = nullptr);
    ~DocumentScene() override;

    void addRenderer(vtkRenderer* renderer);
    /// World bounds (mm) of what is shown, as xmin,xmax,ymin,ymax,zmin,zmax; false when empty.
    bool bounds(double out[6]) const;
    void setShadowsVisible(bool visible);

    /// Hides or shows a hoop with its shadow and holes.
    void setHoopVisible(model::HoopId hoop, bool visible);

    /// Highlights what `selection` holds, following its changes (nullptr: no highlight).
    void setSelection(const SelectionModel* selection);
    /// Strings as plain lines (fast, while the user drags) or as tubes of the string diameter.
    void setStringTubes(bool tubes);
    bool stringTubes() const;
    /// The least width (px) strings are drawn with, tubes or not (1; wider for a classroom).
    void setStringLineWidth(float pixels);
    float stringLineWidth() const;

    /// While the user drags or orbits, hoops are drawn from a coarse mesh (software GL spends
    /// most of a frame on the many small triangles of thin tubes); at rest, at full detail.
    void setInteractive(bool interactive);
    bool isInteractive() const;

    /// Colours a stringing's strings by tension (physics results): utilisation t / breaking load
    /// from blue (0) through yellow (0.5) to red (1 and more); slack strings grey. An empty list
    /// returns the stringing to its own colour.
    void setStringTensions(model::StringingId stringing, const std::vector<double>& tensionsN);
    void clearStringTensions();
    /// The colour a string of the given utilisation gets (for legends).
    static QColor tensionColour(double utilisation, bool slack);

    /// Shows hoops moved by `deltas` (design -> current, world mm; e.g. a running simulation)
    /// with their holes, strings and hook strings following, without changing the document.
    /// An empty list shows the design again.
    void setPoseOverrides(const std::vector<std::pair<model::HoopId, Eigen::Isometry3d>>& deltas);
    bool hasPoseOverrides() const;

    /// The Rotation tool's rings: three per hoop, around its local x, y and z axes (the paper's
    /// Figure 12). Picking a ring reports its hoop and axis.
    void setRotationGizmosVisible(bool visible);
    bool rotationGizmosVisible() const;
    /// Radius (mm) of a hoop's rotation rings.
    double gizmoRadius(model::HoopId hoop) const;
    /// Highlights one ring (wider, lighter) before the user drags it; an invalid hoop or an axis
    /// outside 0..2 highlights none.
    void setGizmoHover(model::HoopId hoop, int axis);
    model::HoopId gizmoHoverHoop() const;
    int gizmoHoverAxis() const; // -1: none
    /// The rotation ring nearest to display point (x, y) of `renderer`, in screen space: the
    /// distance in pixels to each ring's projected polyline, without the rings' back parts, and
    /// a ring seen nearly edge-on only when no other ring is that near. No hit beyond
    /// `tolerancePx` or while the rings are hidden. pick() uses it first while they are shown.
    PickResult pickGizmo(vtkRenderer* renderer, double x, double y, double tolerancePx) const;

    /// Selected hoops keep their colour and get an outline: an unlit band in outlineColour()
    /// edged in outlineEdgeColour() around their silhouette.
    bool isOutlined(model::HoopId hoop) const;
    static QColor outlineColour();
    static QColor outlineEdgeColour();

    /// What is under display point (x, y) (VTK display coordinates: pixels, origin bottom-left)
    /// in `renderer`, which must be one this scene was added to.
    PickResult pick(vtkRenderer* renderer, double x, double y) const;
    /// Before a frame: lays out what many changes left to do once (the merged holes, shadows and
    /// coarse hoops). SceneView calls it for its frames; pick() calls it itself.
    void prepareFrame() const;

    /// Counters for tests and benchmarks: how often hoop meshes / string sets were rebuilt.
    quint64 hoopMeshBuilds() const;
    quint64 stringingBuilds() const;
    /// How often the merged sector holes / hoop shadows were laid out anew (a moved hoop
    /// rewrites its points in place instead).
    quint64 holeLayouts() const;
    quint64 hoopShadowLayouts() const;
    /// How often the plain hoops' merged coarse mesh (drawn while interacting) was laid out anew.
    quint64 coarseHoopLayouts() const;

signals:
    /// Something visible changed; the owner re-renders.
    void changed();

private:
    struct Private;
    std::unique_ptr<Private> d_;
};

} // namespace views
