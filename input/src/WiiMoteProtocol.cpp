// WiiMoteProtocol: byte layouts of the WiiMote's output and input reports.
#include "input/WiiMoteProtocol.h"

namespace input::wiimote {

namespace {
char rumbleBit(bool rumble) {
    return rumble ? 0x01 : 0x00;
}
quint8 byteAt(const QByteArray& r, int i) {
    return quint8(r[i]);
}
} // namespace

QByteArray ledsReport(quint8 ledMask, bool rumble) {
    return QByteArray{"\x11", 1} + char((ledMask & 0xF0) | rumbleBit(rumble));
}

QByteArray reportingModeReport(quint8 mode, bool continuous, bool rumble) {
    QByteArray r(3, '\0');
    r[0] = 0x12;
    r[1] = char((continuous ? 0x04 : 0x00) | rumbleBit(rumble));
    r[2] = char(mode);
    return r;
}

QByteArray statusRequestReport(bool rumble) {
    return QByteArray{"\x15", 1} + rumbleBit(rumble);
}

QByteArray readMemoryReport(quint8 space, quint32 address, quint16 length, bool rumble) {
    QByteArray r(7, '\0');
    r[0] = 0x17;
    r[1] = char((space & 0xFE) | rumbleBit(rumble));
    r[2] = char((address >> 16) & 0xFF);
    r[3] = char((address >> 8) & 0xFF);
    r[4] = char(address & 0xFF);
    r[5] = char((length >> 8) & 0xFF);
    r[6] = char(length & 0xFF);
    return r;
}

QByteArray rumbleReport(bool rumble) {
    return QByteArray{"\x10", 1} + rumbleBit(rumble);
}

std::optional<quint32> buttons(const QByteArray& report) {
    if (report.size() < 3)
        return std::nullopt;
    const quint8 id = byteAt(report, 0);
    const bool carries =
        (id >= 0x20 && id <= 0x22) || (id >= 0x30 && id <= 0x37) || id == 0x3e || id == 0x3f;
    if (!carries)
        return std::nullopt;
    return (quint32(byteAt(report, 2)) << 8 | byteAt(report, 1)) & kButtonMask;
}

std::optional<Eigen::Vector3i> rawAcceleration(const QByteArray& report) {
    if (report.size() < 6)
        return std::nullopt;
    const quint8 id = byteAt(report, 0);
    if (id != 0x31 && id != 0x33 && id != 0x35 && id != 0x37)
        return std::nullopt;
    const quint8 b0 = byteAt(report, 1), b1 = byteAt(report, 2);
    return Eigen::Vector3i(byteAt(report, 3) << 2 | ((b0 >> 5) & 0x3),
                           byteAt(report, 4) << 2 | ((b1 >> 4) & 0x2),
                           byteAt(report, 5) << 2 | ((b1 >> 5) & 0x2));
}

Eigen::Vector3d AccelCalibration::toG(const Eigen::Vector3i& raw) const {
    Eigen::Vector3d g;
    for (int i = 0; i < 3; ++i) {
        const int span = one[i] - zero[i];
        g[i] = span == 0 ? 0.0 : double(raw[i] - zero[i]) / double(span);
    }
    return g;
}

std::optional<AccelCalibration> AccelCalibration::fromEeprom(const QByteArray& b) {
    if (b.size() < 8)
        return std::nullopt;
    AccelCalibration c;
    const quint8 zeroLsb = byteAt(b, 3), oneLsb = byteAt(b, 7);
    for (int i = 0; i < 3; ++i) {
        const int shift = 4 - 2 * i; // --XXYYZZ
        c.zero[i] = byteAt(b, i) << 2 | ((zeroLsb >> shift) & 0x3);
        c.one[i] = byteAt(b, 4 + i) << 2 | ((oneLsb >> shift) & 0x3);
        if (c.one[i] <= c.zero[i])
            return std::nullopt; // not a calibration (blank or corrupt EEPROM)
    }
    return c;
}

std::optional<MemoryReply> memoryReply(const QByteArray& report) {
    if (report.size() < 22 || byteAt(report, 0) != 0x21)
        return std::nullopt;
    MemoryReply m;
    m.buttons = *buttons(report);
    m.size = (byteAt(report, 3) >> 4) + 1;
    m.error = byteAt(report, 3) & 0x0F;
    m.address = quint16(byteAt(report, 4) << 8 | byteAt(report, 5));
    m.data = report.mid(6, m.size);
    return m;
}

std::optional<Status> status(const QByteArray& report) {
    if (report.size() < 7 || byteAt(report, 0) != 0x20)
        return std::nullopt;
    Status s;
    s.buttons = *buttons(report);
    s.flags = byteAt(report, 3);
    s.battery = byteAt(report, 6);
    return s;
}

} // namespace input::wiimote
