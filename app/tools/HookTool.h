// Hook: hangs the sculpture. Click a hoop to hang it from a new hook above the clicked point;
// drag a hook's fixed point to move it; with a hook selected, Ctrl+click another point of any
// hoop to re-attach it there; Delete (or the context menu) removes it.
#pragma once

#include "Tool.h"
#include "ToolSupport.h"

#include "model/Ids.h"

#include <Eigen/Core>

namespace app {

class HookTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Hook"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-hook.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_H); }
    QString hint() const override {
        return tr("click a hoop to hang it from a hook; drag a hook to move it; Ctrl+click a hoop "
                  "to re-attach the selected hook; Delete removes it");
    }

    double newHookLength() const { return newHookLength_; }
    void setNewHookLength(double mm) { newHookLength_ = mm; }

    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool keyPress(views::SceneView* view, QKeyEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;

private:
    model::HookId selectedHook() const;

    model::HookId dragged_;
    Eigen::Vector3d grabOffset_ = Eigen::Vector3d::Zero();
    double newHookLength_ = 150.0; // mm
    quint64 gesture_ = 0;          ///< the drag in progress (its edits merge into one undo step)
};

} // namespace app
