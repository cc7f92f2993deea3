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
    : CursorSource(parent), transport_(std::move(transport)), spacenav_(makeSpacenavdConnection()),
      cursorName_(std::move(cursorName)) {
    pollTimer_.setInterval(10);
    connect(&pollTimer_, &QTimer::timeout, this, &SpaceMouseDevice::poll);
}

void SpaceMouseDevice::setSpaceNavConnection(std::unique_ptr<SpaceNavConnection> connection) {
    if (backend_ == Backend::Spacenavd)
        disconnectDevice();
    spacenav_ = std::move(connection);
}

QString SpaceMouseDevice::toString(Backend backend) {
    switch (backend) {
    case Backend::None:
        return QStringLiteral("none");
    case Backend::Spacenavd:
        return QStringLiteral("spacenavd");
    case Backend::Hidraw:
        return QStringLiteral("hidraw");
    }
    return {};
}

void SpaceMouseDevice::startPolling(const QString& status) {
    translation_.setZero();
    rotation_.setZero();
    buttons_ = 0;
    sinceLastPoll_.start();
    pollTimer_.start();
    emit statusChanged(status);
    publish(true);
}

bool SpaceMouseDevice::connectAuto() {
    if (connectSpacenavd())
        return true;
    const QString why = spacenav_ ? spacenav_->lastError() : QStringLiteral("no spacenavd");
    if (connectFirst())
        return true;
    emit statusChanged(QStringLiteral("no SpaceMouse: %1, and none on hidraw").arg(why));
    return false;
}

bool SpaceMouseDevice::connectSpacenavd() {
    disconnectDevice();
    if (!spacenav_ || !spacenav_->open())
        return false;
    backend_ = Backend::Spacenavd;
    startPolling(QStringLiteral("connected (spacenavd)"));
    return true;
}

bool SpaceMouseDevice::connectTo(const QString& path) {
    disconnectDevice();
    if (!transport_->open(path)) {
        emit statusChanged(transport_->lastError());
        return false;
    }
    backend_ = Backend::Hidraw;
    startPolling(QStringLiteral("connected (%1)").arg(path));
    return true;
}

bool SpaceMouseDevice::connectFirst() {
    for (const Model& m : knownModels())
        for (const HidDeviceInfo& d : transport_->enumerate(m.vendorId, m.productId))
            if (connectTo(d.path))
                return true;
    return false;
}

void SpaceMouseDevice::disconnectDevice() {
    if (backend_ == Backend::None)
        return;
    if (backend_ == Backend::Spacenavd)
        spacenav_->close();
    else
        transport_->close();
    backend_ = Backend::None;
    pollTimer_.stop();
    translation_.setZero();
    rotation_.setZero();
    buttons_ = 0;
    publish(false);
    emit statusChanged(QStringLiteral("disconnected"));
}

void SpaceMouseDevice::handleSpaceNavEvent(const SpaceNavEvent& e) {
    if (e.type == SpaceNavEvent::Type::Motion) {
        translation_ = SpaceNavEvent::toScene(e.translation);
        rotation_ = SpaceNavEvent::toScene(e.rotation);
        for (Eigen::Vector3d* v : {&translation_, &rotation_})
            for (int i = 0; i < 3; ++i)
                if (std::abs((*v)[i]) <= deadzone_)
                    (*v)[i] = 0.0;
        return;
    }
    if (e.button < 0 || e.button > 31)
        return; // beyond the 32-bit mask
    const quint32 bit = 1u << e.button;
    const quint32 b = e.pressed ? (buttons_ | bit) : (buttons_ & ~bit);
    if (b != buttons_) {
        buttons_ = b;
        publish(isConnected());
    }
}

void SpaceMouseDevice::setSensitivity(double mmPerSecondPerCount, double radiansPerSecondPerCount) {
    mmPerCount_ = mmPerSecondPerCount;
    radPerCount_ = radiansPerSecondPerCount;
}

void SpaceMouseDevice::setPose(const Eigen::Vector3d& sceneMm,
                               const Eigen::Quaterniond& orientation) {
    position_ = sceneMm;
    orientation_ = orientation.normalized();
}

Eigen::Vector3d SpaceMouseDevice::toScene(const QByteArray& r, int offset) const {
    qint16 v[3];
    std::memcpy(v, r.constData() + offset, sizeof v);
    Eigen::Vector3d counts(v[0], -double(v[1]), -double(v[2]));
    for (int i = 0; i < 3; ++i)
        if (std::abs(counts[i]) <= deadzone_)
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
        translation_ = toScene(r, 1);
        if (r.size() >= 13)
            rotation_ = toScene(r, 7); // newer models send all six axes in report 1
        return true;
    case 2:
        if (r.size() < 7)
            return false;
        rotation_ = toScene(r, 1);
        return true;
    case 3: {
        quint32 b = 0;
        for (int i = 1; i < std::min<qsizetype>(r.size(), 5); ++i)
            b |= quint32(quint8(r[i])) << (8 * (i - 1));
        const bool changed = b != buttons_;
        buttons_ = b;
        if (changed)
            publish(isConnected());
        return true;
    }
    default:
        return false;
    }
}

void SpaceMouseDevice::integrate(double dt) {
    dt = std::clamp(dt, 0.0, 0.1);
    if (dt > 0.0) {
        position_ += mmPerCount_ * dt * translation_;
        const Eigen::Vector3d w = radPerCount_ * rotation_;
        const double angle = w.norm() * dt;
        if (angle > 0.0)
            orientation_ =
                (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized())) * orientation_)
                    .normalized();
    }
    publish(isConnected());
}

void SpaceMouseDevice::poll() {
    if (backend_ == Backend::Spacenavd) {
        SpaceNavEvent event;
        for (int i = 0; i < 256 && backend_ == Backend::Spacenavd; ++i) {
            const int n = spacenav_->poll(event);
            if (n < 0) {
                disconnectDevice();
                return;
            }
            if (n == 0)
                break;
            handleSpaceNavEvent(event);
        }
    } else {
        QByteArray report;
        for (int i = 0; i < 64 && backend_ == Backend::Hidraw; ++i) {
            const int n = transport_->read(report, 0);
            if (n < 0) {
                disconnectDevice();
                return;
            }
            if (n == 0)
                break;
            handleReport(report);
        }
    }
    const double dt = sinceLastPoll_.isValid() ? sinceLastPoll_.nsecsElapsed() * 1e-9 : 0.0;
    sinceLastPoll_.restart();
    if (isConnected() && (!translation_.isZero() || !rotation_.isZero()))
        integrate(dt);
}

void SpaceMouseDevice::publish(bool valid) {
    CursorState s;
    s.name = cursorName_;
    s.position = position_;
    s.orientation = orientation_;
    s.buttons = buttons_;
    s.valid = valid;
    s.timestampUs = CursorHub::nowUs();
    s.fields = CursorState::All;
    emit cursorChanged(s);
}

} // namespace input
