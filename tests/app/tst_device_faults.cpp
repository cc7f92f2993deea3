// Devices under fault, on a real editor window: a NatNet stream that stops (the Devices panel says
// "no data", the hands are lost and a stroke ends), a flood of frames at 10x Motive's usual rate
// from another thread (the event loop stays responsive, the panel shows the rate), garbage UDP
// datagrams on the client's port (counted as dropped and shown), and a WiiMote unplugged in the
// middle of a stroke (the stroke ends cleanly, the panel says it is gone).
#include "NatNetTestSetup.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/DevicesDock.h"
#include "input/CursorHub.h"
#include "input/CursorSource.h"
#include "input/HidTransport.h"
#include "input/NatNetClient.h"
#include "input/NatNetCodec.h"
#include "input/NatNetSimulator.h"
#include "input/WiiMoteDevice.h"
#include "input/WiiMoteProtocol.h"
#include "model/Document.h"
#include "src/DeviceServices.h"
#include "src/Docks.h"
#include "tools/CursorToolDriver.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QRandomGenerator>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

using namespace std::chrono_literals;

namespace {

const QString kHand = QStringLiteral("right hand");

/// Sends datagrams from 127.0.0.1 to a local port on its own thread, at a fixed rate.
class UdpSender {
public:
    UdpSender() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {}
    ~UdpSender() {
        stop();
        if (fd_ >= 0)
            ::close(fd_);
    }
    bool ok() const { return fd_ >= 0; }
    bool send(quint16 port, const QByteArray& bytes) const {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(port);
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return ::sendto(fd_, bytes.constData(), size_t(bytes.size()), 0,
                        reinterpret_cast<sockaddr*>(&to), sizeof to) == bytes.size();
    }
    /// Streams frames of one rigid body (id 1) going round a circle at `hz`, until stop().
    void stream(quint16 port, input::natnet::Version version, double hz) {
        running_ = true;
        thread_ = std::thread([this, port, version, hz] {
            const auto start = std::chrono::steady_clock::now();
            for (qint32 n = 1; running_; ++n) {
                input::natnet::Frame f;
                f.frameNumber = n;
                input::natnet::RigidBody rb;
                rb.id = 1;
                const double t = n / hz;
                rb.position =
                    Eigen::Vector3f(float(0.2 * std::cos(t)), 1.2f, float(0.2 * std::sin(t)));
                f.rigidBodies.push_back(rb);
                if (send(port, input::natnet::encodeFrame(f, version)))
                    ++sent_;
                std::this_thread::sleep_until(start + std::chrono::duration<double>(n / hz));
            }
        });
    }
    void stop() {
        running_ = false;
        if (thread_.joinable())
            thread_.join();
    }
    quint64 sent() const { return sent_; }

private:
    int fd_;
    std::atomic<bool> running_{false};
    std::atomic<quint64> sent_{0};
    std::thread thread_;
};

/// The gaps between the ticks of a 10 ms timer while `work` runs the event loop: the longest one
/// and the 95th percentile (a shared build machine may stall any process now and then; the
/// percentile is what a flood would raise).
struct EventLoopGaps {
    double longestMs = 0.0;
    double p95Ms = 0.0;
};

template <class Work> EventLoopGaps eventLoopGaps(Work work) {
    QElapsedTimer clock;
    clock.start();
    qint64 last = clock.elapsed();
    std::vector<qint64> gaps;
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.setInterval(10);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        gaps.push_back(now - last);
        last = now;
    });
    tick.start();
    work();
    tick.stop();
    EventLoopGaps out;
    if (gaps.empty())
        return {1e9, 1e9};
    std::sort(gaps.begin(), gaps.end());
    out.longestMs = double(gaps.back());
    out.p95Ms = double(gaps[std::min(gaps.size() - 1, size_t(0.95 * double(gaps.size())))]);
    return out;
}

} // namespace

class TestDeviceFaults : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
        QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
    }
    void init() {
        window_ = new app::MainWindow;
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
    }
    void cleanup() {
        window_->session().devices().disconnectNatNet();
        window_->document().undoStack().setClean();
        delete window_;
        window_ = nullptr;
    }

    void natnetStreamStoppingShowsNoDataAndEndsTheStroke();
    void natnetFloodKeepsTheEditorResponsive();
    void garbageDatagramsAreCountedAsDropped();
    void wiimoteUnpluggedMidStrokeEndsIt();

    void devicesPanelReceivesMotiveStyleMulticast() {
        // A server that streams multicast, as Motive does by default: the panel's Auto mode joins
        // the group SERVERINFO announces, the hand cursor moves, and the status says multicast.
        input::NatNetSimulator sim;
        const input::NatNetSimulator::Options options = natnettest::simOptions(
            input::natnet::Version{4, 1, 0, 0}, natnettest::testGroup(), natnettest::freeUdpPort());
        QString error;
        QVERIFY2(sim.start(options, &error), qPrintable(error));
        app::DevicesDock* dock = window_->docks().devices();
        auto* mode = dock->findChild<QComboBox*>(QStringLiteral("NatNetMode"));
        QVERIFY(mode);
        QCOMPARE(mode->currentData().toString(), QStringLiteral("auto"));
        QVERIFY2(window_->session().devices().connectNatNet(QStringLiteral("127.0.0.1"),
                                                            sim.commandPort(), &error,
                                                            mode->currentData().toString()),
                 qPrintable(error));
        input::NatNetClient* client = window_->session().devices().natNet();
        QTRY_VERIFY_WITH_TIMEOUT(client->isReceivingMulticast() && client->framesDecoded() > 10,
                                 5000);
        QCOMPARE(client->multicastGroup(), options.multicastGroup);
        dock->refresh();
        QVERIFY2(dock->natNetStatusLabel()->text().contains(QStringLiteral("multicast")),
                 qPrintable(dock->natNetStatusLabel()->text()));
        // Unicast mode refuses to join: against this server no frame arrives.
        window_->session().devices().disconnectNatNet();
        QVERIFY(window_->session().devices().connectNatNet(
            QStringLiteral("127.0.0.1"), sim.commandPort(), &error, QStringLiteral("unicast")));
        client = window_->session().devices().natNet();
        QTest::qWait(500);
        QVERIFY(!client->isReceivingMulticast());
        QCOMPARE(client->framesDecoded(), quint64(0));
        // A mode that is not one is refused with a reason.
        QVERIFY(!window_->session().devices().connectNatNet(
            QStringLiteral("127.0.0.1"), sim.commandPort(), &error, QStringLiteral("broadcast")));
        QVERIFY(error.contains(QStringLiteral("auto, multicast or unicast")));
    }

private:
    /// A handshake-only simulator (no streaming timer) and the dock connected to it.
    bool connectToSilentServer(input::NatNetSimulator& sim);

    QTemporaryDir settingsDir_;
    app::MainWindow* window_ = nullptr;
};

bool TestDeviceFaults::connectToSilentServer(input::NatNetSimulator& sim) {
    input::NatNetSimulator::Options options;
    options.commandPort = 0;
    options.rateHz = 0; // frames come from the test's own sender
    options.version = input::natnet::Version{4, 1, 0, 0};
    QString error;
    if (!sim.start(options, &error)) {
        qWarning("simulator: %s", qPrintable(error));
        return false;
    }
    window_->cursors().setCalibration(kHand, input::CursorCalibration::optiTrackYUpMetres());
    if (!window_->session().devices().connectNatNet(QStringLiteral("127.0.0.1"), sim.commandPort(),
                                                    &error)) {
        qWarning("connect: %s", qPrintable(error));
        return false;
    }
    return QTest::qWaitFor(
        [&] {
            return window_->session().devices().natNet()->state() ==
                   input::NatNetClient::State::Connected;
        },
        5000);
}

void TestDeviceFaults::natnetStreamStoppingShowsNoDataAndEndsTheStroke() {
    input::NatNetSimulator sim;
    QVERIFY(connectToSilentServer(sim));
    app::DevicesDock* dock = window_->docks().devices();
    input::NatNetClient* client = window_->session().devices().natNet();
    UdpSender sender;
    QVERIFY(sender.ok());
    sender.stream(client->localPort(), client->version(), 120);
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->cursors().state(kHand) && window_->cursors().state(kHand)->valid, 5000);
    // Draw with the hand: the WiiMote half of it holds A.
    auto* buttons = new input::ManualCursorSource(kHand);
    buttons->setFields(input::CursorState::Buttons);
    window_->cursors().addSource(buttons);
    buttons->setValid(true);
    buttons->press(input::wiimote::A);
    QVERIFY(window_->cursorTools().isDrawing(kHand));
    QTRY_VERIFY_WITH_TIMEOUT(
        dock->natNetStatusLabel()->text().startsWith(QStringLiteral("connected")), 3000);

    // The stream stops; the server is still there. Within the stale time (0.5 s) plus a refresh,
    // the hand is lost, the stroke is over and the panel says there is no data.
    sender.stop();
    QElapsedTimer clock;
    clock.start();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->cursorTools().isDrawing(kHand), 2000);
    QVERIFY2(clock.elapsed() < 1500, qPrintable(QString::number(clock.elapsed())));
    QVERIFY(!window_->cursors().state(kHand)->valid);
    QTRY_VERIFY_WITH_TIMEOUT(
        dock->natNetStatusLabel()->text().startsWith(QStringLiteral("no data for")), 2000);
    QVERIFY(client->isStale());
    // The server goes too: after the silence timeout the client goes back to connecting and the
    // panel keeps saying why.
    sim.stop();
    QTRY_VERIFY_WITH_TIMEOUT(client->state() == input::NatNetClient::State::Connecting, 6000);
    QTRY_VERIFY_WITH_TIMEOUT(
        dock->natNetStatusLabel()->text().contains(QStringLiteral("reconnecting")), 2000);
    QVERIFY(dock->natNetStatusLabel()->text().startsWith(QStringLiteral("no data for")));
    buttons->release(input::wiimote::A);
    // The stroke that was cut off left no broken hoop behind (too short, or a valid one).
    for (const model::Hoop& h : window_->document().hoops())
        QVERIFY(h.shape.curve.points.size() >= 3);
}

void TestDeviceFaults::natnetFloodKeepsTheEditorResponsive() {
    input::NatNetSimulator sim;
    QVERIFY(connectToSilentServer(sim));
    app::DevicesDock* dock = window_->docks().devices();
    input::NatNetClient* client = window_->session().devices().natNet();
    UdpSender sender;
    QVERIFY(sender.ok());
    // First the usual 120 Hz, for the baseline of this machine at this moment.
    sender.stream(client->localPort(), client->version(), 120);
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->cursors().state(kHand) && window_->cursors().state(kHand)->valid, 5000);
    QTest::qWait(500);
    const EventLoopGaps normal = eventLoopGaps([] { QTest::qWait(2000); });
    sender.stop();
    // Then 1,200 frames per second: ten times Motive's usual rate (FLOOD_HZ=… for other rates).
    const int floodHz =
        qEnvironmentVariableIntValue("FLOOD_HZ") ? qEnvironmentVariableIntValue("FLOOD_HZ") : 1200;
    sender.stream(client->localPort(), client->version(), floodHz);
    QTest::qWait(1200); // a whole rate window
    const quint64 before = client->framesDecoded();
    const EventLoopGaps flood = eventLoopGaps([] { QTest::qWait(3000); });
    const quint64 decoded = client->framesDecoded() - before;
    const double rate = client->frameRateHz();
    const QString status = dock->natNetStatusLabel()->text();
    sender.stop();
    qInfo("120 Hz: event-loop gaps p95 %.0f ms, longest %.0f ms; %d Hz: sent %llu, decoded %llu in "
          "3 s, "
          "client rate %.0f Hz, gaps p95 %.0f ms, longest %.0f ms; status \"%s\"",
          normal.p95Ms, normal.longestMs, floodHz, sender.sent(), decoded, rate, flood.p95Ms,
          flood.longestMs, qPrintable(status));
    // Responsive: 95 % of the 10 ms ticks come within 100 ms — or, on a machine so loaded that one
    // software-GL repaint of the four views already takes longer at the usual rate, within 1.5
    // times what they take there — and nothing hangs for a second. The sanitizer build
    // (scripts/test --sanitize) runs the decoder and the repaints 2–3 times slower: 250 ms there.
#ifdef STRINGSCULPT_SANITIZED_BUILD
    constexpr double kFloorMs = 250.0;
#else
    constexpr double kFloorMs = 100.0;
#endif
    const double bound = std::max(kFloorMs, 1.5 * normal.p95Ms);
    QVERIFY2(flood.p95Ms < bound,
             qPrintable(QStringLiteral("p95 gap %1 ms (bound %2 ms)").arg(flood.p95Ms).arg(bound)));
    QVERIFY2(flood.longestMs < 1000.0,
             qPrintable(QStringLiteral("stalled for %1 ms").arg(flood.longestMs)));
    QVERIFY2(decoded > quint64(3 * floodHz / 2),
             qPrintable(QString::number(decoded))); // most of the flood is decoded
    QVERIFY2(rate > floodHz / 2, qPrintable(QString::number(rate)));
    // The panel shows the rate it measured.
    const QRegularExpression hz(QStringLiteral("(\\d+) Hz"));
    const auto match = hz.match(status);
    QVERIFY2(match.hasMatch(), qPrintable(status));
    QVERIFY2(match.captured(1).toInt() > floodHz / 2, qPrintable(status));
}

void TestDeviceFaults::garbageDatagramsAreCountedAsDropped() {
    input::NatNetSimulator sim;
    QVERIFY(connectToSilentServer(sim));
    app::DevicesDock* dock = window_->docks().devices();
    input::NatNetClient* client = window_->session().devices().natNet();
    UdpSender sender;
    QVERIFY(sender.ok());
    const quint64 droppedBefore = client->packetsDropped();
    QRandomGenerator random(9);
    constexpr int kGarbage = 300;
    for (int i = 0; i < kGarbage; ++i) {
        QByteArray junk(1 + random.bounded(600), Qt::Uninitialized);
        for (char& c : junk)
            c = char(random.bounded(256));
        if (i % 3 == 0 && junk.size() >= 4) { // a plausible header: a frame of the right length
            junk[0] = char(input::natnet::FrameOfData);
            junk[1] = 0;
            junk[2] = char((junk.size() - 4) & 0xff);
            junk[3] = char((junk.size() - 4) >> 8);
        }
        QVERIFY(sender.send(client->localPort(), junk));
        if (i % 50 == 0)
            QTest::qWait(5); // let the socket drain
    }
    // A good frame among them still goes through.
    input::natnet::Frame good;
    good.frameNumber = 7;
    good.rigidBodies.push_back(input::natnet::RigidBody{});
    good.rigidBodies.back().id = 1;
    good.rigidBodies.back().position = Eigen::Vector3f(0, 1.2f, 0);
    QVERIFY(sender.send(client->localPort(), input::natnet::encodeFrame(good, client->version())));
    QTRY_COMPARE_WITH_TIMEOUT(client->packetsDropped() - droppedBefore, quint64(kGarbage), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(client->framesDecoded() >= 1, 2000);
    QTRY_VERIFY_WITH_TIMEOUT(
        dock->natNetStatusLabel()->text().contains(
            QStringLiteral("%1 dropped (last: ").arg(client->packetsDropped())),
        2000);
    QCOMPARE(client->state(), input::NatNetClient::State::Connected);
}

void TestDeviceFaults::wiimoteUnpluggedMidStrokeEndsIt() {
    // The hand's pose from tracking, its buttons from a WiiMote on a scripted HID transport.
    auto* pose = new input::ManualCursorSource(kHand);
    pose->setFields(input::CursorState::Pose);
    window_->cursors().addSource(pose);
    pose->setPose({150, 0, 400});
    pose->setValid(true);
    auto transport = std::make_unique<input::ScriptedHidTransport>();
    input::ScriptedHidTransport* hid = transport.get();
    hid->devices.append({QStringLiteral("/dev/hidraw-test0"), 0x057e, 0x0306,
                         QStringLiteral("Nintendo RVL-CNT-01"), QString()});
    app::DevicesDock* dock = window_->docks().devices();
    input::WiiMoteDevice* wiimote =
        window_->session().devices().addWiiMote(std::move(transport), kHand);
    QVERIFY(wiimote);
    wiimote->setHotPlug(false);
    QVERIFY(dock->wiiMoteStatusLabel()->text().contains(QStringLiteral("battery")));
    // Press A (report 0x30, core buttons) and draw most of a circle.
    hid->queue(QByteArray::fromHex("300008"));
    QTRY_VERIFY_WITH_TIMEOUT(window_->cursorTools().isDrawing(kHand), 2000);
    for (int i = 1; i <= 30; ++i) {
        const double t = 2 * std::numbers::pi * i / 40.0;
        pose->setPose({150 * std::cos(t), 150 * std::sin(t), 400});
    }
    // The WiiMote goes (battery out, out of Bluetooth range): the next read fails.
    hid->unplug();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->cursorTools().isDrawing(kHand), 2000);
    QCOMPARE(wiimote->state(), input::WiiMoteDevice::State::Disconnected);
    QVERIFY(!window_->cursors().state(kHand)->valid);
    QVERIFY(window_->cursors().heldActions(kHand).isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(
        dock->wiiMoteStatusLabel()->text().contains(QStringLiteral("disconnected")), 2000);
    // The stroke ended as if released: at most one hoop, a whole one, undoable in one step.
    const auto& hoops = window_->document().hoops();
    QVERIFY(hoops.size() <= 1);
    if (!hoops.empty()) {
        QVERIFY(hoops.front().shape.curve.points.size() >= 3);
        window_->document().undoStack().undo();
        QVERIFY(window_->document().hoops().empty());
    }
    // Moving the hand afterwards draws nothing.
    pose->setPose({0, 0, 500});
    QVERIFY(!window_->cursorTools().isDrawing(kHand));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestDeviceFaults test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_device_faults.moc"
