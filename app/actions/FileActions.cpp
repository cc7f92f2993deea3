// The File menu's reactions (see FileActions.h).
#include "FileActions.h"

#include "BuildSheetDialog.h"
#include "DeviceServices.h"
#include "DocumentFiles.h"
#include "ExportDialog.h"
#include "ExportImageDialog.h"
#include "ImportMeshDialog.h"
#include "app/EditorSession.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>

namespace app {

FileActions::FileActions(EditorSession& session, views::ViewLayout& layout, QMainWindow& window,
                         QObject* parent)
    : QObject(parent), session_(session), layout_(layout), window_(window) {
    importMesh_ = new QAction(tr("Import &Mesh…"), this);
    importMesh_->setObjectName(QStringLiteral("ImportMeshAction"));
    importMesh_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    importMesh_->setStatusTip(
        tr("Add a closed mesh (OBJ, STL, PLY, 3DS, glTF, COLLADA, X3D) as a rigid part"));
    connect(importMesh_, &QAction::triggered, this, &FileActions::importMesh);

    export_ = new QAction(tr("&Export…"), this);
    export_->setObjectName(QStringLiteral("ExportAction"));
    export_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    export_->setStatusTip(
        tr("Write the sculpture as a mesh file: OBJ, STL, PLY, glTF, 3DS or X3D"));
    connect(export_, &QAction::triggered, this, &FileActions::exportMesh);

    exportImage_ = new QAction(tr("Export &Image…"), this);
    exportImage_->setObjectName(QStringLiteral("ExportImageAction"));
    exportImage_->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E));
    exportImage_->setStatusTip(tr("Save the active view as a PNG at any resolution up to 8192 px, "
                                  "optionally with a transparent background"));
    connect(exportImage_, &QAction::triggered, this, &FileActions::exportImage);

    buildSheet_ = new QAction(tr("&Build Sheet…"), this);
    buildSheet_->setObjectName(QStringLiteral("BuildSheetAction"));
    buildSheet_->setStatusTip(
        tr("Write drilling templates, string lengths and the threading order for fabrication"));
    connect(buildSheet_, &QAction::triggered, this, &FileActions::buildSheet);

    replay_ = new QAction(tr("Replay &Input…"), this);
    replay_->setObjectName(QStringLiteral("ReplayInputAction"));
    replay_->setStatusTip(tr("Play a recorded cursor stream (tracked hands) into the editor"));
    connect(replay_, &QAction::triggered, this, &FileActions::replay);

    quit_ = new QAction(tr("&Quit"), this);
    quit_->setShortcut(QKeySequence::Quit);
    quit_->setMenuRole(QAction::QuitRole);
    connect(quit_, &QAction::triggered, &window_, &QWidget::close);
}

void FileActions::fillMenu(QMenu* menu, QMenu* templates) const {
    DocumentFiles& files = session_.files();
    menu->addAction(files.newAction());
    menu->addMenu(templates);
    menu->addAction(files.openAction());
    menu->addMenu(files.recentMenu());
    menu->addSeparator();
    menu->addAction(files.saveAction());
    menu->addAction(files.saveAsAction());
    menu->addSeparator();
    menu->addAction(importMesh_);
    menu->addSeparator();
    menu->addAction(export_);
    menu->addAction(exportImage_);
    menu->addAction(buildSheet_);
    menu->addSeparator();
    menu->addAction(replay_);
    menu->addSeparator();
    menu->addAction(quit_);
}

void FileActions::importMesh() {
    const QString path = QFileDialog::getOpenFileName(
        &window_, tr("Import Mesh"), session_.files().lastFolder(), meshFileFilter());
    if (!path.isEmpty())
        importMeshFile(path);
}

void FileActions::importMeshFile(const QString& path) {
    session_.files().rememberFolder(path);
    auto* dialog = new ImportMeshDialog(session_.document(), path, &window_);
    dialog->setObjectName(QStringLiteral("ImportMeshDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const MeshImportOutcome& outcome = dialog->outcome();
        session_.selection().select(views::SelectionItem::hoop(outcome.hoop));
        QString text = tr("Imported %1 triangles (%2 cm³, %3 g)")
                           .arg(outcome.triangles)
                           .arg(outcome.volumeMm3 / 1000.0, 0, 'f', 1)
                           .arg(outcome.massG, 0, 'f', 1);
        if (!outcome.warnings.isEmpty())
            text += QStringLiteral(" — ") + outcome.warnings.join(QStringLiteral("; "));
        emit message(text);
    });
    dialog->open();
}

void FileActions::exportMesh() {
    const QString suggested = session_.files().suggestedPath(QStringLiteral(".obj"));
    if (ExportDialog::run(&window_, session_.document(), suggested))
        emit message(tr("Exported"));
}

void FileActions::exportImage() {
    views::SceneView* view = layout_.activeView();
    if (!view)
        return;
    const QSize viewSize = view->size() * view->devicePixelRatioF();
    auto* dialog = new ExportImageDialog(
        viewSize, session_.files().suggestedPath(QStringLiteral(".png")), &window_);
    dialog->setObjectName(QStringLiteral("ExportImageDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    const views::CameraState camera = view->cameraState();
    connect(dialog, &QDialog::accepted, this, [this, dialog, camera] {
        const ExportImageSettings settings = dialog->settings();
        session_.files().rememberFolder(settings.path);
        QApplication::setOverrideCursor(Qt::WaitCursor);
        emit message(
            tr("Rendering %1 × %2…").arg(settings.size.width()).arg(settings.size.height()));
        QString error;
        const bool ok = exportViewImage(session_.document(), camera, settings, &error);
        QApplication::restoreOverrideCursor();
        if (!ok) {
            emit message(QString());
            QMessageBox::warning(&window_, tr("Export Image"),
                                 tr("The image was not exported: %1").arg(error));
            return;
        }
        emit message(tr("Exported %1 (%2 × %3)")
                         .arg(QDir::toNativeSeparators(settings.path))
                         .arg(settings.size.width())
                         .arg(settings.size.height()));
    });
    dialog->open();
}

void FileActions::buildSheet() {
    BuildSheetDialog dialog(session_.document(), session_.files().currentPath(), &window_);
    dialog.exec();
}

void FileActions::replay() {
    const QString path = QFileDialog::getOpenFileName(
        &window_, tr("Replay Input"), session_.files().lastFolder(),
        tr("Cursor recordings (*.cursors.jsonl *.jsonl);;All files (*)"));
    if (!path.isEmpty())
        replayFile(path);
}

bool FileActions::replayFile(const QString& path) {
    QString error;
    if (!session_.devices().replay(path, 1.0, &error)) {
        QMessageBox::warning(&window_, tr("Replay Input"),
                             tr("Cannot replay '%1': %2").arg(path, error));
        return false;
    }
    session_.files().rememberFolder(path);
    emit message(tr("Replaying %1 with cursors of its own (\"replay: …\"); the status bar shows "
                    "its progress, Pause and Stop")
                     .arg(QFileInfo(path).fileName()));
    return true;
}

} // namespace app
