// Small helpers shared by the tools: click-versus-drag detection, live drags that replace their
// own last command (so one gesture is one undo step), and stringing context menus.
#pragma once

#include "model/Ids.h"

#include <QPoint>
#include <QUndoCommand>

#include <functional>

class QMenu;
class QWidget;

namespace model {
class Document;
}

namespace views {
class SelectionModel;
}

namespace app {

/// Pixels the mouse may move before a press becomes a drag.
constexpr int kDragThresholdPx = 4;

inline bool isDrag(const QPoint& from, const QPoint& to) {
    return (to - from).manhattanLength() > kDragThresholdPx;
}

/// For edits that have no merging command: each step of the drag undoes the previous step's
/// command and pushes a new one, so the gesture leaves exactly one command on the stack. The
/// command is made by `make` after that undo, so it captures the state from before the gesture.
class LiveEdit {
public:
    explicit LiveEdit(model::Document& document) : document_(document) {}
    void push(const std::function<QUndoCommand*()>& make);
    void finish() { last_ = nullptr; }
    bool active() const { return last_ != nullptr; }

private:
    model::Document& document_;
    const QUndoCommand* last_ = nullptr; // the command this gesture pushed last, if it landed
};

/// A fresh id for each drag gesture, so that merging commands keep gestures apart.
quint64 nextDragId();

/// Adds the stringing entries (pattern, parameters, colour, holes, delete) for a stringing to a
/// menu. `dialogParent` parents the dialogs the entries open.
void addStringingMenu(QMenu* menu, model::Document& document, model::StringingId stringing,
                      QWidget* dialogParent);
/// Adds the sector entries (holes, side, direction, connect to the other selected sector,
/// delete), and the stringing entries of the sector's stringings.
void addSectorMenu(QMenu* menu, model::Document& document, views::SelectionModel& selection,
                   model::SectorId sector, QWidget* dialogParent);

} // namespace app
