// Selector: selects hoops, sectors, strings and hooks with a click (Ctrl adds), creates a sector by
// dragging along a hoop, moves a sector's end by dragging its first or last hole, and edits the
// stringing parameters from the sector's context menu (the paper's most important tool).
#pragma once

#include "Tool.h"
#include "ToolSupport.h"

#include "model/Ids.h"

#include <QPoint>

namespace app {

class SelectorTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Selector"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-selector.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_S); }
    QString hint() const override {
        return tr("click to select, drag along a hoop to make a sector, drag a sector's end hole "
                  "to resize it, right-click for stringing options");
    }

    /// Holes a new sector gets.
    int newSectorHoles() const { return newSectorHoles_; }
    void setNewSectorHoles(int holes) { newSectorHoles_ = holes; }

    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;

private:
    enum class Mode { Idle, Pending, DragSector, DragSectorEnd };
    double arcFraction(model::HoopId hoop, double arcLength) const;
    void updateSectorPreview(views::SceneView* view, double toArc);
    void finishNewSector(views::SceneView* view);
    bool startEndDrag(views::SceneView* view, const QPoint& pos);

    Mode mode_ = Mode::Idle;
    QPoint pressPos_;
    Qt::KeyboardModifiers pressModifiers_;
    model::HoopId hoop_;
    double startArc_ = 0.0;
    double endArc_ = 0.0;
    double sideRad_ = 0.0;
    model::SectorId draggedSector_;
    bool draggingStart_ = false;
    int newSectorHoles_ = 24;
    quint64 gesture_ = 0; ///< the drag in progress (its edits merge into one undo step)
};

} // namespace app
