// CursorToolDriver: the tools driven by 3D cursors (tracked hands, a 3D mouse, a replayed
// session). While a cursor holds the "draw" action, Paint draws a 3D stroke along it (the sweep's
// incremental frames keep the preview live); while it holds "grasp", Tongs holds the nearest hoop
// and it follows the hand's motion, position and rotation. Every cursor is shown in the views.
// The button → action mapping is the CursorHub's (configurable); defaults map a WiiMote's A to
// "draw" and B to "grasp" on every cursor, and the mouse cursor's primary/secondary buttons.
// Triggers that are not device buttons (a held key or foot switch, the stroke on/off toggle, a
// dwell or pinch of the tracked hand; DeviceServices) hold the action "trigger", which does what
// the active tool does: grasp with Tongs, draw otherwise.
// Rendering follows the display, not the network: cursor updates only record what changed; the
// stroke preview, the cursor markers and a grasped hoop's move are applied at most once per
// display frame (kOverlayIntervalMs) while a hand draws or grasps, every other frame while cursors
// only move (kCursorIntervalMs), all views in one pass (one composed window frame), so the views
// redraw at most once per display frame however fast a tracker streams (the first update after a
// quiet spell is shown at once).
#pragma once

#include "model/Types.h"
#include "views/SceneView.h"

#include <QColor>
#include <QHash>
#include <QObject>
#include <QTimer>

#include <optional>
#include <vector>

namespace input {
class CursorHub;
}
namespace model {
class Document;
}
namespace views {
class SceneView;
class SelectionModel;
class ViewLayout;
} // namespace views

namespace app {

class PaintTool;

class CursorToolDriver : public QObject {
    Q_OBJECT
public:
    CursorToolDriver(input::CursorHub& hub, model::Document& document,
                     views::SelectionModel& selection, views::ViewLayout& layout, PaintTool& paint,
                     QObject* parent = nullptr);

    /// Which tracked-device buttons draw and grasp (device button bits, e.g. input::wiimote::A);
    /// the mouse cursor keeps its primary = draw, secondary = grasp.
    void setButtons(quint32 drawMask, quint32 graspMask);

    /// How far (mm) from a hoop's centreline a grasp still takes it.
    void setGraspReach(double mm) { reachMm_ = mm; }
    bool isDrawing(const QString& cursor) const { return drawing_.contains(cursor); }
    bool isGrasping(const QString& cursor) const { return grasps_.contains(cursor); }
    /// What the "trigger" action does now: "grasp" while Tongs is the active tool, else "draw".
    QString triggerAction() const;
    /// Overlay rebuilds (stroke preview + markers) so far: at most one per display frame.
    quint64 overlayUpdates() const { return overlayUpdates_; }
    /// The colour a cursor's marker is drawn in (right hand orange, left hand green, ...).
    static QColor cursorColour(const QString& cursor);

signals:
    /// A grasp took a hoop: devices give feedback (WiiMote rumble).
    void graspStarted(const QString& cursorName, model::HoopId hoop);

private:
    void onPressed(const QString& cursor, const QString& action);
    void onReleased(const QString& cursor, const QString& action);
    void onUpdated(const QString& cursor);
    void showCursors();
    void refreshOverlays(); ///< stroke preview, cursor markers and grasp moves, one per frame
    void applyOverlays();
    void applyGraspMoves(); ///< pushes the latest pose of each grasped hoop
    model::HoopId nearestHoop(const Eigen::Vector3d& point, double* distance) const;

    struct Grasp {
        model::HoopId hoop;
        model::Pose hoopStart;
        Eigen::Isometry3d cursorStart = Eigen::Isometry3d::Identity();
        quint64 dragId = 0;
        std::optional<Eigen::Isometry3d> pendingCursor; ///< latest hand pose not yet applied
    };
    input::CursorHub& hub_;
    model::Document& document_;
    views::SelectionModel& selection_;
    views::ViewLayout& layout_;
    PaintTool& paint_;
    QHash<QString, bool> drawing_;
    QHash<QString, Grasp> grasps_;
    QHash<QString, QString> triggered_; ///< cursor -> the action its "trigger" started
    double reachMm_ = 150.0;
    static constexpr int kOverlayIntervalMs = 16; ///< drawing or grasping: every display frame
    static constexpr int kCursorIntervalMs = 33;  ///< only cursors move: every other frame
    static constexpr double kMarkerStillMm = 0.5; ///< markers closer than this are not redrawn
    std::vector<views::SceneView::CursorMarker> shownMarkers_;
    qsizetype markersShownIn_ = 0;
    QTimer overlayTimer_;
    bool overlayPending_ = false;
    quint64 overlayUpdates_ = 0;
};

} // namespace app
