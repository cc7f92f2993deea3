// HelpActions: the Help menu — Keyboard and Mouse (F1: the mouse gestures of the views, each
// tool's gestures and modifiers, then every keyboard shortcut of the window), About, About Qt.
#pragma once

#include <QObject>

class QAction;
class QMenu;
class QWidget;

namespace app {

class ToolManager;

class HelpActions : public QObject {
    Q_OBJECT
public:
    HelpActions(const ToolManager& tools, QWidget* window, QObject* parent = nullptr);

    QAction* shortcutsAction() const { return shortcuts_; }
    void fillMenu(QMenu* menu) const;
    /// The text F1 shows (HTML): mouse gestures, the tools, the keyboard shortcuts.
    QString shortcutsText() const;

private:
    const ToolManager& tools_;
    QWidget* window_;
    QAction* shortcuts_;
    QAction* about_;
    QAction* aboutQt_;
};

} // namespace app
