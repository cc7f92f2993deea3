// bench_input.cpp — benchmark of input/. Prints key=value lines, headlines last:
//   memcpy_of_frame_bytes_per_s: anchor, copying the bytes of one frame over and over;
//   natnet_decode_frames_per_s_3_1 / natnet_decode_frames_per_s: frames of 10 rigid bodies (and
//     10 labelled markers) decoded per second, NatNet 3.1 and 4.1 (target >= 1,000,000), CPU time
//     of this single-threaded process (the build machine is shared);
//   cursor_latency_us: median time from a sender thread writing a FRAMEOFDATA datagram on a real
//     loopback UDP socket (every 2 ms) to the CursorHub subscriber, idle in the event loop of the
//     main thread, seeing the cursor update (target <= 1,000), with p99/max. This includes the
//     receiver's wake-up. cursor_latency_same_thread_us: the same path when the datagram is
//     written from the receiving thread just before it enters its event loop (no wake-up).
//   multicast_cursor_latency_us: the same cross-thread path when the datagram goes to a multicast
//     group on the loopback interface (as Motive streams by default) and the client receives it
//     on the group it joined from SERVERINFO (auto mode), with p99;
//   head_to_frustum_us: one tracked head pose -> both eyes' off-axis projection and view matrices
//     (HeadTracking.h, Kooima), CPU time per call.
//   streaming_cpu_share (headline, last): a hand streamed at 240 Hz over loopback NatNet into a
//     real editor window (four views, the hand's labelled marker) for a few seconds: the process's
//     CPU time (all threads, getrusage) over the wall time (target < 0.25), with renders_per_s
//     (frames the views drew per second, all views) and idle_window_cpu_share, the same window
//     for the same time with nothing streaming (the anchor); single_view_streaming_cpu_share: the
//     active view alone; diagnostic_hidden_window_*: the stream with the window hidden (nothing
//     drawn: the cost of decoding and the cursor pipeline). Needs X (xvfb-run).
// --smoke: a short run with the same keys.
#include <input/CursorHub.h>
#include <input/HeadTracking.h>
#include <input/NatNetCursorSource.h>
#include <input/NatNetSimulator.h>

#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "src/DeviceServices.h"
#include "tools/CursorToolDriver.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QThread>
#include <QTimer>

#include <sys/resource.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <future>
#include <thread>
#include <vector>

using namespace input;

namespace {

natnet::Frame tenBodies() {
    natnet::Frame f;
    f.frameNumber = 1;
    for (int i = 0; i < 10; ++i) {
        natnet::RigidBody rb;
        rb.id = i + 1;
        rb.position = Eigen::Vector3f(0.1f * i, 1.2f, -0.05f * i);
        rb.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(0.2f * i, Eigen::Vector3f::UnitY()));
        f.rigidBodies.push_back(rb);
        f.labeledMarkers.push_back({i, Eigen::Vector3f(0.1f * i, 1.0f, 0.0f), 0.014f, 0, 0.0001f});
    }
    return f;
}

double cpuSeconds() {
    return double(std::clock()) / CLOCKS_PER_SEC;
}

/// CPU seconds of the whole process (every thread: Mesa's render threads too).
double processCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

quint64 framesDrawn(app::MainWindow& window) {
    quint64 n = 0;
    for (views::SceneView* view : window.viewLayout().views())
        n += view->frameCount();
    return n;
}

struct Share {
    double cpuShare = 0.0, rendersPerS = 0.0, updatesPerS = 0.0, overlaysPerS = 0.0;
};

/// Runs the event loop for `seconds` and measures the process's CPU share and the renders.
Share measure(app::MainWindow& window, input::CursorHub& hub, double seconds) {
    const quint64 frames0 = framesDrawn(window);
    const quint64 overlays0 = window.cursorTools().overlayUpdates();
    const quint64 updates0 = hub.updateCount(QStringLiteral("right hand"));
    const double cpu0 = processCpuSeconds();
    QElapsedTimer wall;
    wall.start();
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    const double elapsed = double(wall.nsecsElapsed()) * 1e-9;
    Share s;
    s.cpuShare = (processCpuSeconds() - cpu0) / elapsed;
    s.rendersPerS = double(framesDrawn(window) - frames0) / elapsed;
    s.updatesPerS = double(hub.updateCount(QStringLiteral("right hand")) - updates0) / elapsed;
    s.overlaysPerS = double(window.cursorTools().overlayUpdates() - overlays0) / elapsed;
    return s;
}

void clobber(void* p) {
    asm volatile("" : : "g"(p) : "memory");
}

/// Median, p99 and max of the time from a plain POSIX sender thread writing `packet` to `to`
/// (every 2 ms; multicast: out of the loopback interface, looped back) to the hub's subscriber
/// seeing the cursor update, the receiver idle in its event loop. Sorted samples in `latencies`.
void crossThreadLatency(CursorHub& hub, const QByteArray& packet, sockaddr_in to, bool multicast,
                        int samples, std::vector<double>& latencies) {
    latencies.clear();
    latencies.reserve(size_t(samples));
    std::atomic<qint64> sentNs{0};
    std::atomic<bool> stopSender{false};
    QEventLoop loop;
    const auto connection =
        QObject::connect(&hub, &CursorHub::cursorUpdated, &loop, [&](const QString&) {
            const qint64 sent = sentNs.load();
            const qint64 now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count();
            if (sent > 0)
                latencies.push_back(double(now - sent) / 1000.0);
            if (int(latencies.size()) >= samples)
                loop.quit();
        });
    std::thread sender([&] {
        const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        if (multicast) {
            in_addr loopback{};
            loopback.s_addr = htonl(INADDR_LOOPBACK);
            const unsigned char on = 1;
            ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
            ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &on, sizeof on);
        }
        for (int i = 0; i < samples * 3 && !stopSender.load(); ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            sentNs.store(std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count());
            ::sendto(fd, packet.constData(), size_t(packet.size()), 0,
                     reinterpret_cast<sockaddr*>(&to), sizeof to);
        }
        ::close(fd);
    });
    QTimer::singleShot(samples * 20 + 5000, &loop, &QEventLoop::quit); // bounded
    loop.exec();
    stopSender.store(true);
    sender.join();
    QObject::disconnect(connection);
    std::sort(latencies.begin(), latencies.end());
}

double percentile(const std::vector<double>& sorted, double p) {
    return sorted.empty() ? -1.0 : sorted[size_t(p * double(sorted.size() - 1))];
}

bool waitConnected(NatNetClient& client) {
    QEventLoop wait;
    QObject::connect(&client, &NatNetClient::connected, &wait, &QEventLoop::quit);
    QTimer::singleShot(5000, &wait, &QEventLoop::quit);
    if (client.state() != NatNetClient::State::Connected)
        wait.exec();
    return client.state() == NatNetClient::State::Connected;
}

double decodeRate(const QByteArray& packet, natnet::Version v, long iterations, long& checksum) {
    const auto split = natnet::splitPacket(packet);
    natnet::Frame frame;
    double best = 0.0;
    for (int run = 0; run < 3; ++run) {
        const double c0 = cpuSeconds();
        for (long i = 0; i < iterations; ++i) {
            if (natnet::decodeFrameInto(split->payload, v, frame) == natnet::DecodeError::None)
                checksum += frame.rigidBodies.size();
            clobber(&frame);
        }
        const double dt = std::max(cpuSeconds() - c0, 1e-9);
        best = std::max(best, double(iterations) / dt);
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptBench"));
    const long iterations = smoke ? 20'000 : 1'000'000;
    const int latencySamples = smoke ? 50 : 2000;

    const natnet::Frame frame = tenBodies();
    const QByteArray packet41 = natnet::encodeFrame(frame, {4, 1, 0, 0});
    const QByteArray packet31 = natnet::encodeFrame(frame, {3, 1, 0, 0});

    // Anchor: memcpy of the same bytes.
    std::vector<char> sink(size_t(packet41.size()));
    const long copies = iterations * 10;
    const double m0 = cpuSeconds();
    for (long i = 0; i < copies; ++i) {
        std::memcpy(sink.data(), packet41.constData(), sink.size());
        clobber(sink.data());
    }
    const double memcpyBytesPerS =
        double(copies) * double(sink.size()) / std::max(cpuSeconds() - m0, 1e-9);

    // Head-tracked viewing: a head moving in front of a 52 x 32 cm screen, both eyes per call.
    headtracking::PhysicalScreen screen;
    screen.lowerLeft = Eigen::Vector3d(-0.26, 0.9, -0.4);
    screen.lowerRight = Eigen::Vector3d(0.26, 0.9, -0.4);
    screen.upperLeft = Eigen::Vector3d(-0.26, 1.22, -0.4);
    const long headIterations = smoke ? 20'000 : 2'000'000;
    double headSum = 0.0;
    const double h0 = cpuSeconds();
    for (long i = 0; i < headIterations; ++i) {
        Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
        head.translate(Eigen::Vector3d(0.001 * double(i % 100), 1.1, 0.3));
        head.rotate(Eigen::AngleAxisd(0.0001 * double(i % 1000), Eigen::Vector3d::UnitY()));
        const auto eyes = headtracking::stereoView(screen, head, 0.064, 0.01, 10.0);
        if (eyes)
            headSum += eyes->left.projection(0, 2) + eyes->right.view(0, 3);
        clobber(&headSum);
    }
    const double headUs = (cpuSeconds() - h0) * 1e6 / double(headIterations);

    long checksum = 0;
    const double rate31 = decodeRate(packet31, {3, 1, 0, 0}, iterations, checksum);
    const double rate41 = decodeRate(packet41, {4, 1, 0, 0}, iterations, checksum);

    // Latency over real loopback UDP: simulator socket -> client socket -> hub -> subscriber.
    NatNetSimulator sim;
    NatNetSimulator::Options simOptions;
    simOptions.commandPort = 0;
    simOptions.rateHz = 0; // frames only when we send them
    if (!sim.start(simOptions)) {
        std::fprintf(stderr, "bench_input: cannot start the simulator\n");
        return 1;
    }
    CursorHub hub;
    auto* optitrack = new NatNetCursorSource;
    optitrack->mapRigidBodyId(1, QStringLiteral("right hand"));
    hub.addSource(optitrack);
    NatNetClient::Options clientOptions;
    clientOptions.commandPort = sim.commandPort();
    optitrack->client().start(clientOptions);
    if (!waitConnected(optitrack->client())) {
        std::fprintf(stderr, "bench_input: client did not connect\n");
        return 1;
    }
    std::vector<double> latencies;
    latencies.reserve(size_t(latencySamples));
    std::chrono::steady_clock::time_point sentAt;
    QEventLoop loop;
    QObject::connect(&hub, &CursorHub::cursorUpdated, &loop, [&](const QString&) {
        latencies.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - sentAt)
                .count());
        loop.quit();
    });
    QTimer guard;
    guard.setSingleShot(true);
    QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
    int lost = 0;
    for (int i = 0; i < latencySamples + 10; ++i) {
        const size_t before = latencies.size();
        guard.start(1000);
        sentAt = std::chrono::steady_clock::now();
        sim.sendRawToClients(packet41);
        loop.exec();
        if (latencies.size() == before)
            ++lost;
        if (i < 10 && latencies.size() > before)
            latencies.pop_back(); // warm-up
    }
    std::sort(latencies.begin(), latencies.end());
    const double sameThreadMedian = latencies.empty() ? -1.0 : latencies[latencies.size() / 2];

    // Cross-thread: a plain POSIX sender thread, the receiver idle in its event loop.
    QObject::disconnect(&hub, &CursorHub::cursorUpdated, &loop, nullptr);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(optitrack->client().localPort());
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    crossThreadLatency(hub, packet41, to, false, latencySamples, latencies);
    const std::vector<double> unicast = latencies;

    // Multicast: a simulator announcing a group, the client joining it (auto mode).
    NatNetSimulator multicastSim;
    NatNetSimulator::Options mcOptions = simOptions;
    mcOptions.multicast = true;
    mcOptions.multicastGroup =
        QHostAddress(QStringLiteral("239.255.42.%1").arg(200 + getpid() % 50));
    mcOptions.multicastPort = quint16(20000 + getpid() % 20000);
    std::vector<double> multicast;
    bool multicastOk = multicastSim.start(mcOptions);
    if (multicastOk) {
        auto* mcSource = new NatNetCursorSource;
        mcSource->mapRigidBodyId(1, QStringLiteral("multicast hand"));
        hub.addSource(mcSource);
        NatNetClient::Options mc;
        mc.commandPort = multicastSim.commandPort();
        mc.mode = NatNetClient::StreamMode::Auto;
        mcSource->client().start(mc);
        multicastOk =
            waitConnected(mcSource->client()) && mcSource->client().isReceivingMulticast();
        optitrack->client().stop(); // only the multicast client updates cursors now
        if (multicastOk) {
            sockaddr_in group{};
            group.sin_family = AF_INET;
            group.sin_port = htons(mcOptions.multicastPort);
            group.sin_addr.s_addr = htonl(mcOptions.multicastGroup.toIPv4Address());
            crossThreadLatency(hub, packet41, group, true, latencySamples, multicast);
        }
    }
    if (!multicastOk)
        std::fprintf(stderr, "bench_input: multicast client did not join the group\n");
    latencies = unicast;
    auto pct = [&](double p) { return percentile(latencies, p); };

    std::printf("frame_bytes=%lld\nrigid_bodies_per_frame=10\nlabeled_markers_per_frame=10\n",
                (long long)packet41.size());
    std::printf("decode_iterations=%ld\ndecode_checksum=%ld\n", iterations, checksum);
    std::printf("memcpy_of_frame_bytes_per_s=%.0f\n", memcpyBytesPerS);
    std::printf("natnet_decode_bytes_per_s=%.0f\n", rate41 * double(packet41.size()));
    std::printf("natnet_decode_frames_per_s_3_1=%.0f\n", rate31);
    std::printf("cursor_latency_same_thread_us=%.1f\ncursor_latency_same_thread_lost=%d\n",
                sameThreadMedian, lost);
    std::printf("cursor_latency_samples=%zu\n", latencies.size());
    std::printf("cursor_latency_p99_us=%.1f\ncursor_latency_max_us=%.1f\n", pct(0.99),
                latencies.empty() ? -1.0 : latencies.back());
    std::printf("multicast_cursor_latency_samples=%zu\n", multicast.size());
    std::printf("multicast_cursor_latency_p99_us=%.1f\n", percentile(multicast, 0.99));
    std::printf("multicast_cursor_latency_us=%.1f\n", percentile(multicast, 0.5));
    std::printf("head_to_frustum_checksum=%.3f\nhead_to_frustum_us=%.3f\n", headSum, headUs);
    std::printf("natnet_decode_frames_per_s=%.0f\n", rate41);
    std::printf("cursor_latency_us=%.1f\n", pct(0.5));

    // Streaming into a real window: a hand at 240 Hz over loopback NatNet, the views drawing its
    // marker. The views must render once per display frame, not once per datagram.
    Share idle, streaming, single, hidden;
    double streamedHz = 0.0;
    {
        app::MainWindow window;
        window.resize(1280, 800);
        window.show();
        QEventLoop settle;
        QTimer::singleShot(500, &settle, &QEventLoop::quit);
        settle.exec();
        input::CursorHub& windowHub = window.session().devices().cursors();
        const double seconds = smoke ? 1.0 : 5.0;
        idle = measure(window, windowHub, seconds);
        // The server runs on a thread of its own (Motive is another machine): the GUI thread's
        // renders must not slow the stream down.
        std::promise<quint16> portPromise;
        std::future<quint16> portFuture = portPromise.get_future();
        std::atomic<quint64> simFrames{0};
        std::atomic<double> simSeconds{0.0};
        QThread* simThread = QThread::create([&] {
            NatNetSimulator handSim;
            NatNetSimulator::Options handOptions;
            handOptions.commandPort = 0;
            handOptions.rateHz = 240;
            portPromise.set_value(handSim.start(handOptions) ? handSim.commandPort() : 0);
            QEventLoop loop;
            loop.exec(); // until QThread::quit
            simFrames = handSim.framesSent();
            simSeconds = handSim.elapsedSeconds();
        });
        simThread->start();
        const quint16 simPort = portFuture.get();
        QString error = QStringLiteral("cannot start the simulator");
        if (simPort == 0 || !window.session().devices().connectNatNet(QStringLiteral("127.0.0.1"),
                                                                      simPort, &error)) {
            std::fprintf(stderr, "bench_input: streaming: %s\n", qPrintable(error));
            return 1;
        }
        windowHub.setCalibration(QStringLiteral("right hand"),
                                 CursorCalibration::optiTrackYUpMetres());
        QEventLoop connecting;
        QTimer::singleShot(500, &connecting, &QEventLoop::quit);
        connecting.exec();
        streaming = measure(window, windowHub, seconds);
        window.viewLayout().setSingleView(true); // the active view alone (Ctrl+Space)
        single = measure(window, windowHub, seconds);
        window.viewLayout().setSingleView(false);
        window.hide(); // diagnostic: the same stream with nothing to draw
        hidden = measure(window, windowHub, seconds);
        window.session().devices().disconnectNatNet();
        simThread->quit();
        simThread->wait();
        delete simThread;
        streamedHz = double(simFrames) / std::max(1e-9, double(simSeconds));
    }
    std::printf("idle_window_cpu_share=%.3f\nidle_window_renders_per_s=%.1f\n", idle.cpuShare,
                idle.rendersPerS);
    std::printf("streamed_frames_per_s=%.1f\nstreaming_cursor_updates_per_s=%.1f\n", streamedHz,
                streaming.updatesPerS);
    std::printf("single_view_streaming_cpu_share=%.3f\nsingle_view_renders_per_s=%.1f\n",
                single.cpuShare, single.rendersPerS);
    std::printf("diagnostic_hidden_window_streaming_cpu_share=%.3f\n", hidden.cpuShare);
    std::printf("diagnostic_hidden_window_renders_per_s=%.1f\n", hidden.rendersPerS);
    std::printf("overlay_updates_per_s=%.1f\n", streaming.overlaysPerS);
    std::printf("cpu_ms_per_cursor_frame=%.2f\n",
                streaming.overlaysPerS > 0 ? 1000.0 * streaming.cpuShare / streaming.overlaysPerS
                                           : 0.0);
    std::printf("cpu_ms_per_render=%.2f\n",
                streaming.rendersPerS > 0 ? 1000.0 * streaming.cpuShare / streaming.rendersPerS
                                          : 0.0);
    std::printf("renders_per_s=%.1f\n", streaming.rendersPerS);
    std::printf("streaming_cpu_share=%.3f\n", streaming.cpuShare);
    if (streaming.updatesPerS < 20) { // a starved machine still streams; none is a failure
        std::fprintf(stderr, "bench_input: the hand did not stream (%.0f updates/s)\n",
                     streaming.updatesPerS);
        return 1;
    }
    return lost > latencySamples / 10 || int(latencies.size()) < latencySamples / 2 ||
                   int(multicast.size()) < latencySamples / 2
               ? 1
               : 0;
}
