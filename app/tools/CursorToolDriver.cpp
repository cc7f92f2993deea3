// Cursor-driven Paint and Tongs (see CursorToolDriver.h).
#include "CursorToolDriver.h"

#include "PaintTool.h"
#include "TongsTool.h"
#include "ToolManager.h"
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
const QString kTrigger = QStringLiteral("trigger");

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

QString CursorToolDriver::triggerAction() const {
    const auto* tools = qobject_cast<const ToolManager*>(paint_.parent());
    return tools && qobject_cast<const TongsTool*>(tools->activeTool()) ? kGrasp : kDraw;
}

QColor CursorToolDriver::cursorColour(const QString& cursor) {
    if (cursor.contains(QLatin1String("right")))
        return QColor(235, 120, 30);
    if (cursor.contains(QLatin1String("left")))
        return QColor(40, 170, 80);
    if (cursor == QLatin1String("head"))
        return QColor(150, 80, 200);
    return QColor(25, 170, 220);
}

void CursorToolDriver::onPressed(const QString& cursor, const QString& action) {
    if (action == kTrigger) {
        const QString what = triggerAction();
        triggered_.insert(cursor, what);
        onPressed(cursor, what);
        return;
    }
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
        grasps_.insert(cursor, Grasp{hoop, document_.hoop(hoop)->pose, poseOf(*state), nextDragId(),
                                     std::nullopt});
        selection_.select(views::SelectionItem::hoop(hoop));
        for (views::SceneView* view : layout_.views())
            view->beginInteraction();
        emit graspStarted(cursor, hoop);
    }
    refreshOverlays(); // the marker's label says what the hand does
}

void CursorToolDriver::onReleased(const QString& cursor, const QString& action) {
    if (action == kTrigger) {
        const QString what = triggered_.take(cursor);
        if (!what.isEmpty() && !hub_.heldActions(cursor).contains(what))
            onReleased(cursor, what); // unless a button still holds it
        return;
    }
    if (action == kGrasp && grasps_.contains(cursor))
        applyGraspMoves(); // the last pose the hand reached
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
    refreshOverlays();
}

void CursorToolDriver::onUpdated(const QString& cursor) {
    const auto state = hub_.state(cursor);
    if (!state)
        return;
    if (drawing_.contains(cursor) && state->valid)
        paint_.addStrokePoint(state->position);
    auto grasp = grasps_.find(cursor);
    if (grasp != grasps_.end() && state->valid)
        grasp->pendingCursor = poseOf(*state); // moved once per frame (applyOverlays)
    refreshOverlays();
}

void CursorToolDriver::applyGraspMoves() {
    for (auto grasp = grasps_.begin(); grasp != grasps_.end(); ++grasp) {
        if (!grasp->pendingCursor || !document_.hoop(grasp->hoop))
            continue;
        // The hoop keeps its offset from the hand: new = hand_now * hand_start^-1 * hoop_start.
        const Eigen::Isometry3d motion = *grasp->pendingCursor * grasp->cursorStart.inverse();
        grasp->pendingCursor.reset();
        const model::Pose pose = model::Pose::fromIsometry(motion * grasp->hoopStart.isometry());
        document_.undoStack().push(
            new model::MoveHoopCommand(document_, grasp->hoop, pose, grasp->dragId));
    }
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
    // All views in one pass: each pass is one composed window frame, whatever changed in it.
    overlayPending_ = false;
    ++overlayUpdates_;
    applyGraspMoves();
    if (!drawing_.isEmpty())
        for (views::SceneView* view : layout_.views())
            view->setOverlayPolyline(paint_.stroke());
    showCursors();
    // While a hand draws or grasps, every display frame; while cursors only move, every other.
    overlayTimer_.setInterval(drawing_.isEmpty() && grasps_.isEmpty() ? kCursorIntervalMs
                                                                      : kOverlayIntervalMs);
}

void CursorToolDriver::showCursors() {
    std::vector<views::SceneView::CursorMarker> markers;
    for (const QString& name : hub_.cursorNames()) {
        const auto state = hub_.state(name);
        if (!state || !state->valid || name == QLatin1String("mouse"))
            continue;
        QString label = name;
        if (drawing_.contains(name))
            label += tr(" · drawing");
        else if (grasps_.contains(name))
            label += tr(" · grasping");
        markers.push_back({state->position, label, cursorColour(name)});
    }
    // A resting hand (jitter under 0.5 mm) does not redraw the views.
    bool same = markers.size() == shownMarkers_.size();
    for (size_t i = 0; same && i < markers.size(); ++i)
        same = markers[i].label == shownMarkers_[i].label &&
               (markers[i].point - shownMarkers_[i].point).norm() < kMarkerStillMm;
    if (same && layout_.views().size() == markersShownIn_)
        return;
    shownMarkers_ = markers;
    markersShownIn_ = layout_.views().size();
    for (views::SceneView* view : layout_.views())
        view->setCursorMarkers(markers);
}

} // namespace app
