// InputCli: the option tables and the work of natnet-sim / natnet-listen (see InputCli.h).
#include "InputCli.h"

#include <input/NatNetClient.h>
#include <input/NatNetSimulator.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <csignal>

namespace app::cli {

namespace {

std::atomic<int> g_stopSignal{0};

extern "C" void onStopSignal(int sig) {
    g_stopSignal.store(sig);
}

QJsonArray array(const Eigen::Vector3f& v) {
    return QJsonArray{double(v.x()), double(v.y()), double(v.z())};
}

/// "GROUP" or "GROUP:PORT" (an IPv4 multicast address, port 1..65535; `port` keeps its default
/// when none is given). False with `why` otherwise.
bool parseGroup(const QString& text, QHostAddress* group, quint16* port, QString* why) {
    const qsizetype colon = text.indexOf(QLatin1Char(':'));
    const QHostAddress address(colon < 0 ? text : text.left(colon));
    if (address.protocol() != QAbstractSocket::IPv4Protocol || !address.isMulticast()) {
        *why = QStringLiteral("--group needs an IPv4 multicast group (224.0.0.0 to "
                              "239.255.255.255), optionally :PORT, not '%1'")
                   .arg(text);
        return false;
    }
    if (colon >= 0) {
        bool ok = false;
        const uint p = text.mid(colon + 1).toUInt(&ok);
        if (!ok || p < 1 || p > 65535) {
            *why = QStringLiteral("--group: the port must be 1..65535, not '%1'")
                       .arg(text.mid(colon + 1));
            return false;
        }
        *port = quint16(p);
    }
    *group = address;
    return true;
}

QString versionRange() {
    return QStringLiteral("2.0 to %1").arg(input::natnet::Version::newestKnown().toString());
}

} // namespace

const CommandSpec& NatnetSimCommand::spec() const {
    static const CommandSpec spec{
        .name = "natnet-sim",
        .summary =
            "an OptiTrack NatNet server on loopback (127.0.0.1) sending scripted rigid bodies",
        .options =
            {
                {.names = {"port"},
                 .valueName = "P",
                 .help = "command port 0..65534 (0: any free one; data on P + 1); default 1510"},
                {.names = {"rate"},
                 .valueName = "HZ",
                 .help = "frames per second 1..10000; "
                         "default 120"},
                {.names = {"version"},
                 .valueName = "X.Y",
                 .help = "the newest NatNet version to stream, 2.0 to 4.2 (a client asking for an "
                         "older one in CONNECT gets that); default 4.1"},
                {.names = {"multicast"},
                 .help = "stream frames to a multicast group as Motive does by default (default "
                         "group 239.255.42.99:1511), not to each client"},
                {.names = {"group"},
                 .valueName = "GROUP[:PORT]",
                 .help = "the multicast group and data port to stream to (implies --multicast)"},
                {.names = {"script"},
                 .valueName = "FILE",
                 .help = "JSON script of the rigid bodies (keyframes, circles; docs/INPUT.md)"},
                {.names = {"duration"},
                 .valueName = "S",
                 .help = "seconds to run 0..86400 (SIGINT/SIGTERM stop it sooner); default 60"},
            },
        .details =
            {"Prints \"listening on 127.0.0.1:P\", a line per client that connects and, when "
             "it stops,",
             "the frames sent. Multicast frames go out on the loopback interface (with "
             "IP_MULTICAST_LOOP),",
             "so listeners on this machine receive them."},
        .exitStatus = "0 ran and stopped, 1 cannot bind the ports, 2 bad input or usage",
    };
    return spec;
}

ExitCode NatnetSimCommand::run(const Invocation& in) const {
    QTextStream& out = in.out();
    double rate = 120, duration = 60;
    int port = 1510;
    if (!in.integer(QStringLiteral("port"), 0, 65534, &port) ||
        !in.number(QStringLiteral("rate"), 1, 10000, &rate) ||
        !in.number(QStringLiteral("duration"), 0, 86400, &duration))
        return ExitCode::Usage;
    input::NatNetSimulator::Options options;
    options.commandPort = quint16(port);
    options.rateHz = rate;
    if (in.isSet(QStringLiteral("version"))) {
        options.version = input::natnet::Version::fromString(in.value(QStringLiteral("version")));
        if (!options.version.supported())
            return in.fail(
                ExitCode::Usage,
                QStringLiteral("--version must be %1: %2")
                    .arg(versionRange(), input::natnet::unsupportedVersionText(options.version)));
    }
    options.multicast = in.isSet(QStringLiteral("multicast")) || in.isSet(QStringLiteral("group"));
    if (in.isSet(QStringLiteral("group"))) {
        QString why;
        if (!parseGroup(in.value(QStringLiteral("group")), &options.multicastGroup,
                        &options.multicastPort, &why))
            return in.fail(ExitCode::Usage, why);
    }
    QString error;
    if (in.isSet(QStringLiteral("script"))) {
        const auto script =
            input::NatNetSimScript::load(in.value(QStringLiteral("script")), &error);
        if (!script)
            return in.fail(ExitCode::BadInput, error);
        options.script = *script;
    }

    input::NatNetSimulator sim;
    if (!sim.start(options, &error))
        return in.fail(ExitCode::Failed, error);
    out << "natnet-sim: listening on 127.0.0.1:" << sim.commandPort() << " (data port "
        << sim.dataPort() << "), ";
    if (options.multicast)
        out << "multicast to " << options.multicastGroup.toString() << ":" << options.multicastPort
            << ", ";
    out << "NatNet " << options.version.toString() << ", " << rate << " Hz, "
        << options.script.rigidBodies.size() << " rigid bodies, " << duration << " s\n";
    out.flush();

    g_stopSignal.store(0);
    const auto oldInt = std::signal(SIGINT, onStopSignal);
    const auto oldTerm = std::signal(SIGTERM, onStopSignal);
    QEventLoop loop;
    QTimer::singleShot(int(duration * 1000.0), &loop, &QEventLoop::quit);
    QTimer signalPoll;
    QObject::connect(&signalPoll, &QTimer::timeout, &loop, [&] {
        if (g_stopSignal.load())
            loop.quit();
    });
    signalPoll.start(50);
    QObject::connect(&sim, &input::NatNetSimulator::clientConnected, &loop,
                     [&](const QHostAddress& a, quint16 p) {
                         out << "natnet-sim: client " << a.toString() << ":" << p << "\n";
                         out.flush();
                     });
    loop.exec();
    std::signal(SIGINT, oldInt);
    std::signal(SIGTERM, oldTerm);
    out << "natnet-sim: stopped after " << QString::number(sim.elapsedSeconds(), 'f', 2)
        << " s, frames_sent=" << sim.framesSent() << " clients=" << sim.clientCount() << "\n";
    out.flush();
    sim.stop();
    return ExitCode::Ok;
}

const CommandSpec& NatnetListenCommand::spec() const {
    static const CommandSpec spec{
        .name = "natnet-listen",
        .summary = "a diagnostic NatNet client: connects, prints the rigid bodies of N frames",
        .options =
            {
                {.names = {"server"},
                 .valueName = "ADDR",
                 .help = "the server's IP address (or localhost)",
                 .required = true},
                {.names = {"port"},
                 .valueName = "P",
                 .help = "the server's command port 1..65535; default 1510"},
                {.names = {"frames"},
                 .valueName = "N",
                 .help = "frames to receive 0..10000000 (0: stop once connected); default 10"},
                {.names = {"timeout"},
                 .valueName = "S",
                 .help = "seconds to wait for them 0.1..3600; default 5"},
                {.names = {"mode"},
                 .valueName = "auto|multicast|unicast",
                 .help = "how frames arrive: as the server says (joins the multicast group it "
                         "announces), from the multicast group, or unicast only; default auto"},
                {.names = {"interface"},
                 .valueName = "ADDR",
                 .help = "the local IPv4 address of the interface to join the group on (default: "
                         "loopback for a loopback server, else as routed)"},
                {.names = {"group"},
                 .valueName = "GROUP[:PORT]",
                 .help = "the group for servers that announce none (NatNet < 3.0) in multicast "
                         "mode; default 239.255.42.99:1511"},
                {.names = {"json"},
                 .help = "one JSON summary (per rigid body: frames, last pose, tracking) instead "
                         "of a line per body and frame"},
            },
        .details = {"Several listeners can run on one machine: the multicast data socket shares "
                    "its port."},
        .exitStatus = "0 received N frames, 1 no server answered or too few frames, 2 bad input "
                      "or usage",
    };
    return spec;
}

ExitCode NatnetListenCommand::run(const Invocation& in) const {
    QTextStream& out = in.out();
    const QString given = in.value(QStringLiteral("server"));
    const QHostAddress server(given == QLatin1String("localhost") ? QStringLiteral("127.0.0.1")
                                                                  : given);
    if (server.isNull())
        return in.fail(ExitCode::Usage,
                       QStringLiteral("--server must be an IP address, not '%1'").arg(given));
    int port = 1510, frames = 10;
    double timeout = 5;
    if (!in.integer(QStringLiteral("port"), 1, 65535, &port) ||
        !in.integer(QStringLiteral("frames"), 0, 10000000, &frames) ||
        !in.number(QStringLiteral("timeout"), 0.1, 3600, &timeout))
        return ExitCode::Usage;
    const bool json = in.isSet(QStringLiteral("json"));

    input::NatNetClient client;
    input::NatNetClient::Options options;
    options.server = server;
    options.commandPort = quint16(port);
    if (in.isSet(QStringLiteral("mode"))) {
        const auto mode =
            input::NatNetClient::streamModeFromString(in.value(QStringLiteral("mode")));
        if (!mode)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--mode must be auto, multicast or unicast, not '%1'")
                               .arg(in.value(QStringLiteral("mode"))));
        options.mode = *mode;
    }
    if (in.isSet(QStringLiteral("interface"))) {
        const QHostAddress local(in.value(QStringLiteral("interface")));
        if (local.protocol() != QAbstractSocket::IPv4Protocol)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--interface must be a local IPv4 address, not '%1'")
                               .arg(in.value(QStringLiteral("interface"))));
        options.interfaceAddress = local;
    }
    if (in.isSet(QStringLiteral("group"))) {
        QString why;
        if (!parseGroup(in.value(QStringLiteral("group")), &options.multicastGroup,
                        &options.multicastDataPort, &why))
            return in.fail(ExitCode::Usage, why);
    }
    if (!client.start(options))
        return in.fail(ExitCode::Failed, client.errorString());
    struct Seen {
        Eigen::Vector3f position = Eigen::Vector3f::Zero();
        Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
        bool valid = false;
        quint64 count = 0;
    };
    QMap<qint32, Seen> seen;
    QEventLoop loop;
    QTimer::singleShot(int(timeout * 1000.0), &loop, &QEventLoop::quit);
    const quint64 wanted = quint64(frames);
    QObject::connect(&client, &input::NatNetClient::connected, &loop,
                     [&](const input::natnet::ServerDescription& s) {
                         if (!json) {
                             out << "server: " << s.appName << ", NatNet "
                                 << s.natnetVersion.toString() << ", data port " << s.dataPort;
                             if (client.isReceivingMulticast())
                                 out << ", multicast " << client.multicastGroup().toString() << ":"
                                     << client.multicastPort();
                             out << "\n";
                         }
                         if (wanted == 0)
                             loop.quit();
                     });
    QObject::connect(
        &client, &input::NatNetClient::frameReceived, &loop, [&](const input::natnet::Frame& f) {
            for (const auto& rb : f.rigidBodies) {
                Seen& s = seen[rb.id];
                s.position = rb.position;
                s.orientation = rb.orientation;
                s.valid = rb.trackingValid;
                ++s.count;
                if (!json)
                    out << "frame " << f.frameNumber << " rigid body " << rb.id << " '"
                        << client.rigidBodyName(rb.id) << "' position " << rb.position.x() << " "
                        << rb.position.y() << " " << rb.position.z()
                        << (rb.trackingValid ? "" : " (not tracked)") << "\n";
            }
            if (client.framesDecoded() >= wanted)
                loop.quit();
        });
    loop.exec();

    const bool connected = client.state() == input::NatNetClient::State::Connected;
    const bool enough = connected && client.framesDecoded() >= wanted;
    const QString multicastText = client.isReceivingMulticast()
                                      ? QStringLiteral("%1:%2")
                                            .arg(client.multicastGroup().toString())
                                            .arg(client.multicastPort())
                                      : QString();
    if (json) {
        QJsonArray bodies;
        for (auto it = seen.cbegin(); it != seen.cend(); ++it) {
            const auto& q = it->orientation;
            bodies.append(QJsonObject{{"id", it.key()},
                                      {"name", client.rigidBodyName(it.key())},
                                      {"frames", double(it->count)},
                                      {"position", array(it->position)},
                                      {"orientation", QJsonArray{double(q.w()), double(q.x()),
                                                                 double(q.y()), double(q.z())}},
                                      {"tracking_valid", it->valid}});
        }
        const QJsonObject summary{
            {"connected", connected},
            {"server", client.server().appName},
            {"natnet_version", connected ? client.version().toString() : QString()},
            {"frames", double(client.framesDecoded())},
            {"dropped", double(client.packetsDropped())},
            {"last_drop_reason",
             QString::fromLatin1(input::natnet::toString(client.lastDropReason()))},
            {"rigid_bodies_dropped", double(client.rigidBodiesDropped())},
            {"mode", input::NatNetClient::toString(options.mode)},
            {"multicast", multicastText},
            {"error", client.errorString()},
            {"rigid_bodies", bodies}};
        out << QJsonDocument(summary).toJson(QJsonDocument::Compact) << "\n";
    } else {
        out << "frames=" << client.framesDecoded() << " dropped=" << client.packetsDropped()
            << "\n";
    }
    out.flush();
    client.stop();
    if (!connected && client.versionRefused())
        return in.fail(ExitCode::Failed, QStringLiteral("the server at %1:%2 answered: %3")
                                             .arg(server.toString())
                                             .arg(port)
                                             .arg(client.errorString()));
    if (!connected)
        return in.fail(
            ExitCode::Failed,
            QStringLiteral("no NatNet server answered at %1:%2").arg(server.toString()).arg(port));
    if (!enough)
        return in.fail(ExitCode::Failed,
                       QStringLiteral("only %1 of %2 frames within %3 s%4")
                           .arg(client.framesDecoded())
                           .arg(wanted)
                           .arg(timeout)
                           .arg(client.errorString().isEmpty()
                                    ? QStringLiteral(" (mode %1%2)")
                                          .arg(input::NatNetClient::toString(options.mode),
                                               multicastText.isEmpty()
                                                   ? QString()
                                                   : QStringLiteral(", group ") + multicastText)
                                    : QStringLiteral(" (") + client.errorString() + ")"));
    return ExitCode::Ok;
}

} // namespace app::cli

int runNatnetSimCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::NatnetSimCommand(), args, out, err);
}

int runNatnetListenCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::NatnetListenCommand(), args, out, err);
}
