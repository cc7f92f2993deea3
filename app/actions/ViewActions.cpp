// The View menu's reactions (see ViewActions.h).
#include "ViewActions.h"

#include "views/SceneView.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QActionGroup>
#include <QIcon>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>

namespace app {

ViewActions::ViewActions(views::ViewLayout& layout, QMainWindow& window, QObject* parent)
    : QObject(parent), layout_(layout), window_(window) {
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
            views::SceneView* view = layout_.activeView();
            view->setCameraPreset(preset);
            emit message(tr("%1 view: %2").arg(view->title(), views::cameraPresetName(preset)));
        });
        presets_.append(action);
    }

    zoomFit_ = new QAction(QIcon(QStringLiteral(":/icons/zoom-fit.svg")), tr("Zoom to &Fit"), this);
    zoomFit_->setShortcut(QKeySequence(Qt::Key_F));
    zoomFit_->setStatusTip(tr("Fit the sculpture into every view (F)"));
    connect(zoomFit_, &QAction::triggered, &layout_, &views::ViewLayout::zoomAllToFit);

    singleView_ =
        new QAction(QIcon(QStringLiteral(":/icons/view-single.svg")), tr("Single &View"), this);
    singleView_->setCheckable(true);
    singleView_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    singleView_->setStatusTip(tr("Show only the active view, or all four (Ctrl+Space)"));
    connect(singleView_, &QAction::toggled, &layout_, &views::ViewLayout::setSingleView);

    perspective_ = new QAction(tr("&Perspective Projection"), this);
    perspective_->setCheckable(true);
    perspective_->setShortcut(QKeySequence(Qt::Key_5));
    perspective_->setStatusTip(tr("Perspective or orthographic projection in the active view (5)"));
    connect(perspective_, &QAction::triggered, this, [this](bool perspective) {
        layout_.activeView()->setParallelProjection(!perspective);
    });
    // The menu shows the active view's state: its projection and its stereo mode.
    connect(&layout_, &views::ViewLayout::activeViewChanged, this, [this](views::SceneView* view) {
        perspective_->setChecked(!view->parallelProjection());
        showStereoMode();
    });
    perspective_->setChecked(!layout_.activeView()->parallelProjection());

    antiAlias_ = new QAction(tr("&Anti-aliasing"), this);
    antiAlias_->setCheckable(true);
    antiAlias_->setStatusTip(
        tr("Smooth edges with 8x multisampling (4x slower without a graphics card)"));
    connect(antiAlias_, &QAction::toggled, this, [this](bool on) {
        layout_.setMultiSamples(on ? 8 : 0);
        QSettings().setValue(QStringLiteral("view/antiAliasing"), on);
    });

    shadows_ = new QAction(tr("&Shadows on the Ground"), this);
    shadows_->setCheckable(true);
    shadows_->setChecked(true);
    connect(shadows_, &QAction::toggled, &layout_, &views::ViewLayout::setShadowsVisible);

    tubes_ = new QAction(tr("Strings as &Tubes at Rest"), this);
    tubes_->setCheckable(true);
    tubes_->setChecked(true);
    tubes_->setStatusTip(tr("Draw strings as tubes of their diameter when the view is still"));
    connect(tubes_, &QAction::toggled, &layout_, &views::ViewLayout::setTubesAtRest);

    presentation_ = new QAction(tr("&Classroom Mode"), this);
    presentation_->setObjectName(QStringLiteral("PresentationAction"));
    presentation_->setCheckable(true);
    presentation_->setShortcut(QKeySequence(Qt::Key_F11));
    presentation_->setStatusTip(
        tr("Full screen, one large view on a turntable, a caption with the file and the verdict, "
           "Space simulates (F11 or Esc leaves)"));

    stereo_ = new QActionGroup(this);
    const std::pair<views::StereoMode, QString> stereo[] = {
        {views::StereoMode::Off, tr("Off")},
        {views::StereoMode::Anaglyph, tr("Anaglyph (Red/Cyan)")},
        {views::StereoMode::SideBySide, tr("Side by Side")},
        {views::StereoMode::QuadBuffer, tr("Quad-Buffer (Shutter Glasses)")}};
    for (const auto& [mode, text] : stereo) {
        QAction* action = stereo_->addAction(text);
        action->setCheckable(true);
        action->setData(int(mode));
        action->setObjectName(QStringLiteral("Stereo") + QString::number(int(mode)));
    }
    connect(stereo_, &QActionGroup::triggered, this, &ViewActions::chooseStereo);
    showStereoMode();

    resetLayout_ = new QAction(tr("&Reset Window Layout"), this);
    resetLayout_->setStatusTip(tr("Forget the saved window size and dock layout"));
    connect(resetLayout_, &QAction::triggered, this, [this] {
        QSettings().remove(QStringLiteral("window"));
        window_.resize(1280, 800);
    });

    // The view keys are the window's too: they work while the menus are hidden (classroom mode).
    window_.addActions(presets_);
    window_.addActions({zoomFit_, singleView_, perspective_, presentation_});
}

void ViewActions::fillMenu(QMenu* menu) const {
    for (QAction* action : presets_)
        menu->addAction(action);
    menu->addSeparator();
    menu->addAction(zoomFit_);
    menu->addAction(singleView_);
    menu->addAction(perspective_);
    menu->addSeparator();
    menu->addAction(shadows_);
    menu->addAction(tubes_);
    menu->addAction(antiAlias_);
    QMenu* stereo = menu->addMenu(tr("S&tereo"));
    stereo->setObjectName(QStringLiteral("StereoMenu"));
    stereo->addActions(stereo_->actions());
    menu->addAction(presentation_);
    menu->addSeparator();
    menu->addAction(resetLayout_);
}

void ViewActions::chooseStereo(QAction* action) {
    const auto mode = views::StereoMode(action->data().toInt());
    QString problem;
    views::SceneView* view = layout_.activeView();
    if (!view->setStereoMode(mode, &problem))
        QMessageBox::information(&window_, tr("Stereo"), problem);
    showStereoMode(); // what the view shows now: the new mode, or the one it kept
}

void ViewActions::showStereoMode() {
    const views::StereoMode shown = layout_.activeView()->stereoMode();
    for (QAction* action : stereo_->actions()) {
        const QSignalBlocker block(action);
        action->setChecked(views::StereoMode(action->data().toInt()) == shown);
    }
}

bool ViewActions::presentationMode() const {
    return presentation_->isChecked();
}

void ViewActions::setPresentationMode(bool on) {
    presentation_->setChecked(on);
}

} // namespace app
