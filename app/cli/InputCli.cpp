// InputCli: argument parsing and output of natnet-sim / natnet-listen (see InputCli.h).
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

namespace {

std::atomic<int> g_stopSignal{0};

extern "C" void onStopSignal(int sig) {
    g_stopSignal.store(sig);
}

/// Parses `--name value` pairs and bare flags; returns false with a message on bad usage.
struct Args {
    QMap<QString, QString> values;
    QStringList flags;
    bool parse(const QStringList& args, const QStringList& valued, const QStringList& bare,
               QString& error) {
        for (int i = 0; i < args.size(); ++i) {
            const QString& a = args[i];
            if (bare.contains(a)) {
                flags.append(a);
            } else if (valued.contains(a)) {
                if (i + 1 >= args.size()) {
                    error = QStringLiteral("%1 needs a value").arg(a);
                    return false;
                }
                values.insert(a, args[++i]);
            } else {
                error = QStringLiteral("unknown argument '%1'").arg(a);
                return false;
            }
        }
        return true;
    }
    bool number(const QString& name, double lo, double hi, double& out, QString& error) const {
        if (!values.contains(name))
            return true;
        bool ok = false;
        const double v = values.value(name).toDouble(&ok);
        if (!ok || !std::isfinite(v) || v < lo || v > hi) {
            error = QStringLiteral("%1 must be a number in [%2, %3]").arg(name).arg(lo).arg(hi);
            return false;
        }
        out = v;
        return true;
    }
};

int usage(QTextStream& err, const QString& command, const QString& why, const char* synopsis) {
    err << command << ": " << why << "\nusage: stringsculpt-cli " << synopsis << "\n";
    err.flush();
    return 2;
}

const char* kSimSynopsis =
    "natnet-sim [--port P] [--rate HZ] [--version X.Y] [--script FILE] [--duration S]";
const char* kListenSynopsis =
    "natnet-listen --server ADDR [--port P] [--frames N] [--timeout S] [--json]";

QJsonArray array(const Eigen::Vector3f& v) {
    return QJsonArray{double(v.x()), double(v.y()), double(v.z())};
}

} // namespace

int runNatnetSimCommand(const QStringList& rawArgs, QTextStream& out, QTextStream& err) {
    const QString cmd = QStringLiteral("natnet-sim");
    Args args;
    QString error;
    if (!args.parse(rawArgs, {"--port", "--rate", "--version", "--script", "--duration"}, {},
                    error))
        return usage(err, cmd, error, kSimSynopsis);
    double port = 1510, rate = 120, duration = 60;
    if (!args.number("--port", 0, 65534, port, error) ||
        !args.number("--rate", 1, 10000, rate, error) ||
        !args.number("--duration", 0, 86400, duration, error) || std::floor(port) != port)
        return usage(err, cmd,
                     error.isEmpty() ? QStringLiteral("--port must be an integer") : error,
                     kSimSynopsis);
    input::NatNetSimulator::Options options;
    options.commandPort = quint16(port);
    options.rateHz = rate;
    if (args.values.contains("--version")) {
        options.version = input::natnet::Version::fromString(args.values.value("--version"));
        if (!options.version.supported())
            return usage(err, cmd, QStringLiteral("--version must be 2.x, 3.x or 4.x"),
                         kSimSynopsis);
    }
    if (args.values.contains("--script")) {
        const auto script = input::NatNetSimScript::load(args.values.value("--script"), &error);
        if (!script)
            return usage(err, cmd, error, kSimSynopsis);
        options.script = *script;
    }

    input::NatNetSimulator sim;
    if (!sim.start(options, &error)) {
        err << cmd << ": " << error << "\n";
        return 1;
    }
    out << "natnet-sim: listening on 127.0.0.1:" << sim.commandPort() << " (data port "
        << sim.dataPort() << "), NatNet " << options.version.toString() << ", " << rate << " Hz, "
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
    return 0;
}

int runNatnetListenCommand(const QStringList& rawArgs, QTextStream& out, QTextStream& err) {
    const QString cmd = QStringLiteral("natnet-listen");
    Args args;
    QString error;
    if (!args.parse(rawArgs, {"--server", "--port", "--frames", "--timeout"}, {"--json"}, error))
        return usage(err, cmd, error, kListenSynopsis);
    if (!args.values.contains("--server"))
        return usage(err, cmd, QStringLiteral("--server ADDR is required"), kListenSynopsis);
    const QHostAddress server(args.values.value("--server") == QLatin1String("localhost")
                                  ? QStringLiteral("127.0.0.1")
                                  : args.values.value("--server"));
    if (server.isNull())
        return usage(err, cmd, QStringLiteral("--server must be an IP address"), kListenSynopsis);
    double port = 1510, frames = 10, timeout = 5;
    if (!args.number("--port", 1, 65535, port, error) ||
        !args.number("--frames", 0, 1e7, frames, error) ||
        !args.number("--timeout", 0.1, 3600, timeout, error))
        return usage(err, cmd, error, kListenSynopsis);
    const bool json = args.flags.contains("--json");

    input::NatNetClient client;
    input::NatNetClient::Options options;
    options.server = server;
    options.commandPort = quint16(port);
    if (!client.start(options)) {
        err << cmd << ": " << client.errorString() << "\n";
        return 1;
    }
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
                         if (!json)
                             out << "server: " << s.appName << ", NatNet "
                                 << s.natnetVersion.toString() << ", data port " << s.dataPort
                                 << "\n";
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
            {"rigid_bodies", bodies}};
        out << QJsonDocument(summary).toJson(QJsonDocument::Compact) << "\n";
    } else {
        out << "frames=" << client.framesDecoded() << " dropped=" << client.packetsDropped()
            << "\n";
    }
    out.flush();
    client.stop();
    if (!connected) {
        err << cmd << ": no NatNet server answered at " << server.toString() << ":" << quint16(port)
            << "\n";
        return 1;
    }
    if (!enough) {
        err << cmd << ": only " << client.framesDecoded() << " of " << wanted << " frames within "
            << timeout << " s\n";
        return 1;
    }
    return 0;
}
