// NatNetClient: the UDP side of the NatNet protocol (handshake, keep-alive, frames, model defs).
#include "input/NatNetClient.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QNetworkDatagram>
#include <QUdpSocket>

namespace input {

using namespace natnet;

namespace {
qint64 nowMs() {
    static const QElapsedTimer timer = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return timer.elapsed();
}
constexpr int kMaxDatagramsPerRead = 512; // bounded work per readyRead
} // namespace

NatNetClient::NatNetClient(QObject* parent) : QObject(parent) {
    qRegisterMetaType<input::natnet::Frame>();
    m_tick.setInterval(100);
    connect(&m_tick, &QTimer::timeout, this, &NatNetClient::onTick);
    m_buffer.resize(70000);
}

NatNetClient::~NatNetClient() {
    stop();
}

quint16 NatNetClient::localPort() const {
    return m_socket ? m_socket->localPort() : 0;
}

bool NatNetClient::start(const Options& options) {
    stop();
    m_options = options;
    m_server = {};
    m_models = {};
    m_rigidBodyNames.clear();
    m_frame.clear();
    m_framesDecoded = m_packetsDropped = 0;
    m_lastDropReason = DecodeError::None;
    m_lastFrameMs = m_rateWindowStartMs = nowMs();
    m_rateWindowFrames = 0;
    m_frameRateHz = 0.0;
    m_stale = false;
    m_socket = new QUdpSocket(this);
    const QHostAddress local = options.server.isLoopback() ? QHostAddress(QHostAddress::LocalHost)
                                                           : QHostAddress(QHostAddress::AnyIPv4);
    if (!m_socket->bind(local, 0)) {
        m_error = m_socket->errorString();
        delete m_socket;
        m_socket = nullptr;
        return false;
    }
    connect(m_socket, &QUdpSocket::readyRead, this, [this] { readSocket(m_socket); });
    if (options.joinMulticast) {
        m_multicast = new QUdpSocket(this);
        if (!m_multicast->bind(QHostAddress(QHostAddress::AnyIPv4), options.multicastDataPort,
                               QUdpSocket::ShareAddress | QUdpSocket::ReuseAddressHint) ||
            !m_multicast->joinMulticastGroup(options.multicastGroup)) {
            m_error = QStringLiteral("multicast: ") + m_multicast->errorString(); // unicast goes on
            delete m_multicast;
            m_multicast = nullptr;
        } else {
            connect(m_multicast, &QUdpSocket::readyRead, this, [this] { readSocket(m_multicast); });
        }
    }
    setState(State::Connecting);
    sendConnect();
    m_tick.start();
    return true;
}

void NatNetClient::stop() {
    m_tick.stop();
    if (m_socket && m_state == State::Connected)
        sendCommand(Disconnect);
    delete m_socket;
    m_socket = nullptr;
    delete m_multicast;
    m_multicast = nullptr;
    m_frameRateHz = 0.0;
    setStale(false);
    if (m_state != State::Idle)
        setState(State::Idle);
}

qint64 NatNetClient::msSinceLastFrame() const {
    return m_state == State::Idle ? -1 : nowMs() - m_lastFrameMs;
}

void NatNetClient::updateRate(qint64 now) {
    const qint64 window = now - m_rateWindowStartMs;
    if (window >= 1000) {
        m_frameRateHz = double(m_rateWindowFrames) * 1000.0 / double(window);
        m_rateWindowFrames = 0;
        m_rateWindowStartMs = now;
    }
}

void NatNetClient::setStale(bool stale) {
    if (stale == m_stale)
        return;
    m_stale = stale;
    emit staleChanged(stale);
}

void NatNetClient::setState(State s) {
    if (s == m_state)
        return;
    m_state = s;
    emit stateChanged(s);
}

void NatNetClient::sendCommand(quint16 messageId, QByteArrayView payload) {
    if (m_socket)
        m_socket->writeDatagram(encodePacket(messageId, payload), m_options.server,
                                m_options.commandPort);
}

void NatNetClient::sendConnect() {
    m_lastConnectMs = nowMs();
    if (m_socket)
        m_socket->writeDatagram(encodeConnect(m_options.requestedVersion), m_options.server,
                                m_options.commandPort);
}

void NatNetClient::onTick() {
    // Datagrams waiting in the socket are not silence: a busy event loop (a long repaint) may run
    // this tick before readyRead; read them first so that neither the stale check nor the silence
    // timeout fires on a stream that is still flowing.
    if (m_socket && m_socket->hasPendingDatagrams())
        readSocket(m_socket);
    if (m_multicast && m_multicast->hasPendingDatagrams())
        readSocket(m_multicast);
    const qint64 now = nowMs();
    updateRate(now);
    setStale(m_state == State::Connected && now - m_lastFrameMs > m_options.staleFrameMs);
    if (m_state == State::Connecting) {
        if (now - m_lastConnectMs >= m_options.connectRetryMs)
            sendConnect();
        return;
    }
    if (m_state != State::Connected)
        return;
    if (now - m_lastPacketMs > m_options.silenceTimeoutMs) {
        setState(State::Connecting);
        sendConnect();
        return;
    }
    if (now - m_lastKeepAliveMs >= m_options.keepAliveMs) {
        m_lastKeepAliveMs = now;
        sendCommand(KeepAlive);
    }
}

void NatNetClient::readSocket(QUdpSocket* socket) {
    for (int i = 0; i < kMaxDatagramsPerRead && socket->hasPendingDatagrams(); ++i) {
        QHostAddress sender;
        const qint64 n = socket->readDatagram(m_buffer.data(), m_buffer.size(), &sender);
        if (n < 0)
            break;
        // Unicast replies and frames come from the server's host (command or data port).
        if (socket == m_socket &&
            !sender.isEqual(m_options.server, QHostAddress::TolerantConversion)) {
            drop(DecodeError::WrongMessage);
            continue;
        }
        processDatagram(QByteArrayView(m_buffer.constData(), n));
    }
}

void NatNetClient::drop(DecodeError reason) {
    ++m_packetsDropped;
    m_lastDropReason = reason;
    emit packetDropped(reason);
}

void NatNetClient::processDatagram(QByteArrayView datagram) {
    DecodeError error = DecodeError::None;
    const std::optional<Packet> packet = splitPacket(datagram, &error);
    if (!packet)
        return drop(error);
    // Only a packet that decodes counts as a sign of life (garbage must not keep a dead server
    // "connected").
    const qint64 now = nowMs();
    switch (packet->messageId) {
    case ServerInfo: {
        const auto info = decodeServerInfo(packet->payload, &error);
        if (!info)
            return drop(error);
        const bool first = m_state != State::Connected;
        m_lastPacketMs = now;
        m_server = *info;
        setState(State::Connected);
        m_lastKeepAliveMs = m_lastPacketMs;
        if (first && m_options.requestModelDefinitions)
            sendCommand(RequestModelDef);
        emit connected(m_server);
        break;
    }
    case ModelDef: {
        if (m_state != State::Connected)
            return drop(DecodeError::WrongMessage);
        const auto defs = decodeModelDef(packet->payload, m_server.natnetVersion, &error);
        if (!defs)
            return drop(error);
        m_lastPacketMs = now;
        m_models = *defs;
        m_rigidBodyNames.clear();
        for (const RigidBodyDescription& d : m_models.rigidBodies)
            m_rigidBodyNames.insert(d.id, d.name);
        emit modelsReceived(m_models);
        break;
    }
    case FrameOfData: {
        if (m_state != State::Connected) // the version is unknown before SERVERINFO
            return drop(DecodeError::UnsupportedVersion);
        error = decodeFrameInto(packet->payload, m_server.natnetVersion, m_frame);
        if (error != DecodeError::None)
            return drop(error);
        ++m_framesDecoded;
        ++m_rateWindowFrames;
        m_lastPacketMs = m_lastFrameMs = now;
        updateRate(now);
        setStale(false);
        if ((m_frame.params & 0x02) && m_options.requestModelDefinitions)
            sendCommand(RequestModelDef); // models changed
        emit frameReceived(m_frame);
        break;
    }
    case Response:
    case MessageString:
    case KeepAlive:
    case UnrecognizedRequest:
        m_lastPacketMs = now; // replies and echoes: nothing to do
        break;
    default:
        return drop(DecodeError::WrongMessage); // no server sends these to a client
    }
}

} // namespace input
