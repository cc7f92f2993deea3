// Head-tracked viewing (see HeadTrackedView.h).
#include "HeadTrackedView.h"

#include "input/CursorHub.h"
#include "views/SceneView.h"
#include "views/ViewLayout.h"

#include <QSettings>
#include <QVariantList>

#include <algorithm>
#include <cmath>

namespace app {

namespace {
const QString kHeadKey = QStringLiteral("input/headTracking/head");
const QString kScreenKey = QStringLiteral("input/headTracking/screen");
const QString kEyeKey = QStringLiteral("input/headTracking/eyeDistance");
const QString kPointer = QStringLiteral("right hand");

// A 600 × 340 mm monitor standing upright 300 mm in front of the origin, facing -y.
input::headtracking::PhysicalScreen defaultScreen() {
    input::headtracking::PhysicalScreen s;
    s.lowerLeft = Eigen::Vector3d(-300, -300, 0);
    s.lowerRight = Eigen::Vector3d(300, -300, 0);
    s.upperLeft = Eigen::Vector3d(-300, -300, 340);
    return s;
}
} // namespace

HeadTrackedView::HeadTrackedView(input::CursorHub& hub, QObject* parent)
    : QObject(parent), hub_(hub), screen_(defaultScreen()) {
    restore();
    connect(&hub_, &input::CursorHub::cursorUpdated, this, &HeadTrackedView::cursorUpdated);
}

HeadTrackedView::~HeadTrackedView() = default;

void HeadTrackedView::restore() {
    QSettings settings;
    head_ = settings.value(kHeadKey).toString();
    const QVariantList corners = settings.value(kScreenKey).toList();
    if (corners.size() == 9) {
        input::headtracking::PhysicalScreen s;
        Eigen::Vector3d* points[3] = {&s.lowerLeft, &s.lowerRight, &s.upperLeft};
        for (int i = 0; i < 9; ++i)
            (*points[i / 3])[i % 3] = corners[i].toDouble();
        if (s.isValid())
            screen_ = s;
    }
    const double eye = settings.value(kEyeKey, kDefaultEyeDistanceMm).toDouble();
    if (std::isfinite(eye))
        eyeDistance_ = std::clamp(eye, 0.0, 200.0);
}

void HeadTrackedView::save() const {
    QSettings settings;
    settings.setValue(kHeadKey, head_);
    QVariantList corners;
    for (const Eigen::Vector3d* p : {&screen_.lowerLeft, &screen_.lowerRight, &screen_.upperLeft})
        for (int i = 0; i < 3; ++i)
            corners.append((*p)[i]);
    settings.setValue(kScreenKey, corners);
    settings.setValue(kEyeKey, eyeDistance_);
}

void HeadTrackedView::setHeadCursor(const QString& cursor) {
    if (cursor == head_)
        return;
    head_ = cursor;
    save();
    if (enabled_ && head_.isEmpty())
        setEnabled(false);
    apply();
    emit changed();
}

bool HeadTrackedView::setScreen(const input::headtracking::PhysicalScreen& screen, QString* error) {
    if (!screen.isValid()) {
        if (error)
            *error = tr("The screen's corners do not make a rectangle: lower left → lower right "
                        "and lower left → upper left must be two edges at a right angle.");
        return false;
    }
    screen_ = screen;
    save();
    apply();
    emit changed();
    return true;
}

bool HeadTrackedView::captureCorner(Corner corner, const QString& pointer, QString* error) {
    const auto state = hub_.state(pointer);
    if (!state || !state->valid || !state->position.allFinite()) {
        if (error)
            *error = tr("'%1' is not tracked: hold the pointer on the screen's corner where the "
                        "tracking system sees it.")
                         .arg(pointer);
        return false;
    }
    Eigen::Vector3d* points[3] = {&screen_.lowerLeft, &screen_.lowerRight, &screen_.upperLeft};
    *points[corner] = state->position;
    save();
    if (screen_.isValid())
        apply();
    emit changed();
    return true;
}

void HeadTrackedView::setEyeDistance(double mm) {
    if (!std::isfinite(mm))
        return;
    eyeDistance_ = std::clamp(mm, 0.0, 200.0);
    save();
    apply();
    emit changed();
}

bool HeadTrackedView::setEnabled(bool on, QString* error) {
    if (on == enabled_)
        return true;
    if (on) {
        QString problem;
        if (head_.isEmpty())
            problem = tr("Choose the head's cursor first (a tracked rigid body).");
        else if (!screen_.isValid())
            problem = tr("The screen's corners do not make a rectangle; measure them again.");
        if (!problem.isEmpty()) {
            if (error)
                *error = problem;
            return false;
        }
        // Same tracking space as the pointer the corners were captured with: a head without a
        // calibration of its own takes the pointer's (without its tip offset).
        const input::CursorCalibration none;
        input::CursorCalibration pointer = hub_.calibration(kPointer);
        if (hub_.calibration(head_) == none && !(pointer == none)) {
            pointer.tipOffset = Eigen::Vector3d::Zero();
            hub_.setCalibration(head_, pointer);
        }
        enabled_ = true;
        applied_ = 0;
        apply();
    } else {
        enabled_ = false;
        release();
    }
    emit changed();
    return true;
}

void HeadTrackedView::setViewLayout(views::ViewLayout* layout) {
    if (layout_)
        disconnect(layout_, nullptr, this, nullptr);
    layout_ = layout;
    if (!layout)
        return setView(nullptr);
    connect(layout, &views::ViewLayout::activeViewChanged, this,
            [this](views::SceneView* view) { setView(view); });
    setView(layout->activeView());
}

void HeadTrackedView::setView(views::ViewportWidget* view) {
    if (view == view_)
        return;
    release();
    view_ = view;
    apply();
}

views::ViewportWidget* HeadTrackedView::view() const {
    return view_;
}

void HeadTrackedView::release() {
    if (view_)
        view_->clearHeadTrackedFrustum();
}

void HeadTrackedView::cursorUpdated(const QString& name) {
    if (enabled_ && name == head_)
        apply();
}

void HeadTrackedView::apply() {
    if (!enabled_ || !view_)
        return;
    const auto state = hub_.state(head_);
    if (!state || !state->valid)
        return; // the head is lost: keep the last frustum rather than jump
    namespace ht = input::headtracking;
    const Eigen::Vector3d eye = state->position;
    const auto centre = ht::offAxisView(screen_, eye, kNearPlaneMm, kFarPlaneMm);
    if (!centre)
        return; // on or behind the screen's plane
    const double focal = (eye - screen_.center()).dot(screen_.normal());
    view_->setHeadTrackedFrustum(centre->view, centre->projection, focal);
    if (view_->stereoMode() != views::StereoMode::Off) {
        Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
        head.linear() = state->orientation.normalized().toRotationMatrix();
        head.translation() = eye;
        if (const auto eyes =
                ht::stereoView(screen_, head, eyeDistance_, kNearPlaneMm, kFarPlaneMm))
            view_->setHeadTrackedEyes(eyes->left.view, eyes->left.projection, eyes->right.view,
                                      eyes->right.projection);
    }
    ++applied_;
}

QString HeadTrackedView::statusText() const {
    if (!enabled_)
        return tr("off");
    const auto state = hub_.state(head_);
    if (!state || !state->valid)
        return tr("'%1' not tracked: keeping the last view").arg(head_);
    if ((state->position - screen_.lowerLeft).dot(screen_.normal()) <= 0)
        return tr("the head is behind the screen's plane");
    return tr("tracking '%1' · %2 Hz").arg(head_).arg(hub_.updateRateHz(head_), 0, 'f', 0);
}

} // namespace app
