// The editor's main window (see MainWindow.h).
#include "app/MainWindow.h"

#include "app/Version.h"
#include "views/ViewportWidget.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>

// The icons are compiled into the static app library; make sure the linker keeps them.
static void initialiseResources() { Q_INIT_RESOURCE(resources); }

namespace app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    initialiseResources();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowTitle(applicationName());
    setWindowIcon(QIcon(QStringLiteral(":/icons/stringsculpt.svg")));
    setDockNestingEnabled(true);
    setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    undoStack_ = new QUndoStack(this);
    viewport_ = new views::ViewportWidget(this);
    viewport_->setObjectName(QStringLiteral("PerspectiveViewport"));
    setCentralWidget(viewport_);

    createActions();
    createMenus();
    createToolBar();
    createStatusBar();
    resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
    openAction_ = new QAction(style()->standardIcon(QStyle::SP_DialogOpenButton),
                              tr("&Open…"), this);
    openAction_->setShortcut(QKeySequence::Open);
    openAction_->setStatusTip(tr("Open a sculpture file (.sculpt)"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::openWithDialog);

    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    undoAction_ = undoStack_->createUndoAction(this, tr("&Undo"));
    undoAction_->setShortcut(QKeySequence::Undo);
    undoAction_->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
    redoAction_ = undoStack_->createRedoAction(this, tr("&Redo"));
    redoAction_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redoAction_->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));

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
        action->setStatusTip(tr("Look at the scene from a standard direction (%1)")
                                 .arg(spec.key.toString(QKeySequence::NativeText)));
        const views::CameraPreset preset = spec.preset;
        connect(action, &QAction::triggered, this, [this, preset] {
            viewport_->setCameraPreset(preset);
            statusView_->setText(tr("View: %1").arg(views::cameraPresetName(preset)));
        });
        presetActions_.append(action);
    }

    zoomFitAction_ = new QAction(QIcon(QStringLiteral(":/icons/zoom-fit.svg")), tr("Zoom to &Fit"),
                                 this);
    zoomFitAction_->setShortcut(QKeySequence(Qt::Key_F));
    zoomFitAction_->setStatusTip(tr("Fit the whole scene into the view (F)"));
    connect(zoomFitAction_, &QAction::triggered, viewport_, &views::ViewportWidget::zoomToFit);

    perspectiveAction_ = new QAction(tr("&Perspective Projection"), this);
    perspectiveAction_->setCheckable(true);
    perspectiveAction_->setChecked(true);
    perspectiveAction_->setShortcut(QKeySequence(Qt::Key_5));
    perspectiveAction_->setStatusTip(tr("Switch between perspective and orthographic projection (5)"));
    connect(perspectiveAction_, &QAction::toggled, this,
            [this](bool perspective) { viewport_->setParallelProjection(!perspective); });

    antiAliasAction_ = new QAction(tr("&Anti-aliasing"), this);
    antiAliasAction_->setCheckable(true);
    antiAliasAction_->setStatusTip(
        tr("Smooth edges with 8x multisampling (slow without a graphics card)"));
    connect(antiAliasAction_, &QAction::toggled, this, [this](bool on) {
        viewport_->setMultiSamples(on ? 8 : 0);
        QSettings().setValue(QStringLiteral("view/antiAliasing"), on);
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("FileMenu"));
    file->addAction(openAction_);
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("EditMenu"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("ViewMenu"));
    for (QAction* action : presetActions_)
        view->addAction(action);
    view->addSeparator();
    view->addAction(zoomFitAction_);
    view->addAction(perspectiveAction_);
    view->addAction(antiAliasAction_);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->setObjectName(QStringLiteral("ToolsMenu"));
    QAction* resetLayout = tools->addAction(tr("&Reset Window Layout"));
    resetLayout->setStatusTip(tr("Forget the saved window size and dock layout"));
    connect(resetLayout, &QAction::triggered, this, [this] {
        QSettings settings;
        settings.remove(QStringLiteral("window"));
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
    bar->addAction(openAction_);
    bar->addSeparator();
    bar->addAction(undoAction_);
    bar->addAction(redoAction_);
    bar->addSeparator();
    for (QAction* action : presetActions_)
        bar->addAction(action);
    bar->addAction(zoomFitAction_);
}

void MainWindow::createStatusBar() {
    statusView_ = new QLabel(tr("View: iso"), this);
    statusBar()->addPermanentWidget(new QLabel(tr("Units: mm"), this));
    statusBar()->addPermanentWidget(statusView_);
    statusBar()->showMessage(
        tr("Ready — drag to orbit, Shift+drag to pan, wheel to zoom"));
}

bool MainWindow::openFile(const QString& path, QString* error) {
    const QFileInfo info(path);
    if (!info.exists()) {
        *error = tr("cannot open '%1': no such file").arg(path);
        return false;
    }
    if (!info.isReadable()) {
        *error = tr("cannot open '%1': permission denied").arg(path);
        return false;
    }
    *error = tr("cannot open '%1': this build cannot read sculpture files yet").arg(path);
    return false;
}

void MainWindow::openWithDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Sculpture"), QString(),
                                                      tr("Sculptures (*.sculpt);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!openFile(path, &error))
        QMessageBox::warning(this, tr("Open Sculpture"), error);
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About StringSculpt"),
        tr("<h3>StringSculpt %1</h3><p>An editor for string sculptures: rigid hoops joined by "
           "tightened strings, hung from hooks and tested for stability.</p>")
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
    antiAliasAction_->setChecked(settings.value(QStringLiteral("view/antiAliasing"), false).toBool());
}

void MainWindow::saveWindowState() {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveWindowState();
    event->accept();
}

} // namespace app
