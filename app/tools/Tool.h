// Tool: one of the editor's six tools (Selector, Paint, Tongs, Rotation, Eraser, Hook). The
// ToolManager hands the active tool the mouse and key events of every viewport; a tool returns
// true for the events it uses, and the rest (orbit, pan, zoom) go to the camera. Tools edit the
// document only by pushing commands onto its undo stack.
#pragma once

#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QString>

#include <functional>

class QContextMenuEvent;
class QKeyEvent;
class QMouseEvent;
class QMenu;

namespace input {
class ManualCursorSource;
}
namespace model {
class Document;
}

namespace views {
class SceneView;
class SelectionModel;
class ViewLayout;
} // namespace views

namespace app {

/// What every tool works with; passed in, never global.
struct ToolContext {
    model::Document& document;
    views::SelectionModel& selection;
    views::ViewLayout& layout;
    std::function<void(const QString&)> showMessage; // status bar
    /// The mouse as a 3D cursor: tools that act where a cursor is (Paint, Tongs) feed it, and the
    /// same CursorToolDriver code path serves the mouse and tracked hands. May be null (tests).
    input::ManualCursorSource* mouseCursor = nullptr;
};

class Tool : public QObject {
    Q_OBJECT
public:
    explicit Tool(ToolContext context, QObject* parent = nullptr)
        : QObject(parent), ctx_(std::move(context)) {}

    virtual QString name() const = 0;
    virtual QString iconPath() const = 0;
    virtual QKeySequence shortcut() const = 0;
    /// One sentence for the tooltip and the status bar.
    virtual QString hint() const = 0;

    virtual void activate() {}
    virtual void deactivate() {}

    virtual bool mousePress(views::SceneView*, QMouseEvent*) { return false; }
    virtual bool mouseMove(views::SceneView*, QMouseEvent*) { return false; }
    virtual bool mouseRelease(views::SceneView*, QMouseEvent*) { return false; }
    virtual bool keyPress(views::SceneView*, QKeyEvent*) { return false; }
    /// Adds the tool's entries to a viewport's context menu; false when it has none here.
    virtual bool fillContextMenu(views::SceneView*, const QPoint&, QMenu*) { return false; }

protected:
    ToolContext ctx_;
};

} // namespace app
