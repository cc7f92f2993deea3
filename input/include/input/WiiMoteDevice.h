// WiiMoteDevice: one WiiMote as the button half of a named hand cursor (the pose of that hand
// comes from its OptiTrack rigid body; CursorHub joins both by cursor name). Over a HidTransport:
// on connect it lights the hand's LED (0x11), sets continuous buttons+accelerometer reporting
// (12 04 31) and reads the accelerometer calibration (17 00 00 00 16 00 08 -> reply 0x21);
// an unrequested status report (0x20) makes it send the reporting mode again. rumble(ms) sets
// bit 0 of output reports for a while. A read error is a disconnect: state Disconnected,
// `disconnected()`, and a cursor update with no buttons and valid = false so gestures end.
// Hot-plug: with setHotPlug(true) it enumerates 057e:0306 / 057e:0330 periodically while
// disconnected and connects to the first device found.
#pragma once

#include "input/CursorSource.h"
#include "input/HidTransport.h"
#include "input/WiiMoteProtocol.h"

#include <QTimer>

#include <memory>

namespace input {

class WiiMoteDevice : public CursorSource {
    Q_OBJECT
public:
    enum class State { Disconnected, Connected };
    Q_ENUM(State)

    WiiMoteDevice(std::unique_ptr<HidTransport> transport, QString cursorName,
                  QObject* parent = nullptr);
    ~WiiMoteDevice() override;

    QString sourceName() const override { return QStringLiteral("WiiMote"); }
    QString cursorName() const { return cursorName_; }
    State state() const { return state_; }
    HidTransport& transport() { return *transport_; }

    /// LEDs showing which hand; default Led1 for a name containing "left", Led2 otherwise.
    void setLeds(quint8 ledMask);
    quint8 leds() const { return leds_; }

    bool connectTo(const QString& path);
    bool connectFirst(); ///< enumerates both product ids
    void disconnectDevice();
    void setHotPlug(bool enabled, int intervalMs = 2000);
    /// Polling interval of the input reports (0: only explicit poll()).
    void setPollInterval(int ms);

    void rumble(int milliseconds);
    bool isRumbling() const { return rumbling_; }

    quint32 buttons() const { return buttons_; }
    Eigen::Vector3d acceleration() const { return accelG_; } ///< in g
    const wiimote::AccelCalibration& calibration() const { return calibration_; }
    bool hasCalibration() const { return calibrated_; }
    int batteryLevel() const { return battery_; }

    /// Reads and handles pending input reports (at most 64).
    void poll();
    /// Handles one input report (poll() calls this; tests may too).
    void handleReport(const QByteArray& report);

signals:
    void connected();
    void disconnected();
    void buttonsChanged(quint32 buttons);
    void accelerationChanged(const Eigen::Vector3d& g);

private:
    void write(const QByteArray& report);
    void setup();
    void lost();
    void publishButtons(bool valid);

    std::unique_ptr<HidTransport> transport_;
    QString cursorName_;
    State state_ = State::Disconnected;
    quint8 leds_;
    bool rumbling_ = false;
    QTimer pollTimer_, hotPlugTimer_, rumbleTimer_;
    quint32 buttons_ = 0;
    Eigen::Vector3d accelG_ = Eigen::Vector3d::Zero();
    wiimote::AccelCalibration calibration_;
    bool calibrated_ = false;
    int battery_ = 0;
};

} // namespace input
