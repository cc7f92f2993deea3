// NatNetClient: connects to an OptiTrack Motive (or natnet-sim) server the way the NatNet SDK does:
// CONNECT to the command port -> SERVERINFO (whose NatNet version decides how frames are parsed),
// REQUEST_MODELDEF for rigid-body names, KEEPALIVE while connected. Frames arrive unicast on the
// command socket or, as Motive streams by default, on a multicast group: in StreamMode::Auto the
// client joins the group and data port that SERVERINFO announces (NatNet >= 3.0) when the server
// says it streams multicast; Multicast joins it whatever the server says (the Options' group for
// servers that announce none); Unicast never joins. The data socket shares its address and port
// (SO_REUSEADDR), so several listeners can run on one machine. Malformed packets are counted and
// dropped. A silent server (no packet for `silenceTimeoutMs`) sends the client back to Connecting,
// where it re-sends CONNECT every `connectRetryMs`. A connected server whose frames stop for
// `staleFrameMs` makes the stream stale (staleChanged): the cursor source reports its cursors lost
// at once instead of holding the last pose until the silence timeout. A server that speaks a
// NatNet version newer than the newest layout known is refused (errorString says which).
#pragma once

#include "input/NatNetCodec.h"

#include <QHash>
#include <QHostAddress>
#include <QObject>
#include <QTimer>

#include <optional>

class QUdpSocket;

namespace input {

class NatNetClient : public QObject {
    Q_OBJECT
public:
    /// How frames are received: as the server says, always from the multicast group, or only
    /// unicast (the command socket).
    enum class StreamMode { Auto, Multicast, Unicast };
    Q_ENUM(StreamMode)
    static QString toString(StreamMode mode); ///< "auto", "multicast", "unicast"
    static std::optional<StreamMode> streamModeFromString(const QString& text);

    struct Options {
        QHostAddress server = QHostAddress(QHostAddress::LocalHost);
        quint16 commandPort = natnet::kDefaultCommandPort;
        /// Sent in CONNECT; Motive (and natnet-sim) stream this version when they can.
        natnet::Version requestedVersion = natnet::Version::newestKnown();
        StreamMode mode = StreamMode::Auto;
        /// Local interface (one of its IPv4 addresses) to join the group on. Null: the loopback
        /// interface for a loopback server, otherwise the one the system routes the group to.
        QHostAddress interfaceAddress;
        /// Group and data port for servers that announce none (NatNet < 3.0) in Multicast mode.
        QHostAddress multicastGroup =
            QHostAddress(QString::fromLatin1(natnet::kDefaultMulticastGroup));
        quint16 multicastDataPort = natnet::kDefaultDataPort;
        int keepAliveMs = 1000;
        int connectRetryMs = 1000;
        int silenceTimeoutMs = 3000;
        int staleFrameMs = 500; ///< connected, but no frame for this long: the stream is stale
        bool requestModelDefinitions = true;
    };
    enum class State { Idle, Connecting, Connected };
    Q_ENUM(State)

    explicit NatNetClient(QObject* parent = nullptr);
    ~NatNetClient() override;

    /// Binds a local UDP socket (ephemeral port) and sends CONNECT. False (see errorString) when
    /// the socket cannot be bound.
    bool start(const Options& options);
    void stop(); ///< sends DISCONNECT when connected, closes the sockets
    State state() const { return state_; }
    /// Why start() failed, why joining the group failed (unicast goes on), or why the server's
    /// version was refused.
    QString errorString() const { return error_; }
    quint16 localPort() const;

    const natnet::ServerDescription& server() const { return server_; }
    natnet::Version version() const { return server_.natnetVersion; }
    const natnet::ModelDefinitions& models() const { return models_; }
    QString rigidBodyName(qint32 id) const { return rigidBodyNames_.value(id); }
    const natnet::Frame& lastFrame() const { return frame_; }

    /// The group and port frames are received from, when joined (null / 0 otherwise).
    QHostAddress multicastGroup() const { return joinedGroup_; }
    quint16 multicastPort() const { return joinedPort_; }
    bool isReceivingMulticast() const { return multicast_ != nullptr; }
    /// A SERVERINFO with a version newer than the newest known one was seen (and refused).
    bool versionRefused() const { return versionRefused_; }

    quint64 framesDecoded() const { return framesDecoded_; }
    /// Rigid bodies left out of decoded frames (a zero quaternion on a tracked body), in total.
    quint64 rigidBodiesDropped() const { return rigidBodiesDropped_; }
    quint64 packetsDropped() const { return packetsDropped_; }
    natnet::DecodeError lastDropReason() const { return lastDropReason_; }
    /// Frames decoded per second, over the last whole second (0 when none arrive).
    double frameRateHz() const { return frameRateHz_; }
    /// Milliseconds since the last decoded frame (since start() when none yet); -1 when idle.
    qint64 msSinceLastFrame() const;
    /// Connected, but no frame for Options::staleFrameMs.
    bool isStale() const { return stale_; }

    /// One datagram as if it arrived on the socket (used by the sockets, tests and the benchmark).
    void processDatagram(QByteArrayView datagram);

signals:
    void connected(const input::natnet::ServerDescription& server);
    /// Joined (or, with a null group, left) the multicast group frames come from.
    void multicastChanged(const QHostAddress& group, quint16 port);
    void stateChanged(input::NatNetClient::State state);
    void frameReceived(const input::natnet::Frame& frame);
    void modelsReceived(const input::natnet::ModelDefinitions& models);
    void packetDropped(input::natnet::DecodeError reason);
    void staleChanged(bool stale);

private:
    void readSocket(QUdpSocket* socket);
    void sendCommand(quint16 messageId, QByteArrayView payload = {});
    void sendConnect();
    void onTick();
    void setState(State s);
    void drop(natnet::DecodeError reason);
    void updateRate(qint64 now);
    void setStale(bool stale);
    void updateMulticast();
    void leaveMulticast();

    Options options_;
    QUdpSocket* socket_ = nullptr;
    QUdpSocket* multicast_ = nullptr;
    QTimer tick_;
    State state_ = State::Idle;
    QString error_;
    natnet::ServerDescription server_;
    natnet::ModelDefinitions models_;
    QHash<qint32, QString> rigidBodyNames_;
    natnet::Frame frame_;
    QByteArray buffer_;
    qint64 lastPacketMs_ = 0, lastKeepAliveMs_ = 0, lastConnectMs_ = 0;
    quint64 framesDecoded_ = 0, packetsDropped_ = 0, rigidBodiesDropped_ = 0;
    QHostAddress joinedGroup_;
    quint16 joinedPort_ = 0;
    bool versionRefused_ = false;
    qint64 lastFrameMs_ = 0, rateWindowStartMs_ = 0;
    quint64 rateWindowFrames_ = 0;
    double frameRateHz_ = 0.0;
    bool stale_ = false;
    natnet::DecodeError lastDropReason_ = natnet::DecodeError::None;
};

} // namespace input
