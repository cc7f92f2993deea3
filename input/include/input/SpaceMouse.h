// SpaceMouse: a 3Dconnexion 6-DOF controller as a velocity cursor. Over a HidTransport it decodes
// report 1 (translation, 3 x int16; 12-byte variants also carry rotation), report 2 (rotation,
// 3 x int16) and report 3 (buttons bit mask), and integrates the velocities into a pose in scene
// mm with a sensitivity setting. HID axes (x right, y toward the user, z down) become scene axes
// (x right, y away from the user, z up).
#pragma once

#include "input/CursorSource.h"
#include "input/HidTransport.h"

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
    HidTransport& transport() { return *m_transport; }

    bool connectTo(const QString& path);
    bool connectFirst();
    void disconnectDevice();
    bool isConnected() const { return m_connected; }

    /// Scene mm per second per count, radians per second per count; |count| <= deadzone is 0.
    void setSensitivity(double mmPerSecondPerCount, double radiansPerSecondPerCount);
    void setDeadzone(int counts) { m_deadzone = std::max(0, counts); }
    void setPose(const Eigen::Vector3d& sceneMm, const Eigen::Quaterniond& orientation);

    /// Decodes one input report; false when it is none of reports 1, 2, 3.
    bool handleReport(const QByteArray& report);
    /// Advances the pose by the current velocities over `dtSeconds` (clamped to 0.1 s) and
    /// publishes.
    void integrate(double dtSeconds);
    /// Reads pending reports, then integrates over the time since the last poll.
    void poll();

    Eigen::Vector3d translationCounts() const { return m_translation; } ///< scene axes
    Eigen::Vector3d rotationCounts() const { return m_rotation; }       ///< scene axes
    quint32 buttons() const { return m_buttons; }
    Eigen::Vector3d position() const { return m_position; }
    Eigen::Quaterniond orientation() const { return m_orientation; }

private:
    Eigen::Vector3d toScene(const QByteArray& r, int offset) const;
    void publish(bool valid);

    std::unique_ptr<HidTransport> m_transport;
    QString m_cursorName;
    bool m_connected = false;
    double m_mmPerCount = 0.5, m_radPerCount = 0.004;
    int m_deadzone = 0;
    Eigen::Vector3d m_translation = Eigen::Vector3d::Zero(), m_rotation = Eigen::Vector3d::Zero();
    quint32 m_buttons = 0;
    Eigen::Vector3d m_position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond m_orientation = Eigen::Quaterniond::Identity();
    QTimer m_pollTimer;
    QElapsedTimer m_sinceLastPoll;
};

} // namespace input
