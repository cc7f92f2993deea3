// DevicesDock: the tracked input devices — OptiTrack over NatNet (server, connect, version,
// frames, dropped packets), WiiMotes (find, state, battery), the live values of every 3D cursor
// with its update rate, the calibration from tracking space to the scene, and recording and
// replaying the cursor stream (for tests and classroom demonstrations).
#pragma once

#include <QDockWidget>

#include <memory>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace input {
class CursorHub;
class HidTransport;
class CursorRecorder;
class NatNetClient;
class NatNetCursorSource;
class ReplayCursorSource;
class WiiMoteDevice;
} // namespace input

namespace app {

class DevicesDock : public QDockWidget {
    Q_OBJECT
public:
    DevicesDock(input::CursorHub& hub, QWidget* parent = nullptr);
    ~DevicesDock() override;

    /// Connects to a NatNet server (its command port); false with a reason in *error.
    bool connectNatNet(const QString& address, quint16 port, QString* error);
    void disconnectNatNet();
    input::NatNetClient* natNet() const { return natnet_; }
    /// Replays a recorded cursor stream into the hub; false with a reason.
    bool replay(const QString& path, double speed, QString* error);
    bool startRecording(const QString& path, QString* error);
    void stopRecording();
    /// Rumbles the WiiMote of that hand (grasp feedback).
    void rumble(const QString& cursorName);
    QTableWidget* cursorTable() const { return cursors_; }
    /// The device buttons chosen for drawing and grasping (WiiMote button bits).
    quint32 drawButton() const;
    quint32 graspButton() const;
    void setButtons(quint32 draw, quint32 grasp);
    void refresh();
    /// "connected · NatNet 4.1 · 120 Hz · N frames · M dropped (last: reason)", "no data for 2.5 s
    /// …"
    QString natNetStatusText() const;
    QLabel* natNetStatusLabel() const { return natnetStatus_; }
    QLabel* wiiMoteStatusLabel() const { return wiimoteStatus_; }
    /// Adds a WiiMote for `hand` over `transport` (Find WiiMotes uses hidapi; tests a scripted
    /// transport); nullptr when none connects.
    input::WiiMoteDevice* addWiiMote(std::unique_ptr<input::HidTransport> transport,
                                     const QString& hand);

signals:
    void buttonMappingChanged(quint32 drawMask, quint32 graspMask);

private:
    void findWiiMotes();
    void calibrate();

    input::CursorHub& hub_;
    input::NatNetClient* natnet_ = nullptr;
    input::NatNetCursorSource* natnetSource_ = nullptr;
    input::CursorRecorder* recorder_ = nullptr;
    QList<input::WiiMoteDevice*> wiimotes_;
    QLineEdit* server_;
    QSpinBox* port_;
    QPushButton* connect_;
    QLabel* natnetStatus_;
    QLabel* wiimoteStatus_;
    QPushButton* record_;
    QComboBox* drawButton_;
    QComboBox* graspButton_;
    QTableWidget* cursors_;
    QTimer* refresh_;
};

} // namespace app
