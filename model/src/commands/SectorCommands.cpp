// SectorCommands: see model/commands/SectorCommands.h.
#include "model/commands/SectorCommands.h"

#include "model/Patterns.h"
#include "model/Validation.h"

namespace model {

AddSectorCommand::AddSectorCommand(Document& document, Sector sector)
    : QUndoCommand(QObject::tr("Add sector")), document_(document), sector_(std::move(sector)) {
    if (!document.hoop(sector_.hoop))
        problems_ << QStringLiteral("sector.hoop: no hoop with id %1").arg(sector_.hoop.value);
    else if (document.hoop(sector_.hoop)->shape.isMesh())
        problems_ << "sector.hoop: " + meshPartHasNoHolesMessage();
    checkSector(sector_, "sector", problems_);
    if (!problems_.isEmpty()) {
        setObsolete(true);
        return;
    }
    sector_.id = SectorId(document_.allocateId());
}

void AddSectorCommand::redo() {
    document_.insertSector(int(document_.sectors().size()), sector_);
}

void AddSectorCommand::undo() {
    document_.eraseSector(sector_.id);
}

EditSectorCommand::EditSectorCommand(Document& document, const Sector& sector, quint64 gesture)
    : ValueCommand(document, QObject::tr("Edit sector")) {
    joinGesture(gesture, sector.id.value);
    const Sector* current = document.sector(sector.id);
    if (!current) {
        refuse(QStringLiteral("no sector with id %1").arg(sector.id.value));
        return;
    }
    QStringList problems;
    if (!document.hoop(sector.hoop))
        problems << QStringLiteral("sector.hoop: no hoop with id %1").arg(sector.hoop.value);
    else if (document.hoop(sector.hoop)->shape.isMesh())
        problems << "sector.hoop: " + meshPartHasNoHolesMessage();
    checkSector(sector, "sector", problems);
    // New hole counts must suit the formulas of the stringings on this sector (else the file
    // would not load again).
    if (problems.isEmpty() && sector.anchorCount != current->anchorCount) {
        for (StringingId id : document.stringingsOf(sector.id)) {
            const Stringing* s = document.stringing(id);
            if (!s || s->pattern.kind != PatternKind::Formula)
                continue;
            const Sector* other = document.sector(s->from == sector.id ? s->to : s->from);
            const int n = s->from == sector.id ? sector.anchorCount
                          : other              ? other->anchorCount
                                               : 0;
            const int m = s->to == sector.id ? sector.anchorCount : other ? other->anchorCount : 0;
            const PatternEvaluation e = evaluatePattern(s->pattern, n, m);
            if (e.error.isError())
                problems << QStringLiteral("sector.anchors: the formula of %1 fails for %2 and %3 "
                                           "holes: %4")
                                .arg(s->name.isEmpty()
                                         ? QStringLiteral("stringing %1").arg(id.value)
                                         : "'" + s->name + "'")
                                .arg(n)
                                .arg(m)
                                .arg(e.error.toString());
        }
    }
    init(*current, sector, problems);
}

RemoveSectorCommand::RemoveSectorCommand(Document& document, SectorId sector)
    : QUndoCommand(QObject::tr("Remove sector")), document_(document) {
    const Sector* s = document.sector(sector);
    if (!s) {
        setObsolete(true);
        return;
    }
    index_ = document.indexOf(sector);
    sector_ = *s;
    for (StringingId id : document.stringingsOf(sector))
        stringings_.emplace_back(document.indexOf(id), *document.stringing(id));
}

void RemoveSectorCommand::redo() {
    for (const auto& [index, stringing] : stringings_)
        document_.eraseStringing(stringing.id);
    document_.eraseSector(sector_.id);
}

void RemoveSectorCommand::undo() {
    document_.insertSector(index_, sector_);
    for (const auto& [index, stringing] : stringings_)
        document_.insertStringing(index, stringing);
}

} // namespace model
