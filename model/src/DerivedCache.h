// DerivedCache: the Document's private bookkeeping — id -> position lookups,
// who-is-attached-to-whom lists (rebuilt lazily after structural edits), and the derived geometry
// entries with their staleness flags: the swept solid per hoop (local coordinates), holes per
// sector (local and world), hole pairs and world strings per stringing. Not part of the public API.
#pragma once

#include "model/Document.h"

#include <QHash>
#include <optional>
#include <unordered_map>

namespace model {

struct HoopEntry {
    std::optional<sweep::HoopSolid> solid;
    QString error;
    bool solidStale = true;
};

struct SectorEntry {
    std::vector<Vec3> local;
    std::vector<Vec3> world;
    bool localStale = true;
    bool worldStale = true;
};

struct StringingEntry {
    std::vector<AnchorPair> pairs;
    std::vector<StringSegment> strings;
    bool pairsStale = true;
    bool stringsStale = true;
};

class DerivedCache {
public:
    // Structure index (valid when !structureStale).
    bool structureStale = true;
    QHash<quint64, int> hoopIndex, sectorIndex, stringingIndex, hookIndex;
    QHash<quint64, std::vector<SectorId>> sectorsByHoop;
    QHash<quint64, std::vector<StringingId>> stringingsBySector;
    QHash<quint64, std::vector<HookId>> hooksByHoop;

    // Geometry. Node-based maps: a reference to an entry stays valid while other entries come
    // and go, so accessors can hand out references to cached vectors.
    std::unordered_map<quint64, HoopEntry> hoops;
    std::unordered_map<quint64, SectorEntry> sectors;
    std::unordered_map<quint64, StringingEntry> stringings;
    quint64 solidBuilds = 0;

    void rebuildStructure(const DocumentData& data);
    void clear();
};

} // namespace model
