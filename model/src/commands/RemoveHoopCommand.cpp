// RemoveHoopCommand: plans the deletion (eraser rule) when made, applies it in redo(), puts every
// object back at its old index in undo(). See the header and docs/MODEL.md for the rule.
#include "model/commands/RemoveHoopCommand.h"

#include <QSet>
#include <algorithm>

namespace model {
namespace {

using SectorPair = QPair<quint64, quint64>; // unordered: smaller id first

SectorPair pairKey(SectorId a, SectorId b) {
    return {std::min(a.value, b.value), std::max(a.value, b.value)};
}

/// First sector of the first remaining hoop after `removed` (wrapping), skipping `survivor`.
SectorId nextRemainingSector(const Document& document, HoopId removed, HoopId survivor) {
    const auto& hoops = document.hoops();
    const int start = document.indexOf(removed);
    const int count = int(hoops.size());
    for (int step = 1; step < count; ++step) {
        const Hoop& candidate = hoops[(start + step) % count];
        if (candidate.id == survivor)
            continue;
        const std::vector<SectorId> sectors = document.sectorsOf(candidate.id);
        if (!sectors.empty())
            return sectors.front();
    }
    return {};
}

} // namespace

RemoveHoopCommand::RemoveHoopCommand(Document& document, HoopId hoop)
    : QUndoCommand(QObject::tr("Remove hoop")), document_(document) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        setObsolete(true);
        return;
    }
    hoop_ = {document.indexOf(hoop), *h};
    QSet<quint64> doomedSectors;
    for (SectorId s : document.sectorsOf(hoop)) {
        doomedSectors.insert(s.value);
        sectors_.push_back({document.indexOf(s), *document.sector(s)});
    }
    for (HookId k : document.hooksOf(hoop))
        hooks_.push_back({document.indexOf(k), *document.hook(k)});

    QSet<SectorPair> strung; // sector pairs already joined by a stringing that stays as it is
    for (const Stringing& s : document.stringings())
        if (!doomedSectors.contains(s.from.value) && !doomedSectors.contains(s.to.value))
            strung.insert(pairKey(s.from, s.to));

    const auto& all = document.stringings();
    for (int i = 0; i < int(all.size()); ++i) {
        const Stringing& s = all[i];
        const bool fromLost = doomedSectors.contains(s.from.value);
        const bool toLost = doomedSectors.contains(s.to.value);
        if (!fromLost && !toLost)
            continue;
        SectorId replacement;
        if (fromLost != toLost) {
            const SectorId survivor = fromLost ? s.to : s.from;
            replacement = nextRemainingSector(document, hoop, document.sector(survivor)->hoop);
            if (replacement && strung.contains(pairKey(survivor, replacement)))
                replacement = {};
        }
        if (!replacement) {
            stringings_.push_back({i, s});
            continue;
        }
        Stringing after = s;
        (fromLost ? after.from : after.to) = replacement;
        strung.insert(pairKey(after.from, after.to));
        rejoined_.push_back({s, after});
    }
}

std::vector<StringingId> RemoveHoopCommand::removedStringings() const {
    std::vector<StringingId> ids;
    for (const auto& placed : stringings_)
        ids.push_back(placed.item.id);
    return ids;
}

void RemoveHoopCommand::redo() {
    for (const Rejoin& r : rejoined_)
        document_.replaceStringing(r.after);
    for (const auto& placed : stringings_)
        document_.eraseStringing(placed.item.id);
    for (const auto& placed : hooks_)
        document_.eraseHook(placed.item.id);
    for (const auto& placed : sectors_)
        document_.eraseSector(placed.item.id);
    document_.eraseHoop(hoop_.item.id);
}

void RemoveHoopCommand::undo() {
    // Ascending original indices: each insert lands exactly where the object was.
    document_.insertHoop(hoop_.index, hoop_.item);
    for (const auto& placed : sectors_)
        document_.insertSector(placed.index, placed.item);
    for (const auto& placed : hooks_)
        document_.insertHook(placed.index, placed.item);
    for (const auto& placed : stringings_)
        document_.insertStringing(placed.index, placed.item);
    for (const Rejoin& r : rejoined_)
        document_.replaceStringing(r.before);
}

} // namespace model
