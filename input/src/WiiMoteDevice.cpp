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
    : CursorSource(parent), transport_(std::move(transport)), cursorName_(std::move(cursorName)),
      leds_(cursorName_.contains(QLatin1String("left"), Qt::CaseInsensitive) ? Led1 : Led2) {
    connect(&pollTimer_, &QTimer::timeout, this, &WiiMoteDevice::poll);
    connect(&hotPlugTimer_, &QTimer::timeout, this, [this] {
        if (state_ == State::Disconnected)
            connectFirst();
    });
    rumbleTimer_.setSingleShot(true);
    connect(&rumbleTimer_, &QTimer::timeout, this, [this] {
        rumbling_ = false;
        write(rumbleReport(false));
    });
    pollTimer_.setInterval(5);
}

WiiMoteDevice::~WiiMoteDevice() {
    if (transport_)
        transport_->close();
}

void WiiMoteDevice::setLeds(quint8 ledMask) {
    leds_ = ledMask;
    if (state_ == State::Connected)
        write(ledsReport(leds_, rumbling_));
}

void WiiMoteDevice::write(const QByteArray& report) {
    if (state_ == State::Connected && transport_->write(report) < 0)
        lost();
}

bool WiiMoteDevice::connectTo(const QString& path) {
    if (state_ == State::Connected)
        disconnectDevice();
    if (!transport_->open(path)) {
        emit statusChanged(transport_->lastError());
        return false;
    }
    state_ = State::Connected;
    calibrated_ = false;
    buttons_ = 0;
    setup();
    if (state_ != State::Connected)
        return false;
    if (pollTimer_.interval() > 0)
        pollTimer_.start();
    emit statusChanged(QStringLiteral("connected (%1)").arg(path));
    emit connected();
    publishButtons(true);
    return true;
}

bool WiiMoteDevice::connectFirst() {
    for (quint16 product : kProductIds) {
        const QList<HidDeviceInfo> found = transport_->enumerate(kVendorId, product);
        for (const HidDeviceInfo& d : found)
            if (connectTo(d.path))
                return true;
    }
    return false;
}

void WiiMoteDevice::disconnectDevice() {
    if (state_ != State::Connected)
        return;
    rumbleTimer_.stop();
    if (rumbling_) {
        rumbling_ = false;
        write(rumbleReport(false));
    }
    lost();
}

void WiiMoteDevice::setHotPlug(bool enabled, int intervalMs) {
    if (enabled)
        hotPlugTimer_.start(std::max(100, intervalMs));
    else
        hotPlugTimer_.stop();
}

void WiiMoteDevice::setPollInterval(int ms) {
    pollTimer_.setInterval(std::max(0, ms));
    if (ms <= 0)
        pollTimer_.stop();
    else if (state_ == State::Connected)
        pollTimer_.start();
}

void WiiMoteDevice::setup() {
    write(ledsReport(leds_, rumbling_));
    write(reportingModeReport(kModeButtonsAccel, true, rumbling_));
    write(readMemoryReport(0x00, kCalibrationAddress, 8, rumbling_));
}

void WiiMoteDevice::rumble(int milliseconds) {
    if (state_ != State::Connected || milliseconds <= 0)
        return;
    rumbling_ = true;
    write(rumbleReport(true));
    rumbleTimer_.start(std::min(milliseconds, 5000));
}

void WiiMoteDevice::lost() {
    if (state_ == State::Disconnected)
        return;
    state_ = State::Disconnected;
    pollTimer_.stop();
    rumbleTimer_.stop();
    rumbling_ = false;
    transport_->close();
    buttons_ = 0;
    emit buttonsChanged(0);
    publishButtons(false); // tools see the buttons released and the cursor invalid
    emit statusChanged(QStringLiteral("disconnected"));
    emit disconnected();
}

void WiiMoteDevice::publishButtons(bool valid) {
    CursorState s;
    s.name = cursorName_;
    s.buttons = buttons_;
    s.valid = valid;
    s.timestampUs = CursorHub::nowUs();
    s.fields = CursorState::Buttons;
    emit cursorChanged(s);
}

void WiiMoteDevice::poll() {
    QByteArray report;
    for (int i = 0; i < 64 && state_ == State::Connected; ++i) {
        const int n = transport_->read(report, 0);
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
    if (report.isEmpty() || state_ != State::Connected)
        return;
    const quint8 id = quint8(report[0]);
    if (id == 0x20) {
        if (const auto st = wiimote::status(report))
            battery_ = st->battery;
        // An unrequested status report resets the reporting mode: set it again.
        write(reportingModeReport(kModeButtonsAccel, true, rumbling_));
    } else if (id == 0x21) {
        const auto reply = memoryReply(report);
        if (reply && reply->error == 0 && reply->address == kCalibrationAddress) {
            if (const auto cal = AccelCalibration::fromEeprom(reply->data)) {
                calibration_ = *cal;
                calibrated_ = true;
            }
        }
    }
    if (const auto raw = rawAcceleration(report)) {
        accelG_ = calibration_.toG(*raw);
        emit accelerationChanged(accelG_);
    }
    if (const auto b = wiimote::buttons(report); b && *b != buttons_) {
        buttons_ = *b;
        emit buttonsChanged(buttons_);
        publishButtons(true);
    }
}

} // namespace input
