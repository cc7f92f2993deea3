// The shared document edits (see Edits.h).
#include "Edits.h"

#include "model/Document.h"
#include "model/UndoMacro.h"
#include "model/commands/HookCommands.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/RemoveHoopCommand.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "views/Selection.h"

#include <QObject>

namespace app::edits {

namespace {

/// Pushes a validated command (one undo step); a refused one is dropped, its reasons in *problem.
template <class Command>
bool pushChecked(model::Document& document, Command* command, QString* problem) {
    if (!command->problems().isEmpty()) {
        if (problem)
            *problem = command->problems().join(QLatin1Char('\n'));
        delete command;
        return false;
    }
    document.undoStack().push(command);
    return true;
}

} // namespace

bool setPattern(model::Document& document, model::StringingId id, const QString& name) {
    const model::Stringing* stringing = document.stringing(id);
    if (!stringing ||
        (stringing->pattern.kind == model::PatternKind::BuiltIn && stringing->pattern.name == name))
        return false;
    model::PatternSpec spec;
    spec.name = name;
    document.undoStack().push(new model::SetStringingPatternCommand(document, id, spec));
    return true;
}

bool setPatternSpec(model::Document& document, model::StringingId id,
                    const model::PatternSpec& spec, const QString& text, QString* problem) {
    const model::Stringing* stringing = document.stringing(id);
    if (!stringing || stringing->pattern == spec)
        return false;
    return pushChecked(document, new model::SetStringingPatternCommand(document, id, spec, text),
                       problem);
}

bool setPatternParameter(model::Document& document, model::StringingId id, const QString& key,
                         int value) {
    const model::Stringing* stringing = document.stringing(id);
    if (!stringing || stringing->pattern.parameters.value(key, value + 1) == value)
        return false;
    model::PatternSpec spec = stringing->pattern;
    spec.parameters[key] = value;
    document.undoStack().push(new model::SetStringingPatternCommand(document, id, spec));
    return true;
}

bool recolourStringing(model::Document& document, model::StringingId id, const QColor& colour) {
    const model::Stringing* stringing = document.stringing(id);
    if (!stringing || !colour.isValid() || stringing->colour == colour)
        return false;
    document.undoStack().push(new model::RecolourStringingCommand(document, id, colour));
    return true;
}

bool setSectorHoles(model::Document& document, model::SectorId id, int holes, QString* problem) {
    const model::Sector* sector = document.sector(id);
    if (!sector || sector->anchorCount == holes)
        return false;
    model::Sector edited = *sector;
    edited.anchorCount = holes;
    return pushChecked(document, new model::EditSectorCommand(document, edited), problem);
}

bool reverseSector(model::Document& document, model::SectorId id) {
    const model::Sector* sector = document.sector(id);
    if (!sector)
        return false;
    model::Sector edited = *sector;
    edited.direction = sector->direction == model::SectorDirection::Forward
                           ? model::SectorDirection::Reverse
                           : model::SectorDirection::Forward;
    document.undoStack().push(new model::EditSectorCommand(document, edited));
    return true;
}

bool deleteItems(model::Document& document, const QList<views::SelectionItem>& items) {
    using Kind = views::SelectionItem::Kind;
    auto exists = [&document](const views::SelectionItem& item) {
        switch (item.kind) {
        case Kind::Hook:
            return document.hook(model::HookId(item.id)) != nullptr;
        case Kind::Stringing:
            return document.stringing(model::StringingId(item.id)) != nullptr;
        case Kind::Sector:
            return document.sector(model::SectorId(item.id)) != nullptr;
        case Kind::Hoop:
            return document.hoop(model::HoopId(item.id)) != nullptr;
        }
        return false;
    };
    if (std::none_of(items.begin(), items.end(), exists))
        return false;
    model::UndoMacro macro(document.undoStack(),
                           items.size() == 1 ? QObject::tr("Delete 1 object")
                                             : QObject::tr("Delete %1 objects").arg(items.size()));
    QUndoStack& stack = document.undoStack();
    for (Kind kind : {Kind::Hook, Kind::Stringing, Kind::Sector, Kind::Hoop}) {
        for (const views::SelectionItem& item : items) {
            if (item.kind != kind || !exists(item))
                continue; // removed with its hoop already
            switch (kind) {
            case Kind::Hook:
                stack.push(new model::RemoveHookCommand(document, model::HookId(item.id)));
                break;
            case Kind::Stringing:
                stack.push(
                    new model::RemoveStringingCommand(document, model::StringingId(item.id)));
                break;
            case Kind::Sector:
                stack.push(new model::RemoveSectorCommand(document, model::SectorId(item.id)));
                break;
            case Kind::Hoop:
                stack.push(new model::RemoveHoopCommand(document, model::HoopId(item.id)));
                break;
            }
        }
    }
    return true;
}

bool nudgeHoops(model::Document& document, const QList<model::HoopId>& hoops,
                const Eigen::Vector3d& delta) {
    QList<model::HoopId> present;
    for (model::HoopId id : hoops)
        if (document.hoop(id))
            present << id;
    if (present.isEmpty())
        return false;
    const QString text = present.size() == 1
                             ? QObject::tr("Nudge '%1'").arg(document.hoop(present.front())->name)
                             : QObject::tr("Nudge %1 hoops").arg(present.size());
    model::UndoMacro macro(document.undoStack(), text);
    for (model::HoopId id : present) {
        model::Pose pose = document.hoop(id)->pose;
        pose.position += delta;
        document.undoStack().push(new model::MoveHoopCommand(document, id, pose, 0));
    }
    return true;
}

} // namespace app::edits
