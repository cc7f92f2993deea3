// MainWindow: the editor's frame — four viewports in the centre, menus, tool bars, the six tools,
// dock panels and the status bar. It wires the document, the views and the tools together and
// contains no editing logic of its own.
#pragma once

#include <QMainWindow>

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QTimer;
class QUndoStack;

namespace input {
class CursorHub;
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

class CursorToolDriver;
class DocumentFiles;
class EditorSession;
class PhysicsActions;
class TemplateActions;
class Docks;
class ToolManager;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a sculpture file; returns false and sets *error (one line) when it cannot.
    bool openFile(const QString& path, QString* error);

    /// Asks the unit and options for a mesh file and imports it as a mesh part (File → Import Mesh…
    /// after the file dialog).
    void importMeshFile(const QString& path);

    /// The active viewport (the last one clicked).
    views::SceneView* viewport() const;
    views::ViewLayout& viewLayout() const { return *layout_; }
    QUndoStack* undoStack() const;
    EditorSession& session() const { return *session_; }
    model::Document& document() const { return *document_; }
    views::SelectionModel& selection() const { return *selection_; }
    ToolManager& tools() const { return *tools_; }
    DocumentFiles& files() const { return *files_; }
    PhysicsActions& physicsActions() const { return *physicsActions_; }
    TemplateActions& templateActions() const { return *templateActions_; }
    Docks& docks() const { return *docks_; }
    input::CursorHub& cursors() const { return *cursors_; }
    CursorToolDriver& cursorTools() const { return *cursorTools_; }
    QAction* preferencesAction() const { return preferencesAction_; }

    /// Restores window geometry and dock layout saved by a previous session.
    void restoreWindowState();
    /// Deletes what is selected, in one undo step.
    void deleteSelection();
    void setPresentationMode(bool on);

public slots:
    void showStatusMessage(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createToolBar();
    void createStatusBar();
    void saveWindowState();
    void showAbout();
    void showShortcuts();
    void updateTitle();
    void replayInput();
    void exportImage();

    EditorSession* session_ = nullptr;
    model::Document* document_ = nullptr;
    views::SelectionModel* selection_ = nullptr;
    views::ViewLayout* layout_ = nullptr;
    DocumentFiles* files_ = nullptr;
    PhysicsActions* physicsActions_ = nullptr;
    TemplateActions* templateActions_ = nullptr;
    ToolManager* tools_ = nullptr;
    Docks* docks_ = nullptr;
    input::CursorHub* cursors_ = nullptr;
    CursorToolDriver* cursorTools_ = nullptr;
    QLabel* statusView_ = nullptr;
    QLabel* statusCounts_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QTimer* turntable_ = nullptr;
    QByteArray presentationState_;

    QAction* quitAction_ = nullptr;
    QAction* undoAction_ = nullptr;
    QAction* redoAction_ = nullptr;
    QAction* deleteAction_ = nullptr;
    QAction* preferencesAction_ = nullptr;
    QAction* zoomFitAction_ = nullptr;
    QAction* singleViewAction_ = nullptr;
    QAction* perspectiveAction_ = nullptr;
    QAction* antiAliasAction_ = nullptr;
    QAction* shadowsAction_ = nullptr;
    QAction* tubesAction_ = nullptr;
    QAction* presentationAction_ = nullptr;
    QActionGroup* stereoGroup_ = nullptr;
    QList<QAction*> presetActions_;
};

} // namespace app
