// SpaceMouse: 3Dconnexion HID report decoding and velocity integration.
#include "input/SpaceMouse.h"

#include "input/CursorHub.h"

#include <cstring>

namespace input {

const std::vector<SpaceMouseDevice::Model>& SpaceMouseDevice::knownModels() {
    static const std::vector<Model> models = {
        {0x046d, 0xc626, "SpaceNavigator"},
        {0x046d, 0xc627, "SpaceExplorer"},
        {0x046d, 0xc628, "SpaceNavigator for Notebooks"},
        {0x046d, 0xc629, "SpacePilot Pro"},
        {0x046d, 0xc62b, "SpaceMouse Pro"},
        {0x256f, 0xc62e, "SpaceMouse Wireless (cabled)"},
        {0x256f, 0xc62f, "SpaceMouse Wireless receiver"},
        {0x256f, 0xc631, "SpaceMouse Pro Wireless (cabled)"},
        {0x256f, 0xc632, "SpaceMouse Pro Wireless receiver"},
        {0x256f, 0xc635, "SpaceMouse Compact"},
        {0x256f, 0xc652, "3Dconnexion Universal Receiver"},
    };
    return models;
}

bool SpaceMouseDevice::isSpaceMouse(quint16 vendorId, quint16 productId) {
    for (const Model& m : knownModels())
        if (m.vendorId == vendorId && m.productId == productId)
            return true;
    return false;
}

SpaceMouseDevice::SpaceMouseDevice(std::unique_ptr<HidTransport> transport, QString cursorName,
                                   QObject* parent)
    : CursorSource(parent), m_transport(std::move(transport)), m_cursorName(std::move(cursorName)) {
    m_pollTimer.setInterval(10);
    connect(&m_pollTimer, &QTimer::timeout, this, &SpaceMouseDevice::poll);
}

bool SpaceMouseDevice::connectTo(const QString& path) {
    disconnectDevice();
    if (!m_transport->open(path)) {
        emit statusChanged(m_transport->lastError());
        return false;
    }
    m_connected = true;
    m_translation.setZero();
    m_rotation.setZero();
    m_buttons = 0;
    m_sinceLastPoll.start();
    m_pollTimer.start();
    emit statusChanged(QStringLiteral("connected (%1)").arg(path));
    publish(true);
    return true;
}

bool SpaceMouseDevice::connectFirst() {
    for (const Model& m : knownModels())
        for (const HidDeviceInfo& d : m_transport->enumerate(m.vendorId, m.productId))
            if (connectTo(d.path))
                return true;
    return false;
}

void SpaceMouseDevice::disconnectDevice() {
    if (!m_connected)
        return;
    m_connected = false;
    m_pollTimer.stop();
    m_transport->close();
    m_translation.setZero();
    m_rotation.setZero();
    m_buttons = 0;
    publish(false);
    emit statusChanged(QStringLiteral("disconnected"));
}

void SpaceMouseDevice::setSensitivity(double mmPerSecondPerCount, double radiansPerSecondPerCount) {
    m_mmPerCount = mmPerSecondPerCount;
    m_radPerCount = radiansPerSecondPerCount;
}

void SpaceMouseDevice::setPose(const Eigen::Vector3d& sceneMm,
                               const Eigen::Quaterniond& orientation) {
    m_position = sceneMm;
    m_orientation = orientation.normalized();
}

Eigen::Vector3d SpaceMouseDevice::toScene(const QByteArray& r, int offset) const {
    qint16 v[3];
    std::memcpy(v, r.constData() + offset, sizeof v);
    Eigen::Vector3d counts(v[0], -double(v[1]), -double(v[2]));
    for (int i = 0; i < 3; ++i)
        if (std::abs(counts[i]) <= m_deadzone)
            counts[i] = 0.0;
    return counts;
}

bool SpaceMouseDevice::handleReport(const QByteArray& r) {
    if (r.isEmpty())
        return false;
    switch (quint8(r[0])) {
    case 1:
        if (r.size() < 7)
            return false;
        m_translation = toScene(r, 1);
        if (r.size() >= 13)
            m_rotation = toScene(r, 7); // newer models send all six axes in report 1
        return true;
    case 2:
        if (r.size() < 7)
            return false;
        m_rotation = toScene(r, 1);
        return true;
    case 3: {
        quint32 b = 0;
        for (int i = 1; i < std::min<qsizetype>(r.size(), 5); ++i)
            b |= quint32(quint8(r[i])) << (8 * (i - 1));
        const bool changed = b != m_buttons;
        m_buttons = b;
        if (changed)
            publish(m_connected);
        return true;
    }
    default:
        return false;
    }
}

void SpaceMouseDevice::integrate(double dt) {
    dt = std::clamp(dt, 0.0, 0.1);
    if (dt > 0.0) {
        m_position += m_mmPerCount * dt * m_translation;
        const Eigen::Vector3d w = m_radPerCount * m_rotation;
        const double angle = w.norm() * dt;
        if (angle > 0.0)
            m_orientation =
                (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * m_orientation)
                    .normalized();
    }
    publish(m_connected);
}

void SpaceMouseDevice::poll() {
    QByteArray report;
    for (int i = 0; i < 64 && m_connected; ++i) {
        const int n = m_transport->read(report, 0);
        if (n < 0) {
            disconnectDevice();
            return;
        }
        if (n == 0)
            break;
        handleReport(report);
    }
    const double dt = m_sinceLastPoll.isValid() ? m_sinceLastPoll.nsecsElapsed() * 1e-9 : 0.0;
    m_sinceLastPoll.restart();
    if (m_connected && (!m_translation.isZero() || !m_rotation.isZero()))
        integrate(dt);
}

void SpaceMouseDevice::publish(bool valid) {
    CursorState s;
    s.name = m_cursorName;
    s.position = m_position;
    s.orientation = m_orientation;
    s.buttons = m_buttons;
    s.valid = valid;
    s.timestampUs = CursorHub::nowUs();
    s.fields = CursorState::All;
    emit cursorChanged(s);
}

} // namespace input
