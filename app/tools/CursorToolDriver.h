// CursorToolDriver: the tools driven by 3D cursors (tracked hands, a 3D mouse, a replayed
// session). While a cursor holds the "draw" action, Paint draws a 3D stroke along it (the sweep's
// incremental frames keep the preview live); while it holds "grasp", Tongs holds the nearest hoop
// and it follows the hand's motion, position and rotation. Every cursor is shown in the views.
// The button → action mapping is the CursorHub's (configurable); defaults map a WiiMote's A to
// "draw" and B to "grasp" on every cursor, and the mouse cursor's primary/secondary buttons.
#pragma once

#include "model/Types.h"

#include <QHash>
#include <QObject>
#include <QTimer>

namespace input {
class CursorHub;
}
namespace model {
class Document;
}
namespace views {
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

signals:
    /// A grasp took a hoop: devices give feedback (WiiMote rumble).
    void graspStarted(const QString& cursorName, model::HoopId hoop);

private:
    void onPressed(const QString& cursor, const QString& action);
    void onReleased(const QString& cursor, const QString& action);
    void onUpdated(const QString& cursor);
    void showCursors();
    void refreshOverlays(); ///< stroke preview and cursor markers, throttled
    void applyOverlays();
    model::HoopId nearestHoop(const Eigen::Vector3d& point, double* distance) const;

    struct Grasp {
        model::HoopId hoop;
        model::Pose hoopStart;
        Eigen::Isometry3d cursorStart = Eigen::Isometry3d::Identity();
        quint64 dragId = 0;
    };
    input::CursorHub& hub_;
    model::Document& document_;
    views::SelectionModel& selection_;
    views::ViewLayout& layout_;
    PaintTool& paint_;
    QHash<QString, bool> drawing_;
    QHash<QString, Grasp> grasps_;
    double reachMm_ = 150.0;
    static constexpr int kOverlayIntervalMs = 16;
    QTimer overlayTimer_;
    bool overlayPending_ = false;
};

} // namespace app
