// EditActions: the Edit menu — Undo and Redo (named after the step they undo), Delete (the
// selection, in one undo step, wherever the focus is in the window except inside a text field),
// Select None, Preferences, and the nudges: the arrow keys move the selected hoops along X and Y,
// Page Up/Down along Z (10 mm; Shift ×10, Ctrl ×0.1), wherever the focus is in the window except in
// a text field; with nothing selected the keys stay with the focused widget (the Outliner moves
// its current row, Tongs in a view moves the whole sculpture).
#pragma once

#include <QList>
#include <QObject>

class QAction;
class QMenu;
class QWidget;

namespace views {
class ViewLayout;
}

namespace app {

class EditorSession;

class EditActions : public QObject {
    Q_OBJECT
public:
    EditActions(EditorSession& session, views::ViewLayout& layout, QWidget* window,
                QObject* parent = nullptr);

    QAction* undoAction() const { return undo_; }
    QAction* redoAction() const { return redo_; }
    QAction* deleteAction() const { return delete_; }
    QAction* preferencesAction() const { return preferences_; }
    void fillMenu(QMenu* menu) const;

    /// Deletes what is selected, in one undo step.
    void deleteSelection();

protected:
    /// Fields keep their own arrow keys: a focused spin box, line edit, combo box or slider takes
    /// Up/Down/Left/Right/Page Up/Page Down, the nudges do not.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    EditorSession& session_;
    views::ViewLayout& layout_;
    QWidget* window_;
    QAction* undo_;
    QAction* redo_;
    QAction* delete_;
    QAction* selectNone_;
    QAction* preferences_;
    QList<QAction*> nudges_;
};

} // namespace app
