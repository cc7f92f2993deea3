// Tool routing (see ToolManager.h).
#include "ToolManager.h"

#include "EraserTool.h"
#include "HookTool.h"
#include "PaintTool.h"
#include "RotationTool.h"
#include "SelectorTool.h"
#include "TongsTool.h"

#include "views/SceneView.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QMenu>

namespace app {

ToolManager::ToolManager(ToolContext context, QObject* parent)
    : QObject(parent), ctx_(std::move(context)) {
    tools_ = {new SelectorTool(ctx_, this), new PaintTool(ctx_, this),  new TongsTool(ctx_, this),
              new RotationTool(ctx_, this), new EraserTool(ctx_, this), new HookTool(ctx_, this)};
    group_ = new QActionGroup(this);
    group_->setExclusive(true);
    for (Tool* tool : tools_) {
        auto* action = new QAction(QIcon(tool->iconPath()), tool->name(), this);
        action->setObjectName(tool->name() + QStringLiteral("ToolAction"));
        action->setCheckable(true);
        action->setShortcut(tool->shortcut());
        action->setToolTip(QStringLiteral("%1 (%2) — %3")
                               .arg(tool->name(),
                                    tool->shortcut().toString(QKeySequence::NativeText),
                                    tool->hint()));
        action->setStatusTip(tool->hint());
        group_->addAction(action);
        connect(action, &QAction::triggered, this, [this, tool] { setActiveTool(tool); });
        actions_.append(action);
    }
    setActiveTool(tools_.front());
}

Tool* ToolManager::tool(const QString& name) const {
    for (Tool* t : tools_)
        if (t->name() == name)
            return t;
    return nullptr;
}

void ToolManager::setActiveTool(Tool* tool) {
    if (tool == active_ || !tools_.contains(tool))
        return;
    if (active_)
        active_->deactivate();
    active_ = tool;
    actions_[tools_.indexOf(tool)]->setChecked(true);
    active_->activate();
    if (ctx_.showMessage)
        ctx_.showMessage(QStringLiteral("%1: %2").arg(tool->name(), tool->hint()));
    emit activeToolChanged(tool);
}

void ToolManager::attach() {
    for (views::SceneView* view : ctx_.layout.views()) {
        view->installEventFilter(this);
        view->setContextMenuPolicy(Qt::DefaultContextMenu);
    }
}

bool ToolManager::eventFilter(QObject* watched, QEvent* event) {
    auto* view = qobject_cast<views::SceneView*>(watched);
    if (!view || !active_)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        return active_->mousePress(view, static_cast<QMouseEvent*>(event));
    case QEvent::MouseMove:
        return active_->mouseMove(view, static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease:
        return active_->mouseRelease(view, static_cast<QMouseEvent*>(event));
    case QEvent::KeyPress:
        return active_->keyPress(view, static_cast<QKeyEvent*>(event));
    case QEvent::ContextMenu: {
        auto* e = static_cast<QContextMenuEvent*>(event);
        QMenu menu(view);
        if (active_->fillContextMenu(view, e->pos(), &menu) && !menu.isEmpty()) {
            menu.exec(e->globalPos());
            return true;
        }
        return false;
    }
    default:
        return QObject::eventFilter(watched, event);
    }
}

} // namespace app
