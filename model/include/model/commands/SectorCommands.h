// SectorCommands: add, edit and remove sectors (the parts of hoops that carry anchor holes).
// Removing a sector also removes the stringings that use it; undo puts them back in place.
#pragma once

#include "model/commands/ValueCommand.h"

namespace model {

class AddSectorCommand : public QUndoCommand {
public:
    /// sector.id is ignored: a new id is given (sectorId()). sector.hoop must exist.
    AddSectorCommand(Document& document, Sector sector);
    SectorId sectorId() const { return sector_.id; }
    const QStringList& problems() const { return problems_; }
    void redo() override;
    void undo() override;

private:
    Document& document_;
    Sector sector_;
    QStringList problems_;
};

/// Replaces every field of the sector with id sector.id (start, end, holes, side, direction,
/// even its hoop).
class EditSectorCommand : public ValueCommand<Sector> {
public:
    /// `gesture`: the drag this edit belongs to (its steps merge), 0 for an edit of its own.
    EditSectorCommand(Document& document, const Sector& sector, quint64 gesture = 0);

private:
    int mergeKind() const override { return EditSectorMergeId; }
    void apply(const Sector& sector) override { document_.replaceSector(sector); }
};

class RemoveSectorCommand : public QUndoCommand {
public:
    RemoveSectorCommand(Document& document, SectorId sector);
    void redo() override;
    void undo() override;

private:
    Document& document_;
    int index_ = -1;
    Sector sector_;
    std::vector<std::pair<int, Stringing>> stringings_; // (index, stringing), ascending
};

} // namespace model
