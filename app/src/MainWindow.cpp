// The editor's main window (see MainWindow.h): it makes the session, the views, the action
// families and the dock panels, and builds the menus and tool bars from the actions; the behaviour
// lives in those objects.
#include "app/MainWindow.h"

#include "ClassroomMode.h"
#include "DeviceServices.h"
#include "Docks.h"
#include "DocumentFiles.h"
#include "EditActions.h"
#include "FileActions.h"
#include "HelpActions.h"
#include "PhysicsActions.h"
#include "PreferencesDialog.h"
#include "ReplayBar.h"
#include "StartPanel.h"
#include "TemplateActions.h"
#include "ViewActions.h"
#include "app/EditorSession.h"
#include "app/Version.h"
#include "model/Document.h"
#include "sweep/HoopSolid.h"
#include "tools/ToolManager.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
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

    // The session owns the document and the services; everything here observes and calls it.
    session_ = new EditorSession(this);
    layout_ = new views::ViewLayout(session_->document(), &session_->selection(), this);
    setCentralWidget(layout_);
    session_->attachViews(*layout_, [this](const QString& text) { showStatusMessage(text); });

    fileActions_ = new FileActions(*session_, *layout_, *this, this);
    editActions_ = new EditActions(*session_, *layout_, this, this);
    PreferencesDialog::applySavedOrbitStyle(*layout_);
    viewActions_ = new ViewActions(*layout_, *this, this);
    physicsActions_ = new PhysicsActions(*session_, *layout_, this, this);
    templateActions_ = new TemplateActions(session_->files(), *layout_, this, this);
    for (QObject* family : std::initializer_list<QObject*>{fileActions_, viewActions_,
                                                           physicsActions_, templateActions_})
        connect(family, SIGNAL(message(QString)), this, SLOT(showStatusMessage(QString)));
    createMenus();
    createToolBars();
    createStatusBar();
    helpActions_ = new HelpActions(session_->tools(), this, this);
    helpActions_->fillMenu(menuBar()->addMenu(tr("&Help")));
    menuBar()->actions().back()->menu()->setObjectName(QStringLiteral("HelpMenu"));
    docks_ = new Docks(*this, *session_, *layout_);
    docks_->addTo(this, viewMenu_);
    startPanel_ = new StartPanel(*session_, *templateActions_, layout_);
    classroom_ = new ClassroomMode(*session_, *layout_, *this, *viewActions_, this);
    addAction(physicsActions_->simulateAction()); // Ctrl+R also with the menus hidden

    DocumentFiles& files = session_->files();
    connect(&files, &DocumentFiles::currentPathChanged, this, &MainWindow::updateTitle);
    connect(&files, &DocumentFiles::opened, this, [this] {
        for (views::SceneView* view : layout_->views())
            view->setCameraPreset(view->cameraPreset());
    });
    model::Document& document = session_->document();
    connect(&document.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&document.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
    connect(&document, &model::Document::documentReset, this, &MainWindow::updateTitle);
    // A part placed or painted where it would be a speck in the view gets framed.
    connect(&document, &model::Document::hoopAdded, this, &MainWindow::frameNewPart);
    updateTitle();
    fitToScreen();
}

void MainWindow::fitToScreen() {
    const QSize preferred(1280, 800);
    const QScreen* shown = screen() ? screen() : QGuiApplication::primaryScreen();
    if (!shown) {
        resize(preferred);
        return;
    }
    // On a small screen (a 1024×768 projector) the window takes the available area, maximised:
    // the panels, the status bar and the title bar's buttons stay on the screen.
    const QRect available = shown->availableGeometry();
    if (available.width() >= preferred.width() + 40 &&
        available.height() >= preferred.height() + 60) {
        resize(preferred);
        return;
    }
    setGeometry(available); // without a window manager, maximised means nothing
    setWindowState(windowState() | Qt::WindowMaximized);
}

MainWindow::~MainWindow() {
    // The document (a child) clears its undo stack as it dies; the title must not follow it then.
    disconnect(&session_->document().undoStack(), nullptr, this, nullptr);
    // Docks is no QObject: it only points at the dock widgets (children of the window, deleted
    // with it), so it is deleted here — LeakSanitizer found it left behind by every window.
    delete docks_;
    docks_ = nullptr;
}

model::Document& MainWindow::document() const {
    return session_->document();
}
views::SelectionModel& MainWindow::selection() const {
    return session_->selection();
}
ToolManager& MainWindow::tools() const {
    return session_->tools();
}
DocumentFiles& MainWindow::files() const {
    return session_->files();
}
input::CursorHub& MainWindow::cursors() const {
    return session_->devices().cursors();
}
CursorToolDriver& MainWindow::cursorTools() const {
    return session_->cursorTools();
}
QAction* MainWindow::preferencesAction() const {
    return editActions_->preferencesAction();
}
QUndoStack* MainWindow::undoStack() const {
    return &session_->document().undoStack();
}
views::SceneView* MainWindow::viewport() const {
    return layout_->activeView();
}
void MainWindow::deleteSelection() {
    editActions_->deleteSelection();
}
void MainWindow::setPresentationMode(bool on) {
    classroom_->setActive(on);
}
bool MainWindow::openFile(const QString& path, QString* error) {
    return session_->files().open(path, error);
}
void MainWindow::importMeshFile(const QString& path) {
    fileActions_->importMeshFile(path);
}

void MainWindow::showStatusMessage(const QString& message) {
    if (message.isEmpty())
        statusBar()->clearMessage();
    else
        statusBar()->showMessage(message, 10000);
}

void MainWindow::updateTitle() {
    model::Document& document = session_->document();
    setWindowTitle(QStringLiteral("%1[*] — %2").arg(files().displayName(), applicationName()));
    setWindowModified(!document.undoStack().isClean());
    if (statusCounts_) {
        statusCounts_->setText(tr("%1 hoops · %2 strings · %3 hooks")
                                   .arg(document.hoops().size())
                                   .arg(document.stringCount())
                                   .arg(document.hooks().size()));
    }
}

void MainWindow::frameNewPart(model::HoopId hoop) {
    // After the views have the new part (queued: the scene builds its actors on the same signal).
    QTimer::singleShot(0, this, [this, hoop] {
        model::Document& document = session_->document();
        if (!document.hoop(hoop))
            return;
        const std::vector<float>& xyz = document.solid(hoop).mesh().positions;
        const Eigen::Isometry3d toWorld = document.hoopTransform(hoop);
        Eigen::AlignedBox3d box;
        for (size_t i = 0; i + 2 < xyz.size(); i += 3)
            box.extend(toWorld * Eigen::Vector3d(xyz[i], xyz[i + 1], xyz[i + 2]));
        if (!box.isEmpty())
            layout_->frameIfSmall(box, 0.1);
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("FileMenu"));
    auto* templates = new QMenu(tr("New from &Template"), file);
    templates->setObjectName(QStringLiteral("NewFromTemplateMenu"));
    templates->addActions(templateActions_->actions());
    fileActions_->fillMenu(file, templates);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("EditMenu"));
    editActions_->fillMenu(edit);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->setObjectName(QStringLiteral("ViewMenu"));
    viewActions_->fillMenu(viewMenu_);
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
    for (QAction* action : session_->tools().actions())
        tools->addAction(action);
    tools->addSeparator();
    // The tracked hand's stroke (Paint) or grasp (Tongs) held on until pressed again: the Devices
    // panel's "Stroke on/off" button, from the keyboard.
    auto* strokeToggle = new QAction(tr("Hand &Stroke On/Off"), this);
    strokeToggle->setObjectName(QStringLiteral("StrokeToggleAction"));
    strokeToggle->setCheckable(true);
    strokeToggle->setShortcut(QKeySequence(Qt::Key_F8));
    strokeToggle->setToolTip(
        tr("The tracked hand draws (Paint) or holds (Tongs) until this is "
           "turned off (F8); holding the trigger key does the same while held"));
    DeviceServices& devices = session_->devices();
    connect(strokeToggle, &QAction::toggled, &devices, &DeviceServices::setStrokeToggle);
    connect(&devices, &DeviceServices::triggersChanged, strokeToggle, [strokeToggle, &devices] {
        const QSignalBlocker block(strokeToggle);
        strokeToggle->setChecked(devices.strokeToggle());
    });
    tools->addAction(strokeToggle);
}

void MainWindow::createToolBars() {
    DocumentFiles& files = session_->files();
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("MainToolBar"));
    bar->setIconSize(QSize(24, 24));
    bar->addAction(files.newAction());
    bar->addAction(files.openAction());
    bar->addAction(files.saveAction());
    bar->addSeparator();
    bar->addAction(editActions_->undoAction());
    bar->addAction(editActions_->redoAction());
    bar->addSeparator();
    for (QAction* action : viewActions_->presetActions())
        bar->addAction(action);
    bar->addAction(viewActions_->zoomFitAction());
    bar->addAction(viewActions_->singleViewAction());

    QToolBar* toolBar = addToolBar(tr("Tools"));
    toolBar->setObjectName(QStringLiteral("ToolsToolBar"));
    toolBar->setIconSize(QSize(28, 28));
    for (QAction* action : session_->tools().actions())
        toolBar->addAction(action);
}

void MainWindow::createStatusBar() {
    statusView_ = new QLabel(tr("Active: %1").arg(viewport()->title()), this);
    statusCounts_ = new QLabel(this);
    // Recording and replaying the cursor stream: shown only while they run.
    statusBar()->addPermanentWidget(new RecordingIndicator(session_->devices(), this));
    statusBar()->addPermanentWidget(new ReplayBar(session_->devices(), this));
    statusBar()->addPermanentWidget(statusCounts_);
    statusBar()->addPermanentWidget(new QLabel(tr("Units: mm"), this));
    statusBar()->addPermanentWidget(statusView_);
    connect(layout_, &views::ViewLayout::activeViewChanged, this, [this](views::SceneView* view) {
        statusView_->setText(tr("Active: %1").arg(view->title()));
    });
    statusBar()->showMessage(tr("Ready — drag to orbit, Shift+drag to pan, wheel to zoom; "
                                "S P T R E H pick the tools; F1 lists every key and gesture"));
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
    // Esc leaves classroom mode also when its shortcut cannot fire (the window is not active).
    if (event->key() == Qt::Key_Escape && classroom_->isActive()) {
        classroom_->setActive(false);
        return;
    }
    QMainWindow::keyPressEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() &&
        urls.front().toLocalFile().endsWith(QStringLiteral(".sculpt"), Qt::CaseInsensitive))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !files().maybeSave())
        return;
    files().openOrShow(urls.front().toLocalFile());
    event->acceptProposedAction();
}

void MainWindow::restoreWindowState() {
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    viewActions_->antiAliasAction()->setChecked(
        settings.value(QStringLiteral("view/antiAliasing"), false).toBool());
}

void MainWindow::saveWindowState() {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!files().maybeSave()) {
        event->ignore();
        return;
    }
    if (classroom_->isActive())
        classroom_->setActive(false);
    saveWindowState();
    event->accept();
}

} // namespace app
