// tst_spacemouse: SpaceMouse report decoding (translation id 1, rotation id 2, buttons id 3, the
// 12-byte six-axis variant) and velocity integration into a pose, over a scripted HID transport.
#include <input/CursorHub.h>
#include <input/SpaceMouse.h>

#include <QSignalSpy>
#include <QtTest>

using namespace input;

namespace {
QByteArray axes(quint8 id, qint16 a, qint16 b, qint16 c) {
    QByteArray r(1, char(id));
    for (qint16 v : {a, b, c}) {
        r.append(char(v & 0xFF));
        r.append(char((v >> 8) & 0xFF));
    }
    return r;
}
} // namespace

class TestSpaceMouse : public QObject {
    Q_OBJECT
private slots:
    void knownModels() {
        QVERIFY(SpaceMouseDevice::isSpaceMouse(0x046d, 0xc626));
        QVERIFY(SpaceMouseDevice::isSpaceMouse(0x046d, 0xc62b));
        QVERIFY(SpaceMouseDevice::isSpaceMouse(0x256f, 0xc635));
        QVERIFY(SpaceMouseDevice::isSpaceMouse(0x256f, 0xc652));
        QVERIFY(!SpaceMouseDevice::isSpaceMouse(0x057e, 0x0306));
    }

    void decodesReports() {
        SpaceMouseDevice mouse(std::make_unique<ScriptedHidTransport>());
        QVERIFY(mouse.handleReport(axes(1, 100, -200, 300)));
        // HID: x right, y toward the user, z down -> scene: x right, y away, z up.
        QCOMPARE(mouse.translationCounts(), Eigen::Vector3d(100, 200, -300));
        QVERIFY(mouse.handleReport(axes(2, -350, 0, 350)));
        QCOMPARE(mouse.rotationCounts(), Eigen::Vector3d(-350, 0, -350));
        QVERIFY(mouse.handleReport(QByteArray("\x03\x02\x00", 3)));
        QCOMPARE(mouse.buttons(), 2u);
        QByteArray six = axes(1, 1, 2, 3) + axes(1, 4, 5, 6).mid(1); // 12-byte variant
        QVERIFY(mouse.handleReport(six));
        QCOMPARE(mouse.translationCounts(), Eigen::Vector3d(1, -2, -3));
        QCOMPARE(mouse.rotationCounts(), Eigen::Vector3d(4, -5, -6));
        QVERIFY(!mouse.handleReport(QByteArray("\x01\x00", 2))); // short
        QVERIFY(!mouse.handleReport(QByteArray("\x17\x00\x00\x00\x00\x00\x00", 7)));
        QVERIFY(!mouse.handleReport(QByteArray()));
        mouse.setDeadzone(10);
        mouse.handleReport(axes(1, 5, -9, 11));
        QCOMPARE(mouse.translationCounts(), Eigen::Vector3d(0, 0, -11));
    }

    void integratesVelocity() {
        auto transport = std::make_unique<ScriptedHidTransport>();
        ScriptedHidTransport* hid = transport.get();
        hid->devices.append({"/dev/hidraw-sm", 0x256f, 0xc635, "SpaceMouse Compact", ""});
        auto* mouse = new SpaceMouseDevice(std::move(transport), "spacemouse");
        CursorHub hub;
        hub.addSource(mouse);
        QVERIFY(mouse->connectFirst());
        mouse->setSensitivity(1.0, 0.01); // 1 mm/s and 0.01 rad/s per count
        mouse->setPose(Eigen::Vector3d(0, 0, 100), Eigen::Quaterniond::Identity());
        mouse->handleReport(axes(1, 50, 0, 0));
        mouse->handleReport(axes(2, 0, 0, -100)); // scene +z, 1 rad/s
        mouse->integrate(0.1);
        QVERIFY(mouse->position().isApprox(Eigen::Vector3d(5, 0, 100), 1e-12));
        const Eigen::AngleAxisd turned(mouse->orientation());
        QVERIFY(std::abs(turned.angle() - 0.1) < 1e-12);
        QVERIFY(turned.axis().isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
        auto s = hub.state("spacemouse");
        QVERIFY(s && s->valid);
        QVERIFY(s->position.isApprox(Eigen::Vector3d(5, 0, 100), 1e-12));
        mouse->integrate(10.0); // a stall is clamped to 0.1 s
        QVERIFY(mouse->position().isApprox(Eigen::Vector3d(10, 0, 100), 1e-12));
        // Unplugged: invalid cursor, velocities zeroed.
        hid->unplug();
        mouse->poll();
        QVERIFY(!mouse->isConnected());
        QVERIFY(!hub.state("spacemouse")->valid);
        QVERIFY(mouse->translationCounts().isZero());
    }
};

QTEST_GUILESS_MAIN(TestSpaceMouse)
#include "tst_spacemouse.moc"
