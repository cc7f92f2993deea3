// ClassroomMode: see ClassroomMode.h.
#include "ClassroomMode.h"

#include "DocumentFiles.h"
#include "ViewActions.h"
#include "app/EditorSession.h"
#include "model/Document.h"
#include "physics/PhysicsRunner.h"
#include "views/SceneView.h"
#include "views/ViewLayout.h"

#include <Eigen/Geometry>
#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QFrame>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <numbers>

namespace app {

namespace {

QLabel* captionLabel(QWidget* parent, const char* name, double points, bool bold,
                     const QString& colour) {
    auto* label = new QLabel(parent);
    label->setObjectName(QLatin1String(name));
    QFont font = label->font();
    font.setPointSizeF(points);
    font.setBold(bold);
    label->setFont(font);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: %1; background: transparent;").arg(colour));
    return label;
}

/// Turns a camera about the world's vertical axis through its focal point and stands it upright
/// (its up is world Z, as far as the view direction allows): the elevation stays as it is.
views::CameraState turnedUpright(views::CameraState c, double degrees) {
    const Eigen::AngleAxisd turn(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ());
    c.position = c.focalPoint + turn * (c.position - c.focalPoint);
    const Eigen::Vector3d direction = (c.focalPoint - c.position).normalized();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = z - z.dot(direction) * direction;
    c.viewUp =
        up.norm() > 1e-6 ? Eigen::Vector3d(up.normalized()) : Eigen::Vector3d(turn * c.viewUp);
    return c;
}

} // namespace

ClassroomMode::ClassroomMode(EditorSession& session, views::ViewLayout& layout, QMainWindow& window,
                             ViewActions& views, QObject* parent)
    : QObject(parent), session_(session), layout_(layout), window_(window), views_(views) {
    // The keys: window-wide, so they work with the menus hidden; only while in the mode (Space
    // and Home mean nothing elsewhere, and Esc keeps its other uses).
    startPause_ = new QAction(tr("Simulate / Pause (Classroom Mode)"), this);
    startPause_->setObjectName(QStringLiteral("ClassroomStartPauseAction"));
    startPause_->setShortcut(QKeySequence(Qt::Key_Space));
    connect(startPause_, &QAction::triggered, this, &ClassroomMode::startOrPause);
    reset_ = new QAction(tr("Reset the Simulation (Classroom Mode)"), this);
    reset_->setObjectName(QStringLiteral("ClassroomResetAction"));
    reset_->setShortcut(QKeySequence(Qt::Key_Home));
    connect(reset_, &QAction::triggered, this, [this] {
        if (session_.simulationActive())
            session_.physics().reset();
    });
    leave_ = new QAction(tr("Leave Classroom Mode"), this);
    leave_->setObjectName(QStringLiteral("ClassroomLeaveAction"));
    leave_->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(leave_, &QAction::triggered, this, [this] { setActive(false); });
    for (QAction* action : {startPause_, reset_, leave_}) {
        action->setShortcutContext(Qt::WindowShortcut);
        action->setEnabled(false);
        window_.addAction(action);
    }
    connect(views_.presentationAction(), &QAction::toggled, this, &ClassroomMode::setActive);

    turntable_ = new QTimer(this);
    turntable_->setInterval(40);
    connect(turntable_, &QTimer::timeout, this, &ClassroomMode::turn);
    resume_ = new QTimer(this);
    resume_->setSingleShot(true);
    resume_->setInterval(1000); // a second after the drag the turntable goes on
    connect(resume_, &QTimer::timeout, this, [this] { dragging_ = false; });

    // The caption: light on dark, large, over the top of the view; mouse events pass through.
    auto* frame = new QFrame(&layout_);
    frame->setObjectName(QStringLiteral("ClassroomCaption"));
    frame->setAttribute(Qt::WA_TransparentForMouseEvents);
    frame->setAttribute(Qt::WA_StyledBackground);
    frame->setStyleSheet(QStringLiteral(
        "#ClassroomCaption { background: rgba(0, 0, 0, 200); border-radius: 10px; }"));
    auto* column = new QVBoxLayout(frame);
    column->setContentsMargins(24, 14, 24, 14);
    column->setSpacing(4);
    fileName_ = captionLabel(frame, "ClassroomFileName", 30, true, QStringLiteral("#ffffff"));
    verdict_ = captionLabel(frame, "ClassroomVerdict", 26, true, QStringLiteral("#ffffff"));
    simulation_ = captionLabel(frame, "ClassroomTime", 20, false, QStringLiteral("#ffffff"));
    keys_ = captionLabel(frame, "ClassroomKeys", 14, false, QStringLiteral("#d8d8d8"));
    keys_->setText(tr("Space: simulate / pause · Home: reset · 0 1 3 7: views · F: fit · "
                      "drag: look around · F11 or Esc: leave"));
    qualityLabel_ = captionLabel(frame, "ClassroomQuality", 14, false, QStringLiteral("#ffd27f"));
    qualityLabel_->hide();
    for (QLabel* label : {fileName_, verdict_, simulation_, keys_, qualityLabel_})
        column->addWidget(label);
    // Presentation quality while the frames keep up; looked at twice a second.
    qualityCheck_ = new QTimer(this);
    qualityCheck_->setInterval(500);
    connect(qualityCheck_, &QTimer::timeout, this, &ClassroomMode::checkFrameRate);
    caption_ = frame;
    caption_->hide();
    layout_.installEventFilter(this); // keeps the caption placed when the view resizes

    connect(&session_.files(), &DocumentFiles::currentPathChanged, this,
            &ClassroomMode::showFileName);
    connect(&session_.document(), &model::Document::documentReset, this,
            &ClassroomMode::showFileName);
    connect(&session_, &EditorSession::verdictChanged, this, &ClassroomMode::showVerdict);
    connect(&session_, &EditorSession::verdictCleared, this, [this] {
        simulatedSeconds_ = -1.0;
        showVerdict();
        showSimulation();
    });
    connect(&session_, &EditorSession::simulationStarted, this, [this] {
        simulatedSeconds_ = 0.0;
        verdict_->setText(tr("Simulating…"));
        verdict_->setStyleSheet(QStringLiteral("color: #ffffff; background: transparent;"));
        showSimulation();
    });
    physics::PhysicsRunner& runner = session_.physics();
    connect(&runner, &physics::PhysicsRunner::simulationFrame, this,
            [this](const physics::SimulationFrame& frame) {
                simulatedSeconds_ = frame.time;
                if (active_)
                    showSimulation();
            });
    connect(&runner, &physics::PhysicsRunner::simulationStateChanged, this,
            &ClassroomMode::showSimulation);
    connect(&runner, &physics::PhysicsRunner::simulationCancelled, this, [this] {
        simulatedSeconds_ = -1.0;
        showSimulation();
    });
    showFileName();
    showVerdict();
    showSimulation();
}

ClassroomMode::~ClassroomMode() = default;

void ClassroomMode::setActive(bool on) {
    {
        const QSignalBlocker block(views_.presentationAction());
        views_.presentationAction()->setChecked(on);
    }
    if (on == active_)
        return;
    if (on)
        enter();
    else
        leave();
    emit activeChanged(on);
}

void ClassroomMode::enter() {
    saved_.geometry = window_.saveGeometry();
    saved_.state = window_.saveState();
    saved_.windowState = window_.windowState();
    saved_.menuBar = window_.menuBar()->isVisibleTo(&window_);
    saved_.statusBar = window_.statusBar()->isVisibleTo(&window_);
    saved_.cameras = layout_.cameraStates();
    saved_.activeView = layout_.activeView();
    saved_.singleView = views_.singleViewAction()->isChecked();
    saved_.orbitStyle = int(layout_.orbitStyle());
    saved_.qualities.clear();
    for (views::SceneView* view : layout_.views())
        saved_.qualities.push_back(view->renderQuality());
    active_ = true;

    for (QDockWidget* dock : window_.findChildren<QDockWidget*>())
        dock->hide();
    for (QToolBar* bar : window_.findChildren<QToolBar*>())
        bar->hide();
    window_.menuBar()->hide();
    window_.statusBar()->hide();
    views::SceneView* main = layout_.views().front();
    layout_.setActiveView(main);
    views_.singleViewAction()->setChecked(true);
    layout_.setLargeLabels(true);
    layout_.setOrbitStyle(views::OrbitStyle::Turntable); // a drag cannot roll or tilt the axis
    layout_.setTubesAtRest(true);
    layout_.setThickStrings(true);
    quality_ = views::RenderQuality::Presentation;
    main->setRenderQuality(quality_);
    framesAtEntry_ = main->frameCount();
    qualityLabel_->hide();
    qualityCheck_->start();
    // A drag in the view orbits the camera (never a tool's edit) and pauses the turntable.
    for (views::SceneView* view : layout_.views()) {
        view->installEventFilter(this);
        connect(view, &views::SceneView::interactingChanged, this, &ClassroomMode::dragging);
    }
    for (QAction* action : {startPause_, reset_, leave_})
        action->setEnabled(true);
    window_.showFullScreen();
    showFileName();
    showVerdict();
    showSimulation();
    caption_->show();
    caption_->raise();
    placeCaption();
    dragging_ = false;
    turntable_->start();
}

void ClassroomMode::leave() {
    active_ = false;
    turntable_->stop();
    resume_->stop();
    qualityCheck_->stop();
    caption_->hide();
    qualityLabel_->hide();
    const auto all = layout_.views();
    for (qsizetype i = 0; i < all.size() && i < qsizetype(saved_.qualities.size()); ++i)
        all[i]->setRenderQuality(saved_.qualities[size_t(i)]);
    for (views::SceneView* view : layout_.views()) {
        view->removeEventFilter(this);
        disconnect(view, &views::SceneView::interactingChanged, this, &ClassroomMode::dragging);
    }
    for (QAction* action : {startPause_, reset_, leave_})
        action->setEnabled(false);
    layout_.setLargeLabels(false);
    layout_.setThickStrings(false);
    layout_.setTubesAtRest(views_.tubesAction()->isChecked());
    layout_.setOrbitStyle(views::OrbitStyle(saved_.orbitStyle));
    views_.singleViewAction()->setChecked(saved_.singleView);
    layout_.setActiveView(saved_.activeView);
    // The window as it was: full screen, maximised or its normal geometry.
    if (saved_.windowState & Qt::WindowFullScreen) {
        window_.showFullScreen();
    } else if (saved_.windowState & Qt::WindowMaximized) {
        window_.showMaximized();
    } else {
        window_.showNormal();
        window_.restoreGeometry(saved_.geometry);
    }
    window_.menuBar()->setVisible(saved_.menuBar);
    window_.statusBar()->setVisible(saved_.statusBar);
    window_.restoreState(saved_.state);      // the panels and tool bars, where and as they were
    layout_.setCameraStates(saved_.cameras); // the turntable and the drags leave no trace
}

void ClassroomMode::startOrPause() {
    using State = physics::PhysicsRunner::SimulationState;
    physics::PhysicsRunner& runner = session_.physics();
    switch (runner.simulationState()) {
    case State::Running:
        runner.pause();
        break;
    case State::Paused:
        runner.resume();
        break;
    case State::Idle:
    case State::Finished:
        session_.startSimulation();
        break;
    }
}

bool ClassroomMode::turntableTurning() const {
    return active_ && turntable_->isActive() && !dragging_ &&
           !layout_.views().front()->headTracked();
}

void ClassroomMode::turn() {
    if (!turntableTurning())
        return; // a drag holds it; a tracked head moves the camera itself
    views::SceneView* view = layout_.activeView();
    view->setCameraState(turnedUpright(view->cameraState(), kTurnDegrees));
}

void ClassroomMode::dragging(bool on) {
    if (on) {
        resume_->stop();
        dragging_ = true;
    } else if (dragging_) {
        resume_->start();
    }
}

bool ClassroomMode::eventFilter(QObject* watched, QEvent* event) {
    if (watched == &layout_) {
        if (event->type() == QEvent::Resize && caption_->isVisible())
            placeCaption();
        return QObject::eventFilter(watched, event);
    }
    if (!active_ || !qobject_cast<views::SceneView*>(watched))
        return QObject::eventFilter(watched, event);
    // Installed after the tools' filter, this one sees the view's events first: the mouse and the
    // keys go straight to the view's camera, past the active tool.
    switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
        static_cast<QObject*>(watched)->event(event);
        return true;
    case QEvent::ContextMenu:
        return true;
    default:
        return QObject::eventFilter(watched, event);
    }
}

void ClassroomMode::checkFrameRate() {
    views::SceneView* main = layout_.views().front();
    if (!active_ || quality_ != views::RenderQuality::Presentation ||
        main->frameCount() < framesAtEntry_ + 5)
        return; // too few frames yet to judge
    const double ms = main->recentFrameMs();
    if (ms <= frameBudgetMs_)
        return;
    quality_ = views::RenderQuality::Edit;
    main->setRenderQuality(quality_);
    const double fps = ms > 0.0 ? 1000.0 / ms : 0.0;
    qualityLabel_->setText(tr("Edit quality: this computer draws the presentation quality at "
                              "%1 frames a second (it needs %2)")
                               .arg(fps, 0, 'f', fps < 10 ? 1 : 0)
                               .arg(kPresentationFps, 0, 'f', 0));
    qualityLabel_->show();
    placeCaption();
}

QString ClassroomMode::qualityNotice() const {
    return qualityLabel_->isVisibleTo(caption_) ? qualityLabel_->text() : QString();
}

void ClassroomMode::placeCaption() {
    const int margin = 16;
    const int width = std::max(100, layout_.width() - 2 * margin);
    const int height =
        std::min(caption_->heightForWidth(width) > 0 ? caption_->heightForWidth(width)
                                                     : caption_->sizeHint().height(),
                 std::max(60, layout_.height() / 3));
    caption_->setGeometry(margin, margin, width, height);
    caption_->raise();
}

void ClassroomMode::showFileName() {
    fileName_->setText(session_.files().displayName());
}

void ClassroomMode::showVerdict() {
    if (!session_.hasVerdict()) {
        verdict_->setText(tr("Checking…"));
        verdict_->setStyleSheet(QStringLiteral("color: #ffffff; background: transparent;"));
        return;
    }
    const physics::DocumentVerdict& verdict = session_.verdict();
    const physics::Diagnosis& diagnosis = session_.diagnosis();
    QString headline = diagnosis.headline;
    if (headline.isEmpty())
        headline = verdict.stable ? tr("Stable") : tr("Unstable");
    if (verdict.simulated && !diagnosis.empty)
        headline += tr(" (simulated)");
    verdict_->setText(headline);
    // Bright colours on the dark caption: readable on a projector from the back of the room.
    const QString colour = diagnosis.empty  ? QStringLiteral("#ffffff")
                           : !verdict.valid ? QStringLiteral("#ffb347")
                           : verdict.stable ? QStringLiteral("#7cfc8a")
                                            : QStringLiteral("#ff7b72");
    verdict_->setStyleSheet(QStringLiteral("color: %1; background: transparent;").arg(colour));
}

void ClassroomMode::showSimulation() {
    using State = physics::PhysicsRunner::SimulationState;
    const State state = session_.physics().simulationState();
    const QString time =
        simulatedSeconds_ >= 0.0 ? tr("t = %1 s").arg(simulatedSeconds_, 0, 'f', 1) : QString();
    switch (state) {
    case State::Idle:
        simulation_->setText(tr("Not simulated — Space simulates"));
        break;
    case State::Running:
        simulation_->setText(tr("Simulating · %1").arg(time));
        break;
    case State::Paused:
        simulation_->setText(tr("Paused · %1 — Space resumes").arg(time));
        break;
    case State::Finished:
        simulation_->setText(tr("Simulated · %1 — Space simulates again").arg(time));
        break;
    }
    if (caption_->isVisible())
        placeCaption();
}

QString ClassroomMode::captionText() const {
    QStringList lines{fileName_->text(), verdict_->text(), simulation_->text(), keys_->text()};
    if (!qualityNotice().isEmpty())
        lines << qualityNotice();
    return lines.join(QLatin1Char('\n'));
}

} // namespace app
