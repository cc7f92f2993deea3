// The Rotation tool (see RotationTool.h).
#include "RotationTool.h"

#include "ToolSupport.h"

#include "model/Document.h"
#include "model/Euler.h"
#include "model/commands/HoopCommands.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace app {

void RotationTool::showRings(bool visible) {
    for (views::SceneView* view : ctx_.layout.views())
        view->scene().setRotationGizmosVisible(visible);
}

void RotationTool::activate() {
    showRings(true);
}
void RotationTool::deactivate() {
    axis_ = -1;
    ctx_.layout.setGizmoHover(model::HoopId(), -1);
    showRings(false);
}

Eigen::Vector3d RotationTool::eulerDegrees(const Eigen::Quaterniond& rotation) {
    return model::eulerDegrees(rotation); // one definition with the Properties fields
}

Eigen::Quaterniond RotationTool::fromEulerDegrees(const Eigen::Vector3d& degrees) {
    return model::fromEulerDegrees(degrees);
}

QString RotationTool::rotationText(const QString& hoopName, double degrees, int axis) {
    static const char* names[] = {"x", "y", "z"};
    const double shown = std::round(degrees * 10.0) / 10.0;
    return tr("Rotate '%1' %2° about local %3")
        .arg(hoopName, QString::number(shown == 0.0 ? 0.0 : shown))
        .arg(QLatin1String(names[std::clamp(axis, 0, 2)]));
}

void RotationTool::rotateBy(model::HoopId hoop, double xDeg, double yDeg, double zDeg) {
    const model::Hoop* h = ctx_.document.hoop(hoop);
    if (!h)
        return;
    model::Pose pose = h->pose;
    constexpr double toRad = std::numbers::pi / 180.0;
    const Eigen::Quaterniond local = Eigen::AngleAxisd(zDeg * toRad, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(yDeg * toRad, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(xDeg * toRad, Eigen::Vector3d::UnitX());
    pose.rotation = (h->pose.rotation.normalized() * local).normalized();
    ctx_.document.undoStack().push(
        new model::MoveHoopCommand(ctx_.document, hoop, pose, nextDragId()));
}

void RotationTool::setOrientation(model::HoopId hoop, const Eigen::Vector3d& degrees) {
    const model::Hoop* h = ctx_.document.hoop(hoop);
    if (!h || !degrees.allFinite())
        return;
    model::Pose pose = h->pose;
    pose.rotation = fromEulerDegrees(degrees);
    auto* command = new model::MoveHoopCommand(ctx_.document, hoop, pose, nextDragId());
    const Eigen::Vector3d shown =
        degrees.unaryExpr([](double v) { return std::round(v * 10) / 10; });
    command->setText(tr("Orient '%1' to x %2°, y %3°, z %4°")
                         .arg(h->name)
                         .arg(shown.x())
                         .arg(shown.y())
                         .arg(shown.z()));
    ctx_.document.undoStack().push(command);
}

void RotationTool::hover(views::SceneView* view, const QPoint& pos) {
    const views::PickResult pick = view->pickGizmoAt(pos);
    if (pick.hit)
        ctx_.layout.setGizmoHover(model::HoopId(pick.item.id), pick.gizmoAxis);
    else
        ctx_.layout.setGizmoHover(model::HoopId(), -1);
}

bool RotationTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return false;
    // The ring nearest the cursor in screen space (the one hovering highlighted).
    const views::PickResult pick = view->pickGizmoAt(event->position().toPoint());
    if (!pick.hit || pick.gizmoAxis < 0 || !ctx_.document.hoop(model::HoopId(pick.item.id)))
        return false; // not on a ring: the camera orbits
    hoop_ = model::HoopId(pick.item.id);
    axis_ = pick.gizmoAxis;
    ctx_.layout.setGizmoHover(hoop_, axis_);
    startPose_ = ctx_.document.hoop(hoop_)->pose;
    pressPos_ = event->position().toPoint();
    dragId_ = nextDragId();
    ctx_.selection.select(views::SelectionItem::hoop(hoop_));
    view->beginInteraction();
    return true;
}

bool RotationTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    if (axis_ < 0) {
        if (!(event->buttons() & (Qt::LeftButton | Qt::MiddleButton)))
            hover(view, event->position().toPoint());
        return false;
    }
    const model::Hoop* hoop = ctx_.document.hoop(hoop_);
    if (!hoop)
        return true;
    const QPointF centre = view->project(startPose_.position);
    const QPointF a = QPointF(pressPos_) - centre;
    const QPointF b = event->position() - centre;
    double angle = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
    angle = std::remainder(angle, 2.0 * std::numbers::pi);
    const Eigen::Vector3d axis = startPose_.rotation.normalized() * Eigen::Vector3d::Unit(axis_);
    // Screen turns clockwise (y down) are turns about the view direction; flip for axes facing us.
    if (axis.dot(view->viewDirection()) < 0)
        angle = -angle;
    double degrees = angle * 180.0 / std::numbers::pi;
    if (snapDeg_ > 0)
        degrees = std::round(degrees / snapDeg_) * snapDeg_;
    model::Pose pose = startPose_;
    pose.rotation = (startPose_.rotation.normalized() *
                     Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0,
                                                          Eigen::Vector3d::Unit(axis_))))
                        .normalized();
    const QString text = rotationText(hoop->name, degrees, axis_);
    auto* command = new model::MoveHoopCommand(ctx_.document, hoop_, pose, dragId_);
    // The drag's moves merge into one step, which takes the latest text: the whole turn.
    command->setText(text);
    ctx_.document.undoStack().push(command);
    ctx_.showMessage(text);
    return true;
}

bool RotationTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || axis_ < 0)
        return false;
    axis_ = -1;
    view->endInteraction();
    hover(view, event->position().toPoint());
    return true;
}

void RotationTool::editOrientation(QWidget* parent, model::HoopId hoop) {
    const model::Hoop* h = ctx_.document.hoop(hoop);
    if (!h)
        return;
    const Eigen::Vector3d current = eulerDegrees(h->pose.rotation);
    QDialog dialog(parent);
    dialog.setObjectName(QStringLiteral("ExactAnglesDialog"));
    dialog.setWindowTitle(tr("Orientation of '%1'").arg(h->name));
    auto* form = new QFormLayout(&dialog);
    auto* note = new QLabel(tr("Absolute angles in degrees: the hoop is turned about the world x, "
                               "then y, then z axis."),
                            &dialog);
    note->setWordWrap(true);
    form->addRow(note);
    QDoubleSpinBox* boxes[3];
    const QString labels[3] = {tr("About x (°):"), tr("About y (°):"), tr("About z (°):")};
    for (int i = 0; i < 3; ++i) {
        boxes[i] = new QDoubleSpinBox(&dialog);
        boxes[i]->setObjectName(QStringLiteral("Angle%1").arg(QChar(u'X' + i)));
        boxes[i]->setRange(i == 1 ? -90.0 : -180.0, i == 1 ? 90.0 : 180.0);
        boxes[i]->setDecimals(2);
        boxes[i]->setSuffix(QStringLiteral(" °"));
        boxes[i]->setValue(current[i]);
        form->addRow(labels[i], boxes[i]);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const Eigen::Vector3d chosen(boxes[0]->value(), boxes[1]->value(), boxes[2]->value());
    if ((chosen - current).cwiseAbs().maxCoeff() < 0.005)
        return; // unchanged (within the dialog's precision): no undo step
    setOrientation(hoop, chosen);
}

bool RotationTool::fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) {
    const views::PickResult pick = view->pickAt(pos);
    model::HoopId hoop = pick.hit && pick.item.kind == views::SelectionItem::Kind::Hoop
                             ? model::HoopId(pick.item.id)
                             : ctx_.selection.currentHoop();
    if (hoop) {
        connect(menu->addAction(tr("Rotate by Exact Angles…")), &QAction::triggered, this,
                [this, hoop, view] { editOrientation(view, hoop); });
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
