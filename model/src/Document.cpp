// Document: data access, raw edits and the change signals. Each raw edit updates the data, marks
// the affected cache entries stale (see DocumentGeometry.cpp for the recomputation) and emits the
// signals that name what changed. Structural edits (insert/erase) only mark the lookup tables
// stale.
#include "model/Document.h"

#include "DerivedCache.h"
#include "model/SculptFile.h"

#include <algorithm>

namespace model {

void DerivedCache::clear() {
    structureStale = true;
    hoops.clear();
    sectors.clear();
    stringings.clear();
}

void DerivedCache::rebuildStructure(const DocumentData& data) {
    hoopIndex.clear();
    sectorIndex.clear();
    stringingIndex.clear();
    hookIndex.clear();
    sectorsByHoop.clear();
    stringingsBySector.clear();
    hooksByHoop.clear();
    for (int i = 0; i < int(data.hoops.size()); ++i)
        hoopIndex.insert(data.hoops[i].id.value, i);
    for (int i = 0; i < int(data.sectors.size()); ++i) {
        sectorIndex.insert(data.sectors[i].id.value, i);
        sectorsByHoop[data.sectors[i].hoop.value].push_back(data.sectors[i].id);
    }
    for (int i = 0; i < int(data.stringings.size()); ++i) {
        const Stringing& s = data.stringings[i];
        stringingIndex.insert(s.id.value, i);
        stringingsBySector[s.from.value].push_back(s.id);
        if (s.to != s.from)
            stringingsBySector[s.to.value].push_back(s.id);
    }
    for (int i = 0; i < int(data.hooks.size()); ++i) {
        hookIndex.insert(data.hooks[i].id.value, i);
        hooksByHoop[data.hooks[i].hoop.value].push_back(data.hooks[i].id);
    }
    structureStale = false;
}

Document::Document(QObject* parent) : QObject(parent), cache_(std::make_unique<DerivedCache>()) {}

Document::~Document() = default;

namespace {
template <class Table>
int lookup(DerivedCache& cache, const DocumentData& data, Table DerivedCache::*table, quint64 id) {
    if (cache.structureStale)
        cache.rebuildStructure(data);
    return (cache.*table).value(id, -1);
}
template <class Id>
std::vector<Id> related(DerivedCache& cache, const DocumentData& data,
                        QHash<quint64, std::vector<Id>> DerivedCache::*table, quint64 id) {
    if (cache.structureStale)
        cache.rebuildStructure(data);
    return (cache.*table).value(id);
}
} // namespace

int Document::indexOf(HoopId id) const {
    return lookup(*cache_, data_, &DerivedCache::hoopIndex, id.value);
}
int Document::indexOf(SectorId id) const {
    return lookup(*cache_, data_, &DerivedCache::sectorIndex, id.value);
}
int Document::indexOf(StringingId id) const {
    return lookup(*cache_, data_, &DerivedCache::stringingIndex, id.value);
}
int Document::indexOf(HookId id) const {
    return lookup(*cache_, data_, &DerivedCache::hookIndex, id.value);
}

const Hoop* Document::hoop(HoopId id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &data_.hoops[i];
}
const Sector* Document::sector(SectorId id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &data_.sectors[i];
}
const Stringing* Document::stringing(StringingId id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &data_.stringings[i];
}
const Hook* Document::hook(HookId id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &data_.hooks[i];
}

std::vector<SectorId> Document::sectorsOf(HoopId hoop) const {
    return related(*cache_, data_, &DerivedCache::sectorsByHoop, hoop.value);
}
std::vector<StringingId> Document::stringingsOf(SectorId sector) const {
    return related(*cache_, data_, &DerivedCache::stringingsBySector, sector.value);
}
std::vector<HookId> Document::hooksOf(HoopId hoop) const {
    return related(*cache_, data_, &DerivedCache::hooksByHoop, hoop.value);
}

// --- Files
// ----------------------------------------------------------------------------------------

bool Document::load(const QString& path, QString* error) {
    SculptFile::ReadResult result = SculptFile::readFile(path);
    if (!result.ok) {
        if (error)
            *error = result.errors.join('\n');
        return false;
    }
    reset(std::move(result.data));
    return true;
}

bool Document::save(const QString& path, QString* error) {
    if (!SculptFile::writeFile(path, data_, error))
        return false;
    undoStack_.setClean();
    return true;
}

void Document::reset(DocumentData data) {
    undoStack_.clear();
    data_ = std::move(data);
    quint64 maxId = 0;
    for (const auto& h : data_.hoops)
        maxId = std::max(maxId, h.id.value);
    for (const auto& s : data_.sectors)
        maxId = std::max(maxId, s.id.value);
    for (const auto& s : data_.stringings)
        maxId = std::max(maxId, s.id.value);
    for (const auto& h : data_.hooks)
        maxId = std::max(maxId, h.id.value);
    data_.nextId = std::max(data_.nextId, maxId + 1);
    cache_->clear();
    undoStack_.setClean();
    emit documentReset();
}

// --- Raw edits
// ------------------------------------------------------------------------------------

void Document::structureChanged() {
    cache_->structureStale = true;
}

void Document::insertHoop(int index, const Hoop& hoop) {
    index = std::clamp(index, 0, int(data_.hoops.size()));
    data_.hoops.insert(data_.hoops.begin() + index, hoop);
    cache_->hoops.erase(hoop.id.value);
    structureChanged();
    emit hoopAdded(hoop.id);
}

void Document::eraseHoop(HoopId id) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops.erase(data_.hoops.begin() + i);
    cache_->hoops.erase(id.value);
    structureChanged();
    emit hoopRemoved(id);
}

void Document::setHoopPose(HoopId id, const Pose& pose) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops[i].pose = pose;
    hoopMoved(id);
}

void Document::hoopMoved(HoopId id) {
    emit hoopPoseChanged(id);
    for (SectorId sector : sectorsOf(id))
        sectorHolesMoved(sector, false);
    for (HookId hook : hooksOf(id))
        emit hookChanged(hook);
}

void Document::sectorHolesMoved(SectorId id, bool shapeChanged) {
    SectorEntry& entry = cache_->sectors[id.value];
    entry.worldStale = true;
    if (shapeChanged)
        entry.localStale = true;
    for (StringingId s : stringingsOf(id)) {
        StringingEntry& stringingEntry = cache_->stringings[s.value];
        stringingEntry.stringsStale = true;
        if (shapeChanged)
            stringingEntry.pairsStale = true;
    }
    emit sectorChanged(id);
    for (StringingId s : stringingsOf(id))
        emit stringingChanged(s);
}

void Document::setHoopShape(HoopId id, const HoopShape& shape, bool fromFreehand) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops[i].shape = shape;
    data_.hoops[i].fromFreehand = fromFreehand;
    cache_->hoops[id.value].solidStale = true;
    emit hoopGeometryChanged(id);
    for (SectorId sector : sectorsOf(id))
        sectorHolesMoved(sector, true);
    for (HookId hook : hooksOf(id))
        emit hookChanged(hook);
}

void Document::setHoopAppearance(HoopId id, const QString& name, const QColor& colour) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops[i].name = name;
    data_.hoops[i].colour = colour;
    emit hoopAppearanceChanged(id);
}

void Document::setHoopFinish(HoopId id, const QString& finish) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops[i].finish = finish;
    emit hoopAppearanceChanged(id);
}

void Document::setHoopDensity(HoopId id, double densityGPerCm3) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hoops[i].densityGPerCm3 = densityGPerCm3;
    emit hoopMaterialChanged(id);
}

void Document::insertSector(int index, const Sector& sector) {
    index = std::clamp(index, 0, int(data_.sectors.size()));
    data_.sectors.insert(data_.sectors.begin() + index, sector);
    cache_->sectors.erase(sector.id.value);
    structureChanged();
    emit sectorAdded(sector.id);
}

void Document::eraseSector(SectorId id) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.sectors.erase(data_.sectors.begin() + i);
    cache_->sectors.erase(id.value);
    structureChanged();
    emit sectorRemoved(id);
}

void Document::replaceSector(const Sector& sector) {
    const int i = indexOf(sector.id);
    if (i < 0)
        return;
    if (data_.sectors[i].hoop != sector.hoop)
        structureChanged();
    data_.sectors[i] = sector;
    sectorHolesMoved(sector.id, true);
}

void Document::insertStringing(int index, const Stringing& stringing) {
    index = std::clamp(index, 0, int(data_.stringings.size()));
    data_.stringings.insert(data_.stringings.begin() + index, stringing);
    cache_->stringings.erase(stringing.id.value);
    structureChanged();
    emit stringingAdded(stringing.id);
}

void Document::eraseStringing(StringingId id) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.stringings.erase(data_.stringings.begin() + i);
    cache_->stringings.erase(id.value);
    structureChanged();
    emit stringingRemoved(id);
}

void Document::replaceStringing(const Stringing& stringing) {
    const int i = indexOf(stringing.id);
    if (i < 0)
        return;
    Stringing& current = data_.stringings[i];
    if (current.from != stringing.from || current.to != stringing.to)
        structureChanged();
    current = stringing;
    StringingEntry& entry = cache_->stringings[stringing.id.value];
    entry.pairsStale = entry.stringsStale = true;
    emit stringingChanged(stringing.id);
}

void Document::insertHook(int index, const Hook& hook) {
    index = std::clamp(index, 0, int(data_.hooks.size()));
    data_.hooks.insert(data_.hooks.begin() + index, hook);
    structureChanged();
    emit hookAdded(hook.id);
}

void Document::eraseHook(HookId id) {
    const int i = indexOf(id);
    if (i < 0)
        return;
    data_.hooks.erase(data_.hooks.begin() + i);
    structureChanged();
    emit hookRemoved(id);
}

void Document::replaceHook(const Hook& hook) {
    const int i = indexOf(hook.id);
    if (i < 0)
        return;
    if (data_.hooks[i].hoop != hook.hoop)
        structureChanged();
    data_.hooks[i] = hook;
    emit hookChanged(hook.id);
}

void Document::setScene(const Scene& scene) {
    data_.scene = scene;
    emit sceneChanged();
}

} // namespace model
