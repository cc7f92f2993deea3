// ToolManager: owns the six tools, their checkable actions (toolbar, Tools menu, shortcuts) and
// routes each viewport's mouse, key and context-menu events to the active tool.
#pragma once

#include "Tool.h"

#include <QList>
#include <QObject>

class QAction;
class QActionGroup;

namespace app {

/// The tools by identity, in toolbar order (never looked up by their translated names).
enum class ToolId { Selector, Paint, Tongs, Rotation, Eraser, Hook };

class ToolManager : public QObject {
    Q_OBJECT
public:
    ToolManager(ToolContext context, QObject* parent = nullptr);

    const QList<Tool*>& tools() const { return tools_; }
    const QList<QAction*>& actions() const { return actions_; }
    Tool* activeTool() const { return active_; }
    Tool* tool(ToolId id) const { return tools_.value(int(id)); }
    /// The tool of that class (e.g. find<PaintTool>()), or nullptr.
    template <class T> T* find() const {
        for (Tool* t : tools_)
            if (auto* typed = dynamic_cast<T*>(t))
                return typed;
        return nullptr;
    }
    /// By its (untranslated) object name, "Paint" — for scripts and tests.
    Tool* tool(const QString& name) const;
    void setActiveTool(Tool* tool);
    /// Starts routing the events of the layout's viewports.
    void attach();

signals:
    void activeToolChanged(app::Tool* tool);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    ToolContext ctx_;
    QList<Tool*> tools_;
    QList<QAction*> actions_;
    QActionGroup* group_ = nullptr;
    Tool* active_ = nullptr;
};

} // namespace app
