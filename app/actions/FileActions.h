// FileActions: the File menu, one reaction per action (after ParaView's pqReaction): New, Open,
// Open Recent, Save, Save As (the session's DocumentFiles), Import Mesh, Export, Export Image,
// Build Sheet, Replay Input and Quit. File dialogs start in the last folder used; exports are
// suggested beside the document, named after it.
#pragma once

#include <QObject>

class QAction;
class QMainWindow;
class QMenu;

namespace views {
class ViewLayout;
}

namespace app {

class EditorSession;

class FileActions : public QObject {
    Q_OBJECT
public:
    FileActions(EditorSession& session, views::ViewLayout& layout, QMainWindow& window,
                QObject* parent = nullptr);

    QAction* importMeshAction() const { return importMesh_; }
    QAction* exportAction() const { return export_; }
    QAction* exportImageAction() const { return exportImage_; }
    QAction* buildSheetAction() const { return buildSheet_; }
    QAction* replayAction() const { return replay_; }
    QAction* quitAction() const { return quit_; }
    /// The File menu, in order.
    void fillMenu(QMenu* menu, QMenu* templates) const;

    /// Asks the unit and options for a mesh file and imports it as a mesh part.
    void importMeshFile(const QString& path);
    /// Plays a recorded cursor stream into the editor; false (and a message box) when it cannot.
    bool replayFile(const QString& path);

signals:
    void message(const QString& text);

private:
    void importMesh();
    void exportMesh();
    void exportImage();
    void buildSheet();
    void replay();

    EditorSession& session_;
    views::ViewLayout& layout_;
    QMainWindow& window_;
    QAction* importMesh_;
    QAction* export_;
    QAction* exportImage_;
    QAction* buildSheet_;
    QAction* replay_;
    QAction* quit_;
};

} // namespace app
