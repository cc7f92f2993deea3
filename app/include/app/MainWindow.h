// MainWindow: the editor's frame — the 3D viewport in the centre, menus, toolbar, status bar and
// dock areas. It wires actions to the document and the views; it contains no editing logic.
#pragma once

#include <QMainWindow>

class QUndoStack;
class QAction;
class QLabel;

namespace views {
class ViewportWidget;
}

namespace app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a sculpture file; returns false and sets *error (one line) when it cannot.
    bool openFile(const QString& path, QString* error);

    views::ViewportWidget* viewport() const { return viewport_; }
    QUndoStack* undoStack() const { return undoStack_; }

    /// Restores window geometry and dock layout saved by a previous session.
    void restoreWindowState();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createToolBar();
    void createStatusBar();
    void saveWindowState();
    void showAbout();
    void showShortcuts();
    void openWithDialog();

    views::ViewportWidget* viewport_ = nullptr;
    QUndoStack* undoStack_ = nullptr;
    QLabel* statusView_ = nullptr;

    QAction* openAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* zoomFitAction_ = nullptr;
    QAction* perspectiveAction_ = nullptr;
    QAction* antiAliasAction_ = nullptr;
    QList<QAction*> presetActions_;
};

} // namespace app
