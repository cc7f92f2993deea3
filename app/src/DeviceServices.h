// DeviceServices: the tracked input of one editing session — the 3D cursor hub (with the "mouse"
// cursor the tools feed), OptiTrack over NatNet, WiiMotes, a 3D mouse, recording and replaying the
// cursor stream, the saved calibrations, which device buttons draw and grasp, and head-tracked
// viewing (HeadTrackedView). Owned by the
// EditorSession; the Devices panel and the device actions only observe and call it.
#pragma once

#include "input/Gestures.h"
#include "input/NatNetCursorSource.h"

#include <Eigen/Core>
#include <QHash>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>

#include <array>
#include <memory>
#include <optional>

namespace input {
class CursorHub;
class CursorRecorder;
class ReplayCursorSource;
class HidTransport;
class ManualCursorSource;
class NatNetClient;
class WiiMoteDevice;
} // namespace input

namespace app {

class HeadTrackedView;

class DeviceServices : public QObject {
    Q_OBJECT
public:
    explicit DeviceServices(QObject* parent = nullptr);
    ~DeviceServices() override;

    input::CursorHub& cursors() const { return *hub_; }
    /// The cursor the mouse drives (Paint and Tongs feed it).
    input::ManualCursorSource* mouseCursor() const { return mouse_; }

    // --- OptiTrack ---------------------------------------------------------------------------
    /// Connects to a NatNet server (its command port); false with a reason in *error. `mode`:
    /// "auto" (as the server's SERVERINFO says — Motive streams multicast by default),
    /// "multicast" or "unicast"; `interfaceAddress`: the network interface multicast is joined on
    /// (empty: any).
    bool connectNatNet(const QString& address, quint16 port, QString* error,
                       const QString& mode = QStringLiteral("auto"),
                       const QString& interfaceAddress = QString());
    void disconnectNatNet();
    input::NatNetClient* natNet() const { return natnet_; }
    /// "connected · NatNet 4.1 · 120 Hz · N frames · M dropped (last: reason)", "no data for 2.5
    /// s".
    QString natNetStatusText() const;
    input::NatNetCursorSource* natNetSource() const { return natnetSource_; }

    // --- Rigid bodies as Motive names them -----------------------------------------------------
    /// The cursors a tracked body can drive: "right hand", "left hand", "head".
    static QStringList trackedCursors();
    /// Every body the server defines or streams (empty while not connected).
    QList<input::NatNetCursorSource::BodyInfo> natNetBodies() const;
    /// Assigns a body to a cursor (by name, falling back to id) and saves it for this server
    /// (QSettings "input/natnetBodies", keyed by "address:port"). Defaults: right hand body 1,
    /// left hand body 2, head the body named "head" or 3.
    void assignBody(const QString& cursor, const input::NatNetCursorSource::BodyRef& body);
    input::NatNetCursorSource::BodyRef assignedBody(const QString& cursor) const;
    /// "right hand: body 'Hand_R' not in the stream", or empty while it streams tracked (or when
    /// not connected).
    QString cursorProblem(const QString& cursor) const;
    /// The server said it is Motive (SERVERINFO's application name): tracked cursors without a
    /// calibration of their own got Motive's metres and Y-up.
    bool serverIsMotive() const { return motive_; }

    // --- Calibration for Motive ----------------------------------------------------------------
    /// "Set origin here": the cursor's current tip becomes the scene origin (saved). False with
    /// a reason when the cursor is not tracked.
    bool setOriginHere(const QString& cursor, QString* error);
    /// Three-point alignment: capture the cursor's tip at the origin (0), on +x (1) and on the +y
    /// side (2); the third completes it (CursorCalibration::fromThreePoints, saved). False with a
    /// reason (not tracked, bad index, points on a line — the calibration is then unchanged).
    bool captureAlignmentPoint(const QString& cursor, int index, QString* error);
    /// Which of the three points are captured for a cursor.
    std::array<bool, 3> alignmentPointsCaptured(const QString& cursor) const;

    // --- Strokes and grasps from any source ----------------------------------------------------
    // A key or foot switch, the stroke on/off toggle, a dwell or a pinch hold the action
    // "trigger" on the trigger cursor (CursorHub::setActionHeld); the CursorToolDriver makes it a
    // stroke (Paint) or a grasp (Tongs). Saved with the settings (input/trigger/...).
    QString triggerCursor() const { return triggerCursor_; }
    void setTriggerCursor(const QString& cursor);
    /// The key (Qt::Key) held to draw or grasp; a USB foot switch sends one. Default F9.
    int triggerKey() const { return triggerKey_; }
    void setTriggerKey(int key);
    static constexpr int kDefaultTriggerKey = 0x01000038; // Qt::Key_F9
    /// The stroke on/off toggle: on holds the trigger until it is turned off.
    bool strokeToggle() const;
    void setStrokeToggle(bool on);
    struct GestureSettings {
        bool dwell = false;
        input::DwellDetector::Settings dwellSettings; ///< 15 mm for 1.0 s
        bool pinch = false;
        QString pinchWith = QStringLiteral("left hand"); ///< the other body of the pinch
        input::PinchDetector::Settings pinchSettings;    ///< 40 mm pressed, 60 mm released
    };
    const GestureSettings& gestures() const { return gestures_; }
    /// False (settings unchanged) for a radius, time or distance that is not positive.
    bool setGestures(const GestureSettings& settings, QString* error = nullptr);
    /// Seconds the trigger cursor has been holding still (for the panel's dwell progress).
    double dwellStillSeconds() const;

    bool eventFilter(QObject* watched, QEvent* event) override;

    // --- WiiMotes and the 3D mouse -------------------------------------------------------------
    /// Adds a WiiMote for `hand` over `transport`; nullptr when none connects.
    input::WiiMoteDevice* addWiiMote(std::unique_ptr<input::HidTransport> transport,
                                     const QString& hand);
    /// Looks for WiiMotes on hidraw for the hands that have none; how many were added.
    int findWiiMotes();
    const QList<input::WiiMoteDevice*>& wiiMotes() const { return wiimotes_; }
    /// Rumbles the WiiMote of that hand (grasp feedback).
    void rumble(const QString& cursorName);
    /// Connects the first 3D mouse found; false when there is none.
    bool findSpaceMouse();
    bool spaceMouseConnected() const { return spaceMouse_; }

    // --- Button mapping (saved with the settings) ---------------------------------------------
    quint32 drawButton() const { return draw_; }
    quint32 graspButton() const { return grasp_; }
    void setButtons(quint32 draw, quint32 grasp);

    // --- Recording and replay ------------------------------------------------------------------
    /// Records every cursor update to `path`; a name typed without an extension gets
    /// kRecordingSuffix (".cursors.jsonl", what File → Replay Input lists).
    bool startRecording(const QString& path, QString* error);
    void stopRecording();
    bool isRecording() const;
    static const QString kRecordingSuffix;
    /// The file being (or last) recorded, with its extension.
    QString recordingPath() const { return recordingPath_; }
    /// Updates recorded so far and milliseconds since the recording began (0 when none).
    quint64 recordedCount() const;
    qint64 recordingElapsedMs() const;
    /// Replays a recorded cursor stream into the hub; false with a reason.
    /// The replay has cursors of its own, "replay: <recorded name>" (replayCursorName), so it never
    /// fights a live device for one; a recorded mouse's buttons draw and grasp as a hand's do. At
    /// the end (or stopReplay) its cursors become untracked. One replay at a time: a new one stops
    /// the previous one.
    bool replay(const QString& path, double speed, QString* error);
    static QString replayCursorName(const QString& recordedName);
    bool isReplaying() const;
    bool replayPaused() const;
    void setReplayPaused(bool paused);
    void stopReplay();
    /// Updates played and in all; the file replayed.
    int replayPosition() const;
    int replayLength() const;
    QString replayPath() const { return replayPath_; }

    /// Sets and saves the calibration of one cursor (tracking space → scene).
    void saveCalibration(const QString& cursor);

    // --- Head-tracked viewing ------------------------------------------------------------------
    /// A tracked head drives the active view as an off-axis frustum (HeadTrackedView.h).
    HeadTrackedView& headTracking() const { return *headTracking_; }

signals:
    void buttonMappingChanged(quint32 drawMask, quint32 graspMask);
    /// The trigger cursor, key, toggle or gestures changed.
    void triggersChanged();
    /// Body assignments or the streamed bodies changed.
    void bodiesChanged();
    /// A device connected, disconnected, started or stopped recording.
    void devicesChanged();
    /// Recording started or stopped.
    void recordingChanged(bool recording);
    /// A replay started, paused, resumed, finished or was stopped.
    void replayChanged();

private:
    void restoreCalibrations();
    void restoreTriggers();
    void onCursorUpdated(const QString& name);
    void onServerInfo(const QString& appName);
    QString serverKey() const;
    void restoreAssignments();
    std::optional<Eigen::Vector3d> trackingTip(const QString& cursor, QString* error) const;

    input::CursorHub* hub_;
    input::ManualCursorSource* mouse_;
    input::NatNetClient* natnet_ = nullptr;
    input::NatNetCursorSource* natnetSource_ = nullptr;
    input::CursorRecorder* recorder_ = nullptr;
    QString recordingPath_;
    qint64 recordingStartedMs_ = 0; ///< QDateTime msecs at the start of the recording
    input::ReplayCursorSource* replay_ = nullptr;
    QStringList replayCursors_; ///< the replay's cursor names, made untracked at its end
    QString replayPath_;
    void endReplay();
    HeadTrackedView* headTracking_ = nullptr;
    QList<input::WiiMoteDevice*> wiimotes_;
    bool spaceMouse_ = false;
    quint32 draw_ = 0;
    quint32 grasp_ = 0;
    QString natnetAddress_;
    quint16 natnetPort_ = 0;
    bool motive_ = false;
    QString triggerCursor_ = QStringLiteral("right hand");
    int triggerKey_ = kDefaultTriggerKey;
    GestureSettings gestures_;
    input::DwellDetector dwell_;
    input::PinchDetector pinch_;
    QHash<QString, std::array<std::optional<Eigen::Vector3d>, 3>> alignment_;
};

} // namespace app
