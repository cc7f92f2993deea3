// NatNetClient: the UDP side of the NatNet protocol (handshake, keep-alive, frames, model defs).
#include "input/NatNetClient.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QNetworkDatagram>
#include <QNetworkInterface>
#include <QUdpSocket>

namespace input {

using namespace natnet;

namespace {
/// The interface that has `address` among its IPv4 addresses (invalid when none has).
QNetworkInterface interfaceWithAddress(const QHostAddress& address) {
    for (const QNetworkInterface& iface : QNetworkInterface::allInterfaces())
        for (const QNetworkAddressEntry& entry : iface.addressEntries())
            if (entry.ip().isEqual(address, QHostAddress::TolerantConversion))
                return iface;
    return {};
}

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
    tick_.setInterval(100);
    connect(&tick_, &QTimer::timeout, this, &NatNetClient::onTick);
    buffer_.resize(70000);
}

NatNetClient::~NatNetClient() {
    stop();
}

QString NatNetClient::toString(StreamMode mode) {
    switch (mode) {
    case StreamMode::Auto:
        return QStringLiteral("auto");
    case StreamMode::Multicast:
        return QStringLiteral("multicast");
    case StreamMode::Unicast:
        return QStringLiteral("unicast");
    }
    return {};
}

std::optional<NatNetClient::StreamMode> NatNetClient::streamModeFromString(const QString& text) {
    for (StreamMode m : {StreamMode::Auto, StreamMode::Multicast, StreamMode::Unicast})
        if (text.compare(toString(m), Qt::CaseInsensitive) == 0)
            return m;
    return std::nullopt;
}

void NatNetClient::leaveMulticast() {
    const bool had = multicast_ != nullptr;
    delete multicast_; // closing the socket leaves the group
    multicast_ = nullptr;
    joinedGroup_.clear();
    joinedPort_ = 0;
    if (had)
        emit multicastChanged({}, 0);
}

void NatNetClient::updateMulticast() {
    // Which group the frames come from, by the mode and what the server announced.
    QHostAddress group;
    quint16 port = 0;
    const quint8* a = server_.multicastAddress;
    const bool announced = server_.natnetVersion.atLeast(3, 0) && (a[0] | a[1] | a[2] | a[3]) != 0;
    const QHostAddress announcedGroup(quint32(a[0]) << 24 | quint32(a[1]) << 16 |
                                      quint32(a[2]) << 8 | quint32(a[3]));
    const quint16 announcedPort = server_.dataPort != 0 ? server_.dataPort : kDefaultDataPort;
    switch (options_.mode) {
    case StreamMode::Auto:
        if (announced && server_.isMulticast) {
            group = announcedGroup;
            port = announcedPort;
        }
        break;
    case StreamMode::Multicast:
        group = announced ? announcedGroup : options_.multicastGroup;
        port = announced ? announcedPort : options_.multicastDataPort;
        break;
    case StreamMode::Unicast:
        break;
    }
    if (!group.isNull() && !group.isMulticast()) {
        error_ = QStringLiteral("multicast: the server announced %1, not a multicast group")
                     .arg(group.toString());
        group.clear();
    }
    if (group.isNull()) {
        leaveMulticast();
        return;
    }
    if (multicast_ && joinedGroup_ == group && joinedPort_ == port)
        return; // already there
    leaveMulticast();

    QHostAddress local = options_.interfaceAddress;
    if (local.isNull() && options_.server.isLoopback())
        local = QHostAddress(QHostAddress::LocalHost);
    QNetworkInterface iface;
    if (!local.isNull()) {
        iface = interfaceWithAddress(local);
        if (!iface.isValid()) {
            error_ = QStringLiteral("multicast: no local interface has the address %1")
                         .arg(local.toString());
            return;
        }
    }
    multicast_ = new QUdpSocket(this);
    // Bound to the group itself (Linux): only that group's datagrams arrive, not unicast traffic to
    // the same port; shared, so that several listeners on one machine each get every frame.
#ifdef Q_OS_LINUX
    const QHostAddress bindAddress = group;
#else
    const QHostAddress bindAddress(QHostAddress::AnyIPv4);
#endif
    const bool joined = multicast_->bind(bindAddress, port,
                                         QUdpSocket::ShareAddress | QUdpSocket::ReuseAddressHint) &&
                        (iface.isValid() ? multicast_->joinMulticastGroup(group, iface)
                                         : multicast_->joinMulticastGroup(group));
    if (!joined) {
        error_ = QStringLiteral("multicast: cannot join %1:%2%3: %4")
                     .arg(group.toString())
                     .arg(port)
                     .arg(local.isNull() ? QString() : QStringLiteral(" on ") + local.toString())
                     .arg(multicast_->errorString()); // unicast goes on
        delete multicast_;
        multicast_ = nullptr;
        return;
    }
    multicast_->setReadBufferSize(1 << 20); // bursts of large frames
    joinedGroup_ = group;
    joinedPort_ = port;
    connect(multicast_, &QUdpSocket::readyRead, this, [this] { readSocket(multicast_); });
    emit multicastChanged(group, port);
}

quint16 NatNetClient::localPort() const {
    return socket_ ? socket_->localPort() : 0;
}

bool NatNetClient::start(const Options& options) {
    stop();
    options_ = options;
    server_ = {};
    models_ = {};
    rigidBodyNames_.clear();
    frame_.clear();
    framesDecoded_ = packetsDropped_ = rigidBodiesDropped_ = 0;
    versionRefused_ = false;
    error_.clear();
    lastDropReason_ = DecodeError::None;
    lastFrameMs_ = rateWindowStartMs_ = nowMs();
    rateWindowFrames_ = 0;
    frameRateHz_ = 0.0;
    stale_ = false;
    socket_ = new QUdpSocket(this);
    const QHostAddress local = !options.interfaceAddress.isNull() ? options.interfaceAddress
                               : options.server.isLoopback() ? QHostAddress(QHostAddress::LocalHost)
                                                             : QHostAddress(QHostAddress::AnyIPv4);
    if (!socket_->bind(local, 0)) {
        error_ = socket_->errorString();
        delete socket_;
        socket_ = nullptr;
        return false;
    }
    connect(socket_, &QUdpSocket::readyRead, this, [this] { readSocket(socket_); });
    setState(State::Connecting);
    sendConnect();
    tick_.start();
    return true;
}

void NatNetClient::stop() {
    tick_.stop();
    if (socket_ && state_ == State::Connected)
        sendCommand(Disconnect);
    delete socket_;
    socket_ = nullptr;
    leaveMulticast();
    frameRateHz_ = 0.0;
    setStale(false);
    if (state_ != State::Idle)
        setState(State::Idle);
}

qint64 NatNetClient::msSinceLastFrame() const {
    return state_ == State::Idle ? -1 : nowMs() - lastFrameMs_;
}

void NatNetClient::updateRate(qint64 now) {
    const qint64 window = now - rateWindowStartMs_;
    if (window >= 1000) {
        frameRateHz_ = double(rateWindowFrames_) * 1000.0 / double(window);
        rateWindowFrames_ = 0;
        rateWindowStartMs_ = now;
    }
}

void NatNetClient::setStale(bool stale) {
    if (stale == stale_)
        return;
    stale_ = stale;
    emit staleChanged(stale);
}

void NatNetClient::setState(State s) {
    if (s == state_)
        return;
    state_ = s;
    emit stateChanged(s);
}

void NatNetClient::sendCommand(quint16 messageId, QByteArrayView payload) {
    if (socket_)
        socket_->writeDatagram(encodePacket(messageId, payload), options_.server,
                               options_.commandPort);
}

void NatNetClient::sendConnect() {
    lastConnectMs_ = nowMs();
    if (socket_)
        socket_->writeDatagram(encodeConnect(options_.requestedVersion), options_.server,
                               options_.commandPort);
}

void NatNetClient::onTick() {
    // Datagrams waiting in the socket are not silence: a busy event loop (a long repaint) may run
    // this tick before readyRead; read them first so that neither the stale check nor the silence
    // timeout fires on a stream that is still flowing.
    if (socket_ && socket_->hasPendingDatagrams())
        readSocket(socket_);
    if (multicast_ && multicast_->hasPendingDatagrams())
        readSocket(multicast_);
    const qint64 now = nowMs();
    updateRate(now);
    setStale(state_ == State::Connected && now - lastFrameMs_ > options_.staleFrameMs);
    if (state_ == State::Connecting) {
        if (now - lastConnectMs_ >= options_.connectRetryMs)
            sendConnect();
        return;
    }
    if (state_ != State::Connected)
        return;
    if (now - lastPacketMs_ > options_.silenceTimeoutMs) {
        setState(State::Connecting);
        sendConnect();
        return;
    }
    if (now - lastKeepAliveMs_ >= options_.keepAliveMs) {
        lastKeepAliveMs_ = now;
        sendCommand(KeepAlive);
    }
}

void NatNetClient::readSocket(QUdpSocket* socket) {
    for (int i = 0; i < kMaxDatagramsPerRead && socket->hasPendingDatagrams(); ++i) {
        QHostAddress sender;
        const qint64 n = socket->readDatagram(buffer_.data(), buffer_.size(), &sender);
        if (n < 0)
            break;
        // Unicast replies and frames come from the server's host (command or data port).
        if (socket == socket_ &&
            !sender.isEqual(options_.server, QHostAddress::TolerantConversion)) {
            drop(DecodeError::WrongMessage);
            continue;
        }
        processDatagram(QByteArrayView(buffer_.constData(), n));
    }
}

void NatNetClient::drop(DecodeError reason) {
    ++packetsDropped_;
    lastDropReason_ = reason;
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
        if (!info) {
            if (error == DecodeError::UnsupportedVersion) {
                if (const auto v = serverInfoVersion(packet->payload)) {
                    versionRefused_ = true;
                    error_ = unsupportedVersionText(*v);
                }
            }
            return drop(error);
        }
        const bool first = state_ != State::Connected;
        lastPacketMs_ = now;
        server_ = *info;
        versionRefused_ = false;
        setState(State::Connected);
        updateMulticast();
        lastKeepAliveMs_ = lastPacketMs_;
        if (first && options_.requestModelDefinitions)
            sendCommand(RequestModelDef);
        emit connected(server_);
        break;
    }
    case ModelDef: {
        if (state_ != State::Connected)
            return drop(DecodeError::WrongMessage);
        const auto defs = decodeModelDef(packet->payload, server_.natnetVersion, &error);
        if (!defs)
            return drop(error);
        lastPacketMs_ = now;
        models_ = *defs;
        rigidBodyNames_.clear();
        for (const RigidBodyDescription& d : models_.rigidBodies)
            rigidBodyNames_.insert(d.id, d.name);
        emit modelsReceived(models_);
        break;
    }
    case FrameOfData: {
        if (state_ != State::Connected) // the version is unknown before SERVERINFO
            return drop(DecodeError::UnsupportedVersion);
        error = decodeFrameInto(packet->payload, server_.natnetVersion, frame_);
        if (error != DecodeError::None)
            return drop(error);
        ++framesDecoded_;
        rigidBodiesDropped_ += quint64(frame_.rigidBodiesDropped);
        ++rateWindowFrames_;
        lastPacketMs_ = lastFrameMs_ = now;
        updateRate(now);
        setStale(false);
        if ((frame_.params & 0x02) && options_.requestModelDefinitions)
            sendCommand(RequestModelDef); // models changed
        emit frameReceived(frame_);
        break;
    }
    case Response:
    case MessageString:
    case KeepAlive:
    case UnrecognizedRequest:
        lastPacketMs_ = now; // replies and echoes: nothing to do
        break;
    default:
        return drop(DecodeError::WrongMessage); // no server sends these to a client
    }
}

} // namespace input
