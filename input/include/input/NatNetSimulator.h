// NatNetSimulator: a NatNet server on loopback (127.0.0.1 only) for work without Motive — the code
// behind `stringsculpt-cli natnet-sim` and the end-to-end tests. It answers CONNECT with
// SERVERINFO, REQUEST_MODELDEF with the script's rigid-body names, tracks clients by KEEPALIVE
// (forgotten after clientTimeoutMs of silence or on DISCONNECT) and streams FRAMEOFDATA of the
// scripted motion at `rateHz`, from the data port: unicast to each client's address, or, with
// `multicast`, the way Motive does by default: one datagram per frame to the group and port that
// SERVERINFO announces (sent on the loopback interface with IP_MULTICAST_LOOP, so listeners on this
// machine get it), whether or not a client has connected. Like Motive, it streams the bitstream
// version a client requests in CONNECT (SDK 4.x clients send one) when it is a known one no newer
// than Options::version; older clients get Options::version. Unicast clients each get their own
// version; the multicast stream takes the version of the latest CONNECT.
// Port 0 binds ephemeral ports (tests); otherwise the data port is commandPort + 1.
#pragma once

#include "input/NatNetSimScript.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QList>
#include <QObject>
#include <QTimer>

#include <optional>

class QUdpSocket;

namespace input {

class NatNetSimulator : public QObject {
    Q_OBJECT
public:
    struct Options {
        quint16 commandPort = natnet::kDefaultCommandPort;
        double rateHz = 120.0; ///< 0: no streaming timer (frames only via sendFrameNow)
        natnet::Version version{4, 1, 0, 0}; ///< the newest it streams (2.0 .. newestKnown())
        bool honourRequestedVersion = true;  ///< a CONNECT's version request is followed
        bool multicast = false;
        QHostAddress multicastGroup =
            QHostAddress(QString::fromLatin1(natnet::kDefaultMulticastGroup));
        quint16 multicastPort = natnet::kDefaultDataPort;
        NatNetSimScript script = NatNetSimScript::defaultCircle();
        int clientTimeoutMs = 10000;
        /// SERVERINFO's application name ("Motive" makes the editor assume Motive's units).
        QString appName = QStringLiteral("StringSculpt natnet-sim");
        int maxClients = 16;
    };

    explicit NatNetSimulator(QObject* parent = nullptr);
    ~NatNetSimulator() override;

    bool start(const Options& options, QString* error = nullptr);
    void stop();
    bool isRunning() const { return command_ != nullptr; }

    quint16 commandPort() const;
    quint16 dataPort() const;
    int clientCount() const { return int(clients_.size()); }
    quint64 framesSent() const { return framesSent_; }
    /// The version of the multicast stream (the latest CONNECT's), or Options::version.
    natnet::Version streamVersion() const { return streamVersion_; }
    /// The version the client at address:port was answered with (nullopt: not a client).
    std::optional<natnet::Version> clientVersion(const QHostAddress& address, quint16 port) const;
    double elapsedSeconds() const;

    /// Encodes the script at the current time and sends it to every client now.
    void sendFrameNow();
    /// Sends a raw datagram from the data port to every client, and to the group when
    /// multicasting (tests: hostile packets).
    void sendRawToClients(const QByteArray& datagram);

signals:
    void clientConnected(const QHostAddress& address, quint16 port);

private:
    struct Client {
        QHostAddress address;
        quint16 port;
        qint64 lastSeenMs;
        natnet::Version version;
    };
    natnet::Version versionFor(QByteArrayView connectPayload) const;
    void readCommands();
    void forgetSilentClients();

    Options options_;
    QUdpSocket* command_ = nullptr;
    QUdpSocket* data_ = nullptr;
    QTimer streamTimer_;
    QElapsedTimer clock_;
    QList<Client> clients_;
    qint32 frameNumber_ = 0;
    quint64 framesSent_ = 0;
    natnet::Version streamVersion_;
};

} // namespace input
