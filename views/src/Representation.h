// Private to views/: the parts a DocumentScene is made of (as FreeCAD's view providers). Each
// Representation draws one kind of thing — hoops, strings, sector holes, hooks, shadows, the
// Rotation tool's rings, the selection outline — and updates its own VTK actors when the
// DocumentScene hands it a document change. They share one SceneContext: the document, the
// renderers, the selection, the hidden hoops, the simulated poses and the level of detail.
#pragma once

#include "model/Ids.h"
#include "model/Types.h"
#include "views/PickResult.h"

#include <Eigen/Geometry>
#include <QColor>
#include <QPointer>
#include <QSet>

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <unordered_map>
#include <utility>
#include <vector>

class vtkActor;
class vtkCellArray;
class vtkIdTypeArray;
class vtkMatrix4x4;
class vtkPoints;
class vtkPolyData;
class vtkProp;
class vtkProperty;
class vtkRenderer;
class vtkTubeFilter;

namespace model {
class Document;
}

namespace views {
class HoopMeshCache;
class SelectionModel;
} // namespace views

namespace views::detail {

/// The colour of selected strings, holes and hooks, and of the band of the hoops' outline.
inline const QColor kHighlight(255, 170, 0);
constexpr double kShadowLift = 0.3; // mm above the ground, against z-fighting with the grid

using Segments = std::vector<std::pair<model::Vec3, model::Vec3>>;

void setMatrix(vtkMatrix4x4* target, const Eigen::Matrix4d& m);
/// Straight-down projection onto the ground plane: a cheap shadow that shows where the ground is.
Eigen::Matrix4d groundProjection(double groundZ);
void setColour(vtkProperty* property, const QColor& colour);
vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data);
/// Opaque, in a grey a little darker than the ground: translucent actors would switch VTK to
/// order-independent translucency, several extra full-window passes per frame.
vtkSmartPointer<vtkActor> makeShadowActor(vtkPolyData* data, double darkness);
/// Replaces `target`'s points and lines by the segments (in place: mappers keep their input).
void fillLines(vtkPolyData* target, const Segments& segments);
/// Appends the cells of `polys` to a cell array's (offsets, connectivity), each point id moved by
/// `firstPoint` (a mesh merged into a larger poly-data).
void appendPolys(vtkCellArray* polys, vtkIdType firstPoint, vtkIdTypeArray* offsets,
                 vtkIdTypeArray* connectivity);
/// Writes `source`'s points transformed by `m` into `target` from `first` on.
void writeTransformedPoints(vtkPoints* source, const Eigen::Matrix4d& m, vtkPoints* target,
                            vtkIdType first);

/// What every representation of one DocumentScene shares.
struct SceneContext {
    explicit SceneContext(const model::Document& doc) : document(doc) {}

    const model::Document& document;
    HoopMeshCache* meshes = nullptr;
    std::vector<vtkRenderer*> renderers;
    QPointer<const SelectionModel> selection;
    QSet<quint64> hiddenHoops;
    // Simulated motion shown without touching the document: design -> current, world mm.
    std::unordered_map<model::HoopId, Eigen::Isometry3d> deltas;
    bool shadows = true;
    bool interactive = false;     // coarse meshes and plain lines while the user drags or orbits
    float stringLineWidth = 1.0f; // px, the least width a string is drawn with (classroom: wider)

    Eigen::Isometry3d delta(model::HoopId id) const;
    /// The hoop's local -> world matrix as shown (pose override included).
    Eigen::Matrix4d hoopMatrix(model::HoopId id) const;
    model::HoopId hoopOfSector(model::SectorId id) const;
    double groundZ() const;
    bool selected(const SelectionItem& item) const;
    bool hoopHidden(model::HoopId id) const { return hiddenHoops.contains(id.value); }
    void addProp(vtkProp* prop) const;
    void removeProp(vtkProp* prop) const;
};

enum class HoopChange { Added, Geometry, Pose, Appearance, Removed };

/// One kind of thing drawn for the document. DocumentScene calls these in a fixed order (hoops,
/// strings, shadows, holes, hooks, rings, selection), so a later one may read an earlier one.
class Representation {
public:
    explicit Representation(SceneContext& context) : ctx_(context) {}
    virtual ~Representation() = default;
    Representation(const Representation&) = delete;
    Representation& operator=(const Representation&) = delete;

    /// Every prop this representation has in its renderers now.
    virtual std::vector<vtkProp*> props() const = 0;
    /// A renderer was added to the scene: show the props there too.
    virtual void attach(vtkRenderer* renderer);
    /// Everything may have changed (a new document, the scene's settings): rebuild.
    virtual void documentChanged() = 0;
    virtual void hoopChanged(model::HoopId, HoopChange) {}
    virtual void sectorChanged(model::SectorId) {}
    virtual void stringingChanged(model::StringingId) {}
    virtual void hookChanged(model::HookId) {}
    virtual void selectionChanged() {}
    /// SceneContext::deltas changed.
    virtual void posesChanged() {}
    /// SceneContext::hiddenHoops changed for this hoop.
    virtual void hoopVisibilityChanged(model::HoopId) {}
    /// SceneContext::interactive or SceneContext::shadows changed.
    virtual void setLevelOfDetail(bool /*interactive*/) {}
    /// Before a frame is drawn or a pick made: work put off until then (a merged poly-data laid
    /// out once after many changes, not once per change).
    virtual void prepare() {}
    /// When `prop` (found by the scene's picker, `cell` its cell) is one of this
    /// representation's, fills `result` and returns true.
    virtual bool pick(vtkProp* /*prop*/, vtkIdType /*cell*/, PickResult& /*result*/) const {
        return false;
    }

protected:
    SceneContext& ctx_;
};

/// Hoops as shaded swept solids: the full mesh at rest, the coarse one while interacting; a hoop
/// with a finish in VTK's PBR (Finish.h). While interacting, the coarse meshes of the plain hoops
/// (no finish) are drawn merged, as the strings are: one poly-data in world coordinates with
/// per-point colours, one actor (on llvmpipe each draw costs about 30 microseconds; the stress
/// sculpture has 1,000 hoops). A moved hoop rewrites its points and normals in place, a recoloured
/// one its colours; anything else lays the merged mesh out again, before it is next drawn.
class HoopRepresentation : public Representation {
public:
    explicit HoopRepresentation(SceneContext& context);
    ~HoopRepresentation() override;
    std::vector<vtkProp*> props() const override;
    /// Also switches the renderer's finish lighting (Finish.h) as the document needs it.
    void attach(vtkRenderer* renderer) override;
    void documentChanged() override;
    void hoopChanged(model::HoopId id, HoopChange change) override;
    /// A stringing's finish may need the finish lighting (Finish.h): switched here.
    void stringingChanged(model::StringingId id) override;
    void posesChanged() override;
    void hoopVisibilityChanged(model::HoopId id) override;
    void setLevelOfDetail(bool interactive) override;
    void prepare() override;
    bool pick(vtkProp* prop, vtkIdType cell, PickResult& result) const override;

    /// Picking works on the full meshes: shows them (not the coarse ones) until called with false.
    void forceFullDetail(bool full);
    quint64 meshBuilds() const { return meshBuilds_; }
    /// How often the merged coarse hoops were laid out anew (tests).
    quint64 coarseLayouts() const { return coarseLayouts_; }
    /// The merged coarse hoops (world mm, point colours), laid out when needed.
    vtkPolyData* mergedCoarse();

private:
    struct Actors {
        vtkSmartPointer<vtkActor> solid;
        vtkSmartPointer<vtkActor> solidLod;
    };
    struct Range {
        vtkIdType first = 0; // first point in merged_
        vtkIdType count = 0;
    };
    void build(model::HoopId id);
    void remove(model::HoopId id);
    void updateTransform(model::HoopId id, Actors& actors);
    void updateAppearance(model::HoopId id, Actors& actors);
    void applyDetail(model::HoopId id, Actors& actors);
    /// Whether `id` is drawn in the merged coarse mesh (shown, no finish).
    bool merges(model::HoopId id) const;
    void layoutMerged();
    bool writeMergedPoints(model::HoopId id, const Range& range);
    void writeMergedColours(model::HoopId id, const Range& range);
    void applyMergedDetail();

    std::unordered_map<model::HoopId, Actors> hoops_;
    vtkSmartPointer<vtkPolyData> merged_;
    vtkSmartPointer<vtkActor> mergedActor_;
    std::unordered_map<model::HoopId, Range> mergedRanges_;
    bool mergedStale_ = true; // lay out before the merged mesh is next shown
    bool forceFull_ = false;
    quint64 meshBuilds_ = 0;
    quint64 coarseLayouts_ = 0;
};

/// Strings: every string of the scene in one poly-data (two points and one line cell each, in
/// document order of the stringings), drawn by one actor with StringLineMapper — at their true
/// diameter, shaded as cylinders, or as anti-aliased lines whose alpha is the pixel's coverage
/// when thinner than a pixel — with per-point colours: the stringing's colour (or its finish's),
/// the highlight when selected, or tension colours. A change of a stringing rewrites its range in
/// place (a new layout only when the number of strings changes); the camera never rebuilds it.
class StringingRepresentation : public Representation {
public:
    explicit StringingRepresentation(SceneContext& context);
    ~StringingRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void attach(vtkRenderer* renderer) override;
    void documentChanged() override;
    void stringingChanged(model::StringingId id) override;
    void selectionChanged() override;
    void posesChanged() override;
    bool pick(vtkProp* prop, vtkIdType cell, PickResult& result) const override;

    /// Tubes: strings at their true diameter (the default at rest); without: hairlines of one
    /// pixel. Either way the same geometry, so switching costs nothing.
    void setTubes(bool tubes);
    bool tubes() const { return tubes_; }
    void setTensions(model::StringingId id, const std::vector<double>& tensionsN);
    void clearTensions();
    /// Re-reads SceneContext::stringLineWidth (the least width).
    void widthChanged();
    /// The strings' actor is drawn after every other prop of its renderers: its coverage
    /// blends over what is behind it (see StringLineMapper.h). Cheap when it already is.
    void keepLast();
    /// One stringing's lines (world mm), shared with their shadows; nullptr when not shown.
    vtkPolyData* lines(model::StringingId id) const;
    /// Every string of the scene: two points per string (point scalars: colours; point array
    /// StringLineMapper::widthArrayName(): radius mm and least half width px).
    vtkPolyData* allStrings() const;
    /// The range of `id`'s strings in allStrings() as (first cell, count); (-1, 0) when none.
    std::pair<vtkIdType, vtkIdType> range(model::StringingId id) const;
    quint64 builds() const { return builds_; }
    /// How often the merged poly-data was laid out anew (strings added or removed).
    quint64 layouts() const { return layouts_; }

private:
    struct Entry {
        vtkSmartPointer<vtkPolyData> lines; // this stringing's, for its shadow
        vtkIdType first = 0;                // its first cell in all_
        vtkIdType count = 0;
    };
    void update(model::StringingId id);
    void layout();
    void writeGeometry(const Entry& entry);
    void writeAppearance(model::StringingId id, const Entry& entry);
    void markModified();

    std::unordered_map<model::StringingId, Entry> stringings_;
    std::vector<model::StringingId> order_; // the stringings in all_, in order of `first`
    std::unordered_map<model::StringingId, std::vector<double>> tensions_;
    vtkSmartPointer<vtkPolyData> all_;
    vtkSmartPointer<vtkActor> actor_;
    bool tubes_ = false;
    quint64 builds_ = 0;
    quint64 layouts_ = 0;
};

/// The sculpture's shadow straight down on the ground: hoops (coarse while interacting) and
/// strings (only at rest: as many lines again). The hoops' shadows are merged, as the strings
/// are: every shown hoop's full mesh projected onto the ground in one poly-data, the coarse ones
/// in another, one actor each (on llvmpipe each draw costs about 30 microseconds; large.sculpt
/// has 50 hoops). A moved hoop rewrites its points in place; anything else lays them out again.
class ShadowRepresentation : public Representation {
public:
    ShadowRepresentation(SceneContext& context, const StringingRepresentation& strings);
    ~ShadowRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void documentChanged() override;
    void hoopChanged(model::HoopId id, HoopChange change) override;
    void stringingChanged(model::StringingId id) override;
    void posesChanged() override;
    void hoopVisibilityChanged(model::HoopId id) override;
    void setLevelOfDetail(bool interactive) override;
    void prepare() override;
    /// How often the hoops' shadows were laid out anew (tests: a moved hoop rewrites in place).
    quint64 layouts() const { return layouts_; }
    /// The merged hoop shadows: full detail (0) or coarse (1).
    vtkPolyData* hoopShadows(int coarse) const;

private:
    struct Merged {
        vtkSmartPointer<vtkPolyData> data;
        vtkSmartPointer<vtkActor> actor;
    };
    struct Range {
        vtkIdType first[2] = {0, 0}; // first point in hoops_[k]
        vtkIdType count[2] = {0, 0};
    };
    void layoutHoops();
    /// Writes `id`'s projected points into its range; false when the mesh no longer fits it.
    bool writeHoop(model::HoopId id, const Range& range);
    void applyDetail();

    const StringingRepresentation& strings_;
    Merged hoops_[2];
    std::unordered_map<model::HoopId, Range> ranges_;
    std::unordered_map<model::StringingId, vtkSmartPointer<vtkActor>> stringings_;
    bool stale_ = true; // lay the hoops' shadows out at the next prepare()
    quint64 layouts_ = 0;
};

/// Sector holes as points, all of the scene's in two poly-datas (one actor each): the holes of
/// unselected sectors, and the larger highlighted ones of selected sectors. One line cell from a
/// hole to itself per hole, drawn as points; a picked cell is found in the sectors' ranges. A
/// sector's change rewrites its range in place while its number of holes stays; anything else
/// lays the two poly-datas out again (a few microseconds per hole). One actor instead of one per
/// sector: on llvmpipe each draw costs about 30 microseconds, and large.sculpt has 98 sectors.
class SectorRepresentation : public Representation {
public:
    explicit SectorRepresentation(SceneContext& context);
    ~SectorRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void documentChanged() override;
    void sectorChanged(model::SectorId id) override;
    void selectionChanged() override;
    void posesChanged() override;
    void hoopVisibilityChanged(model::HoopId id) override;
    bool pick(vtkProp* prop, vtkIdType cell, PickResult& result) const override;
    void prepare() override;
    /// How often the holes were laid out anew (tests: a moved hoop rewrites in place).
    quint64 layouts() const { return layouts_; }

private:
    struct Range {
        int group = 0; // 0: unselected, 1: selected
        vtkIdType first = 0;
        vtkIdType count = 0;
    };
    struct Group {
        vtkSmartPointer<vtkPolyData> points;
        vtkSmartPointer<vtkActor> actor;
        std::vector<model::SectorId> sectorOfCell;
    };
    void layout();
    Segments holesOf(const model::Sector& sector) const;
    Group groups_[2];
    std::unordered_map<model::SectorId, Range> ranges_;
    bool stale_ = true; // lay the holes out at the next prepare()
    quint64 layouts_ = 0;
};

/// Hooks: a rope's string to its fixed point with a cross there; a pin's larger cross.
class HookRepresentation : public Representation {
public:
    using Representation::Representation;
    ~HookRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void documentChanged() override;
    void hoopChanged(model::HoopId id, HoopChange change) override;
    void hookChanged(model::HookId id) override;
    void selectionChanged() override;
    void posesChanged() override;
    bool pick(vtkProp* prop, vtkIdType cell, PickResult& result) const override;

private:
    struct Actors {
        vtkSmartPointer<vtkPolyData> lines;
        vtkSmartPointer<vtkActor> actor;
    };
    void update(model::HookId id);
    void remove(model::HookId id);
    void updateAppearance(model::HookId id, Actors& actors);
    std::unordered_map<model::HookId, Actors> hooks_;
};

/// The Rotation tool's rings: three per hoop, around its local x, y and z axes, picked in screen
/// space (the nearest visible ring to the cursor), the one under the cursor highlighted.
class GizmoRepresentation : public Representation {
public:
    using Representation::Representation;
    ~GizmoRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void documentChanged() override;
    void hoopChanged(model::HoopId id, HoopChange change) override;
    void posesChanged() override;
    void hoopVisibilityChanged(model::HoopId id) override;

    void setVisible(bool visible);
    bool visible() const { return visible_; }
    double radius(model::HoopId id);
    void setHover(model::HoopId id, int axis);
    model::HoopId hoverHoop() const { return hoverHoop_; }
    int hoverAxis() const { return hoverAxis_; }
    /// The ring nearest to display point (x, y) of `renderer` within `tolerancePx` pixels.
    PickResult pickScreen(vtkRenderer* renderer, double x, double y, double tolerancePx);

private:
    struct Rings {
        vtkSmartPointer<vtkActor> rings[3];
        double radius = 50.0;
    };
    Rings& ensure(model::HoopId id);
    void remove(model::HoopId id);
    void updateTransform(model::HoopId id, Rings& rings);
    void updateAppearance(model::HoopId id, Rings& rings);

    std::unordered_map<model::HoopId, Rings> hoops_;
    bool visible_ = false;
    model::HoopId hoverHoop_;
    int hoverAxis_ = -1;
};

/// The outline of selected hoops: two shells around the solid, offset along its normals and seen
/// from inside (front faces culled), so they show only as a rim around the silhouette — an
/// orange band edged in near-black, unlit. Lighting cannot make a hoop's own colour look like
/// that, whatever the colour.
class SelectionRepresentation : public Representation {
public:
    using Representation::Representation;
    ~SelectionRepresentation() override;
    std::vector<vtkProp*> props() const override;
    void documentChanged() override;
    void hoopChanged(model::HoopId id, HoopChange change) override;
    void selectionChanged() override;
    void posesChanged() override;
    void hoopVisibilityChanged(model::HoopId id) override;
    void setLevelOfDetail(bool interactive) override;

    static QColor edgeColour() { return QColor(20, 16, 40); }
    bool outlined(model::HoopId id) const { return hoops_.count(id) != 0; }

private:
    struct Outline {
        vtkSmartPointer<vtkActor> band, edge, bandLod, edgeLod;
    };
    void build(model::HoopId id);
    void remove(model::HoopId id);
    void updateTransform(model::HoopId id, Outline& outline);
    void applyDetail(model::HoopId id, Outline& outline);
    std::unordered_map<model::HoopId, Outline> hoops_;
};

} // namespace views::detail
