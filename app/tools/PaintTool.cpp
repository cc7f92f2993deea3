// The Paint tool (see PaintTool.h).
#include "PaintTool.h"

#include "input/CursorSource.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QInputDialog>
#include <QMenu>
#include <QMouseEvent>

#include <cmath>

namespace app {

namespace {
constexpr double kMinSpacingMm = 2.0;
constexpr double kMinStrokeMm = 20.0;
} // namespace

bool PaintTool::planePoint(views::SceneView* view, const QPoint& pos,
                           Eigen::Vector3d* world) const {
    const Eigen::Vector3d dir = view->viewDirection();
    const double ground = ctx_.document.scene().groundHeightMm;
    if (view->parallelProjection()) {
        // The view plane through the sculpture's centre (or the working height when empty).
        Eigen::Vector3d centre(0, 0, ground + workingHeight_);
        const Eigen::AlignedBox3d box = ctx_.document.bounds();
        if (!box.isEmpty())
            centre = box.center();
        return view->pointOnPlane(pos, centre, dir, world);
    }
    return view->pointOnPlane(pos, Eigen::Vector3d(0, 0, ground + workingHeight_),
                              Eigen::Vector3d::UnitZ(), world);
}

void PaintTool::showPlane() {
    if (active_)
        ctx_.layout.showWorkingPlane(ctx_.document.scene().groundHeightMm + workingHeight_);
}

void PaintTool::activate() {
    active_ = true;
    showPlane();
}

void PaintTool::deactivate() {
    active_ = false;
    ctx_.layout.hideWorkingPlane();
}

void PaintTool::setWorkingHeight(double mm) {
    if (!std::isfinite(mm))
        return;
    workingHeight_ = mm;
    showPlane();
}

void PaintTool::beginStroke() {
    stroke_.clear();
}

void PaintTool::addStrokePoint(const Eigen::Vector3d& world) {
    if (!world.allFinite())
        return;
    if (!stroke_.empty() && (world - stroke_.back()).norm() < kMinSpacingMm)
        return;
    stroke_.push_back(world);
}

bool PaintTool::finishStroke() {
    std::vector<Eigen::Vector3d> points;
    points.swap(stroke_);
    double length = 0.0;
    for (size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    if (points.size() < 4 || length < kMinStrokeMm) {
        ctx_.showMessage(
            tr("Stroke too short (%1 mm) — drag further to draw a hoop").arg(length, 0, 'f', 0));
        return false;
    }
    // A hand-drawn loop usually overshoots its start: cut the tail where it comes closest to the
    // start (searching the last quarter), so the closed curve has no kink at its seam.
    if (closing_ != Closing::Never && points.size() >= 8) {
        size_t best = points.size() - 1;
        for (size_t i = points.size() - points.size() / 4; i < points.size(); ++i)
            if ((points[i] - points.front()).norm() < (points[best] - points.front()).norm())
                best = i;
        if ((points[best] - points.front()).norm() < std::max(30.0, 0.15 * length))
            points.resize(best + 1);
    }
    const double gap = (points.back() - points.front()).norm();
    bool closed = false;
    switch (closing_) {
    case Closing::Auto:
        closed = gap < std::max(30.0, 0.15 * length);
        break;
    case Closing::Always:
        closed = true;
        break;
    case Closing::Never:
        closed = false;
        break;
    }
    if (closed && gap < kMinSpacingMm)
        points.pop_back(); // the curve closes itself; no repeated point at the seam
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points)
        centroid += p;
    centroid /= double(points.size());

    model::Hoop hoop;
    hoop.name = tr("Freehand %1").arg(ctx_.document.hoops().size() + 1);
    hoop.fromFreehand = true;
    hoop.shape.curve.kind = sweep::CurveSpec::Kind::Freehand;
    hoop.shape.curve.closed = closed;
    for (const Eigen::Vector3d& p : points)
        hoop.shape.curve.points.push_back(p - centroid);
    hoop.shape.profile.kind = sweep::ProfileSpec::Kind::Circle;
    hoop.shape.profile.width = hoop.shape.profile.height = profileDiameter_;
    hoop.pose.position = centroid;
    hoop.colour = QColor::fromHsv(int(37 * ctx_.document.hoops().size()) % 360, 150, 200);
    auto* command = new model::AddHoopCommand(ctx_.document, hoop);
    if (!command->problems().isEmpty()) {
        ctx_.showMessage(tr("Cannot make a hoop from this stroke: %1")
                             .arg(command->problems().join(QStringLiteral("; "))));
        delete command;
        return false;
    }
    const model::HoopId id = command->hoopId();
    ctx_.document.undoStack().push(command);
    ctx_.selection.select(views::SelectionItem::hoop(id));
    ctx_.showMessage(tr("%1 hoop drawn, %2 mm long")
                         .arg(closed ? tr("Closed") : tr("Open"))
                         .arg(length, 0, 'f', 0));
    return true;
}

// With the mouse cursor, the mouse only moves a 3D cursor on the working plane and holds its
// primary button; the CursorToolDriver draws, exactly as for a tracked hand.
bool PaintTool::mousePress(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier))
        return false;
    Eigen::Vector3d p;
    if (!planePoint(view, event->position().toPoint(), &p))
        return true;
    strokeView_ = view;
    if (input::ManualCursorSource* mouse = ctx_.mouseCursor) {
        mouse->setPose(p);
        mouse->setValid(true);
        mouse->press(input::buttons::Primary);
        return true;
    }
    beginStroke();
    addStrokePoint(p);
    return true;
}

bool PaintTool::mouseMove(views::SceneView* view, QMouseEvent* event) {
    if (!strokeView_ || view != strokeView_)
        return false;
    Eigen::Vector3d p;
    if (planePoint(view, event->position().toPoint(), &p)) {
        if (ctx_.mouseCursor) {
            ctx_.mouseCursor->setPose(p);
            return true;
        }
        addStrokePoint(p);
        view->setOverlayPolyline(stroke_);
    }
    return true;
}

bool PaintTool::mouseRelease(views::SceneView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !strokeView_)
        return false;
    Eigen::Vector3d p;
    const bool onPlane = planePoint(view, event->position().toPoint(), &p);
    strokeView_ = nullptr;
    if (input::ManualCursorSource* mouse = ctx_.mouseCursor) {
        if (onPlane)
            mouse->setPose(p);
        mouse->release(input::buttons::Primary);
        return true;
    }
    if (onPlane)
        addStrokePoint(p);
    view->setOverlayPolyline({});
    finishStroke();
    return true;
}

bool PaintTool::fillContextMenu(views::SceneView* view, const QPoint&, QMenu* menu) {
    QMenu* closing = menu->addMenu(tr("Close Strokes"));
    const std::pair<Closing, QString> options[] = {
        {Closing::Auto, tr("When Ending Near the Start")},
        {Closing::Always, tr("Always")},
        {Closing::Never, tr("Never")}};
    for (const auto& [value, text] : options) {
        QAction* action = closing->addAction(text);
        action->setCheckable(true);
        action->setChecked(closing_ == value);
        const Closing v = value;
        connect(action, &QAction::triggered, this, [this, v] { closing_ = v; });
    }
    connect(menu->addAction(tr("Profile Diameter (%1 mm)…").arg(profileDiameter_)),
            &QAction::triggered, this, [this, view] {
                bool ok = false;
                const double d = QInputDialog::getDouble(view, tr("Profile"), tr("Diameter (mm):"),
                                                         profileDiameter_, 0.5, 100.0, 1, &ok);
                if (ok)
                    profileDiameter_ = d;
            });
    connect(menu->addAction(tr("Working Height (%1 mm)…").arg(workingHeight_)), &QAction::triggered,
            this, [this, view] {
                bool ok = false;
                const double h = QInputDialog::getDouble(view, tr("Working Plane"),
                                                         tr("Height above the ground (mm):"),
                                                         workingHeight_, -10000.0, 10000.0, 0, &ok);
                if (ok)
                    setWorkingHeight(h);
            });
    return true;
}

} // namespace app
