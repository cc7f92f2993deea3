// Small helpers shared by the tools: click-versus-drag detection, gesture ids (the commands of one
// drag merge into one undo step: model/Gesture.h) and stringing context menus.
#pragma once

#include "model/Gesture.h"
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

/// A fresh id for each drag gesture, so that merging commands keep gestures apart.
inline quint64 nextDragId() {
    return model::newGesture();
}

/// Adds the stringing entries (pattern, parameters, colour, holes, delete) for a stringing to a
/// menu. `dialogParent` parents the dialogs the entries open.
void addStringingMenu(QMenu* menu, model::Document& document, model::StringingId stringing,
                      QWidget* dialogParent);
/// Adds the sector entries (holes, side, direction, connect to the other selected sector,
/// delete), and the stringing entries of the sector's stringings.
void addSectorMenu(QMenu* menu, model::Document& document, views::SelectionModel& selection,
                   model::SectorId sector, QWidget* dialogParent);

} // namespace app
