// NatNetTestSetup: what the NatNet tests over real loopback sockets share — a free UDP port, a
// multicast group nobody else on the machine uses, and simulator options on ephemeral ports
// (tests/input, tests/app). Header-only; needs the input library (Qt Network).
#pragma once

#include "input/NatNetSimulator.h"

#include <QHostAddress>
#include <QRandomGenerator>
#include <QUdpSocket>

namespace natnettest {

/// A currently free UDP port on loopback (bound, read, released).
inline quint16 freeUdpPort() {
    QUdpSocket probe;
    probe.bind(QHostAddress::LocalHost, 0);
    const quint16 port = probe.localPort();
    probe.close();
    return port;
}

/// A multicast group of the administratively scoped range nobody else on this machine uses.
inline QHostAddress testGroup() {
    const quint32 r = QRandomGenerator::global()->bounded(1u, 0xfffeu);
    return QHostAddress((239u << 24) | (255u << 16) | r);
}

/// A simulator on ephemeral ports streaming `version` at 200 Hz, unicast or to `group`:`port`.
inline input::NatNetSimulator::Options
simOptions(input::natnet::Version version, const QHostAddress& group = {}, quint16 port = 0) {
    input::NatNetSimulator::Options o;
    o.commandPort = 0;
    o.rateHz = 200;
    o.version = version;
    o.multicast = !group.isNull();
    if (o.multicast) {
        o.multicastGroup = group;
        o.multicastPort = port;
    }
    return o;
}

} // namespace natnettest
