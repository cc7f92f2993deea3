// Four-view layout (see ViewLayout.h).
#include "views/ViewLayout.h"

#include "views/DocumentScene.h"
#include "views/HoopMeshCache.h"
#include "views/SceneView.h"

#include <QEvent>

#include <vtkRenderer.h>

#include <QGridLayout>
#include <algorithm>

namespace views {

ViewLayout::ViewLayout(const model::Document& document, SelectionModel* selection, QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("ViewLayout"));
    meshes_ = new HoopMeshCache(document, this); // before the views: see HoopMeshCache.h
    grid_ = new QGridLayout(this);
    grid_->setContentsMargins(0, 0, 0, 0);
    grid_->setSpacing(2);
    struct Spec {
        QString title;
        CameraPreset preset;
        bool ortho;
    };
    const Spec specs[] = {{tr("Perspective"), CameraPreset::Iso, false},
                          {tr("Top"), CameraPreset::Top, true},
                          {tr("Front"), CameraPreset::Front, true},
                          {tr("Side"), CameraPreset::Side, true}};
    for (const Spec& spec : specs) {
        auto* view =
            new SceneView(document, selection, spec.title, spec.preset, spec.ortho, this, meshes_);
        view->installEventFilter(this);
        views_.append(view);
        // A drag in one view updates all four: all of them draw fast meanwhile.
        connect(view, &SceneView::interactingChanged, this, [this, view](bool interacting) {
            for (SceneView* other : views_)
                if (other != view)
                    interacting ? other->beginInteraction() : other->setInteracting(false);
        });
    }
    active_ = views_.front();
    relayout();
}

void ViewLayout::setActiveView(SceneView* view) {
    if (!view || view == active_ || !views_.contains(view))
        return;
    active_ = view;
    if (single_)
        relayout();
    emit activeViewChanged(view);
}

void ViewLayout::setSingleView(bool single) {
    if (single_ == single)
        return;
    single_ = single;
    relayout();
    emit layoutChanged(single);
}

void ViewLayout::relayout() {
    for (SceneView* view : views_)
        grid_->removeWidget(view);
    if (single_) {
        for (SceneView* view : views_)
            view->setVisible(view == active_);
        grid_->addWidget(active_, 0, 0);
    } else {
        for (int i = 0; i < views_.size(); ++i) {
            grid_->addWidget(views_[i], i / 2, i % 2);
            views_[i]->setVisible(true);
        }
    }
}

void ViewLayout::zoomAllToFit() {
    for (SceneView* view : views_)
        view->zoomToFit();
}

void ViewLayout::frameBox(const Eigen::AlignedBox3d& box) {
    if (box.isEmpty())
        return;
    const double bounds[6] = {box.min().x(), box.max().x(), box.min().y(),
                              box.max().y(), box.min().z(), box.max().z()};
    for (SceneView* view : views_)
        view->zoomToBounds(bounds);
}

void ViewLayout::setMultiSamples(int samples) {
    for (SceneView* view : views_)
        view->setMultiSamples(samples);
}

void ViewLayout::setShadowsVisible(bool visible) {
    for (SceneView* view : views_)
        view->scene().setShadowsVisible(visible);
}

void ViewLayout::setTubesAtRest(bool enabled) {
    for (SceneView* view : views_)
        view->setTubesAtRest(enabled);
}

void ViewLayout::setStringTensions(model::StringingId stringing,
                                   const std::vector<double>& tensionsN) {
    for (SceneView* view : views_)
        view->scene().setStringTensions(stringing, tensionsN);
}

void ViewLayout::clearStringTensions() {
    for (SceneView* view : views_)
        view->scene().clearStringTensions();
}

void ViewLayout::setPoseOverrides(
    const std::vector<std::pair<model::HoopId, Eigen::Isometry3d>>& deltas) {
    for (SceneView* view : views_)
        view->scene().setPoseOverrides(deltas);
}

void ViewLayout::setLargeLabels(bool large) {
    for (SceneView* view : views_)
        view->setLabelSize(large ? 40 : 15);
}

void ViewLayout::setThickStrings(bool thick) {
    for (SceneView* view : views_)
        view->scene().setStringLineWidth(thick ? kThickStringPixels : 1.0f);
}

void ViewLayout::setHoopVisible(model::HoopId hoop, bool visible) {
    if (visible)
        hidden_.remove(hoop.value);
    else
        hidden_.insert(hoop.value);
    for (SceneView* view : views_)
        view->scene().setHoopVisible(hoop, visible);
}

bool ViewLayout::frameIfSmall(const Eigen::AlignedBox3d& box, double fraction) {
    if (box.isEmpty() || !active_ || !box.min().allFinite() || !box.max().allFinite())
        return false;
    // In normalised view coordinates (-1..1 across the view), so that a view whose window has not
    // been sized yet measures the same as one on screen.
    vtkRenderer* renderer = active_->renderer();
    Eigen::AlignedBox2d screen;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d p = box.corner(Eigen::AlignedBox3d::CornerType(c));
        renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        renderer->WorldToView();
        double view[3];
        renderer->GetViewPoint(view);
        screen.extend(Eigen::Vector2d(view[0], view[1]));
    }
    const Eigen::Vector2d extent = 0.5 * screen.sizes(); // fractions of the view's width, height
    if (!extent.allFinite() || extent.x() >= fraction || extent.y() >= fraction)
        return false;
    const double bounds[6] = {box.min().x(), box.max().x(), box.min().y(),
                              box.max().y(), box.min().z(), box.max().z()};
    active_->zoomToBounds(bounds);
    return true;
}

std::vector<CameraState> ViewLayout::cameraStates() const {
    std::vector<CameraState> states;
    for (SceneView* view : views_)
        states.push_back(view->cameraState());
    return states;
}

void ViewLayout::setCameraStates(const std::vector<CameraState>& states) {
    if (states.size() != size_t(views_.size()))
        return;
    for (int i = 0; i < views_.size(); ++i)
        views_[i]->setCameraState(states[size_t(i)]);
}

void ViewLayout::setOrbitStyle(OrbitStyle style) {
    orbitStyle_ = style;
    for (SceneView* view : views_)
        view->setOrbitStyle(style);
}

void ViewLayout::showWorkingPlane(double heightMm) {
    for (SceneView* view : views_)
        view->showWorkingPlane(heightMm);
}

void ViewLayout::hideWorkingPlane() {
    for (SceneView* view : views_)
        view->hideWorkingPlane();
}

void ViewLayout::setGizmoHover(model::HoopId hoop, int axis) {
    for (SceneView* view : views_)
        view->scene().setGizmoHover(hoop, axis);
}

bool ViewLayout::isHoopVisible(model::HoopId hoop) const {
    return !hidden_.contains(hoop.value);
}

bool ViewLayout::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::FocusIn) {
        if (auto* view = qobject_cast<SceneView*>(watched))
            setActiveView(view);
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace views
