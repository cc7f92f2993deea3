// DeviceServices: the tracked input of one editing session — the 3D cursor hub (with the "mouse"
// cursor the tools feed), OptiTrack over NatNet, WiiMotes, a 3D mouse, recording and replaying the
// cursor stream, the saved calibrations, which device buttons draw and grasp, and head-tracked
// viewing (HeadTrackedView). Owned by the
// EditorSession; the Devices panel and the device actions only observe and call it.
#pragma once

#include <QList>
#include <QObject>
#include <QString>

#include <memory>

namespace input {
class CursorHub;
class CursorRecorder;
class HidTransport;
class ManualCursorSource;
class NatNetClient;
class NatNetCursorSource;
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
    bool startRecording(const QString& path, QString* error);
    void stopRecording();
    bool isRecording() const;
    /// Replays a recorded cursor stream into the hub; false with a reason.
    bool replay(const QString& path, double speed, QString* error);

    /// Sets and saves the calibration of one cursor (tracking space → scene).
    void saveCalibration(const QString& cursor);

    // --- Head-tracked viewing ------------------------------------------------------------------
    /// A tracked head drives the active view as an off-axis frustum (HeadTrackedView.h).
    HeadTrackedView& headTracking() const { return *headTracking_; }

signals:
    void buttonMappingChanged(quint32 drawMask, quint32 graspMask);
    /// A device connected, disconnected, started or stopped recording.
    void devicesChanged();

private:
    void restoreCalibrations();

    input::CursorHub* hub_;
    input::ManualCursorSource* mouse_;
    input::NatNetClient* natnet_ = nullptr;
    input::NatNetCursorSource* natnetSource_ = nullptr;
    input::CursorRecorder* recorder_ = nullptr;
    HeadTrackedView* headTracking_ = nullptr;
    QList<input::WiiMoteDevice*> wiimotes_;
    bool spaceMouse_ = false;
    quint32 draw_ = 0;
    quint32 grasp_ = 0;
};

} // namespace app
