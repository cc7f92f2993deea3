// WiiMoteDevice: connection, setup, report handling, rumble and hot-plug of one WiiMote.
#include "input/WiiMoteDevice.h"

#include "input/CursorHub.h"

namespace input {

using namespace wiimote;

namespace {
constexpr quint8 kModeButtonsAccel = 0x31;
constexpr quint32 kCalibrationAddress = 0x0016;
} // namespace

WiiMoteDevice::WiiMoteDevice(std::unique_ptr<HidTransport> transport, QString cursorName,
                             QObject* parent)
    : CursorSource(parent), m_transport(std::move(transport)), m_cursorName(std::move(cursorName)),
      m_leds(m_cursorName.contains(QLatin1String("left"), Qt::CaseInsensitive) ? Led1 : Led2) {
    connect(&m_pollTimer, &QTimer::timeout, this, &WiiMoteDevice::poll);
    connect(&m_hotPlugTimer, &QTimer::timeout, this, [this] {
        if (m_state == State::Disconnected)
            connectFirst();
    });
    m_rumbleTimer.setSingleShot(true);
    connect(&m_rumbleTimer, &QTimer::timeout, this, [this] {
        m_rumbling = false;
        write(rumbleReport(false));
    });
    m_pollTimer.setInterval(5);
}

WiiMoteDevice::~WiiMoteDevice() {
    if (m_transport)
        m_transport->close();
}

void WiiMoteDevice::setLeds(quint8 ledMask) {
    m_leds = ledMask;
    if (m_state == State::Connected)
        write(ledsReport(m_leds, m_rumbling));
}

void WiiMoteDevice::write(const QByteArray& report) {
    if (m_state == State::Connected && m_transport->write(report) < 0)
        lost();
}

bool WiiMoteDevice::connectTo(const QString& path) {
    if (m_state == State::Connected)
        disconnectDevice();
    if (!m_transport->open(path)) {
        emit statusChanged(m_transport->lastError());
        return false;
    }
    m_state = State::Connected;
    m_calibrated = false;
    m_buttons = 0;
    setup();
    if (m_state != State::Connected)
        return false;
    if (m_pollTimer.interval() > 0)
        m_pollTimer.start();
    emit statusChanged(QStringLiteral("connected (%1)").arg(path));
    emit connected();
    publishButtons(true);
    return true;
}

bool WiiMoteDevice::connectFirst() {
    for (quint16 product : kProductIds) {
        const QList<HidDeviceInfo> found = m_transport->enumerate(kVendorId, product);
        for (const HidDeviceInfo& d : found)
            if (connectTo(d.path))
                return true;
    }
    return false;
}

void WiiMoteDevice::disconnectDevice() {
    if (m_state != State::Connected)
        return;
    m_rumbleTimer.stop();
    if (m_rumbling) {
        m_rumbling = false;
        write(rumbleReport(false));
    }
    lost();
}

void WiiMoteDevice::setHotPlug(bool enabled, int intervalMs) {
    if (enabled)
        m_hotPlugTimer.start(std::max(100, intervalMs));
    else
        m_hotPlugTimer.stop();
}

void WiiMoteDevice::setPollInterval(int ms) {
    m_pollTimer.setInterval(std::max(0, ms));
    if (ms <= 0)
        m_pollTimer.stop();
    else if (m_state == State::Connected)
        m_pollTimer.start();
}

void WiiMoteDevice::setup() {
    write(ledsReport(m_leds, m_rumbling));
    write(reportingModeReport(kModeButtonsAccel, true, m_rumbling));
    write(readMemoryReport(0x00, kCalibrationAddress, 8, m_rumbling));
}

void WiiMoteDevice::rumble(int milliseconds) {
    if (m_state != State::Connected || milliseconds <= 0)
        return;
    m_rumbling = true;
    write(rumbleReport(true));
    m_rumbleTimer.start(std::min(milliseconds, 5000));
}

void WiiMoteDevice::lost() {
    if (m_state == State::Disconnected)
        return;
    m_state = State::Disconnected;
    m_pollTimer.stop();
    m_rumbleTimer.stop();
    m_rumbling = false;
    m_transport->close();
    m_buttons = 0;
    emit buttonsChanged(0);
    publishButtons(false); // tools see the buttons released and the cursor invalid
    emit statusChanged(QStringLiteral("disconnected"));
    emit disconnected();
}

void WiiMoteDevice::publishButtons(bool valid) {
    CursorState s;
    s.name = m_cursorName;
    s.buttons = m_buttons;
    s.valid = valid;
    s.timestampUs = CursorHub::nowUs();
    s.fields = CursorState::Buttons;
    emit cursorChanged(s);
}

void WiiMoteDevice::poll() {
    QByteArray report;
    for (int i = 0; i < 64 && m_state == State::Connected; ++i) {
        const int n = m_transport->read(report, 0);
        if (n < 0) {
            lost();
            return;
        }
        if (n == 0)
            return;
        handleReport(report);
    }
}

void WiiMoteDevice::handleReport(const QByteArray& report) {
    if (report.isEmpty() || m_state != State::Connected)
        return;
    const quint8 id = quint8(report[0]);
    if (id == 0x20) {
        if (const auto st = wiimote::status(report))
            m_battery = st->battery;
        // An unrequested status report resets the reporting mode: set it again.
        write(reportingModeReport(kModeButtonsAccel, true, m_rumbling));
    } else if (id == 0x21) {
        const auto reply = memoryReply(report);
        if (reply && reply->error == 0 && reply->address == kCalibrationAddress) {
            if (const auto cal = AccelCalibration::fromEeprom(reply->data)) {
                m_calibration = *cal;
                m_calibrated = true;
            }
        }
    }
    if (const auto raw = rawAcceleration(report)) {
        m_accelG = m_calibration.toG(*raw);
        emit accelerationChanged(m_accelG);
    }
    if (const auto b = wiimote::buttons(report); b && *b != m_buttons) {
        m_buttons = *b;
        emit buttonsChanged(m_buttons);
        publishButtons(true);
    }
}

} // namespace input
