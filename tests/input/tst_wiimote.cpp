// tst_wiimote: WiiMoteDevice over a scripted HID transport — setup output reports byte for byte
// (LEDs, reporting mode, calibration read), buttons, calibrated g, re-setup after an unrequested
// status report, rumble bit, disconnect mid-stroke (released actions, invalid cursor), hot-plug.
#include <input/CursorHub.h>
#include <input/WiiMoteDevice.h>

#include <QSignalSpy>
#include <QtTest>

using namespace input;

namespace {

QByteArray bytes(std::initializer_list<int> values) {
    QByteArray b;
    for (int v : values)
        b.append(char(v));
    return b;
}

/// 0x21 reply carrying the 8 calibration bytes at 0x0016: zero (500, 504, 508), one (600, 608,
/// 616).
QByteArray calibrationReply() {
    // zero: 500 = 125<<2 | 0; 504 = 126<<2 | 0; 508 = 127<<2 | 0; LSB byte 0
    // one: 600 = 150<<2 | 0; 608 = 152<<2 | 0; 616 = 154<<2 | 0
    QByteArray r = bytes(
        {0x21, 0x00, 0x00, (8 - 1) << 4, 0x00, 0x16, 125, 126, 127, 0x00, 150, 152, 154, 0x00});
    r.resize(22, '\0');
    return r;
}

/// Report 0x31 with buttons and a 10-bit acceleration (the LSBs packed into the button bytes).
QByteArray accelReport(quint16 buttonBits, int x, int y, int z) {
    const int b0 = (buttonBits & 0x1F) | ((x & 0x3) << 5);
    const int b1 = ((buttonBits >> 8) & 0x9F) | (((y >> 1) & 1) << 5) | (((z >> 1) & 1) << 6);
    return bytes({0x31, b0, b1, x >> 2, y >> 2, z >> 2});
}

struct Rig {
    ScriptedHidTransport* hid;
    std::unique_ptr<WiiMoteDevice> wiimote;
    Rig(const QString& hand) {
        auto t = std::make_unique<ScriptedHidTransport>();
        hid = t.get();
        hid->devices.append({"/dev/hidraw-test0", 0x057e, 0x0306, "Nintendo RVL-CNT-01", ""});
        wiimote = std::make_unique<WiiMoteDevice>(std::move(t), hand);
        wiimote->setPollInterval(0); // the test polls
    }
};

} // namespace

class TestWiiMote : public QObject {
    Q_OBJECT
private slots:
    void setupReportsByteForByte() {
        Rig rig("right hand");
        QVERIFY(rig.wiimote->connectFirst());
        QCOMPARE(rig.hid->openedPath, QStringLiteral("/dev/hidraw-test0"));
        QCOMPARE(rig.wiimote->state(), WiiMoteDevice::State::Connected);
        QCOMPARE(rig.hid->outputReports.size(), 3);
        QCOMPARE(rig.hid->outputReports[0], bytes({0x11, 0x20}));       // LED 2: right hand
        QCOMPARE(rig.hid->outputReports[1], bytes({0x12, 0x04, 0x31})); // continuous, buttons+accel
        QCOMPARE(rig.hid->outputReports[2],
                 bytes({0x17, 0x00, 0x00, 0x00, 0x16, 0x00, 0x08})); // EEPROM 0x16, 8 bytes
        Rig left("left hand");
        QVERIFY(left.wiimote->connectFirst());
        QCOMPARE(left.hid->outputReports[0], bytes({0x11, 0x10})); // LED 1: left hand
        left.wiimote->setLeds(0x10 | 0x80);
        QCOMPARE(left.hid->outputReports.last(), bytes({0x11, 0x90}));
    }

    void buttonsAndCalibratedG() {
        Rig rig("right hand");
        QVERIFY(rig.wiimote->connectFirst());
        rig.hid->queue(calibrationReply());
        rig.hid->queue(accelReport(0, 500, 504, 508)); // raw at zero
        rig.wiimote->poll();
        QVERIFY(rig.wiimote->hasCalibration());
        QCOMPARE(rig.wiimote->calibration().zero, Eigen::Vector3i(500, 504, 508));
        QCOMPARE(rig.wiimote->calibration().one, Eigen::Vector3i(600, 608, 616));
        QVERIFY(rig.wiimote->acceleration().isZero(1e-12));
        rig.hid->queue(accelReport(wiimote::A | wiimote::Plus, 600, 608, 616)); // raw at one
        rig.wiimote->poll();
        QVERIFY(rig.wiimote->acceleration().isApprox(Eigen::Vector3d(1, 1, 1), 1e-12));
        QCOMPARE(rig.wiimote->buttons(), quint32(wiimote::A | wiimote::Plus));
        rig.hid->queue(accelReport(wiimote::B, 550, 504, 454)); // LSB bits in the button bytes
        rig.wiimote->poll();
        QCOMPARE(rig.wiimote->buttons(), quint32(wiimote::B)); // accel LSBs are not buttons
        QVERIFY(rig.wiimote->acceleration().isApprox(Eigen::Vector3d(0.5, 0.0, -0.5), 1e-12));
        // Decoding of the 10-bit value with LSBs.
        const auto raw = wiimote::rawAcceleration(accelReport(0, 513, 514, 518));
        QVERIFY(raw);
        QCOMPARE(*raw, Eigen::Vector3i(513, 514, 518));
        // Home / Minus / Two / One bits.
        QCOMPARE(*wiimote::buttons(bytes({0x30, 0x00, 0x80})), quint32(wiimote::Home));
        QCOMPARE(*wiimote::buttons(bytes({0x30, 0x0F, 0x13})), quint32(0x130F));
        QVERIFY(!wiimote::buttons(bytes({0x30, 0x00})));
        QVERIFY(!wiimote::buttons(bytes({0x99, 0x00, 0x00})));
    }

    void calibrationFromEepromLsbs() {
        // --XXYYZZ: X LSBs 0b11, Y 0b10, Z 0b01.
        const auto c = wiimote::AccelCalibration::fromEeprom(
            bytes({128, 128, 128, 0x39, 153, 153, 153, 0x00}));
        QVERIFY(c);
        QCOMPARE(c->zero, Eigen::Vector3i(515, 514, 513));
        QCOMPARE(c->one, Eigen::Vector3i(612, 612, 612));
        QVERIFY(!wiimote::AccelCalibration::fromEeprom(QByteArray(8, '\0'))); // blank
        QVERIFY(!wiimote::AccelCalibration::fromEeprom(QByteArray(4, '\0')));
    }

    void statusReportResetsMode() {
        Rig rig("right hand");
        QVERIFY(rig.wiimote->connectFirst());
        rig.hid->outputReports.clear();
        rig.hid->queue(bytes({0x20, 0x00, 0x00, 0x02, 0x00, 0x00, 0xC0}));
        rig.wiimote->poll();
        QCOMPARE(rig.hid->outputReports, QList<QByteArray>{bytes({0x12, 0x04, 0x31})});
        QCOMPARE(rig.wiimote->batteryLevel(), 0xC0);
    }

    void rumbleBit() {
        Rig rig("right hand");
        QVERIFY(rig.wiimote->connectFirst());
        rig.hid->outputReports.clear();
        rig.wiimote->rumble(30);
        QVERIFY(rig.wiimote->isRumbling());
        QCOMPARE(rig.hid->outputReports.last(), bytes({0x10, 0x01}));
        // While rumbling every output report carries bit 0.
        rig.hid->queue(bytes({0x20, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80}));
        rig.wiimote->poll();
        QCOMPARE(rig.hid->outputReports.last(), bytes({0x12, 0x05, 0x31}));
        rig.wiimote->setLeds(0x20);
        QCOMPARE(rig.hid->outputReports.last(), bytes({0x11, 0x21}));
        QTRY_VERIFY_WITH_TIMEOUT(!rig.wiimote->isRumbling(), 2000);
        QCOMPARE(rig.hid->outputReports.last(), bytes({0x10, 0x00}));
        QCOMPARE(wiimote::readMemoryReport(0x04, 0xA40020, 0x0102, true),
                 bytes({0x17, 0x05, 0xA4, 0x00, 0x20, 0x01, 0x02}));
        QCOMPARE(wiimote::statusRequestReport(false), bytes({0x15, 0x00}));
    }

    void disconnectMidStrokeEndsTheGesture() {
        Rig rig("right hand");
        CursorHub hub;
        auto* tracker = new ManualCursorSource("right hand"); // stands in for the OptiTrack body
        tracker->setFields(CursorState::Pose);                // which brings only the pose
        hub.addSource(tracker);
        WiiMoteDevice* device = rig.wiimote.release();
        hub.addSource(device);
        hub.mapButton("right hand", wiimote::A, "draw");
        hub.mapButton("right hand", wiimote::B, "grasp");
        connect(&hub, &CursorHub::actionPressed, device,
                [device](const QString&, const QString& action) {
                    if (action == QLatin1String("grasp"))
                        device->rumble(100); // how the app wires rumble on grasp
                });
        QSignalSpy pressed(&hub, &CursorHub::actionPressed);
        QSignalSpy released(&hub, &CursorHub::actionReleased);
        QSignalSpy disconnected(device, &WiiMoteDevice::disconnected);

        QVERIFY(device->connectFirst());
        tracker->setPose(Eigen::Vector3d(0, 0, 1000));
        rig.hid->queue(accelReport(wiimote::A | wiimote::B, 512, 512, 512));
        device->poll();
        QCOMPARE(pressed.count(), 2);
        QVERIFY(hub.state("right hand")->valid);
        QCOMPARE(rig.hid->outputReports.last(), bytes({0x10, 0x01})); // rumble on grasp
        rig.hid->disconnectWhenDrained = true;
        device->poll(); // read error mid-stroke
        QCOMPARE(device->state(), WiiMoteDevice::State::Disconnected);
        QCOMPARE(disconnected.count(), 1);
        QCOMPARE(released.count(), 2);
        QVERIFY(!hub.state("right hand")->valid);
        QCOMPARE(hub.state("right hand")->buttons, 0u);
        QVERIFY(!device->isRumbling());
        // Poses alone do not revive the hand while its WiiMote is gone.
        tracker->setPose(Eigen::Vector3d(1, 0, 1000));
        QVERIFY(!hub.state("right hand")->valid);
        QCOMPARE(pressed.count(), 2);

        // Hot-plug: the device comes back, gets found by the periodic enumerate and set up again.
        rig.hid->disconnectWhenDrained = false;
        rig.hid->outputReports.clear();
        rig.hid->devices.append(
            {"/dev/hidraw-test1", 0x057e, 0x0330, "Nintendo RVL-CNT-01-TR", ""});
        device->setHotPlug(true, 100);
        QTRY_COMPARE_WITH_TIMEOUT(device->state(), WiiMoteDevice::State::Connected, 3000);
        QCOMPARE(rig.hid->openedPath, QStringLiteral("/dev/hidraw-test1"));
        QCOMPARE(rig.hid->outputReports.at(1), bytes({0x12, 0x04, 0x31}));
        QVERIFY(hub.state("right hand")->valid);
    }
};

QTEST_GUILESS_MAIN(TestWiiMote)
#include "tst_wiimote.moc"
