// MainWindow: the editor's frame — four viewports in the centre, the menus and tool bars built from
// the action families (app/actions/), the dock panels and the status bar. The session
// (EditorSession) owns the document and every service; the window contains no editing logic.
#pragma once

#include "model/Ids.h"

#include <QMainWindow>

class QAction;
class QLabel;
class QMenu;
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

class ClassroomMode;
class CursorToolDriver;
class DocumentFiles;
class EditActions;
class EditorSession;
class FileActions;
class HelpActions;
class PhysicsActions;
class StartPanel;
class TemplateActions;
class ViewActions;
class Docks;
class ToolManager;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a sculpture file; returns false and sets *error (one sentence) when it cannot.
    bool openFile(const QString& path, QString* error);
    /// Asks the unit and options for a mesh file and imports it as a mesh part.
    void importMeshFile(const QString& path);

    /// The active viewport (the last one clicked).
    views::SceneView* viewport() const;
    views::ViewLayout& viewLayout() const { return *layout_; }
    QUndoStack* undoStack() const;
    EditorSession& session() const { return *session_; }
    model::Document& document() const;
    views::SelectionModel& selection() const;
    ToolManager& tools() const;
    DocumentFiles& files() const;
    input::CursorHub& cursors() const;
    CursorToolDriver& cursorTools() const;
    FileActions& fileActions() const { return *fileActions_; }
    EditActions& editActions() const { return *editActions_; }
    ViewActions& viewActions() const { return *viewActions_; }
    HelpActions& helpActions() const { return *helpActions_; }
    PhysicsActions& physicsActions() const { return *physicsActions_; }
    TemplateActions& templateActions() const { return *templateActions_; }
    Docks& docks() const { return *docks_; }
    StartPanel& startPanel() const { return *startPanel_; }
    ClassroomMode& classroom() const { return *classroom_; }
    QAction* preferencesAction() const;

    /// Restores window geometry and dock layout saved by a previous session.
    void restoreWindowState();
    /// Deletes what is selected, in one undo step.
    void deleteSelection();
    /// Classroom mode (F11): see app/src/ClassroomMode.h.
    void setPresentationMode(bool on);
    /// The size the window opens at: 1280×800, or the screen's available area (maximised) when
    /// the screen is smaller.
    void fitToScreen();

public slots:
    void showStatusMessage(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    void createToolBars();
    void createStatusBar();
    void frameNewPart(model::HoopId hoop);
    void saveWindowState();
    void updateTitle();

    EditorSession* session_ = nullptr;
    views::ViewLayout* layout_ = nullptr;
    FileActions* fileActions_ = nullptr;
    EditActions* editActions_ = nullptr;
    ViewActions* viewActions_ = nullptr;
    HelpActions* helpActions_ = nullptr;
    PhysicsActions* physicsActions_ = nullptr;
    TemplateActions* templateActions_ = nullptr;
    Docks* docks_ = nullptr;
    StartPanel* startPanel_ = nullptr;
    ClassroomMode* classroom_ = nullptr;
    QLabel* statusView_ = nullptr;
    QLabel* statusCounts_ = nullptr;
    QMenu* viewMenu_ = nullptr;
};

} // namespace app
