// Cursor-driven Paint and Tongs (see CursorToolDriver.h).
#include "CursorToolDriver.h"

#include "PaintTool.h"
#include "ToolSupport.h"

#include "input/CursorHub.h"
#include "input/WiiMoteProtocol.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

namespace app {

namespace {
const QString kDraw = QStringLiteral("draw");
const QString kGrasp = QStringLiteral("grasp");

Eigen::Isometry3d poseOf(const input::CursorState& state) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = state.orientation.normalized().toRotationMatrix();
    t.translation() = state.position;
    return t;
}
} // namespace

CursorToolDriver::CursorToolDriver(input::CursorHub& hub, model::Document& document,
                                   views::SelectionModel& selection, views::ViewLayout& layout,
                                   PaintTool& paint, QObject* parent)
    : QObject(parent), hub_(hub), document_(document), selection_(selection), layout_(layout),
      paint_(paint) {
    // Defaults: a hand's WiiMote A draws and B (the trigger) grasps, as in the original system;
    // the mouse cursor's primary and secondary buttons do the same.
    setButtons(input::wiimote::A, input::wiimote::B);
    connect(&hub_, &input::CursorHub::actionPressed, this, &CursorToolDriver::onPressed);
    connect(&hub_, &input::CursorHub::actionReleased, this, &CursorToolDriver::onReleased);
    connect(&hub_, &input::CursorHub::cursorUpdated, this, &CursorToolDriver::onUpdated);
    overlayTimer_.setSingleShot(true);
    overlayTimer_.setInterval(kOverlayIntervalMs);
    connect(&overlayTimer_, &QTimer::timeout, this, [this] {
        if (overlayPending_) {
            applyOverlays();
            overlayTimer_.start();
        }
    });
}

void CursorToolDriver::setButtons(quint32 drawMask, quint32 graspMask) {
    hub_.clearButtonMap();
    hub_.mapButton(QStringLiteral("*"), drawMask, kDraw);
    hub_.mapButton(QStringLiteral("*"), graspMask, kGrasp);
    hub_.mapButton(QStringLiteral("mouse"), input::buttons::Primary, kDraw);
    hub_.mapButton(QStringLiteral("mouse"), input::buttons::Secondary, kGrasp);
}

model::HoopId CursorToolDriver::nearestHoop(const Eigen::Vector3d& point, double* distance) const {
    model::HoopId best;
    double bestDistance = std::numeric_limits<double>::max();
    for (const model::Hoop& hoop : document_.hoops()) {
        const Eigen::Vector3d local = document_.hoopTransform(hoop.id).inverse() * point;
        const sweep::HoopSolid& solid = document_.solid(hoop.id);
        auto consider = [&](const Eigen::Vector3d& p) {
            const double d = (p - local).norm();
            if (d < bestDistance) {
                bestDistance = d;
                best = hoop.id;
            }
        };
        for (const Eigen::Vector3d& p : solid.centreline())
            consider(p);
        if (solid.centreline().empty()) { // an imported mesh part: its vertices stand in
            const std::vector<float>& v = solid.mesh().positions;
            const size_t step = std::max<size_t>(1, v.size() / 3 / 4096); // at most ~4k points
            for (size_t i = 0; i + 2 < v.size(); i += 3 * step)
                consider(Eigen::Vector3d(v[i], v[i + 1], v[i + 2]));
        }
    }
    *distance = bestDistance;
    return best;
}

void CursorToolDriver::onPressed(const QString& cursor, const QString& action) {
    const auto state = hub_.state(cursor);
    if (!state || !state->valid)
        return;
    if (action == kDraw && !drawing_.contains(cursor) && drawing_.isEmpty()) {
        drawing_.insert(cursor, true);
        paint_.beginStroke();
        paint_.addStrokePoint(state->position);
        for (views::SceneView* view : layout_.views())
            view->beginInteraction();
    } else if (action == kGrasp && !grasps_.contains(cursor)) {
        double distance = 0.0;
        const model::HoopId hoop = nearestHoop(state->position, &distance);
        if (!hoop || distance > reachMm_)
            return;
        grasps_.insert(cursor,
                       Grasp{hoop, document_.hoop(hoop)->pose, poseOf(*state), nextDragId()});
        selection_.select(views::SelectionItem::hoop(hoop));
        for (views::SceneView* view : layout_.views())
            view->beginInteraction();
        emit graspStarted(cursor, hoop);
    }
}

void CursorToolDriver::onReleased(const QString& cursor, const QString& action) {
    if (action == kDraw && drawing_.remove(cursor)) {
        for (views::SceneView* view : layout_.views()) {
            view->setOverlayPolyline({});
            view->endInteraction();
        }
        paint_.finishStroke(); // a stroke cut short by a lost device still becomes a hoop if long
                               // enough
    } else if (action == kGrasp && grasps_.remove(cursor)) {
        for (views::SceneView* view : layout_.views())
            view->endInteraction();
    }
}

void CursorToolDriver::onUpdated(const QString& cursor) {
    const auto state = hub_.state(cursor);
    if (!state)
        return;
    if (drawing_.contains(cursor) && state->valid)
        paint_.addStrokePoint(state->position);
    auto grasp = grasps_.find(cursor);
    if (grasp != grasps_.end() && state->valid && document_.hoop(grasp->hoop)) {
        // The hoop keeps its offset from the hand: new = hand_now * hand_start^-1 * hoop_start.
        const Eigen::Isometry3d motion = poseOf(*state) * grasp->cursorStart.inverse();
        const model::Pose pose = model::Pose::fromIsometry(motion * grasp->hoopStart.isometry());
        document_.undoStack().push(
            new model::MoveHoopCommand(document_, grasp->hoop, pose, grasp->dragId));
    }
    refreshOverlays();
}

void CursorToolDriver::refreshOverlays() {
    // At most one overlay rebuild per kOverlayIntervalMs: a tracker streaming at 1,200 Hz would
    // otherwise rebuild the stroke preview (all its points, in every view) for each sample. The
    // first update is shown at once, the last one when the interval is over.
    overlayPending_ = true;
    if (overlayTimer_.isActive())
        return;
    applyOverlays();
    overlayTimer_.start();
}

void CursorToolDriver::applyOverlays() {
    overlayPending_ = false;
    if (!drawing_.isEmpty())
        for (views::SceneView* view : layout_.views())
            view->setOverlayPolyline(paint_.stroke());
    showCursors();
}

void CursorToolDriver::showCursors() {
    std::vector<Eigen::Vector3d> points;
    for (const QString& name : hub_.cursorNames()) {
        const auto state = hub_.state(name);
        if (state && state->valid && name != QLatin1String("mouse"))
            points.push_back(state->position);
    }
    for (views::SceneView* view : layout_.views())
        view->setCursorMarkers(points);
}

} // namespace app
