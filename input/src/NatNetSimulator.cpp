// NatNetSimulator: loopback NatNet server (handshake, model definitions, unicast frame stream).
#include "input/NatNetSimulator.h"

#include "input/NatNetCodec.h"

#include <QUdpSocket>

#include <cmath>

namespace input {

using namespace natnet;

NatNetSimulator::NatNetSimulator(QObject* parent) : QObject(parent) {
    m_streamTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_streamTimer, &QTimer::timeout, this, [this] {
        forgetSilentClients();
        sendFrameNow();
    });
}

NatNetSimulator::~NatNetSimulator() {
    stop();
}

bool NatNetSimulator::start(const Options& options, QString* error) {
    stop();
    auto failed = [&](const QString& why) {
        if (error)
            *error = why;
        stop();
        return false;
    };
    if (!options.version.supported())
        return failed(QStringLiteral("unsupported NatNet version %1 (2.x, 3.x or 4.x)")
                          .arg(options.version.toString()));
    if (!(options.rateHz >= 0.0) || options.rateHz > 10000.0)
        return failed(QStringLiteral("rate must be between 0 and 10000 Hz"));
    m_options = options;
    m_command = new QUdpSocket(this);
    m_data = new QUdpSocket(this);
    const QHostAddress loopback(QHostAddress::LocalHost); // never anything but loopback
    if (!m_command->bind(loopback, options.commandPort))
        return failed(QStringLiteral("cannot bind 127.0.0.1:%1: %2")
                          .arg(options.commandPort)
                          .arg(m_command->errorString()));
    const quint16 dataPort = options.commandPort == 0 ? 0 : quint16(options.commandPort + 1);
    if (!m_data->bind(loopback, dataPort))
        return failed(QStringLiteral("cannot bind data port 127.0.0.1:%1: %2")
                          .arg(dataPort)
                          .arg(m_data->errorString()));
    connect(m_command, &QUdpSocket::readyRead, this, &NatNetSimulator::readCommands);
    m_clock.start();
    m_frameNumber = 0;
    m_framesSent = 0;
    if (options.rateHz > 0.0) {
        m_streamTimer.setInterval(std::max(1, int(std::lround(1000.0 / options.rateHz))));
        m_streamTimer.start();
    }
    return true;
}

void NatNetSimulator::stop() {
    m_streamTimer.stop();
    delete m_command;
    m_command = nullptr;
    delete m_data;
    m_data = nullptr;
    m_clients.clear();
}

quint16 NatNetSimulator::commandPort() const {
    return m_command ? m_command->localPort() : 0;
}

quint16 NatNetSimulator::dataPort() const {
    return m_data ? m_data->localPort() : 0;
}

double NatNetSimulator::elapsedSeconds() const {
    return m_clock.isValid() ? double(m_clock.nsecsElapsed()) * 1e-9 : 0.0;
}

void NatNetSimulator::readCommands() {
    QByteArray buffer(2048, Qt::Uninitialized);
    for (int i = 0; i < 256 && m_command && m_command->hasPendingDatagrams(); ++i) {
        QHostAddress sender;
        quint16 port = 0;
        const qint64 n = m_command->readDatagram(buffer.data(), buffer.size(), &sender, &port);
        if (n < 0 || !sender.isLoopback())
            continue;
        const auto packet = splitPacket(QByteArrayView(buffer.constData(), n));
        if (!packet)
            continue;
        const qint64 now = m_clock.elapsed();
        auto client = std::find_if(m_clients.begin(), m_clients.end(), [&](const Client& c) {
            return c.port == port && c.address.isEqual(sender, QHostAddress::TolerantConversion);
        });
        switch (packet->messageId) {
        case Connect: {
            if (client == m_clients.end()) {
                if (m_clients.size() >= m_options.maxClients)
                    break;
                m_clients.append({sender, port, now});
                emit clientConnected(sender, port);
            } else {
                client->lastSeenMs = now;
            }
            ServerDescription info;
            info.appName = QStringLiteral("StringSculpt natnet-sim");
            info.appVersion[0] = 3;
            info.natnetVersion = m_options.version;
            info.highResClockFrequency = 1'000'000'000ull;
            info.dataPort = m_data->localPort();
            info.isMulticast = false;
            m_command->writeDatagram(encodeServerInfo(info), sender, port);
            break;
        }
        case RequestModelDef:
            if (client != m_clients.end()) {
                client->lastSeenMs = now;
                m_command->writeDatagram(
                    encodeModelDef(m_options.script.modelDefinitions(), m_options.version), sender,
                    port);
            }
            break;
        case KeepAlive:
            if (client != m_clients.end())
                client->lastSeenMs = now;
            break;
        case Disconnect:
            if (client != m_clients.end())
                m_clients.erase(client);
            break;
        case RequestFrameOfData:
            if (client != m_clients.end()) {
                const Frame f = m_options.script.frameAt(elapsedSeconds(), m_frameNumber);
                m_data->writeDatagram(encodeFrame(f, m_options.version), sender, port);
            }
            break;
        default:
            m_command->writeDatagram(encodePacket(UnrecognizedRequest, {}), sender, port);
            break;
        }
    }
}

void NatNetSimulator::forgetSilentClients() {
    const qint64 now = m_clock.elapsed();
    m_clients.removeIf(
        [&](const Client& c) { return now - c.lastSeenMs > m_options.clientTimeoutMs; });
}

void NatNetSimulator::sendFrameNow() {
    if (!m_data || m_clients.isEmpty())
        return;
    Frame f = m_options.script.frameAt(elapsedSeconds(), ++m_frameNumber);
    f.timecode = quint32(m_frameNumber);
    const QByteArray datagram = encodeFrame(f, m_options.version);
    for (const Client& c : std::as_const(m_clients))
        m_data->writeDatagram(datagram, c.address, c.port);
    ++m_framesSent;
}

void NatNetSimulator::sendRawToClients(const QByteArray& datagram) {
    if (!m_data)
        return;
    for (const Client& c : std::as_const(m_clients))
        m_data->writeDatagram(datagram, c.address, c.port);
}

} // namespace input
