// NatNetSimulator: loopback NatNet server (handshake, model definitions, unicast frame stream).
#include "input/NatNetSimulator.h"

#include "input/NatNetCodec.h"

#include <QNetworkInterface>
#include <QUdpSocket>
#include <QVariant>

#include <cmath>

namespace input {

using namespace natnet;

NatNetSimulator::NatNetSimulator(QObject* parent) : QObject(parent) {
    streamTimer_.setTimerType(Qt::PreciseTimer);
    connect(&streamTimer_, &QTimer::timeout, this, [this] {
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
        return failed(unsupportedVersionText(options.version));
    if (options.multicast && !options.multicastGroup.isMulticast())
        return failed(QStringLiteral("%1 is not an IPv4 multicast group (224.0.0.0/4)")
                          .arg(options.multicastGroup.toString()));
    if (options.multicast && options.multicastPort == 0)
        return failed(QStringLiteral("the multicast port must not be 0"));
    if (!(options.rateHz >= 0.0) || options.rateHz > 10000.0)
        return failed(QStringLiteral("rate must be between 0 and 10000 Hz"));
    options_ = options;
    command_ = new QUdpSocket(this);
    data_ = new QUdpSocket(this);
    const QHostAddress loopback(QHostAddress::LocalHost); // never anything but loopback
    if (!command_->bind(loopback, options.commandPort))
        return failed(QStringLiteral("cannot bind 127.0.0.1:%1: %2")
                          .arg(options.commandPort)
                          .arg(command_->errorString()));
    const quint16 dataPort = options.commandPort == 0 ? 0 : quint16(options.commandPort + 1);
    if (!data_->bind(loopback, dataPort))
        return failed(QStringLiteral("cannot bind data port 127.0.0.1:%1: %2")
                          .arg(dataPort)
                          .arg(data_->errorString()));
    if (options.multicast) {
        // Out of the loopback interface, looped back to the listeners on this machine.
        data_->setSocketOption(QAbstractSocket::MulticastLoopbackOption, QVariant(1));
        data_->setSocketOption(QAbstractSocket::MulticastTtlOption, QVariant(1));
        for (const QNetworkInterface& iface : QNetworkInterface::allInterfaces())
            if (iface.flags().testFlag(QNetworkInterface::IsLoopBack))
                for (const QNetworkAddressEntry& e : iface.addressEntries())
                    if (e.ip() == loopback)
                        data_->setMulticastInterface(iface);
    }
    connect(command_, &QUdpSocket::readyRead, this, &NatNetSimulator::readCommands);
    streamVersion_ = options.version;
    clock_.start();
    frameNumber_ = 0;
    framesSent_ = 0;
    if (options.rateHz > 0.0) {
        streamTimer_.setInterval(std::max(1, int(std::lround(1000.0 / options.rateHz))));
        streamTimer_.start();
    }
    return true;
}

void NatNetSimulator::stop() {
    streamTimer_.stop();
    delete command_;
    command_ = nullptr;
    delete data_;
    data_ = nullptr;
    clients_.clear();
}

quint16 NatNetSimulator::commandPort() const {
    return command_ ? command_->localPort() : 0;
}

quint16 NatNetSimulator::dataPort() const {
    return data_ ? data_->localPort() : 0;
}

double NatNetSimulator::elapsedSeconds() const {
    return clock_.isValid() ? double(clock_.nsecsElapsed()) * 1e-9 : 0.0;
}

void NatNetSimulator::readCommands() {
    QByteArray buffer(2048, Qt::Uninitialized);
    for (int i = 0; i < 256 && command_ && command_->hasPendingDatagrams(); ++i) {
        QHostAddress sender;
        quint16 port = 0;
        const qint64 n = command_->readDatagram(buffer.data(), buffer.size(), &sender, &port);
        if (n < 0 || !sender.isLoopback())
            continue;
        const auto packet = splitPacket(QByteArrayView(buffer.constData(), n));
        if (!packet)
            continue;
        const qint64 now = clock_.elapsed();
        auto client = std::find_if(clients_.begin(), clients_.end(), [&](const Client& c) {
            return c.port == port && c.address.isEqual(sender, QHostAddress::TolerantConversion);
        });
        switch (packet->messageId) {
        case Connect: {
            const Version version = versionFor(packet->payload);
            if (client == clients_.end()) {
                if (clients_.size() >= options_.maxClients)
                    break;
                clients_.append({sender, port, now, version});
                client = clients_.end() - 1;
                emit clientConnected(sender, port);
            } else {
                client->lastSeenMs = now;
                client->version = version;
            }
            streamVersion_ = version; // the multicast stream follows the latest request
            ServerDescription info;
            info.appName = options_.appName;
            info.appVersion[0] = 3;
            info.natnetVersion = version;
            info.highResClockFrequency = 1'000'000'000ull;
            info.isMulticast = options_.multicast;
            if (options_.multicast) {
                info.dataPort = options_.multicastPort;
                const quint32 g = options_.multicastGroup.toIPv4Address();
                for (int k = 0; k < 4; ++k)
                    info.multicastAddress[k] = quint8(g >> (24 - 8 * k));
            } else {
                info.dataPort = data_->localPort();
            }
            command_->writeDatagram(encodeServerInfo(info), sender, port);
            break;
        }
        case RequestModelDef:
            if (client != clients_.end()) {
                client->lastSeenMs = now;
                command_->writeDatagram(
                    encodeModelDef(options_.script.modelDefinitions(), client->version), sender,
                    port);
            }
            break;
        case KeepAlive:
            if (client != clients_.end())
                client->lastSeenMs = now;
            break;
        case Disconnect:
            if (client != clients_.end())
                clients_.erase(client);
            break;
        case RequestFrameOfData:
            if (client != clients_.end()) {
                const Frame f = options_.script.frameAt(elapsedSeconds(), frameNumber_);
                data_->writeDatagram(encodeFrame(f, client->version), sender, port);
            }
            break;
        default:
            command_->writeDatagram(encodePacket(UnrecognizedRequest, {}), sender, port);
            break;
        }
    }
}

void NatNetSimulator::forgetSilentClients() {
    const qint64 now = clock_.elapsed();
    clients_.removeIf(
        [&](const Client& c) { return now - c.lastSeenMs > options_.clientTimeoutMs; });
}

Version NatNetSimulator::versionFor(QByteArrayView connectPayload) const {
    const std::optional<Version> requested = decodeConnectVersion(connectPayload);
    if (!options_.honourRequestedVersion || !requested || !requested->supported())
        return options_.version;
    const Version& max = options_.version;
    const bool newer = requested->major > max.major ||
                       (requested->major == max.major && requested->minor > max.minor);
    return newer ? options_.version : Version{requested->major, requested->minor, 0, 0};
}

std::optional<Version> NatNetSimulator::clientVersion(const QHostAddress& address,
                                                      quint16 port) const {
    for (const Client& c : clients_)
        if (c.port == port && c.address.isEqual(address, QHostAddress::TolerantConversion))
            return c.version;
    return std::nullopt;
}

void NatNetSimulator::sendFrameNow() {
    if (!data_ || (clients_.isEmpty() && !options_.multicast))
        return;
    Frame f = options_.script.frameAt(elapsedSeconds(), ++frameNumber_);
    f.timecode = quint32(frameNumber_);
    if (options_.multicast) {
        data_->writeDatagram(encodeFrame(f, streamVersion_), options_.multicastGroup,
                             options_.multicastPort);
    } else {
        // One encoding per version in use (clients usually share one).
        std::vector<std::pair<Version, QByteArray>> encoded;
        for (const Client& c : std::as_const(clients_)) {
            auto it = std::find_if(encoded.begin(), encoded.end(),
                                   [&](const auto& e) { return e.first == c.version; });
            if (it == encoded.end())
                it = encoded.insert(encoded.end(), {c.version, encodeFrame(f, c.version)});
            data_->writeDatagram(it->second, c.address, c.port);
        }
    }
    ++framesSent_;
}

void NatNetSimulator::sendRawToClients(const QByteArray& datagram) {
    if (!data_)
        return;
    if (options_.multicast)
        data_->writeDatagram(datagram, options_.multicastGroup, options_.multicastPort);
    else
        for (const Client& c : std::as_const(clients_))
            data_->writeDatagram(datagram, c.address, c.port);
}

} // namespace input
