// Eraser: deletes the hoop clicked on, with its sectors and hooks; stringings that lose a sector
// are re-joined to the remaining hoops by the model's eraser rule (docs/MODEL.md).
#pragma once

#include "Tool.h"

namespace app {

class EraserTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Eraser"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-eraser.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_E); }
    QString hint() const override {
        return tr("click a hoop to delete it; its stringings are re-joined to the remaining hoops");
    }
    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
};

} // namespace app
