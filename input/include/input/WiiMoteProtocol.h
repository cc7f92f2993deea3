// WiiMoteProtocol: pure encode/decode functions for the Nintendo WiiMote's HID reports (byte 0 is
// the report id; bit 0 of the first data byte of every output report is the rumble motor).
// Output: 0x11 LEDs, 0x12 reporting mode, 0x15 status request, 0x17 memory read, 0x10 rumble.
// Input: 0x20 status, 0x21 memory read reply, 0x22 acknowledge, 0x30..0x3f data reports.
#pragma once

#include <Eigen/Core>
#include <QByteArray>
#include <QtGlobal>

#include <optional>

namespace input::wiimote {

constexpr quint16 kVendorId = 0x057e;
constexpr quint16 kProductIds[] = {0x0306, 0x0330};

/// Button bits as the cursor sees them: (byte 1 << 8 | byte 0) of the core buttons, accel LSBs
/// masked.
enum Button : quint32 {
    Left = 0x0001,
    Right = 0x0002,
    Down = 0x0004,
    Up = 0x0008,
    Plus = 0x0010,
    Two = 0x0100,
    One = 0x0200,
    B = 0x0400,
    A = 0x0800,
    Minus = 0x1000,
    Home = 0x8000,
};
constexpr quint32 kButtonMask = 0x9F1F;

enum LedMask : quint8 { Led1 = 0x10, Led2 = 0x20, Led3 = 0x40, Led4 = 0x80 };

QByteArray ledsReport(quint8 ledMask, bool rumble);
QByteArray reportingModeReport(quint8 mode, bool continuous, bool rumble); ///< 12 TT MM
QByteArray statusRequestReport(bool rumble);
QByteArray readMemoryReport(quint8 space, quint32 address, quint16 length,
                            bool rumble); ///< 17 SS A2 A1 A0 L1 L0
QByteArray rumbleReport(bool rumble);     ///< 10 RR

/// Core buttons of any report that carries them (0x20, 0x21, 0x22, 0x30..0x37, 0x3e/0x3f).
std::optional<quint32> buttons(const QByteArray& report);
/// 10-bit raw accelerometer of reports 0x31, 0x33, 0x35, 0x37.
std::optional<Eigen::Vector3i> rawAcceleration(const QByteArray& report);

struct AccelCalibration {
    Eigen::Vector3i zero{512, 512, 512};
    Eigen::Vector3i one{612, 612, 612}; ///< raw at +1 g on each axis
    Eigen::Vector3d toG(const Eigen::Vector3i& raw) const;
    /// From the 8 bytes at EEPROM 0x0016: zero x,y,z high bits, their LSBs (--XXYYZZ), then +1 g.
    static std::optional<AccelCalibration> fromEeprom(const QByteArray& eightBytes);
};

struct MemoryReply {
    quint32 buttons = 0;
    int size = 0;        ///< bytes of data valid
    int error = 0;       ///< 0 ok, 7 write-only, 8 nonexistent
    quint16 address = 0; ///< low 16 bits of the address
    QByteArray data;
};
std::optional<MemoryReply> memoryReply(const QByteArray& report); ///< report 0x21

struct Status {
    quint32 buttons = 0;
    quint8 flags = 0; ///< 0x01 battery low, 0x02 extension, 0x04 speaker, 0x08 IR, 0x10.. LEDs
    quint8 battery = 0;
};
std::optional<Status> status(const QByteArray& report); ///< report 0x20

} // namespace input::wiimote
