// SpaceMouse: a 3Dconnexion 6-DOF controller as a velocity cursor, read through the spacenavd
// daemon when it runs (connectAuto; the daemon then owns the device) and over hidraw otherwise.
// Over a HidTransport it decodes report 1 (translation, 3 x int16; 12-byte variants also carry
// rotation), report 2 (rotation, 3 x int16) and report 3 (buttons bit mask); from spacenavd it
// takes motion and button events (SpaceNav.h). It integrates the velocities into a pose in scene
// mm with a sensitivity setting. HID axes (x right, y toward the user, z down) and spacenavd's
// (x right, y up, z away) become scene axes (x right, y away from the user, z up).
#pragma once

#include "input/CursorSource.h"
#include "input/HidTransport.h"
#include "input/SpaceNav.h"

#include <QElapsedTimer>
#include <QTimer>

#include <memory>

namespace input {

class SpaceMouseDevice : public CursorSource {
    Q_OBJECT
public:
    struct Model {
        quint16 vendorId;
        quint16 productId;
        const char* name;
    };
    static const std::vector<Model>& knownModels();
    static bool isSpaceMouse(quint16 vendorId, quint16 productId);

    SpaceMouseDevice(std::unique_ptr<HidTransport> transport,
                     QString cursorName = QStringLiteral("spacemouse"), QObject* parent = nullptr);

    QString sourceName() const override { return QStringLiteral("SpaceMouse"); }
    Space space() const override { return Space::Scene; }
    HidTransport& transport() { return *transport_; }
    /// Replaces the spacenavd connection (default: makeSpacenavdConnection(); tests: scripted).
    void setSpaceNavConnection(std::unique_ptr<SpaceNavConnection> connection);

    enum class Backend { None, Spacenavd, Hidraw };
    Backend backend() const { return backend_; }
    static QString toString(Backend backend); ///< "none", "spacenavd", "hidraw"

    /// spacenavd when the daemon runs, otherwise the first known model over hidraw. False (see
    /// statusChanged) when neither is there.
    bool connectAuto();
    /// Through the spacenavd daemon; false when it does not run.
    bool connectSpacenavd();
    bool connectTo(const QString& path); ///< hidraw
    bool connectFirst();                 ///< hidraw
    void disconnectDevice();
    bool isConnected() const { return backend_ != Backend::None; }

    /// Scene mm per second per count, radians per second per count; |count| <= deadzone is 0.
    void setSensitivity(double mmPerSecondPerCount, double radiansPerSecondPerCount);
    void setDeadzone(int counts) { deadzone_ = std::max(0, counts); }
    void setPose(const Eigen::Vector3d& sceneMm, const Eigen::Quaterniond& orientation);

    /// Decodes one input report; false when it is none of reports 1, 2, 3.
    bool handleReport(const QByteArray& report);
    /// Applies one spacenavd event (motion: the current velocities; button: its bit).
    void handleSpaceNavEvent(const SpaceNavEvent& event);
    /// Advances the pose by the current velocities over `dtSeconds` (clamped to 0.1 s) and
    /// publishes.
    void integrate(double dtSeconds);
    /// Reads pending reports, then integrates over the time since the last poll.
    void poll();

    Eigen::Vector3d translationCounts() const { return translation_; } ///< scene axes
    Eigen::Vector3d rotationCounts() const { return rotation_; }       ///< scene axes
    quint32 buttons() const { return buttons_; }
    Eigen::Vector3d position() const { return position_; }
    Eigen::Quaterniond orientation() const { return orientation_; }

private:
    Eigen::Vector3d toScene(const QByteArray& r, int offset) const;
    void publish(bool valid);

    void startPolling(const QString& status);

    std::unique_ptr<HidTransport> transport_;
    std::unique_ptr<SpaceNavConnection> spacenav_;
    QString cursorName_;
    Backend backend_ = Backend::None;
    double mmPerCount_ = 0.5, radPerCount_ = 0.004;
    int deadzone_ = 0;
    Eigen::Vector3d translation_ = Eigen::Vector3d::Zero(), rotation_ = Eigen::Vector3d::Zero();
    quint32 buttons_ = 0;
    Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
    QTimer pollTimer_;
    QElapsedTimer sinceLastPoll_;
};

} // namespace input
