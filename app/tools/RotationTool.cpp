// The Rotation tool (see RotationTool.h).
#include "RotationTool.h"

#include "ToolSupport.h"

#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMenu>
#include <QMouseEvent>

#include <cmath>

namespace app {

void RotationTool::showRings(bool visible) {
    for (views::SceneView* view : ctx_.layout.views())
        view->scene().setRotationGizmosVisible(visible);
}

void RotationTool::activate() {
    showRings(true);
}
void RotationTool::deactivate() {
    showRings(false);
}

void RotationTool::rotateBy(model::HoopId hoop, double xDeg, double yDeg, double zDeg) {
    const model::Hoop* h = ctx_.document.hoop(hoop);
    if (!h)
        return;
    model::Pose pose = h->pose;
    const Eigen::Quaterniond local =
        Eigen::AngleAxisd(zDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(yDeg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(xDeg * M_PI / 180.0, Eigen::Vector3d::UnitX());
    pose.rotation = (h->pose.rotation.normalized() * local).normalized();
    ctx_.document.undoStack().push(
        new model::MoveHoopCommand(ctx_.document, hoop, pose, nextDragId()));
}

bool RotationTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return false;
    const views::PickResult pick = view->pickAt(event->position().toPoint());
    if (!pick.hit || pick.gizmoAxis < 0)
        return false; // not on a ring: the camera orbits
    hoop_ = model::HoopId(pick.item.id);
    axis_ = pick.gizmoAxis;
    startPose_ = ctx_.document.hoop(hoop_)->pose;
    pressPos_ = event->position().toPoint();
    dragId_ = nextDragId();
    ctx_.selection.select(views::SelectionItem::hoop(hoop_));
    view->beginInteraction();
    return true;
}

bool RotationTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    if (axis_ < 0)
        return false;
    const QPointF centre = view->project(startPose_.position);
    const QPointF a = QPointF(pressPos_) - centre;
    const QPointF b = event->position() - centre;
    double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
    angle = std::remainder(angle, 2.0 * M_PI);
    const Eigen::Vector3d axis = startPose_.rotation.normalized() * Eigen::Vector3d::Unit(axis_);
    // Screen turns clockwise (y down) are turns about the view direction; flip for axes facing us.
    if (axis.dot(view->viewDirection()) < 0)
        angle = -angle;
    double degrees = angle * 180.0 / M_PI;
    if (snapDeg_ > 0)
        degrees = std::round(degrees / snapDeg_) * snapDeg_;
    model::Pose pose = startPose_;
    pose.rotation = (startPose_.rotation.normalized() *
                     Eigen::Quaterniond(
                         Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::Unit(axis_))))
                        .normalized();
    ctx_.document.undoStack().push(new model::MoveHoopCommand(ctx_.document, hoop_, pose, dragId_));
    static const char* names[] = {"x", "y", "z"};
    ctx_.showMessage(
        tr("Turned %1° about local %2").arg(degrees, 0, 'f', 1).arg(QLatin1String(names[axis_])));
    return true;
}

bool RotationTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || axis_ < 0)
        return false;
    axis_ = -1;
    view->endInteraction();
    return true;
}

bool RotationTool::fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) {
    const views::PickResult pick = view->pickAt(pos);
    model::HoopId hoop = pick.hit && pick.item.kind == views::SelectionItem::Kind::Hoop
                             ? model::HoopId(pick.item.id)
                             : ctx_.selection.currentHoop();
    if (hoop) {
        connect(menu->addAction(tr("Rotate by Exact Angles…")), &QAction::triggered, this,
                [this, hoop, view] {
                    QDialog dialog(view);
                    dialog.setWindowTitle(tr("Rotate Hoop"));
                    auto* form = new QFormLayout(&dialog);
                    QDoubleSpinBox* boxes[3];
                    const QString labels[3] = {tr("About local x:"), tr("About local y:"),
                                               tr("About local z:")};
                    for (int i = 0; i < 3; ++i) {
                        boxes[i] = new QDoubleSpinBox(&dialog);
                        boxes[i]->setRange(-360.0, 360.0);
                        boxes[i]->setDecimals(2);
                        boxes[i]->setSuffix(QStringLiteral(" °"));
                        form->addRow(labels[i], boxes[i]);
                    }
                    auto* buttons =
                        new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
                    form->addRow(buttons);
                    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
                    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
                    if (dialog.exec() == QDialog::Accepted)
                        rotateBy(hoop, boxes[0]->value(), boxes[1]->value(), boxes[2]->value());
                });
        connect(menu->addAction(tr("Reset Rotation")), &QAction::triggered, this, [this, hoop] {
            const model::Hoop* h = ctx_.document.hoop(hoop);
            if (!h)
                return;
            model::Pose pose = h->pose;
            pose.rotation = Eigen::Quaterniond::Identity();
            ctx_.document.undoStack().push(
                new model::MoveHoopCommand(ctx_.document, hoop, pose, nextDragId()));
        });
    }
    QMenu* snap = menu->addMenu(tr("Snap Step"));
    for (double deg : {0.0, 1.0, 5.0, 15.0, 45.0, 90.0}) {
        QAction* action = snap->addAction(deg == 0.0 ? tr("Off") : tr("%1°").arg(deg));
        action->setCheckable(true);
        action->setChecked(std::abs(snapDeg_ - deg) < 1e-9);
        connect(action, &QAction::triggered, this, [this, deg] { snapDeg_ = deg; });
    }
    return true;
}

} // namespace app
