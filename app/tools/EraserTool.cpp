// The Eraser tool (see EraserTool.h).
#include "EraserTool.h"

#include "model/Document.h"
#include "model/commands/RemoveHoopCommand.h"
#include "views/SceneView.h"
#include "views/Selection.h"

#include <QMouseEvent>

namespace app {

bool EraserTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || event->modifiers() != Qt::NoModifier)
        return false;
    const views::PickResult pick = view->pickAt(event->position().toPoint());
    if (!pick.hit || pick.item.kind != views::SelectionItem::Kind::Hoop)
        return false;
    const model::HoopId id(pick.item.id);
    const QString name = ctx_.document.hoop(id)->name;
    auto* command = new model::RemoveHoopCommand(ctx_.document, id);
    QUndoStack& stack = ctx_.document.undoStack();
    const int before = stack.index();
    stack.push(command);
    if (stack.index() == before) { // refused (and deleted by the stack)
        ctx_.showMessage(tr("“%1” could not be deleted").arg(name));
        return true;
    }
    ctx_.selection.prune(ctx_.document);
    ctx_.showMessage(
        tr("Deleted “%1”; %2 stringing(s) re-joined, %3 removed — Ctrl+Z brings it back")
            .arg(name)
            .arg(command->rejoined().size())
            .arg(command->removedStringings().size()));
    return true;
}

} // namespace app
