// The session's tracked input (see DeviceServices.h).
#include "DeviceServices.h"

#include "HeadTrackedView.h"

#include "input/CursorCalibration.h"
#include "input/CursorHub.h"
#include "input/CursorRecording.h"
#include "input/CursorSource.h"
#include "input/HidTransport.h"
#include "input/NatNetClient.h"
#include "input/NatNetCursorSource.h"
#include "input/SpaceMouse.h"
#include "input/WiiMoteDevice.h"
#include "input/WiiMoteProtocol.h"

#include <QHostAddress>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>

namespace app {

namespace {
const QString kCalibrationsKey = QStringLiteral("input/calibrations");
const QString kRightHand = QStringLiteral("right hand");
const QString kLeftHand = QStringLiteral("left hand");
} // namespace

DeviceServices::DeviceServices(QObject* parent) : QObject(parent) {
    hub_ = new input::CursorHub(this);
    mouse_ = new input::ManualCursorSource(QStringLiteral("mouse"));
    hub_->addSource(mouse_);
    QSettings stored;
    draw_ = stored.value(QStringLiteral("input/drawButton"), quint32(input::wiimote::A)).toUInt();
    grasp_ = stored.value(QStringLiteral("input/graspButton"), quint32(input::wiimote::B)).toUInt();
    restoreCalibrations();
    headTracking_ = new HeadTrackedView(*hub_, this);
}

DeviceServices::~DeviceServices() = default;

void DeviceServices::restoreCalibrations() {
    const QJsonObject saved =
        QJsonDocument::fromJson(QSettings().value(kCalibrationsKey).toByteArray()).object();
    for (auto it = saved.begin(); it != saved.end(); ++it) {
        input::CursorCalibration calibration;
        if (calibration.fromJson(it.value().toObject()))
            hub_->setCalibration(it.key(), calibration);
    }
}

void DeviceServices::saveCalibration(const QString& cursor) {
    QSettings settings;
    QJsonObject saved =
        QJsonDocument::fromJson(settings.value(kCalibrationsKey).toByteArray()).object();
    saved.insert(cursor, hub_->calibration(cursor).toJson());
    settings.setValue(kCalibrationsKey, QJsonDocument(saved).toJson(QJsonDocument::Compact));
}

void DeviceServices::setButtons(quint32 draw, quint32 grasp) {
    draw_ = draw;
    grasp_ = grasp;
    QSettings settings;
    settings.setValue(QStringLiteral("input/drawButton"), draw_);
    settings.setValue(QStringLiteral("input/graspButton"), grasp_);
    emit buttonMappingChanged(draw_, grasp_);
}

bool DeviceServices::connectNatNet(const QString& address, quint16 port, QString* error,
                                   const QString& mode, const QString& interfaceAddress) {
    QHostAddress host;
    if (!host.setAddress(address)) {
        *error = tr("'%1' is not an IP address (e.g. 127.0.0.1 or 192.168.1.20)").arg(address);
        return false;
    }
    const auto streamMode = input::NatNetClient::streamModeFromString(mode);
    if (!streamMode) {
        *error = tr("'%1' is not a stream mode (auto, multicast or unicast)").arg(mode);
        return false;
    }
    QHostAddress interfaceHost;
    if (!interfaceAddress.isEmpty() && !interfaceHost.setAddress(interfaceAddress)) {
        *error = tr("'%1' is not an interface address (e.g. 192.168.1.5)").arg(interfaceAddress);
        return false;
    }
    disconnectNatNet();
    natnetSource_ = new input::NatNetCursorSource;
    natnetSource_->mapRigidBodyId(1, kRightHand);
    natnetSource_->mapRigidBodyId(2, kLeftHand);
    // The viewer's head for head-tracked viewing: body 3, or a body Motive calls "head".
    natnetSource_->mapRigidBodyId(3, QStringLiteral("head"));
    natnetSource_->mapRigidBodyName(QStringLiteral("head"), QStringLiteral("head"));
    hub_->addSource(natnetSource_);
    natnet_ = &natnetSource_->client();
    input::NatNetClient::Options options;
    options.server = host;
    options.commandPort = port;
    options.mode = *streamMode;
    options.interfaceAddress = interfaceHost;
    if (!natnet_->start(options)) {
        *error =
            tr("cannot connect to %1:%2: %3").arg(address).arg(port).arg(natnet_->errorString());
        disconnectNatNet();
        return false;
    }
    emit devicesChanged();
    return true;
}

void DeviceServices::disconnectNatNet() {
    if (!natnetSource_)
        return;
    natnet_->stop(); // the source marks its cursors invalid: strokes in progress end cleanly
    hub_->removeSource(natnetSource_);
    natnetSource_ = nullptr;
    natnet_ = nullptr;
    emit devicesChanged();
}

QString DeviceServices::natNetStatusText() const {
    if (!natnet_)
        return tr("not connected");
    using State = input::NatNetClient::State;
    const qint64 silentMs = natnet_->msSinceLastFrame();
    QString state;
    if (natnet_->state() == State::Connected && !natnet_->isStale())
        state = tr("connected · NatNet %1 · %2 Hz")
                    .arg(natnet_->server().natnetVersion.toString())
                    .arg(natnet_->frameRateHz(), 0, 'f', 0);
    else if (natnet_->state() == State::Connected || natnet_->framesDecoded() > 0)
        // The server stopped sending frames (or went away): say so, and for how long.
        state = tr("no data for %1 s%2")
                    .arg(double(silentMs) / 1000.0, 0, 'f', 1)
                    .arg(natnet_->state() == State::Connected ? QString() : tr(" · reconnecting…"));
    else
        state = tr("connecting…");
    if (natnet_->versionRefused())
        return natnet_
            ->errorString(); // "NatNet 4.3 is not supported: the newest layout known is 4.2"
    if (natnet_->isReceivingMulticast())
        state += tr(" · multicast %1:%2")
                     .arg(natnet_->multicastGroup().toString())
                     .arg(natnet_->multicastPort());
    QString text = tr("%1 · %2 frames · %3 dropped")
                       .arg(state)
                       .arg(natnet_->framesDecoded())
                       .arg(natnet_->packetsDropped());
    if (natnet_->rigidBodiesDropped() > 0)
        text += tr(" · %1 lost bodies left out").arg(natnet_->rigidBodiesDropped());
    if (natnet_->packetsDropped() > 0)
        text += tr(" (last: %1)")
                    .arg(QString::fromLatin1(input::natnet::toString(natnet_->lastDropReason())));
    return text;
}

input::WiiMoteDevice* DeviceServices::addWiiMote(std::unique_ptr<input::HidTransport> transport,
                                                 const QString& hand) {
    auto* device = new input::WiiMoteDevice(std::move(transport), hand);
    if (!device->connectFirst()) {
        delete device;
        return nullptr;
    }
    device->setLeds(hand == kRightHand ? 0x10 : 0x20); // LED 1: right hand, LED 2: left
    device->setHotPlug(true);
    hub_->addSource(device);
    wiimotes_.append(device);
    connect(device, &input::WiiMoteDevice::disconnected, this, &DeviceServices::devicesChanged);
    connect(device, &input::WiiMoteDevice::connected, this, &DeviceServices::devicesChanged);
    emit devicesChanged();
    return device;
}

int DeviceServices::findWiiMotes() {
    int found = 0;
    for (const QString& hand : {kRightHand, kLeftHand}) {
        bool taken = false;
        for (input::WiiMoteDevice* d : wiimotes_)
            taken = taken || d->cursorName() == hand;
        if (taken)
            continue;
        if (!addWiiMote(input::makeHidapiTransport(), hand))
            break;
        ++found;
    }
    return found;
}

void DeviceServices::rumble(const QString& cursorName) {
    for (input::WiiMoteDevice* device : wiimotes_)
        if (device->cursorName() == cursorName)
            device->rumble(150);
}

bool DeviceServices::findSpaceMouse() {
    if (spaceMouse_)
        return true;
    // Through spacenavd when the daemon runs (it owns the device then), else hidraw.
    auto* device = new input::SpaceMouseDevice(input::makeHidapiTransport());
    if (!device->connectAuto()) {
        delete device;
        return false;
    }
    hub_->addSource(device);
    spaceMouse_ = true;
    emit devicesChanged();
    return true;
}

bool DeviceServices::startRecording(const QString& path, QString* error) {
    if (!recorder_)
        recorder_ = new input::CursorRecorder(hub_, this);
    if (!recorder_->start(path, error))
        return false;
    emit devicesChanged();
    return true;
}

void DeviceServices::stopRecording() {
    if (recorder_)
        recorder_->stop();
    emit devicesChanged();
}

bool DeviceServices::isRecording() const {
    return recorder_ && recorder_->isRecording();
}

bool DeviceServices::replay(const QString& path, double speed, QString* error) {
    auto* source = new input::ReplayCursorSource;
    if (!source->load(path, error)) {
        delete source;
        return false;
    }
    hub_->addSource(source);
    connect(source, &input::ReplayCursorSource::finished, this,
            [this, source] { hub_->removeSource(source); });
    source->start(speed);
    return true;
}

} // namespace app
