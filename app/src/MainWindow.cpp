// The editor's main window (see MainWindow.h): it creates the document, the views, the tools and
// the dock panels and wires them together; the behaviour lives in those objects.
#include "app/MainWindow.h"

#include "BuildSheetDialog.h"
#include "Docks.h"
#include "DocumentFiles.h"
#include "ExportDialog.h"
#include "ExportImageDialog.h"
#include "ImportMeshDialog.h"
#include "PhysicsActions.h"
#include "PreferencesDialog.h"
#include "TemplateActions.h"
#include "app/EditorSession.h"
#include "app/Version.h"
#include "docks/DevicesDock.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "model/Document.h"
#include "model/UndoMacro.h"
#include "model/commands/HookCommands.h"
#include "model/commands/RemoveHoopCommand.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "tools/CursorToolDriver.h"
#include "tools/PaintTool.h"
#include "tools/ToolManager.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

// The icons are compiled into the static app library; make sure the linker keeps them.
static void initialiseResources() {
    Q_INIT_RESOURCE(resources);
}

namespace app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    initialiseResources();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/stringsculpt.svg")));
    setDockNestingEnabled(true);
    setAcceptDrops(true);
    setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    // The session owns the document, the selection and the physics; everything here observes it.
    session_ = new EditorSession(this);
    document_ = &session_->document();
    selection_ = &session_->selection();
    layout_ = new views::ViewLayout(*document_, selection_, this);
    setCentralWidget(layout_);

    files_ = new DocumentFiles(*document_, this, this);
    connect(files_, &DocumentFiles::currentPathChanged, this, &MainWindow::updateTitle);
    connect(files_, &DocumentFiles::opened, this, [this] {
        for (views::SceneView* view : layout_->views())
            view->setCameraPreset(view->cameraPreset());
    });
    connect(&document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&document_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
    connect(document_, &model::Document::documentReset, this, &MainWindow::updateTitle);

    cursors_ = new input::CursorHub(this);
    auto* mouseCursor = new input::ManualCursorSource(QStringLiteral("mouse"));
    cursors_->addSource(mouseCursor);
    tools_ = new ToolManager(
        ToolContext{*document_, *selection_, *layout_,
                    [this](const QString& message) { statusBar()->showMessage(message, 8000); },
                    mouseCursor},
        this);
    tools_->attach();
    cursorTools_ = new CursorToolDriver(*cursors_, *document_, *selection_, *layout_,
                                        *tools_->find<PaintTool>(), this);

    physicsActions_ = new PhysicsActions(*session_, *layout_, this, this);
    templateActions_ = new TemplateActions(*files_, *layout_, this, this);
    for (QObject* reactions :
         {static_cast<QObject*>(physicsActions_), static_cast<QObject*>(templateActions_)})
        connect(reactions, SIGNAL(message(QString)), this, SLOT(showStatusMessage(QString)));
    createActions();
    createMenus();
    createToolBar();
    createStatusBar();
    docks_ = new Docks(*this, *session_, *layout_, *cursors_);
    docks_->addTo(this, viewMenu_);
    connect(cursorTools_, &CursorToolDriver::graspStarted, docks_->devices(),
            [this](const QString& cursor) { docks_->devices()->rumble(cursor); });
    connect(docks_->devices(), &DevicesDock::buttonMappingChanged, cursorTools_,
            &CursorToolDriver::setButtons);
    cursorTools_->setButtons(docks_->devices()->drawButton(), docks_->devices()->graspButton());
    updateTitle();
    resize(1280, 800);
}

MainWindow::~MainWindow() {
    // The document (a child) clears its undo stack as it dies; the title must not follow it then.
    disconnect(&document_->undoStack(), nullptr, this, nullptr);
    // Docks is no QObject: it only points at the dock widgets (children of the window, deleted
    // with it), so it is deleted here — LeakSanitizer found it left behind by every window.
    delete docks_;
    docks_ = nullptr;
}

QUndoStack* MainWindow::undoStack() const {
    return &document_->undoStack();
}

views::SceneView* MainWindow::viewport() const {
    return layout_->activeView();
}

void MainWindow::showStatusMessage(const QString& message) {
    statusBar()->showMessage(message, 10000);
}

void MainWindow::updateTitle() {
    setWindowTitle(QStringLiteral("%1[*] — %2").arg(files_->displayName(), applicationName()));
    setWindowModified(!document_->undoStack().isClean());
    if (statusCounts_) {
        statusCounts_->setText(tr("%1 hoops · %2 strings · %3 hooks")
                                   .arg(document_->hoops().size())
                                   .arg(document_->stringCount())
                                   .arg(document_->hooks().size()));
    }
}

void MainWindow::createActions() {
    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    undoAction_ = undoStack()->createUndoAction(this, tr("&Undo"));
    undoAction_->setShortcut(QKeySequence::Undo);
    undoAction_->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
    redoAction_ = undoStack()->createRedoAction(this, tr("&Redo"));
    redoAction_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redoAction_->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));

    deleteAction_ = new QAction(tr("&Delete Selection"), this);
    deleteAction_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
    deleteAction_->setStatusTip(tr("Delete the selected hoops, sectors, stringings and hooks"));
    connect(deleteAction_, &QAction::triggered, this, &MainWindow::deleteSelection);

    struct PresetSpec {
        views::CameraPreset preset;
        QString text;
        QKeySequence key;
        QString icon;
    };
    const PresetSpec presets[] = {
        {views::CameraPreset::Iso, tr("&Isometric View"), QKeySequence(Qt::Key_0),
         QStringLiteral(":/icons/view-iso.svg")},
        {views::CameraPreset::Front, tr("&Front View"), QKeySequence(Qt::Key_1),
         QStringLiteral(":/icons/view-front.svg")},
        {views::CameraPreset::Side, tr("&Side View"), QKeySequence(Qt::Key_3),
         QStringLiteral(":/icons/view-side.svg")},
        {views::CameraPreset::Top, tr("&Top View"), QKeySequence(Qt::Key_7),
         QStringLiteral(":/icons/view-top.svg")},
    };
    for (const PresetSpec& spec : presets) {
        auto* action = new QAction(QIcon(spec.icon), spec.text, this);
        action->setShortcut(spec.key);
        action->setStatusTip(
            tr("Look at the scene from a standard direction in the active view (%1)")
                .arg(spec.key.toString(QKeySequence::NativeText)));
        const views::CameraPreset preset = spec.preset;
        connect(action, &QAction::triggered, this, [this, preset] {
            viewport()->setCameraPreset(preset);
            statusView_->setText(
                tr("%1 view: %2").arg(viewport()->title(), views::cameraPresetName(preset)));
        });
        presetActions_.append(action);
    }

    zoomFitAction_ =
        new QAction(QIcon(QStringLiteral(":/icons/zoom-fit.svg")), tr("Zoom to &Fit"), this);
    zoomFitAction_->setShortcut(QKeySequence(Qt::Key_F));
    zoomFitAction_->setStatusTip(tr("Fit the sculpture into every view (F)"));
    connect(zoomFitAction_, &QAction::triggered, layout_, &views::ViewLayout::zoomAllToFit);

    singleViewAction_ =
        new QAction(QIcon(QStringLiteral(":/icons/view-single.svg")), tr("Single &View"), this);
    singleViewAction_->setCheckable(true);
    singleViewAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    singleViewAction_->setStatusTip(tr("Show only the active view, or all four (Ctrl+Space)"));
    connect(singleViewAction_, &QAction::toggled, layout_, &views::ViewLayout::setSingleView);

    perspectiveAction_ = new QAction(tr("&Perspective Projection"), this);
    perspectiveAction_->setCheckable(true);
    perspectiveAction_->setShortcut(QKeySequence(Qt::Key_5));
    perspectiveAction_->setStatusTip(
        tr("Perspective or orthographic projection in the active view (5)"));
    connect(perspectiveAction_, &QAction::triggered, this,
            [this](bool perspective) { viewport()->setParallelProjection(!perspective); });
    connect(layout_, &views::ViewLayout::activeViewChanged, this, [this](views::SceneView* view) {
        perspectiveAction_->setChecked(!view->parallelProjection());
        statusView_->setText(tr("Active: %1").arg(view->title()));
    });
    perspectiveAction_->setChecked(!viewport()->parallelProjection());

    antiAliasAction_ = new QAction(tr("&Anti-aliasing"), this);
    antiAliasAction_->setCheckable(true);
    antiAliasAction_->setStatusTip(
        tr("Smooth edges with 8x multisampling (4x slower without a graphics card)"));
    connect(antiAliasAction_, &QAction::toggled, this, [this](bool on) {
        layout_->setMultiSamples(on ? 8 : 0);
        QSettings().setValue(QStringLiteral("view/antiAliasing"), on);
    });

    shadowsAction_ = new QAction(tr("&Shadows on the Ground"), this);
    shadowsAction_->setCheckable(true);
    shadowsAction_->setChecked(true);
    connect(shadowsAction_, &QAction::toggled, layout_, &views::ViewLayout::setShadowsVisible);

    tubesAction_ = new QAction(tr("Strings as &Tubes at Rest"), this);
    tubesAction_->setCheckable(true);
    tubesAction_->setChecked(true);
    tubesAction_->setStatusTip(
        tr("Draw strings as tubes of their diameter when the view is still"));
    connect(tubesAction_, &QAction::toggled, layout_, &views::ViewLayout::setTubesAtRest);

    presentationAction_ = new QAction(tr("&Presentation Mode"), this);
    presentationAction_->setCheckable(true);
    presentationAction_->setShortcut(QKeySequence(Qt::Key_F11));
    presentationAction_->setStatusTip(
        tr("Full screen, one large view, slow turntable (F11; Esc leaves)"));
    connect(presentationAction_, &QAction::toggled, this, &MainWindow::setPresentationMode);
    turntable_ = new QTimer(this);
    turntable_->setInterval(40);
    connect(turntable_, &QTimer::timeout, this, [this] { viewport()->orbit(0.4); });

    stereoGroup_ = new QActionGroup(this);
    const std::pair<views::StereoMode, QString> stereo[] = {
        {views::StereoMode::Off, tr("Off")},
        {views::StereoMode::Anaglyph, tr("Anaglyph (Red/Cyan)")},
        {views::StereoMode::SideBySide, tr("Side by Side")},
        {views::StereoMode::QuadBuffer, tr("Quad-Buffer (Shutter Glasses)")}};
    for (const auto& [mode, text] : stereo) {
        QAction* action = stereoGroup_->addAction(text);
        action->setCheckable(true);
        action->setChecked(mode == views::StereoMode::Off);
        const views::StereoMode m = mode;
        connect(action, &QAction::triggered, this, [this, m] {
            QString problem;
            if (!viewport()->setStereoMode(m, &problem)) {
                QMessageBox::information(this, tr("Stereo"), problem);
                stereoGroup_->actions().front()->setChecked(true);
            }
        });
    }
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("FileMenu"));
    file->addAction(files_->newAction());
    QMenu* templates = file->addMenu(tr("New from &Template"));
    templates->setObjectName(QStringLiteral("NewFromTemplateMenu"));
    templates->addActions(templateActions_->actions());
    file->addAction(files_->openAction());
    file->addMenu(files_->recentMenu());
    file->addSeparator();
    file->addAction(files_->saveAction());
    file->addAction(files_->saveAsAction());
    file->addSeparator();
    QAction* importMesh = file->addAction(tr("Import &Mesh…"));
    importMesh->setObjectName(QStringLiteral("ImportMeshAction"));
    importMesh->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    importMesh->setStatusTip(
        tr("Add a closed mesh (OBJ, STL, PLY, 3DS, glTF, COLLADA, X3D) as a rigid part"));
    connect(importMesh, &QAction::triggered, this, [this] {
        const QString dir = files_->currentPath().isEmpty()
                                ? QDir::homePath()
                                : QFileInfo(files_->currentPath()).absolutePath();
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Import Mesh"), dir, meshFileFilter());
        if (!path.isEmpty())
            importMeshFile(path);
    });
    file->addSeparator();
    QAction* exportMesh = file->addAction(tr("&Export…"));
    exportMesh->setObjectName(QStringLiteral("ExportAction"));
    exportMesh->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportMesh->setStatusTip(
        tr("Write the sculpture as a mesh file: OBJ, STL, PLY, glTF, 3DS or X3D"));
    connect(exportMesh, &QAction::triggered, this, [this] {
        const QString current = files_->currentPath();
        const QString suggested =
            current.isEmpty() ? QString()
                              : QFileInfo(current).absolutePath() + QLatin1Char('/') +
                                    QFileInfo(current).completeBaseName() + QStringLiteral(".obj");
        if (ExportDialog::run(this, *document_, suggested))
            statusBar()->showMessage(tr("Exported"), 5000);
    });
    QAction* exportImage = file->addAction(tr("Export &Image…"));
    exportImage->setObjectName(QStringLiteral("ExportImageAction"));
    exportImage->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E));
    exportImage->setStatusTip(tr("Save the active view as a PNG at any resolution up to 8192 px, "
                                 "optionally with a transparent background"));
    connect(exportImage, &QAction::triggered, this, &MainWindow::exportImage);
    QAction* buildSheet = file->addAction(tr("&Build Sheet…"));
    buildSheet->setObjectName(QStringLiteral("BuildSheetAction"));
    buildSheet->setStatusTip(
        tr("Write drilling templates, string lengths and the threading order for fabrication"));
    connect(buildSheet, &QAction::triggered, this, [this] {
        BuildSheetDialog dialog(*document_, files_->currentPath(), this);
        dialog.exec();
    });
    file->addSeparator();
    QAction* replay = file->addAction(tr("Replay &Input…"));
    replay->setStatusTip(tr("Play a recorded cursor stream (tracked hands) into the editor"));
    connect(replay, &QAction::triggered, this, &MainWindow::replayInput);
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("EditMenu"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);
    edit->addSeparator();
    edit->addAction(deleteAction_);
    edit->addSeparator();
    preferencesAction_ = edit->addAction(tr("&Preferences…"));
    preferencesAction_->setObjectName(QStringLiteral("PreferencesAction"));
    preferencesAction_->setShortcut(QKeySequence::Preferences);
    preferencesAction_->setMenuRole(QAction::PreferencesRole);
    preferencesAction_->setStatusTip(tr("Autosave interval and other settings"));
    connect(preferencesAction_, &QAction::triggered, this, [this] {
        PreferencesDialog dialog(*files_, this);
        dialog.exec();
    });

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->setObjectName(QStringLiteral("ViewMenu"));
    for (QAction* action : presetActions_)
        viewMenu_->addAction(action);
    viewMenu_->addSeparator();
    viewMenu_->addAction(zoomFitAction_);
    viewMenu_->addAction(singleViewAction_);
    viewMenu_->addAction(perspectiveAction_);
    viewMenu_->addSeparator();
    viewMenu_->addAction(shadowsAction_);
    viewMenu_->addAction(tubesAction_);
    viewMenu_->addAction(antiAliasAction_);
    QMenu* stereo = viewMenu_->addMenu(tr("S&tereo"));
    stereo->addActions(stereoGroup_->actions());
    viewMenu_->addAction(presentationAction_);
    viewMenu_->addSeparator();

    QMenu* physicsMenu = menuBar()->addMenu(tr("&Physics"));
    physicsMenu->setObjectName(QStringLiteral("PhysicsMenu"));
    physicsMenu->addAction(physicsActions_->checkNowAction());
    physicsMenu->addAction(physicsActions_->simulateAction());
    physicsMenu->addSeparator();
    physicsMenu->addAction(physicsActions_->findFormAction());
    physicsMenu->addAction(physicsActions_->makeItHangAction());

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->setObjectName(QStringLiteral("ToolsMenu"));
    for (QAction* action : tools_->actions())
        tools->addAction(action);
    tools->addSeparator();
    QAction* resetLayout = tools->addAction(tr("&Reset Window Layout"));
    resetLayout->setStatusTip(tr("Forget the saved window size and dock layout"));
    connect(resetLayout, &QAction::triggered, this, [this] {
        QSettings().remove(QStringLiteral("window"));
        resize(1280, 800);
    });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("HelpMenu"));
    QAction* shortcuts = help->addAction(tr("&Keyboard Shortcuts"));
    shortcuts->setShortcut(QKeySequence::HelpContents);
    connect(shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
    QAction* about = help->addAction(tr("&About StringSculpt"));
    about->setMenuRole(QAction::AboutRole);
    connect(about, &QAction::triggered, this, &MainWindow::showAbout);
    QAction* aboutQt = help->addAction(tr("About &Qt"));
    connect(aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createToolBar() {
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("MainToolBar"));
    bar->setIconSize(QSize(24, 24));
    bar->addAction(files_->newAction());
    bar->addAction(files_->openAction());
    bar->addAction(files_->saveAction());
    bar->addSeparator();
    bar->addAction(undoAction_);
    bar->addAction(redoAction_);
    bar->addSeparator();
    for (QAction* action : presetActions_)
        bar->addAction(action);
    bar->addAction(zoomFitAction_);
    bar->addAction(singleViewAction_);

    QToolBar* toolBar = addToolBar(tr("Tools"));
    toolBar->setObjectName(QStringLiteral("ToolsToolBar"));
    toolBar->setIconSize(QSize(28, 28));
    for (QAction* action : tools_->actions())
        toolBar->addAction(action);
}

void MainWindow::createStatusBar() {
    statusView_ = new QLabel(tr("Active: %1").arg(viewport()->title()), this);
    statusCounts_ = new QLabel(this);
    statusBar()->addPermanentWidget(statusCounts_);
    statusBar()->addPermanentWidget(new QLabel(tr("Units: mm"), this));
    statusBar()->addPermanentWidget(statusView_);
    statusBar()->showMessage(tr("Ready — drag to orbit, Shift+drag to pan, wheel to zoom; "
                                "S P T R E H pick the tools"));
}

void MainWindow::deleteSelection() {
    const QList<views::SelectionItem> items = selection_->items();
    if (items.isEmpty())
        return;
    model::UndoMacro macro(document_->undoStack(), tr("Delete selection"));
    // Hooks and stringings first, then sectors, then hoops, so nothing is removed twice.
    for (auto kind : {views::SelectionItem::Kind::Hook, views::SelectionItem::Kind::Stringing,
                      views::SelectionItem::Kind::Sector, views::SelectionItem::Kind::Hoop}) {
        for (const views::SelectionItem& item : items) {
            if (item.kind != kind)
                continue;
            switch (kind) {
            case views::SelectionItem::Kind::Hook:
                if (document_->hook(model::HookId(item.id)))
                    undoStack()->push(
                        new model::RemoveHookCommand(*document_, model::HookId(item.id)));
                break;
            case views::SelectionItem::Kind::Stringing:
                if (document_->stringing(model::StringingId(item.id)))
                    undoStack()->push(
                        new model::RemoveStringingCommand(*document_, model::StringingId(item.id)));
                break;
            case views::SelectionItem::Kind::Sector:
                if (document_->sector(model::SectorId(item.id)))
                    undoStack()->push(
                        new model::RemoveSectorCommand(*document_, model::SectorId(item.id)));
                break;
            case views::SelectionItem::Kind::Hoop:
                if (document_->hoop(model::HoopId(item.id)))
                    undoStack()->push(
                        new model::RemoveHoopCommand(*document_, model::HoopId(item.id)));
                break;
            }
        }
    }
    selection_->prune(*document_);
}

void MainWindow::setPresentationMode(bool on) {
    {
        const QSignalBlocker block(presentationAction_);
        presentationAction_->setChecked(on);
    }
    if (on) {
        presentationState_ = saveState();
        for (QDockWidget* dock : findChildren<QDockWidget*>())
            dock->hide();
        for (QToolBar* bar : findChildren<QToolBar*>())
            bar->hide();
        menuBar()->hide();
        statusBar()->hide();
        singleViewAction_->setChecked(true);
        layout_->setActiveView(layout_->views().front());
        layout_->setLargeLabels(true);
        showFullScreen();
        turntable_->start();
    } else {
        turntable_->stop();
        layout_->setLargeLabels(false);
        showNormal();
        menuBar()->show();
        statusBar()->show();
        singleViewAction_->setChecked(false);
        restoreState(presentationState_);
        for (QToolBar* bar : findChildren<QToolBar*>())
            bar->show();
    }
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && presentationAction_->isChecked()) {
        presentationAction_->setChecked(false);
        return;
    }
    QMainWindow::keyPressEvent(event);
}

bool MainWindow::openFile(const QString& path, QString* error) {
    return files_->open(path, error);
}

void MainWindow::importMeshFile(const QString& path) {
    auto* dialog = new ImportMeshDialog(*document_, path, this);
    dialog->setObjectName(QStringLiteral("ImportMeshDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const MeshImportOutcome& outcome = dialog->outcome();
        selection_->select(views::SelectionItem::hoop(outcome.hoop));
        QString message = tr("Imported %1 triangles (%2 cm³, %3 g)")
                              .arg(outcome.triangles)
                              .arg(outcome.volumeMm3 / 1000.0, 0, 'f', 1)
                              .arg(outcome.massG, 0, 'f', 1);
        if (!outcome.warnings.isEmpty())
            message += QStringLiteral(" — ") + outcome.warnings.join(QStringLiteral("; "));
        statusBar()->showMessage(message, 10000);
    });
    dialog->open();
}

void MainWindow::exportImage() {
    views::SceneView* view = viewport();
    if (!view)
        return;
    const QSize viewSize = view->size() * view->devicePixelRatioF();
    const QString current = files_->currentPath();
    const QString suggested =
        current.isEmpty() ? QDir::home().filePath(QStringLiteral("sculpture.png"))
                          : QFileInfo(current).absolutePath() + QLatin1Char('/') +
                                QFileInfo(current).completeBaseName() + QStringLiteral(".png");
    auto* dialog = new ExportImageDialog(viewSize, suggested, this);
    dialog->setObjectName(QStringLiteral("ExportImageDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    const views::CameraState camera = view->cameraState();
    connect(dialog, &QDialog::accepted, this, [this, dialog, camera] {
        const ExportImageSettings settings = dialog->settings();
        QApplication::setOverrideCursor(Qt::WaitCursor);
        statusBar()->showMessage(
            tr("Rendering %1 × %2…").arg(settings.size.width()).arg(settings.size.height()));
        QString error;
        const bool ok = exportViewImage(*document_, camera, settings, &error);
        QApplication::restoreOverrideCursor();
        if (!ok) {
            statusBar()->clearMessage();
            QMessageBox::warning(this, tr("Export Image"),
                                 tr("The image was not exported: %1").arg(error));
            return;
        }
        statusBar()->showMessage(tr("Exported %1 (%2 × %3)")
                                     .arg(QDir::toNativeSeparators(settings.path))
                                     .arg(settings.size.width())
                                     .arg(settings.size.height()),
                                 8000);
    });
    dialog->open();
}

void MainWindow::replayInput() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Replay Input"), QString(),
        tr("Cursor recordings (*.cursors.jsonl *.jsonl);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!docks_->devices()->replay(path, 1.0, &error))
        QMessageBox::warning(this, tr("Replay Input"),
                             tr("Cannot replay '%1': %2").arg(path, error));
    else
        statusBar()->showMessage(tr("Replaying %1 — Paint draws with the primary button, Tongs "
                                    "grasps with the secondary")
                                     .arg(path),
                                 8000);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() &&
        urls.front().toLocalFile().endsWith(QStringLiteral(".sculpt"), Qt::CaseInsensitive))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !files_->maybeSave())
        return;
    QString error;
    if (!openFile(urls.front().toLocalFile(), &error))
        QMessageBox::warning(this, tr("Open Sculpture"), error);
    event->acceptProposedAction();
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About StringSculpt"),
                       tr("<h3>StringSculpt %1</h3><p>An editor for string sculptures: rigid hoops "
                          "joined by tightened strings, hung from hooks and tested for "
                          "stability.</p>")
                           .arg(applicationVersion()));
}

void MainWindow::showShortcuts() {
    QString rows;
    for (QAction* action : findChildren<QAction*>()) {
        if (action->shortcut().isEmpty())
            continue;
        rows += QStringLiteral("<tr><td>%1</td><td><b>%2</b></td></tr>")
                    .arg(action->text().remove(QLatin1Char('&')),
                         action->shortcut().toString(QKeySequence::NativeText));
    }
    QMessageBox::information(this, tr("Keyboard Shortcuts"),
                             QStringLiteral("<table cellspacing='6'>%1</table>").arg(rows));
}

void MainWindow::restoreWindowState() {
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    antiAliasAction_->setChecked(
        settings.value(QStringLiteral("view/antiAliasing"), false).toBool());
}

void MainWindow::saveWindowState() {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    if (presentationAction_->isChecked())
        presentationAction_->setChecked(false);
    saveWindowState();
    event->accept();
}

} // namespace app
