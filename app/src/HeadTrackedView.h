// HeadTrackedView: head-tracked (fish-tank VR) viewing for one session (issue #17). A tracked head
// (any cursor of the hub, e.g. a rigid body mapped to "head") drives the active view's camera as
// Kooima's off-axis frustum through a calibrated physical screen (input/HeadTracking.h), so the
// sculpture stays put in the room as the viewer moves; with stereo on, each eye gets its own
// frustum from the head pose and the eye distance. Owned by DeviceServices; the Devices panel only
// shows and sets it. Poses and corners are in scene mm (the hub has applied the cursors'
// calibrations). The head cursor, the screen and the eye distance are saved in QSettings; the
// on/off state is not (a restarted editor shows the normal camera).
#pragma once

#include "input/HeadTracking.h"

#include <QObject>
#include <QPointer>
#include <QString>

namespace input {
class CursorHub;
}
namespace views {
class ViewLayout;
class ViewportWidget;
} // namespace views

namespace app {

class HeadTrackedView : public QObject {
    Q_OBJECT
public:
    /// The screen's corners, in the order they are captured.
    enum Corner { LowerLeft = 0, LowerRight = 1, UpperLeft = 2 };
    static constexpr double kNearPlaneMm = 10.0;
    static constexpr double kFarPlaneMm = 100000.0;
    static constexpr double kDefaultEyeDistanceMm = 63.0;

    explicit HeadTrackedView(input::CursorHub& hub, QObject* parent = nullptr);
    ~HeadTrackedView() override;

    /// The cursor whose pose is the head (its x axis to the viewer's right); empty: none (the
    /// default).
    QString headCursor() const { return head_; }
    void setHeadCursor(const QString& cursor);

    const input::headtracking::PhysicalScreen& screen() const { return screen_; }
    /// False with a reason (and the screen unchanged) unless the corners make a rectangle.
    bool setScreen(const input::headtracking::PhysicalScreen& screen, QString* error);
    /// Sets one corner to where cursor `pointer` is now (the tracked pointer, "right hand"). The
    /// corner is kept even while the three do not make a rectangle yet (one is captured at a
    /// time); false with a reason when the pointer is not tracked.
    bool captureCorner(Corner corner, const QString& pointer, QString* error);

    double eyeDistance() const { return eyeDistance_; }
    /// Millimetres, 0..200 (clamped); a non-finite value is refused.
    void setEyeDistance(double mm);

    bool isEnabled() const { return enabled_; }
    /// Turns head tracking on (false with a reason when there is no head cursor or the screen is
    /// not a rectangle) or off (the view gets its normal camera back).
    bool setEnabled(bool on, QString* error = nullptr);

    /// The views it drives: the layout's active view (presentation mode makes that the main
    /// one); when the active view changes the tracking moves with it.
    void setViewLayout(views::ViewLayout* layout);
    /// Drives this one view instead (no layout).
    void setView(views::ViewportWidget* view);
    views::ViewportWidget* view() const;

    /// "tracking head · 120 Hz", "head not tracked", "off".
    QString statusText() const;
    /// Head pose updates applied since it was turned on.
    quint64 updatesApplied() const { return applied_; }

signals:
    /// The head cursor, the screen, the eye distance or the on/off state changed.
    void changed();

private:
    void cursorUpdated(const QString& name);
    void apply();
    void release();
    void save() const;
    void restore();

    input::CursorHub& hub_;
    QString head_;
    input::headtracking::PhysicalScreen screen_;
    double eyeDistance_ = kDefaultEyeDistanceMm;
    bool enabled_ = false;
    QPointer<views::ViewLayout> layout_;
    QPointer<views::ViewportWidget> view_;
    quint64 applied_ = 0;
};

} // namespace app
