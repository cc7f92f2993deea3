// NatNetSimulator: a NatNet server on loopback (127.0.0.1 only) for work without Motive — the code
// behind `stringsculpt-cli natnet-sim` and the end-to-end tests. It answers CONNECT with SERVERINFO
// for the chosen protocol version, REQUEST_MODELDEF with the script's rigid-body names, tracks
// clients by KEEPALIVE (forgotten after clientTimeoutMs of silence or on DISCONNECT) and streams
// FRAMEOFDATA of the scripted motion at `rateHz` to each client's address, from the data port.
// Port 0 binds ephemeral ports (tests); otherwise the data port is commandPort + 1.
#pragma once

#include "input/NatNetSimScript.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QList>
#include <QObject>
#include <QTimer>

class QUdpSocket;

namespace input {

class NatNetSimulator : public QObject {
    Q_OBJECT
public:
    struct Options {
        quint16 commandPort = natnet::kDefaultCommandPort;
        double rateHz = 120.0; ///< 0: no streaming timer (frames only via sendFrameNow)
        natnet::Version version{4, 1, 0, 0};
        NatNetSimScript script = NatNetSimScript::defaultCircle();
        int clientTimeoutMs = 10000;
        int maxClients = 16;
    };

    explicit NatNetSimulator(QObject* parent = nullptr);
    ~NatNetSimulator() override;

    bool start(const Options& options, QString* error = nullptr);
    void stop();
    bool isRunning() const { return m_command != nullptr; }

    quint16 commandPort() const;
    quint16 dataPort() const;
    int clientCount() const { return int(m_clients.size()); }
    quint64 framesSent() const { return m_framesSent; }
    double elapsedSeconds() const;

    /// Encodes the script at the current time and sends it to every client now.
    void sendFrameNow();
    /// Sends a raw datagram from the data port to every client (tests: hostile packets).
    void sendRawToClients(const QByteArray& datagram);

signals:
    void clientConnected(const QHostAddress& address, quint16 port);

private:
    struct Client {
        QHostAddress address;
        quint16 port;
        qint64 lastSeenMs;
    };
    void readCommands();
    void forgetSilentClients();

    Options m_options;
    QUdpSocket* m_command = nullptr;
    QUdpSocket* m_data = nullptr;
    QTimer m_streamTimer;
    QElapsedTimer m_clock;
    QList<Client> m_clients;
    qint32 m_frameNumber = 0;
    quint64 m_framesSent = 0;
};

} // namespace input
