// Document: the sculpture being edited. It owns the DocumentData (hoops, sectors, stringings,
// hooks, scene — each in order of addition), the QUndoStack every edit goes through, and a cache of
// the derived geometry (swept solids in hoop-local coordinates, anchor holes, strings) recomputed
// only for what changed. Views read it through the const accessors and listen to its signals; tools
// edit it only by pushing commands (model/commands/*.h) onto undoStack(). The "raw edits" below are
// the primitives those commands use: they keep the cache and the signals right but check nothing.
#pragma once

#include "model/Patterns.h"
#include "model/Types.h"

#include <Eigen/Geometry>
#include <QObject>
#include <QUndoStack>
#include <memory>
#include <vector>

namespace model {

/// One derived string: which holes it joins, its world end points (mm) and its length (mm).
struct StringSegment {
    AnchorPair holes;
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    double length = 0.0;
};

class DerivedCache;

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    QUndoStack& undoStack() { return undoStack_; }

    // --- The data, in order of addition -------------------------------------------------------
    const DocumentData& data() const { return data_; }
    const Scene& scene() const { return data_.scene; }
    const std::vector<Hoop>& hoops() const { return data_.hoops; }
    const std::vector<Sector>& sectors() const { return data_.sectors; }
    const std::vector<Stringing>& stringings() const { return data_.stringings; }
    const std::vector<Hook>& hooks() const { return data_.hooks; }

    /// nullptr when there is no such object.
    const Hoop* hoop(HoopId id) const;
    const Sector* sector(SectorId id) const;
    const Stringing* stringing(StringingId id) const;
    const Hook* hook(HookId id) const;
    /// Position in order of addition, -1 when absent.
    int indexOf(HoopId id) const;
    int indexOf(SectorId id) const;
    int indexOf(StringingId id) const;
    int indexOf(HookId id) const;

    /// Related objects, each in order of addition.
    std::vector<SectorId> sectorsOf(HoopId hoop) const;
    std::vector<StringingId> stringingsOf(SectorId sector) const;
    std::vector<HookId> hooksOf(HoopId hoop) const;

    // --- Derived geometry (cached; computed on first use after a change) ------------------------
    // Returned references stay valid until that object is edited or removed (or the document is
    // reset); read them again after a change signal.
    /// The hoop's solid in hoop-local coordinates. When the shape cannot be swept, a small default
    /// solid stands in and solidError() says why.
    const sweep::HoopSolid& solid(HoopId id) const;
    QString solidError(HoopId id) const;
    /// Local -> world transform of the hoop (identity for an unknown id).
    Eigen::Isometry3d hoopTransform(HoopId id) const;
    /// Hole positions of a sector in hoop-local and in world coordinates, hole 0 first.
    const std::vector<Vec3>& localAnchorPoints(SectorId id) const;
    const std::vector<Vec3>& anchorPoints(SectorId id) const;
    /// The hole pairs and the world strings of a stringing, in string order.
    const std::vector<AnchorPair>& anchorPairs(StringingId id) const;
    const std::vector<StringSegment>& strings(StringingId id) const;
    /// World point where a hook's string is tied to its hoop.
    Vec3 hookAttachmentPoint(HookId id) const;
    /// World bounding box (mm) of hoop surfaces, strings and hooks; empty when there is nothing.
    Eigen::AlignedBox3d bounds() const;
    int stringCount() const;
    double totalStringLength() const; // mm, strings of all stringings (hook strings not included)
    /// Brings every stale cache entry up to date now (otherwise done lazily by the accessors).
    void updateDerived() const;
    /// How many times a solid has been swept since construction (for tests and benchmarks).
    quint64 solidBuildCount() const;

    // --- Files ----------------------------------------------------------------------------------
    /// Loads a `.sculpt` file. On failure the document is untouched and *error lists the
    /// problems, one per line, each naming the JSON path. On success the undo stack is cleared.
    bool load(const QString& path, QString* error = nullptr);
    /// Saves atomically and deterministically; marks the undo stack clean on success.
    bool save(const QString& path, QString* error = nullptr);
    /// Replaces everything (clears the undo stack) and emits documentReset().
    void reset(DocumentData data);

    // --- Raw edits, for commands only -----------------------------------------------------------
    quint64 allocateId() { return data_.nextId++; }
    void insertHoop(int index, const Hoop& hoop);
    void eraseHoop(HoopId id); // its sectors, stringings and hooks must be gone already
    void setHoopPose(HoopId id, const Pose& pose);
    void setHoopShape(HoopId id, const HoopShape& shape, bool fromFreehand);
    void setHoopAppearance(HoopId id, const QString& name, const QColor& colour);
    void setHoopDensity(HoopId id, double densityGPerCm3);
    void setHoopFinish(HoopId id, const QString& finish); // emits hoopAppearanceChanged
    void insertSector(int index, const Sector& sector);
    void eraseSector(SectorId id); // its stringings must be gone already
    void replaceSector(const Sector& sector);
    void insertStringing(int index, const Stringing& stringing);
    void eraseStringing(StringingId id);
    void replaceStringing(const Stringing& stringing);
    void insertHook(int index, const Hook& hook);
    void eraseHook(HookId id);
    void replaceHook(const Hook& hook);
    void setScene(const Scene& scene);

signals:
    void hoopAdded(model::HoopId id);
    void hoopRemoved(model::HoopId id);
    void hoopGeometryChanged(model::HoopId id);   // curve, profile or sweep options: new solid
    void hoopPoseChanged(model::HoopId id);       // moved: the solid is the same
    void hoopAppearanceChanged(model::HoopId id); // name, colour or finish
    void hoopMaterialChanged(model::HoopId id);   // density
    void sectorAdded(model::SectorId id);
    void sectorRemoved(model::SectorId id);
    void sectorChanged(model::SectorId id); // its fields, or its holes moved with the hoop
    void stringingAdded(model::StringingId id);
    void stringingRemoved(model::StringingId id);
    void stringingChanged(model::StringingId id); // its fields, or its strings moved
    void hookAdded(model::HookId id);
    void hookRemoved(model::HookId id);
    void hookChanged(model::HookId id); // its fields, or its hoop moved
    void sceneChanged();
    void documentReset(); // everything replaced (load, reset)

private:
    void hoopMoved(HoopId id); // signals + cache for a pose change
    void sectorHolesMoved(SectorId id, bool shapeChanged);
    void structureChanged();

    DocumentData data_;
    QUndoStack undoStack_;
    std::unique_ptr<DerivedCache> cache_;
};

} // namespace model
