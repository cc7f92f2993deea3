// NatNetClient: connects to an OptiTrack Motive (or natnet-sim) server the way the NatNet SDK does:
// CONNECT to the command port -> SERVERINFO (whose NatNet version decides how frames are parsed),
// REQUEST_MODELDEF for rigid-body names, KEEPALIVE while connected, frames received unicast on the
// same socket (and, optionally, from a joined multicast group). Malformed packets are counted and
// dropped. A silent server (no packet for `silenceTimeoutMs`) sends the client back to Connecting,
// where it re-sends CONNECT every `connectRetryMs`. A connected server whose frames stop for
// `staleFrameMs` makes the stream stale (staleChanged): the cursor source reports its cursors lost
// at once instead of holding the last pose until the silence timeout.
#pragma once

#include "input/NatNetCodec.h"

#include <QHash>
#include <QHostAddress>
#include <QObject>
#include <QTimer>

class QUdpSocket;

namespace input {

class NatNetClient : public QObject {
    Q_OBJECT
public:
    struct Options {
        QHostAddress server = QHostAddress(QHostAddress::LocalHost);
        quint16 commandPort = natnet::kDefaultCommandPort;
        natnet::Version requestedVersion{4, 1, 0, 0};
        bool joinMulticast = false; ///< optional; unicast always works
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
    State state() const { return m_state; }
    QString errorString() const { return m_error; }
    quint16 localPort() const;

    const natnet::ServerDescription& server() const { return m_server; }
    natnet::Version version() const { return m_server.natnetVersion; }
    const natnet::ModelDefinitions& models() const { return m_models; }
    QString rigidBodyName(qint32 id) const { return m_rigidBodyNames.value(id); }
    const natnet::Frame& lastFrame() const { return m_frame; }

    quint64 framesDecoded() const { return m_framesDecoded; }
    quint64 packetsDropped() const { return m_packetsDropped; }
    natnet::DecodeError lastDropReason() const { return m_lastDropReason; }
    /// Frames decoded per second, over the last whole second (0 when none arrive).
    double frameRateHz() const { return m_frameRateHz; }
    /// Milliseconds since the last decoded frame (since start() when none yet); -1 when idle.
    qint64 msSinceLastFrame() const;
    /// Connected, but no frame for Options::staleFrameMs.
    bool isStale() const { return m_stale; }

    /// One datagram as if it arrived on the socket (used by the sockets, tests and the benchmark).
    void processDatagram(QByteArrayView datagram);

signals:
    void connected(const input::natnet::ServerDescription& server);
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

    Options m_options;
    QUdpSocket* m_socket = nullptr;
    QUdpSocket* m_multicast = nullptr;
    QTimer m_tick;
    State m_state = State::Idle;
    QString m_error;
    natnet::ServerDescription m_server;
    natnet::ModelDefinitions m_models;
    QHash<qint32, QString> m_rigidBodyNames;
    natnet::Frame m_frame;
    QByteArray m_buffer;
    qint64 m_lastPacketMs = 0, m_lastKeepAliveMs = 0, m_lastConnectMs = 0;
    quint64 m_framesDecoded = 0, m_packetsDropped = 0;
    qint64 m_lastFrameMs = 0, m_rateWindowStartMs = 0;
    quint64 m_rateWindowFrames = 0;
    double m_frameRateHz = 0.0;
    bool m_stale = false;
    natnet::DecodeError m_lastDropReason = natnet::DecodeError::None;
};

} // namespace input
