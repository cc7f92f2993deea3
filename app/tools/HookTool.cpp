// The Hook tool (see HookTool.h).
#include "HookTool.h"

#include "model/Document.h"
#include "model/commands/HookCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"

#include <QInputDialog>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>

namespace app {

model::HookId HookTool::selectedHook() const {
    for (const views::SelectionItem& item : ctx_.selection.items())
        if (item.kind == views::SelectionItem::Kind::Hook)
            return model::HookId(item.id);
    return model::HookId();
}

bool HookTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier))
        return false;
    const views::PickResult pick = view->pickAt(event->position().toPoint());
    if (!pick.hit)
        return false;
    if (pick.item.kind == views::SelectionItem::Kind::Hook) {
        dragged_ = model::HookId(pick.item.id);
        const model::Hook* hook = ctx_.document.hook(dragged_);
        Eigen::Vector3d p;
        grabOffset_ = view->pointOnPlane(event->position().toPoint(), hook->position,
                                         view->viewDirection(), &p)
                          ? Eigen::Vector3d(hook->position - p)
                          : Eigen::Vector3d::Zero();
        ctx_.selection.select(pick.item);
        gesture_ = model::newGesture();
        view->beginInteraction();
        return true;
    }
    if (pick.item.kind != views::SelectionItem::Kind::Hoop)
        return false;
    const model::HoopId hoop(pick.item.id);
    const Eigen::Vector3d local = ctx_.document.hoopTransform(hoop).inverse() * pick.world;
    const model::HookId current = selectedHook();
    if ((event->modifiers() & Qt::ControlModifier) && current) {
        model::Hook hook = *ctx_.document.hook(current);
        hook.hoop = hoop;
        hook.localPoint = local;
        hook.lengthMm = (hook.position - pick.world).norm();
        ctx_.document.undoStack().push(new model::EditHookCommand(ctx_.document, hook));
        ctx_.showMessage(tr("Hook re-attached to “%1”").arg(ctx_.document.hoop(hoop)->name));
        return true;
    }
    model::Hook hook;
    hook.hoop = hoop;
    hook.localPoint = local;
    hook.position = pick.world + Eigen::Vector3d(0, 0, newHookLength_);
    hook.lengthMm = newHookLength_;
    hook.name = tr("Hook %1").arg(ctx_.document.hooks().size() + 1);
    auto* add = new model::AddHookCommand(ctx_.document, hook);
    if (!add->problems().isEmpty()) {
        ctx_.showMessage(
            tr("Cannot hang here: %1").arg(add->problems().join(QStringLiteral("; "))));
        delete add;
        return true;
    }
    const model::HookId id = add->hookId();
    ctx_.document.undoStack().push(add);
    ctx_.selection.select(views::SelectionItem::hook(id));
    ctx_.showMessage(
        tr("Hook added %1 mm above the hoop — drag it to move it").arg(newHookLength_));
    return true;
}

bool HookTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    if (!dragged_)
        return false;
    const model::Hook* hook = ctx_.document.hook(dragged_);
    if (!hook)
        return true;
    Eigen::Vector3d p;
    if (!view->pointOnPlane(event->position().toPoint(), hook->position, view->viewDirection(), &p))
        return true;
    const Eigen::Vector3d position = p + grabOffset_;
    // The string keeps the hoop where it is: its length follows the fixed point.
    const double length = (position - ctx_.document.hookAttachmentPoint(dragged_)).norm();
    model::Hook moved = *hook;
    moved.position = position;
    moved.lengthMm = length;
    ctx_.document.undoStack().push(new model::EditHookCommand(ctx_.document, moved, gesture_));
    ctx_.showMessage(tr("Hook string %1 mm").arg(length, 0, 'f', 1));
    return true;
}

bool HookTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragged_)
        return false;
    dragged_ = model::HookId();
    view->endInteraction();
    gesture_ = 0;
    return true;
}

bool HookTool::keyPress(views::SceneView*, QKeyEvent* event) {
    if (event->key() != Qt::Key_Delete && event->key() != Qt::Key_Backspace)
        return false;
    const model::HookId hook = selectedHook();
    if (!hook)
        return false;
    ctx_.document.undoStack().push(new model::RemoveHookCommand(ctx_.document, hook));
    ctx_.selection.prune(ctx_.document);
    return true;
}

bool HookTool::fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) {
    const views::PickResult pick = view->pickAt(pos);
    if (pick.hit && pick.item.kind == views::SelectionItem::Kind::Hook) {
        const model::HookId id(pick.item.id);
        connect(menu->addAction(tr("String Length…")), &QAction::triggered, this, [this, id, view] {
            const model::Hook* hook = ctx_.document.hook(id);
            if (!hook)
                return;
            bool ok = false;
            const double length = QInputDialog::getDouble(
                view, tr("Hook"), tr("String length (mm):"), hook->lengthMm, 1.0, 100000.0, 1, &ok);
            if (!ok)
                return;
            // The hook's fixed point moves along the string so the hoop stays where it is.
            model::Hook edited = *hook;
            const Eigen::Vector3d attach = ctx_.document.hookAttachmentPoint(id);
            Eigen::Vector3d dir = hook->position - attach;
            dir = dir.norm() > 1e-9 ? dir.normalized() : Eigen::Vector3d::UnitZ();
            edited.position = attach + length * dir;
            edited.lengthMm = length;
            ctx_.document.undoStack().push(new model::EditHookCommand(ctx_.document, edited));
        });
        connect(menu->addAction(tr("Remove Hook")), &QAction::triggered, this, [this, id] {
            ctx_.document.undoStack().push(new model::RemoveHookCommand(ctx_.document, id));
            ctx_.selection.prune(ctx_.document);
        });
    }
    connect(menu->addAction(tr("New Hook Length (%1 mm)…").arg(newHookLength_)),
            &QAction::triggered, this, [this, view] {
                bool ok = false;
                const double length =
                    QInputDialog::getDouble(view, tr("Hook"), tr("New hook string length (mm):"),
                                            newHookLength_, 1.0, 100000.0, 0, &ok);
                if (ok)
                    newHookLength_ = length;
            });
    return true;
}

} // namespace app
