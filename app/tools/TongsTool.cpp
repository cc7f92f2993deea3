// The Tongs tool (see TongsTool.h).
#include "TongsTool.h"

#include "ToolSupport.h"

#include "input/CursorSource.h"
#include "model/Document.h"
#include "model/UndoMacro.h"
#include "model/commands/HoopCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>

#include <cmath>
#include <numbers>

namespace app {

namespace {
// Farther than this (mm) from the grabbed point, a ray nearly parallel to the plane is ignored.
constexpr double kMaxStepMm = 1e5;
} // namespace

double TongsTool::planeHeight() const {
    if (const model::Hoop* hoop = ctx_.document.hoop(ctx_.selection.currentHoop()))
        return hoop->pose.position.z();
    const Eigen::AlignedBox3d box = ctx_.document.bounds();
    if (!box.isEmpty())
        return box.center().z();
    return ctx_.document.scene().groundHeightMm + 300.0;
}

void TongsTool::activate() {
    ctx_.layout.showWorkingPlane(planeHeight());
}

void TongsTool::deactivate() {
    ctx_.layout.hideWorkingPlane();
}

bool TongsTool::movePerspective(views::SceneView* view, const QPoint& from, const QPoint& to,
                                bool height, Eigen::Vector3d* point) const {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    if (height) {
        // The vertical plane through the point that faces the camera.
        normal = view->viewDirection();
        normal.z() = 0.0;
        if (normal.norm() < 1e-6)
            return false; // looking straight down: no height to read off the screen
        normal.normalize();
    }
    Eigen::Vector3d a, b;
    if (!view->pointOnPlane(from, dragPoint_, normal, &a) ||
        !view->pointOnPlane(to, dragPoint_, normal, &b))
        return false;
    // A plane seen from nearly edge-on can be met behind the camera: no move then.
    const Eigen::Vector3d eye = view->cameraState().position;
    if ((a - eye).dot(view->viewDirection()) <= 0.0 || (b - eye).dot(view->viewDirection()) <= 0.0)
        return false;
    Eigen::Vector3d delta = b - a;
    if (height)
        delta.head<2>().setZero();
    else
        delta.z() = 0.0;
    if (!delta.allFinite() || delta.norm() > kMaxStepMm)
        return false;
    *point = dragPoint_ + delta;
    return true;
}

bool TongsTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return false;
    const QPoint pos = event->position().toPoint();
    pressPos_ = pos;
    dragId_ = nextDragId();
    if (event->modifiers() & Qt::ControlModifier) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        const Eigen::AlignedBox3d box = ctx_.document.bounds();
        if (!box.isEmpty())
            centre = box.center();
        if (!view->pointOnPlane(pos, centre, view->viewDirection(), &lastPoint_))
            return true;
        mode_ = Mode::MoveSculpture;
        view->beginInteraction();
        return true;
    }
    const views::PickResult pick = view->pickAt(pos);
    if (!pick.hit || pick.item.kind != views::SelectionItem::Kind::Hoop)
        return false; // empty space: the camera orbits
    hoop_ = model::HoopId(pick.item.id);
    startPose_ = ctx_.document.hoop(hoop_)->pose;
    grabPoint_ = pick.world;
    dragPoint_ = grabPoint_;
    lastPos_ = pos;
    heightDrag_ = event->modifiers() & Qt::AltModifier;
    ctx_.selection.select(views::SelectionItem::hoop(hoop_));
    ctx_.layout.showWorkingPlane(grabPoint_.z());
    mode_ = (event->modifiers() & Qt::ShiftModifier) ? Mode::RotateHoop : Mode::MoveHoop;
    view->beginInteraction();
    if (mode_ == Mode::MoveHoop && ctx_.mouseCursor) {
        // The mouse grasps like a tracked hand: the CursorToolDriver moves the hoop with it.
        ctx_.mouseCursor->setPose(grabPoint_);
        ctx_.mouseCursor->setValid(true);
        ctx_.mouseCursor->press(input::buttons::Secondary);
    }
    return true;
}

bool TongsTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    switch (mode_) {
    case Mode::Idle:
        return false;
    case Mode::MoveHoop: {
        Eigen::Vector3d p;
        if (view->parallelProjection()) {
            // Orthographic: in the view plane (the Front and Side views change the height).
            if (!view->pointOnPlane(pos, grabPoint_, view->viewDirection(), &p))
                return true;
        } else {
            // Perspective: within the working plane; Alt changes the height instead.
            const bool height = heightDrag_ || (event->modifiers() & Qt::AltModifier);
            if (!movePerspective(view, lastPos_, pos, height, &p))
                return true;
        }
        lastPos_ = pos;
        if (std::abs(p.z() - dragPoint_.z()) > 1e-9)
            ctx_.layout.showWorkingPlane(p.z());
        dragPoint_ = p;
        if (ctx_.mouseCursor) {
            ctx_.mouseCursor->setPose(p);
            ctx_.showMessage(tr("Moved %1 mm").arg((p - grabPoint_).norm(), 0, 'f', 1));
            return true;
        }
        model::Pose pose = startPose_;
        pose.position = startPose_.position + (p - grabPoint_);
        ctx_.document.undoStack().push(
            new model::MoveHoopCommand(ctx_.document, hoop_, pose, dragId_));
        ctx_.showMessage(tr("Moved %1 mm").arg((p - grabPoint_).norm(), 0, 'f', 1));
        return true;
    }
    case Mode::RotateHoop: {
        const QPointF centre = view->project(startPose_.position);
        const QPointF a = QPointF(pressPos_) - centre;
        const QPointF b = QPointF(pos) - centre;
        double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
        // Screen y points down, so a clockwise screen turn is a turn about the view direction.
        const Eigen::AngleAxisd turn(angle, view->viewDirection());
        model::Pose pose = startPose_;
        pose.rotation = Eigen::Quaterniond(turn) * startPose_.rotation;
        ctx_.document.undoStack().push(
            new model::MoveHoopCommand(ctx_.document, hoop_, pose, dragId_));
        ctx_.showMessage(tr("Rotated %1°").arg(angle * 180.0 / std::numbers::pi, 0, 'f', 1));
        return true;
    }
    case Mode::MoveSculpture: {
        Eigen::Vector3d p;
        if (!view->pointOnPlane(pos, lastPoint_, view->viewDirection(), &p))
            return true;
        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.translation() = p - lastPoint_;
        lastPoint_ = p;
        ctx_.document.undoStack().push(
            new model::TransformSculptureCommand(ctx_.document, delta, dragId_));
        return true;
    }
    }
    return false;
}

bool TongsTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || mode_ == Mode::Idle)
        return false;
    if (mode_ == Mode::MoveHoop && ctx_.mouseCursor)
        ctx_.mouseCursor->release(input::buttons::Secondary);
    mode_ = Mode::Idle;
    ctx_.layout.showWorkingPlane(planeHeight());
    view->endInteraction();
    return true;
}

void TongsTool::nudge(const Eigen::Vector3d& delta) {
    const QList<model::HoopId> hoops = ctx_.selection.hoops();
    if (hoops.isEmpty()) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = delta;
        ctx_.document.undoStack().push(
            new model::TransformSculptureCommand(ctx_.document, t, nextDragId()));
        return;
    }
    model::UndoMacro macro(ctx_.document.undoStack(), tr("Nudge hoops"));
    for (model::HoopId id : hoops) {
        const model::Hoop* hoop = ctx_.document.hoop(id);
        if (!hoop)
            continue;
        model::Pose pose = hoop->pose;
        pose.position += delta;
        ctx_.document.undoStack().push(
            new model::MoveHoopCommand(ctx_.document, id, pose, nextDragId()));
    }
}

bool TongsTool::keyPress(views::SceneView*, QKeyEvent* event) {
    double step = stepMm_;
    if (event->modifiers() & Qt::ShiftModifier)
        step *= 10.0;
    if (event->modifiers() & Qt::ControlModifier)
        step *= 0.1;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    switch (event->key()) {
    case Qt::Key_Left:
        d.x() = -step;
        break;
    case Qt::Key_Right:
        d.x() = step;
        break;
    case Qt::Key_Up:
        d.y() = step;
        break;
    case Qt::Key_Down:
        d.y() = -step;
        break;
    case Qt::Key_PageUp:
        d.z() = step;
        break;
    case Qt::Key_PageDown:
        d.z() = -step;
        break;
    default:
        return false;
    }
    nudge(d);
    ctx_.showMessage(tr("Moved by (%1, %2, %3) mm").arg(d.x()).arg(d.y()).arg(d.z()));
    return true;
}

bool TongsTool::fillContextMenu(views::SceneView*, const QPoint&, QMenu* menu) {
    QMenu* steps = menu->addMenu(tr("Keyboard Step"));
    for (double mm : {1.0, 5.0, 10.0, 50.0, 100.0}) {
        QAction* action = steps->addAction(tr("%1 mm").arg(mm));
        action->setCheckable(true);
        action->setChecked(std::abs(stepMm_ - mm) < 1e-9);
        connect(action, &QAction::triggered, this, [this, mm] { stepMm_ = mm; });
    }
    return true;
}

} // namespace app
