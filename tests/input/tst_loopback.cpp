// tst_loopback: real UDP on 127.0.0.1 (ephemeral ports). The in-process simulator (the code behind
// natnet-sim) -> NatNetClient -> NatNetCursorSource -> CursorHub -> a subscriber that must see the
// scripted circle, for NatNet 2.9, 3.1, 4.1 and 4.2, unicast and multicast (auto mode); hostile
// datagrams on the wire; the natnet-sim and natnet-listen CLI functions; the real stringsculpt-cli
// binaries when STRINGSCULPT_BIN_DIR has them. (The stream modes: tst_multicast.)
#include "InputCli.h"
#include "NatNetTestSetup.h"

#include <input/CursorHub.h>
#include <input/NatNetClient.h>
#include <input/NatNetCursorSource.h>
#include <input/NatNetSimulator.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUdpSocket>
#include <QtTest>

#include <QRandomGenerator>

#include <cmath>
#include <numbers>

using namespace input;

namespace {

using natnettest::freeUdpPort;
using natnettest::simOptions;
using natnettest::testGroup;

struct Received {
    std::vector<Eigen::Vector3d> positions;
    std::vector<double> angles;
};

} // namespace

class TestLoopback : public QObject {
    Q_OBJECT
private slots:
    void simulatorToCursorHub_data() {
        QTest::addColumn<QString>("version");
        QTest::addColumn<bool>("multicast");
        for (const char* v : {"2.9", "3.1", "4.1", "4.2"}) {
            QTest::newRow(v) << QString::fromLatin1(v) << false;
            if (QByteArray(v) >= "3.0") // older servers announce no group: see preThreeMulticast
                QTest::newRow(QByteArray(v).append(" multicast").constData())
                    << QString::fromLatin1(v) << true;
        }
    }
    void simulatorToCursorHub() {
        QFETCH(QString, version);
        QFETCH(bool, multicast);
        NatNetSimulator sim;
        NatNetSimulator::Options options =
            simOptions(natnet::Version::fromString(version),
                       multicast ? testGroup() : QHostAddress(), freeUdpPort());
        QString error;
        QVERIFY2(sim.start(options, &error), qPrintable(error));
        QVERIFY(sim.commandPort() != 0 && sim.dataPort() != 0);

        CursorHub hub;
        auto* optitrack = new NatNetCursorSource;
        optitrack->mapRigidBodyName("right hand", "right hand"); // by name, via MODELDEF
        hub.addSource(optitrack);
        hub.setCalibration("right hand", CursorCalibration::optiTrackYUpMetres());
        NatNetClient::Options client;
        client.server = QHostAddress::LocalHost;
        client.commandPort = sim.commandPort();
        QVERIFY(optitrack->client().start(client));

        Received got;
        connect(&hub, &CursorHub::cursorUpdated, this, [&](const QString& name) {
            const auto s = hub.state(name);
            if (name == QLatin1String("right hand") && s && s->valid) {
                got.positions.push_back(s->position);
                got.angles.push_back(std::atan2(-s->position.y(), s->position.x()));
            }
        });
        QTRY_VERIFY_WITH_TIMEOUT(got.positions.size() >= 40, 10000);
        QCOMPARE(optitrack->client().version(), options.version);
        QCOMPARE(optitrack->client().isReceivingMulticast(), multicast); // auto: as announced
        if (multicast) {
            QCOMPARE(optitrack->client().multicastGroup(), options.multicastGroup);
            QCOMPARE(optitrack->client().multicastPort(), options.multicastPort);
        }
        QCOMPARE(optitrack->client().rigidBodyName(1), QStringLiteral("right hand"));
        QCOMPARE(sim.clientCount(), 1);
        // Scene: a 200 mm circle around (0, 0, 1200), Z up (tracking: 0.2 m around (0, 1.2, 0), Y
        // up).
        for (const Eigen::Vector3d& p : got.positions) {
            QVERIFY2(std::abs(std::hypot(p.x(), p.y()) - 200.0) < 0.01,
                     qPrintable(QString::number(std::hypot(p.x(), p.y()))));
            QVERIFY(std::abs(p.z() - 1200.0) < 0.01);
        }
        // It moves along the circle, one way, at about 90 deg/s.
        double travelled = 0.0;
        for (size_t i = 1; i < got.angles.size(); ++i) {
            double d = got.angles[i] - got.angles[i - 1];
            d = std::remainder(d, 2 * std::numbers::pi);
            QVERIFY(d >= -1e-6);
            travelled += d;
        }
        QVERIFY2(travelled > 0.05, qPrintable(QString::number(travelled)));
        QCOMPARE(optitrack->client().packetsDropped(), quint64(0));

        // Hostile datagrams on the real socket: counted and dropped, the cursor stays on the
        // circle.
        const quint64 before = optitrack->client().packetsDropped();
        QByteArray huge = natnet::encodeFrame(options.script.frameAt(0.0, 1), options.version);
        std::memset(huge.data() + 8, 0xff, 8); // counts -> -1
        sim.sendRawToClients(huge);
        sim.sendRawToClients(QByteArray("\x07\x00\x10\x00garbage", 11));
        sim.sendRawToClients(QByteArray(3, '\x07'));
        QTRY_VERIFY_WITH_TIMEOUT(optitrack->client().packetsDropped() >= before + 3, 5000);
        const size_t n = got.positions.size();
        QTRY_VERIFY_WITH_TIMEOUT(got.positions.size() > n + 5, 5000);
        QVERIFY(std::abs(std::hypot(got.positions.back().x(), got.positions.back().y()) - 200.0) <
                0.01);

        optitrack->client().stop();
        QTRY_COMPARE_WITH_TIMEOUT(sim.clientCount(), 0, 2000); // DISCONNECT forgets the client
    }

    void silentServerMeansNotConnected() {
        QUdpSocket silent; // bound, never answers
        QVERIFY(silent.bind(QHostAddress::LocalHost, 0));
        NatNetClient client;
        NatNetClient::Options o;
        o.commandPort = silent.localPort();
        o.connectRetryMs = 100;
        QVERIFY(client.start(o));
        QTest::qWait(350);
        QCOMPARE(client.state(), NatNetClient::State::Connecting);
        QVERIFY(silent.hasPendingDatagrams()); // CONNECT was sent (and re-sent)
        client.stop();
        QCOMPARE(client.state(), NatNetClient::State::Idle);
    }

    void listenCommand() {
        NatNetSimulator sim;
        NatNetSimulator::Options options;
        options.commandPort = 0;
        options.rateHz = 200;
        options.version = natnet::Version{3, 1, 0, 0};
        QVERIFY(sim.start(options));
        QString outText, errText;
        QTextStream out(&outText), err(&errText);
        const int rc = runNatnetListenCommand({"--server", "127.0.0.1", "--port",
                                               QString::number(sim.commandPort()), "--frames", "20",
                                               "--timeout", "10", "--json"},
                                              out, err);
        QVERIFY2(rc == 0, qPrintable(errText));
        const QJsonObject o = QJsonDocument::fromJson(outText.trimmed().toUtf8()).object();
        QVERIFY2(o.value("frames").toInt() >= 20, qPrintable(outText));
        QCOMPARE(o.value("dropped").toInt(), 0);
        QCOMPARE(o.value("natnet_version").toString(), QStringLiteral("3.1"));
        const QJsonArray bodies = o.value("rigid_bodies").toArray();
        QCOMPARE(bodies.size(), 1);
        QCOMPARE(bodies[0].toObject().value("id").toInt(), 1);
        QCOMPARE(bodies[0].toObject().value("name").toString(), QStringLiteral("right hand"));

        // Plain text output.
        outText.clear();
        QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--port",
                                         QString::number(sim.commandPort()), "--frames", "3"},
                                        out, err),
                 0);
        QVERIFY(outText.contains("NatNet 3.1"));
        QVERIFY(outText.contains("'right hand'"));
    }

    void listenCommandFailures() {
        QString outText, errText;
        QTextStream out(&outText), err(&errText);
        QUdpSocket silent;
        QVERIFY(silent.bind(QHostAddress::LocalHost, 0));
        QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--port",
                                         QString::number(silent.localPort()), "--timeout", "0.5",
                                         "--json"},
                                        out, err),
                 1);
        QVERIFY(errText.contains("no NatNet server answered"));
        QCOMPARE(QJsonDocument::fromJson(outText.trimmed().toUtf8())
                     .object()
                     .value("connected")
                     .toBool(true),
                 false);
        QCOMPARE(runNatnetListenCommand({}, out, err), 2);
        QCOMPARE(runNatnetListenCommand({"--server", "not-an-ip"}, out, err), 2);
        QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--frames", "-3"}, out, err), 2);
        QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--bogus"}, out, err), 2);
        QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--port"}, out, err), 2);
    }

    void simCommand() {
        QTemporaryDir dir;
        QFile script(dir.filePath("script.json"));
        QVERIFY(script.open(QIODevice::WriteOnly));
        script.write(R"({"rigidBodies": [
            {"id": 7, "name": "left hand", "keyframes": [
                {"t": 0, "position": [0, 1, 0]}, {"t": 1, "position": [0.5, 1, 0], "orientation": [1, 0, 0, 0]}]}]})");
        script.close();

        // A client already retrying on the port natnet-sim is about to bind (a free port and the
        // next one for data; retried with another pair should one be taken meanwhile).
        quint16 port = 0;
        NatNetClient client;
        QString outText, errText;
        QTextStream out(&outText), err(&errText);
        int rc = 1;
        for (int attempt = 0; attempt < 3 && rc == 1; ++attempt) {
            port = freeUdpPort();
            NatNetClient::Options o;
            o.commandPort = port;
            o.connectRetryMs = 100;
            QVERIFY(client.start(o));
            outText.clear();
            errText.clear();
            rc = runNatnetSimCommand({"--port", QString::number(port), "--rate", "100", "--version",
                                      "2.9", "--script", script.fileName(), "--duration", "1.5"},
                                     out, err);
        }
        QVERIFY2(rc == 0, qPrintable(errText));
        QVERIFY(outText.contains(QStringLiteral("listening on 127.0.0.1:%1").arg(port)));
        QVERIFY(outText.contains("frames_sent="));
        QVERIFY2(client.framesDecoded() >= 20, qPrintable(outText));
        QCOMPARE(client.version(), (natnet::Version{2, 9, 0, 0}));
        QCOMPARE(client.rigidBodyName(7), QStringLiteral("left hand"));
        QCOMPARE(client.lastFrame().rigidBodies.at(0).id, 7);
        QVERIFY(client.lastFrame().rigidBodies.at(0).position.x() > 0.0f);

        QCOMPARE(runNatnetSimCommand({"--version", "9.0"}, out, err), 2);
        QCOMPARE(runNatnetSimCommand({"--rate", "abc"}, out, err), 2);
        QCOMPARE(runNatnetSimCommand({"--script", dir.filePath("missing.json")}, out, err), 2);
        QCOMPARE(runNatnetSimCommand({"--duration"}, out, err), 2);
        QCOMPARE(runNatnetSimCommand({"extra"}, out, err), 2);
        QUdpSocket taken;
        QVERIFY(taken.bind(QHostAddress::LocalHost, 0));
        QCOMPARE(runNatnetSimCommand(
                     {"--port", QString::number(taken.localPort()), "--duration", "0.1"}, out, err),
                 1);
    }

    // natnet-sim --group streams like Motive; natnet-listen --mode/--group/--interface.
    void multicastCommands() {
        const QHostAddress group = testGroup();
        const quint16 mport = freeUdpPort();
        const QString groupText = QStringLiteral("%1:%2").arg(group.toString()).arg(mport);
        {
            NatNetSimulator sim;
            QVERIFY(sim.start(simOptions({4, 2, 0, 0}, group, mport)));
            QString outText, errText;
            QTextStream out(&outText), err(&errText);
            QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--port",
                                             QString::number(sim.commandPort()), "--frames", "10",
                                             "--json", "--interface", "127.0.0.1"},
                                            out, err),
                     0);
            QJsonObject o = QJsonDocument::fromJson(outText.trimmed().toUtf8()).object();
            QCOMPARE(o.value("mode").toString(), QStringLiteral("auto"));
            QCOMPARE(o.value("multicast").toString(), groupText);
            QCOMPARE(o.value("natnet_version").toString(), QStringLiteral("4.2"));
            QCOMPARE(o.value("dropped").toInt(), 0);
            QCOMPARE(o.value("rigid_bodies").toArray().at(0).toObject().value("name").toString(),
                     QStringLiteral("right hand")); // the 4.2 MODELDEF, rotation and all
            // --mode unicast: connected, no frames: exit 1, says which mode.
            outText.clear();
            errText.clear();
            QCOMPARE(runNatnetListenCommand({"--server", "127.0.0.1", "--port",
                                             QString::number(sim.commandPort()), "--frames", "3",
                                             "--timeout", "0.5", "--mode", "unicast"},
                                            out, err),
                     1);
            QVERIFY2(errText.contains("only 0 of 3 frames") && errText.contains("mode unicast"),
                     qPrintable(errText));
        }
        // natnet-sim --group: a client in auto mode joins what it announces.
        quint16 port = 0;
        NatNetClient client;
        QString outText, errText;
        QTextStream out(&outText), err(&errText);
        int rc = 1;
        for (int attempt = 0; attempt < 3 && rc == 1; ++attempt) {
            port = freeUdpPort();
            NatNetClient::Options o;
            o.commandPort = port;
            o.connectRetryMs = 100;
            QVERIFY(client.start(o));
            outText.clear();
            errText.clear();
            rc = runNatnetSimCommand({"--port", QString::number(port), "--rate", "100", "--group",
                                      groupText, "--version", "4.2", "--duration", "1.5"},
                                     out, err);
        }
        QVERIFY2(rc == 0, qPrintable(errText));
        QVERIFY2(outText.contains("multicast to " + groupText), qPrintable(outText));
        QVERIFY2(client.framesDecoded() >= 20, qPrintable(outText));
        QVERIFY(client.isReceivingMulticast());
        QCOMPARE(client.multicastGroup(), group);
        QCOMPARE(client.version(), (natnet::Version{4, 2, 0, 0}));
        QCOMPARE(client.packetsDropped(), quint64(0));

        // Bad input: usage errors, nothing started.
        for (const QStringList& bad :
             {QStringList{"--mode", "broadcast"}, QStringList{"--group", "10.0.0.1"},
              QStringList{"--group", "239.1.1.1:0"}, QStringList{"--group", "239.1.1.1:x"},
              QStringList{"--interface", "eth0"}}) {
            errText.clear();
            QCOMPARE(runNatnetListenCommand(QStringList{"--server", "127.0.0.1"} + bad, out, err),
                     2);
            QVERIFY2(errText.contains(bad.first()), qPrintable(errText));
        }
        errText.clear();
        QCOMPARE(runNatnetSimCommand({"--group", "1.2.3.4:5"}, out, err), 2);
        QVERIFY2(errText.contains("multicast group"), qPrintable(errText));
        errText.clear();
        QCOMPARE(runNatnetSimCommand({"--version", "4.3"}, out, err), 2);
        QVERIFY2(errText.contains("newest layout known is 4.2"), qPrintable(errText));
    }

    void scriptValidation() {
        QString error;
        QVERIFY(!NatNetSimScript::fromJson("[]", &error));
        QVERIFY(!NatNetSimScript::fromJson(R"({"rigidBodies": []})", &error));
        QVERIFY(
            !NatNetSimScript::fromJson(R"({"rigidBodies": [{"circle": {"periodS": 0}}]})", &error));
        QVERIFY(
            !NatNetSimScript::fromJson(R"({"rigidBodies": [{"keyframes": [{"t": 0}]}]})", &error));
        const auto ok = NatNetSimScript::fromJson(R"({"rigidBodies": [{"id": 3, "name": "r",
            "circle": {"center": [1, 2, 3], "radius": 0.5, "periodS": 2, "plane": "xy"}}]})",
                                                  &error);
        QVERIFY2(ok, qPrintable(error));
        const natnet::RigidBody quarter = ok->rigidBodies[0].poseAt(0.5);
        QVERIFY((quarter.position - Eigen::Vector3f(1, 2.5f, 3)).norm() < 1e-5f);
    }

    void realBinaries() {
        const QString bin = qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + "/stringsculpt-cli";
        // ctest builds stringsculpt-cli first (add_dependencies): a missing one is a failure.
        QVERIFY2(QFile::exists(bin), qPrintable(bin + " is not built"));
        QProcess help;
        help.start(bin, {"--help"});
        QVERIFY(help.waitForFinished(10000));
        QVERIFY2(help.readAllStandardOutput().contains("natnet-sim"),
                 "stringsculpt-cli --help lists no natnet-sim");
        const quint16 port = freeUdpPort();
        QProcess sim;
        sim.start(bin, {"natnet-sim", "--port", QString::number(port), "--rate", "100",
                        "--duration", "8"});
        QVERIFY(sim.waitForStarted(5000));
        QByteArray simOut;
        QTRY_VERIFY_WITH_TIMEOUT((simOut += sim.readAllStandardOutput()).contains("listening"),
                                 5000);
        QProcess listen;
        listen.start(bin, {"natnet-listen", "--server", "127.0.0.1", "--port",
                           QString::number(port), "--frames", "10", "--timeout", "5", "--json"});
        QVERIFY(listen.waitForFinished(10000));
        const QByteArray text = listen.readAllStandardOutput();
        QCOMPARE(listen.exitCode(), 0);
        const QJsonObject o = QJsonDocument::fromJson(text.trimmed()).object();
        QVERIFY2(o.value("frames").toInt() >= 10, text.constData());
        QCOMPARE(o.value("natnet_version").toString(), QStringLiteral("4.1"));
        sim.terminate(); // SIGTERM: stops cleanly with exit 0
        QVERIFY(sim.waitForFinished(5000));
        QCOMPARE(sim.exitStatus(), QProcess::NormalExit);
        QCOMPARE(sim.exitCode(), 0);
    }
};

QTEST_GUILESS_MAIN(TestLoopback)
#include "tst_loopback.moc"
