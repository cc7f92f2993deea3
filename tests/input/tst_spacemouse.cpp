// tst_spacemouse: SpaceMouse report decoding (translation id 1, rotation id 2, buttons id 3, the
// 12-byte six-axis variant) and velocity integration into a pose, over a scripted HID transport;
// spacenavd first when the daemon runs, hidraw otherwise (scripted), and the real libspnav client
// against a stand-in daemon on a UNIX socket ($SPNAV_SOCKET) speaking spacenavd's protocol 0.
#include <input/CursorHub.h>
#include <input/SpaceMouse.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <thread>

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
/// A stand-in spacenavd on a UNIX socket: answers libspnav's protocol handshake with "protocol 0",
/// then sends the given 8-int events and, when `hangUp`, closes.
class FakeSpacenavd {
public:
    FakeSpacenavd(const QString& path, std::vector<std::array<qint32, 8>> events)
        : events_(std::move(events)) {
        listener_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
        sockaddr_un a{};
        a.sun_family = AF_UNIX;
        const QByteArray p = path.toLocal8Bit();
        std::memcpy(a.sun_path, p.constData(), size_t(std::min<qsizetype>(p.size(), 100)));
        ok_ = ::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
              ::listen(listener_, 1) == 0;
        if (ok_)
            thread_ = std::thread([this] { serve(); });
    }
    ~FakeSpacenavd() {
        hangUp = true;
        ::shutdown(listener_, SHUT_RDWR);
        if (thread_.joinable())
            thread_.join();
        ::close(listener_);
    }
    bool ok() const { return ok_; }
    std::atomic<bool> handshaken{false}, sent{false}, hangUp{false};

private:
    void serve() {
        const int c = ::accept(listener_, nullptr, nullptr);
        if (c < 0)
            return;
        qint32 hello = 0;
        if (::read(c, &hello, 4) == 4 && (hello & 0xffffff00) == 0x7faa5500) {
            const qint32 answer = 0x7faa5500; // protocol 0
            if (::write(c, &answer, 4) == 4)
                handshaken = true;
        }
        for (const auto& e : events_)
            if (::write(c, e.data(), sizeof e) != sizeof e)
                break;
        sent = true;
        while (!hangUp)
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ::close(c);
    }
    std::vector<std::array<qint32, 8>> events_;
    int listener_ = -1;
    bool ok_ = false;
    std::thread thread_;
};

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

    void spacenavdFirstWhenTheDaemonRuns() {
        auto* mouse = new SpaceMouseDevice(std::make_unique<ScriptedHidTransport>());
        auto daemon = std::make_unique<ScriptedSpaceNavConnection>();
        ScriptedSpaceNavConnection* nav = daemon.get();
        mouse->setSpaceNavConnection(std::move(daemon));
        CursorHub hub;
        hub.addSource(mouse);
        QVERIFY(mouse->connectAuto());
        QCOMPARE(mouse->backend(), SpaceMouseDevice::Backend::Spacenavd);
        QCOMPARE(SpaceMouseDevice::toString(mouse->backend()), QStringLiteral("spacenavd"));
        // spacenavd: x right, y up, z away -> scene x right, y away, z up.
        nav->events.push_back(SpaceNavEvent::motion({10, 20, 30}, {1, 2, 3}));
        nav->events.push_back(SpaceNavEvent::buttonEvent(1, true));
        nav->events.push_back(SpaceNavEvent::buttonEvent(4, true));
        nav->events.push_back(SpaceNavEvent::buttonEvent(4, false));
        nav->events.push_back(SpaceNavEvent::buttonEvent(99, true)); // beyond the mask: ignored
        mouse->poll();
        QVERIFY(nav->events.empty());
        QCOMPARE(mouse->translationCounts(), Eigen::Vector3d(10, 30, 20));
        QCOMPARE(mouse->rotationCounts(), Eigen::Vector3d(1, 3, 2));
        QCOMPARE(mouse->buttons(), 2u);
        QCOMPARE(hub.state("spacemouse")->buttons, 2u);
        // Pushing the cap away (spacenavd +z) moves the cursor away from the user (scene +y).
        mouse->setSensitivity(1.0, 0.0);
        mouse->setPose(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
        mouse->handleSpaceNavEvent(SpaceNavEvent::motion({0, 0, 100}, {0, 0, 0}));
        mouse->integrate(0.05);
        QVERIFY(mouse->position().isApprox(Eigen::Vector3d(0, 5, 0), 1e-12));
        mouse->setDeadzone(15);
        mouse->handleSpaceNavEvent(SpaceNavEvent::motion({10, -20, 14}, {0, 16, 0}));
        QCOMPARE(mouse->translationCounts(), Eigen::Vector3d(0, 0, -20));
        QCOMPARE(mouse->rotationCounts(), Eigen::Vector3d(0, 0, 16));
        // The daemon goes away: disconnected, the cursor invalid.
        nav->goneWhenDrained = true;
        mouse->poll();
        QVERIFY(!mouse->isConnected());
        QCOMPARE(mouse->backend(), SpaceMouseDevice::Backend::None);
        QVERIFY(!hub.state("spacemouse")->valid);
    }

    void hidrawWhenNoDaemon() {
        auto transport = std::make_unique<ScriptedHidTransport>();
        ScriptedHidTransport* hid = transport.get();
        auto* mouse = new SpaceMouseDevice(std::move(transport));
        auto daemon = std::make_unique<ScriptedSpaceNavConnection>();
        daemon->daemonRunning = false;
        mouse->setSpaceNavConnection(std::move(daemon));
        CursorHub hub;
        hub.addSource(mouse);
        QSignalSpy status(mouse, &CursorSource::statusChanged);
        QVERIFY(!mouse->connectAuto()); // neither the daemon nor a device
        QVERIFY(!mouse->isConnected());
        QVERIFY2(status.last().at(0).toString().contains("spacenavd is not running"),
                 qPrintable(status.last().at(0).toString()));
        hid->devices.append({"/dev/hidraw-sm", 0x046d, 0xc626, "SpaceNavigator", ""});
        QVERIFY(mouse->connectAuto());
        QCOMPARE(mouse->backend(), SpaceMouseDevice::Backend::Hidraw);
        QCOMPARE(hid->openedPath, QStringLiteral("/dev/hidraw-sm"));
        hid->queue(axes(1, 0, -100, 0)); // HID y toward the user: -100 is away
        mouse->poll();
        QCOMPARE(mouse->translationCounts(), Eigen::Vector3d(0, 100, 0));
        mouse->disconnectDevice();
        QVERIFY(!hub.state("spacemouse")->valid);
    }

    // The real libspnav client (when built with it) against a stand-in daemon.
    void libspnavAgainstAStandInDaemon() {
        auto probe = makeSpacenavdConnection();
        QTemporaryDir dir;
        const QString path = dir.filePath("spnav.sock");
        qputenv("SPNAV_SOCKET", path.toLocal8Bit());
        if (probe->lastError().contains("built without libspnav")) {
            QVERIFY(!probe->open());
            QSKIP("built without libspnav: only hidraw");
        }
        QVERIFY(!probe->open()); // no daemon yet
        QVERIFY2(probe->lastError().contains("spacenavd is not running"),
                 qPrintable(probe->lastError()));
        // Protocol 0 events: motion {0, x, y, z, rx, ry, rz, period}, press {1, button},
        // release {2, button}.
        FakeSpacenavd daemon(path, {{0, 10, 20, 30, 1, 2, 3, 16},
                                    {1, 2, 0, 0, 0, 0, 0, 0},
                                    {1, 0, 0, 0, 0, 0, 0, 0},
                                    {2, 0, 0, 0, 0, 0, 0, 0}});
        QVERIFY(daemon.ok());
        auto* mouse = new SpaceMouseDevice(std::make_unique<ScriptedHidTransport>());
        CursorHub hub;
        hub.addSource(mouse);
        QVERIFY(mouse->connectAuto());
        QCOMPARE(mouse->backend(), SpaceMouseDevice::Backend::Spacenavd);
        QTRY_VERIFY(daemon.sent.load());
        QTRY_COMPARE(mouse->translationCounts(), Eigen::Vector3d(10, 30, 20));
        QCOMPARE(mouse->rotationCounts(), Eigen::Vector3d(1, 3, 2));
        QTRY_COMPARE(mouse->buttons(), 4u); // button 2 held, 0 pressed and released
        QVERIFY(daemon.handshaken.load());
        daemon.hangUp = true; // the daemon stops: the cursor is lost
        QTRY_VERIFY(!mouse->isConnected());
        QVERIFY(!hub.state("spacemouse")->valid);
        qunsetenv("SPNAV_SOCKET");
    }
};

QTEST_GUILESS_MAIN(TestSpaceMouse)
#include "tst_spacemouse.moc"
