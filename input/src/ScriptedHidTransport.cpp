// ScriptedHidTransport: deterministic HID transport for tests (no /dev/hidraw needed).
#include "input/HidTransport.h"

namespace input {

HidTransport::~HidTransport() = default;

QList<HidDeviceInfo> ScriptedHidTransport::enumerate(quint16 vendorId, quint16 productId) {
    QList<HidDeviceInfo> found;
    for (const HidDeviceInfo& d : devices)
        if ((vendorId == 0 || d.vendorId == vendorId) &&
            (productId == 0 || d.productId == productId))
            found.append(d);
    return found;
}

bool ScriptedHidTransport::open(const QString& path) {
    if (failOpen) {
        error_ = QStringLiteral("open failed (scripted)");
        return false;
    }
    open_ = true;
    unplugged_ = false;
    openedPath = path;
    return true;
}

int ScriptedHidTransport::write(const QByteArray& report) {
    if (!open_ || unplugged_) {
        error_ = QStringLiteral("device not open");
        return -1;
    }
    outputReports.append(report);
    return int(report.size());
}

int ScriptedHidTransport::read(QByteArray& report, int) {
    if (!open_ || unplugged_) {
        error_ = QStringLiteral("device disconnected");
        return -1;
    }
    if (inputReports.empty()) {
        if (disconnectWhenDrained) {
            unplug();
            return -1;
        }
        return 0;
    }
    report = inputReports.front();
    inputReports.pop_front();
    return int(report.size());
}

void ScriptedHidTransport::unplug() {
    unplugged_ = true;
    error_ = QStringLiteral("device disconnected");
    devices.clear();
}

} // namespace input
