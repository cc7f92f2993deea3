// FinishCommands: set the finish (the rendered material, model/Finishes.h) of a hoop or of a
// stringing's strings; one undo step each. An unknown finish id, or one that does not suit the
// object (cotton thread on a hoop), makes the command obsolete: problems() says why and
// QUndoStack::push drops it. The empty id is the plain colour.
#pragma once

#include "model/commands/StringingCommands.h"
#include "model/commands/ValueCommand.h"

namespace model {

class SetHoopFinishCommand : public ValueCommand<QString> {
public:
    SetHoopFinishCommand(Document& document, HoopId hoop, const QString& finish);

private:
    void apply(const QString& finish) override { document_.setHoopFinish(hoop_, finish); }
    HoopId hoop_;
};

class SetStringingFinishCommand : public EditStringingCommand {
public:
    SetStringingFinishCommand(Document& document, StringingId stringing, const QString& finish);
};

} // namespace model
