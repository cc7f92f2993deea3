// tst_multicast: the NatNet client's stream modes over real sockets on loopback. Motive streams
// multicast by default (frames to the group and data port SERVERINFO announces): Auto and
// Multicast receive them, Unicast does not; two listeners on one machine share the group's port;
// unicast servers reach every mode; pre-3.0 servers announce no group; joining on a named
// interface; the simulator streams the version a client asks for in CONNECT, as Motive does.
#include "NatNetTestSetup.h"
#include <input/NatNetClient.h>
#include <input/NatNetCodec.h>
#include <input/NatNetSimulator.h>

#include <QRandomGenerator>
#include <QUdpSocket>
#include <QtTest>

using namespace input;
using StreamMode = NatNetClient::StreamMode;

namespace {

using natnettest::freeUdpPort;
using natnettest::simOptions;
using natnettest::testGroup;

NatNetClient::Options clientOptions(const NatNetSimulator& sim, StreamMode mode) {
    NatNetClient::Options o;
    o.server = QHostAddress::LocalHost;
    o.commandPort = sim.commandPort();
    o.mode = mode;
    return o;
}

} // namespace

class TestMulticast : public QObject {
    Q_OBJECT
private slots:
    // Motive's default: frames only on the group. Auto and Multicast receive them; Unicast is
    // connected but gets none; two listeners on one machine share the group's port.
    void streamModesAgainstMulticastServer() {
        const QHostAddress group = testGroup();
        const quint16 port = freeUdpPort();
        NatNetSimulator sim;
        QString error;
        QVERIFY2(sim.start(simOptions({4, 1, 0, 0}, group, port), &error), qPrintable(error));
        NatNetClient autoClient, multicastClient, unicastClient, second;
        QVERIFY(autoClient.start(clientOptions(sim, StreamMode::Auto)));
        QVERIFY(multicastClient.start(clientOptions(sim, StreamMode::Multicast)));
        QVERIFY(unicastClient.start(clientOptions(sim, StreamMode::Unicast)));
        QVERIFY(second.start(clientOptions(sim, StreamMode::Auto)));
        for (NatNetClient* c : {&autoClient, &multicastClient, &second})
            QTRY_VERIFY_WITH_TIMEOUT(c->framesDecoded() >= 20, 10000);
        QCOMPARE(unicastClient.state(), NatNetClient::State::Connected);
        QCOMPARE(unicastClient.framesDecoded(), quint64(0));
        QVERIFY(!unicastClient.isReceivingMulticast());
        for (NatNetClient* c : {&autoClient, &multicastClient, &second}) {
            QVERIFY(c->isReceivingMulticast());
            QCOMPARE(c->multicastGroup(), group);
            QCOMPARE(c->multicastPort(), port);
            QCOMPARE(c->packetsDropped(), quint64(0));
            QCOMPARE(c->rigidBodyName(1), QStringLiteral("right hand")); // MODELDEF: unicast
        }
        QCOMPARE(sim.clientCount(), 4);
        // Hostile datagrams on the group: counted and dropped, the stream goes on.
        const quint64 before = autoClient.packetsDropped(), frames = autoClient.framesDecoded();
        sim.sendRawToClients(QByteArray("\x07\x00\x10\x00garbage", 11));
        QTRY_VERIFY_WITH_TIMEOUT(autoClient.packetsDropped() > before, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(autoClient.framesDecoded() > frames + 5, 5000);
        // Stopping leaves the group.
        autoClient.stop();
        QVERIFY(!autoClient.isReceivingMulticast());
        QVERIFY(autoClient.multicastGroup().isNull());
    }

    // A unicast server: every mode gets its frames on the command socket (Multicast also joins
    // the default group, where nothing comes).
    void streamModesAgainstUnicastServer() {
        NatNetSimulator sim;
        QVERIFY(sim.start(simOptions({3, 1, 0, 0})));
        for (StreamMode mode : {StreamMode::Auto, StreamMode::Unicast, StreamMode::Multicast}) {
            NatNetClient client;
            NatNetClient::Options o = clientOptions(sim, mode);
            o.multicastGroup = testGroup();
            o.multicastDataPort = freeUdpPort();
            QVERIFY(client.start(o));
            QTRY_VERIFY_WITH_TIMEOUT(client.framesDecoded() >= 10, 10000);
            QCOMPARE(client.isReceivingMulticast(), mode == StreamMode::Multicast);
            if (mode == StreamMode::Multicast) // the server announced 0.0.0.0: the Options' group
                QCOMPARE(client.multicastGroup(), o.multicastGroup);
        }
    }

    // Before 3.0 SERVERINFO announces no group: Auto stays unicast (and gets nothing from a
    // multicast server), Multicast joins the group it is given.
    void preThreeMulticast() {
        const QHostAddress group = testGroup();
        const quint16 port = freeUdpPort();
        NatNetSimulator sim;
        QVERIFY(sim.start(simOptions({2, 9, 0, 0}, group, port)));
        NatNetClient autoClient, multicastClient;
        QVERIFY(autoClient.start(clientOptions(sim, StreamMode::Auto)));
        NatNetClient::Options o = clientOptions(sim, StreamMode::Multicast);
        o.multicastGroup = group;
        o.multicastDataPort = port;
        QVERIFY(multicastClient.start(o));
        QTRY_VERIFY_WITH_TIMEOUT(multicastClient.framesDecoded() >= 20, 10000);
        QCOMPARE(multicastClient.version(), (natnet::Version{2, 9, 0, 0}));
        QCOMPARE(multicastClient.packetsDropped(), quint64(0));
        QCOMPARE(autoClient.state(), NatNetClient::State::Connected);
        QCOMPARE(autoClient.framesDecoded(), quint64(0));
        QVERIFY(!autoClient.isReceivingMulticast());
    }

    void joiningOnAnInterface() {
        const QHostAddress group = testGroup();
        const quint16 port = freeUdpPort();
        NatNetSimulator sim;
        QVERIFY(sim.start(simOptions({4, 2, 0, 0}, group, port)));
        NatNetClient client;
        NatNetClient::Options o = clientOptions(sim, StreamMode::Auto);
        o.interfaceAddress = QHostAddress::LocalHost;
        QVERIFY(client.start(o));
        QTRY_VERIFY_WITH_TIMEOUT(client.framesDecoded() >= 10, 10000);
        // An address no interface has: connected (unicast works), joining fails with a message.
        NatNetClient wrong;
        o.interfaceAddress = QHostAddress(QStringLiteral("127.0.0.2"));
        o.mode = StreamMode::Multicast;
        QVERIFY(wrong.start(o));
        QTRY_COMPARE_WITH_TIMEOUT(wrong.state(), NatNetClient::State::Connected, 5000);
        QVERIFY(!wrong.isReceivingMulticast());
        QVERIFY2(wrong.errorString().contains("no local interface has the address 127.0.0.2"),
                 qPrintable(wrong.errorString()));
    }

    // Like Motive, the simulator streams the version the client asks for in CONNECT when it can.
    void connectVersionIsHonoured() {
        NatNetSimulator sim;
        QVERIFY(sim.start(simOptions({4, 2, 0, 0})));
        NatNetClient old, newest, current;
        NatNetClient::Options o = clientOptions(sim, StreamMode::Auto);
        o.requestedVersion = {3, 1, 0, 0};
        QVERIFY(old.start(o));
        o.requestedVersion = natnet::Version::newestKnown();
        QVERIFY(newest.start(o));
        o.requestedVersion = {4, 1, 0, 0};
        QVERIFY(current.start(o));
        for (NatNetClient* c : {&old, &newest, &current})
            QTRY_VERIFY_WITH_TIMEOUT(c->framesDecoded() >= 10, 10000);
        QCOMPARE(old.version(), (natnet::Version{3, 1, 0, 0}));
        QCOMPARE(newest.version(), (natnet::Version{4, 2, 0, 0}));
        QCOMPARE(current.version(), (natnet::Version{4, 1, 0, 0}));
        QCOMPARE(sim.clientVersion(QHostAddress::LocalHost, old.localPort()),
                 std::optional<natnet::Version>(natnet::Version{3, 1, 0, 0}));
        for (NatNetClient* c : {&old, &newest, &current}) {
            QCOMPARE(c->packetsDropped(), quint64(0)); // each got frames in its own layout
            QCOMPARE(c->rigidBodyName(1), QStringLiteral("right hand"));
        }

        // Newer than the server streams: its own version. An old client's bare "Ping": the same.
        NatNetSimulator older;
        QVERIFY(older.start(simOptions({3, 0, 0, 0})));
        NatNetClient asksMore;
        QVERIFY(asksMore.start(clientOptions(older, StreamMode::Auto))); // asks for 4.2
        QTRY_VERIFY_WITH_TIMEOUT(asksMore.framesDecoded() >= 5, 10000);
        QCOMPARE(asksMore.version(), (natnet::Version{3, 0, 0, 0}));
        QUdpSocket ping;
        QVERIFY(ping.bind(QHostAddress::LocalHost, 0));
        ping.writeDatagram(natnet::encodePacket(natnet::Connect, QByteArray("Ping\0", 5)),
                           QHostAddress::LocalHost, sim.commandPort());
        QTRY_VERIFY_WITH_TIMEOUT(ping.hasPendingDatagrams(), 5000);
        QByteArray reply(4096, Qt::Uninitialized);
        reply.resize(ping.readDatagram(reply.data(), reply.size()));
        const auto packet = natnet::splitPacket(reply);
        QVERIFY(packet && packet->messageId == natnet::ServerInfo);
        QCOMPARE(natnet::decodeServerInfo(packet->payload)->natnetVersion,
                 (natnet::Version{4, 2, 0, 0}));

        // Not followed when told not to.
        NatNetSimulator fixed;
        NatNetSimulator::Options f = simOptions({4, 2, 0, 0});
        f.honourRequestedVersion = false;
        QVERIFY(fixed.start(f));
        NatNetClient c;
        o = clientOptions(fixed, StreamMode::Auto);
        o.requestedVersion = {3, 1, 0, 0};
        QVERIFY(c.start(o));
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), NatNetClient::State::Connected, 5000);
        QCOMPARE(c.version(), (natnet::Version{4, 2, 0, 0}));
    }

    void simulatorRefusesBadOptions() {
        NatNetSimulator sim;
        QString error;
        QVERIFY(!sim.start(simOptions({4, 3, 0, 0}), &error));
        QVERIFY2(error.contains("newest layout known is 4.2"), qPrintable(error));
        QVERIFY(!sim.start(simOptions({4, 1, 0, 0}, QHostAddress(QStringLiteral("10.1.2.3")), 5000),
                           &error));
        QVERIFY2(error.contains("not an IPv4 multicast group"), qPrintable(error));
        QVERIFY(!sim.isRunning());
    }
};

QTEST_GUILESS_MAIN(TestMulticast)
#include "tst_multicast.moc"
