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

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QHostAddress>
#include <QJsonDocument>
#include <QJsonObject>
#include <QKeyEvent>
#include <QSettings>

namespace app {

namespace {
const QString kCalibrationsKey = QStringLiteral("input/calibrations");
const QString kRightHand = QStringLiteral("right hand");
const QString kLeftHand = QStringLiteral("left hand");
const QString kHead = QStringLiteral("head");
const QString kTrigger = QStringLiteral("trigger");
const QString kBodiesKey = QStringLiteral("input/natnetBodies");
const QString kTriggerGroup = QStringLiteral("input/trigger/");
} // namespace

DeviceServices::DeviceServices(QObject* parent) : QObject(parent) {
    hub_ = new input::CursorHub(this);
    mouse_ = new input::ManualCursorSource(QStringLiteral("mouse"));
    hub_->addSource(mouse_);
    QSettings stored;
    draw_ = stored.value(QStringLiteral("input/drawButton"), quint32(input::wiimote::A)).toUInt();
    grasp_ = stored.value(QStringLiteral("input/graspButton"), quint32(input::wiimote::B)).toUInt();
    restoreCalibrations();
    restoreTriggers();
    headTracking_ = new HeadTrackedView(*hub_, this);
    // Queued: a gesture's hold is set after the hub has finished the update that caused it.
    connect(hub_, &input::CursorHub::cursorUpdated, this, &DeviceServices::onCursorUpdated,
            Qt::QueuedConnection);
    if (QCoreApplication::instance())
        QCoreApplication::instance()->installEventFilter(this); // the trigger key, window-wide
}

DeviceServices::~DeviceServices() {
    if (QCoreApplication::instance())
        QCoreApplication::instance()->removeEventFilter(this);
}

// --- Triggers ---------------------------------------------------------------------------------

void DeviceServices::restoreTriggers() {
    QSettings s;
    triggerCursor_ = s.value(kTriggerGroup + QStringLiteral("cursor"), kRightHand).toString();
    triggerKey_ = s.value(kTriggerGroup + QStringLiteral("key"), kDefaultTriggerKey).toInt();
    GestureSettings g;
    g.dwell = s.value(kTriggerGroup + QStringLiteral("dwell"), false).toBool();
    g.dwellSettings.radiusMm =
        s.value(kTriggerGroup + QStringLiteral("dwellRadiusMm"), g.dwellSettings.radiusMm)
            .toDouble();
    g.dwellSettings.holdS =
        s.value(kTriggerGroup + QStringLiteral("dwellHoldS"), g.dwellSettings.holdS).toDouble();
    g.pinch = s.value(kTriggerGroup + QStringLiteral("pinch"), false).toBool();
    g.pinchWith = s.value(kTriggerGroup + QStringLiteral("pinchWith"), g.pinchWith).toString();
    g.pinchSettings.pressMm =
        s.value(kTriggerGroup + QStringLiteral("pinchMm"), g.pinchSettings.pressMm).toDouble();
    g.pinchSettings.releaseMm = std::max(g.pinchSettings.pressMm * 1.5, g.pinchSettings.pressMm);
    if (!dwell_.setSettings(g.dwellSettings) || !pinch_.setSettings(g.pinchSettings))
        g = GestureSettings{}; // unreadable settings: the defaults
    gestures_ = g;
    dwell_.setSettings(gestures_.dwellSettings);
    pinch_.setSettings(gestures_.pinchSettings);
}

void DeviceServices::setTriggerCursor(const QString& cursor) {
    if (cursor.isEmpty() || cursor == triggerCursor_)
        return;
    for (const QString& holder : {QStringLiteral("key"), QStringLiteral("toggle"),
                                  QStringLiteral("dwell"), QStringLiteral("pinch")})
        hub_->setActionHeld(triggerCursor_, kTrigger, holder, false);
    triggerCursor_ = cursor;
    dwell_.reset();
    pinch_.reset();
    QSettings().setValue(kTriggerGroup + QStringLiteral("cursor"), cursor);
    emit triggersChanged();
}

void DeviceServices::setTriggerKey(int key) {
    if (key <= 0 || key == Qt::Key_unknown || key == triggerKey_)
        return;
    hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("key"), false);
    triggerKey_ = key;
    QSettings().setValue(kTriggerGroup + QStringLiteral("key"), key);
    emit triggersChanged();
}

bool DeviceServices::strokeToggle() const {
    return hub_->isActionHeldBy(triggerCursor_, kTrigger, QStringLiteral("toggle"));
}

void DeviceServices::setStrokeToggle(bool on) {
    if (on == strokeToggle())
        return;
    hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("toggle"), on);
    emit triggersChanged();
}

bool DeviceServices::setGestures(const GestureSettings& settings, QString* error) {
    input::DwellDetector dwell;
    input::PinchDetector pinch;
    GestureSettings g = settings;
    g.pinchSettings.releaseMm = std::max(g.pinchSettings.releaseMm, g.pinchSettings.pressMm);
    if (!dwell.setSettings(g.dwellSettings)) {
        if (error)
            *error = tr("The dwell radius and time must be positive.");
        return false;
    }
    if (!pinch.setSettings(g.pinchSettings)) {
        if (error)
            *error = tr("The pinch distance must be positive.");
        return false;
    }
    gestures_ = g;
    dwell_.setSettings(g.dwellSettings);
    pinch_.setSettings(g.pinchSettings);
    if (!g.dwell) {
        dwell_.reset();
        hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("dwell"), false);
    }
    if (!g.pinch) {
        pinch_.reset();
        hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("pinch"), false);
    }
    QSettings s;
    s.setValue(kTriggerGroup + QStringLiteral("dwell"), g.dwell);
    s.setValue(kTriggerGroup + QStringLiteral("dwellRadiusMm"), g.dwellSettings.radiusMm);
    s.setValue(kTriggerGroup + QStringLiteral("dwellHoldS"), g.dwellSettings.holdS);
    s.setValue(kTriggerGroup + QStringLiteral("pinch"), g.pinch);
    s.setValue(kTriggerGroup + QStringLiteral("pinchWith"), g.pinchWith);
    s.setValue(kTriggerGroup + QStringLiteral("pinchMm"), g.pinchSettings.pressMm);
    emit triggersChanged();
    return true;
}

double DeviceServices::dwellStillSeconds() const {
    return gestures_.dwell ? dwell_.stillSeconds(input::CursorHub::nowUs()) : 0.0;
}

void DeviceServices::onCursorUpdated(const QString& name) {
    if (gestures_.dwell && name == triggerCursor_) {
        const auto state = hub_->state(name);
        if (state) {
            const auto edge = dwell_.update(state->position, state->timestampUs, state->valid);
            if (edge != input::DwellDetector::Edge::None)
                hub_->setActionHeld(name, kTrigger, QStringLiteral("dwell"),
                                    edge == input::DwellDetector::Edge::Pressed);
        }
    }
    if (gestures_.pinch && (name == triggerCursor_ || name == gestures_.pinchWith)) {
        const auto a = hub_->state(triggerCursor_);
        const auto b = hub_->state(gestures_.pinchWith);
        if (a && b) {
            const auto edge = pinch_.update(a->position, a->valid, b->position, b->valid);
            if (edge != input::PinchDetector::Edge::None)
                hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("pinch"),
                                    edge == input::PinchDetector::Edge::Pressed);
        }
    }
}

bool DeviceServices::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease) {
        auto* key = static_cast<QKeyEvent*>(event);
        // Typing in a text or number field (or choosing a new trigger key) is not a trigger.
        const bool typing = watched->inherits("QLineEdit") || watched->inherits("QTextEdit") ||
                            watched->inherits("QPlainTextEdit") ||
                            watched->inherits("QAbstractSpinBox") ||
                            watched->inherits("QKeySequenceEdit");
        if (key->key() == triggerKey_ && !typing) {
            if (!key->isAutoRepeat())
                hub_->setActionHeld(triggerCursor_, kTrigger, QStringLiteral("key"),
                                    event->type() == QEvent::KeyPress);
            return true; // the trigger key does nothing else
        }
    }
    return QObject::eventFilter(watched, event);
}

// --- Rigid bodies -----------------------------------------------------------------------------

QStringList DeviceServices::trackedCursors() {
    return {kRightHand, kLeftHand, kHead};
}

QList<input::NatNetCursorSource::BodyInfo> DeviceServices::natNetBodies() const {
    return natnetSource_ ? natnetSource_->bodies() : QList<input::NatNetCursorSource::BodyInfo>{};
}

QString DeviceServices::serverKey() const {
    return QStringLiteral("%1:%2").arg(natnetAddress_).arg(natnetPort_);
}

void DeviceServices::restoreAssignments() {
    using Ref = input::NatNetCursorSource::BodyRef;
    natnetSource_->assignBody(kRightHand, Ref{QString(), 1});
    natnetSource_->assignBody(kLeftHand, Ref{QString(), 2});
    natnetSource_->assignBody(kHead, Ref{kHead, 3});
    const QJsonObject saved = QJsonDocument::fromJson(QSettings().value(kBodiesKey).toByteArray())
                                  .object()
                                  .value(serverKey())
                                  .toObject();
    for (auto it = saved.begin(); it != saved.end(); ++it) {
        const QJsonObject o = it.value().toObject();
        const Ref ref{o.value(QStringLiteral("name")).toString(),
                      o.value(QStringLiteral("id")).toInt(-1)};
        natnetSource_->assignBody(it.key(), ref);
    }
}

void DeviceServices::assignBody(const QString& cursor,
                                const input::NatNetCursorSource::BodyRef& body) {
    if (!natnetSource_ || cursor.isEmpty())
        return;
    natnetSource_->assignBody(cursor, body);
    QSettings settings;
    QJsonObject all = QJsonDocument::fromJson(settings.value(kBodiesKey).toByteArray()).object();
    QJsonObject server = all.value(serverKey()).toObject();
    server.insert(
        cursor, QJsonObject{{QStringLiteral("name"), body.name}, {QStringLiteral("id"), body.id}});
    all.insert(serverKey(), server);
    settings.setValue(kBodiesKey, QJsonDocument(all).toJson(QJsonDocument::Compact));
    emit bodiesChanged();
}

input::NatNetCursorSource::BodyRef DeviceServices::assignedBody(const QString& cursor) const {
    return natnetSource_ ? natnetSource_->assignedBody(cursor)
                         : input::NatNetCursorSource::BodyRef{};
}

QString DeviceServices::cursorProblem(const QString& cursor) const {
    if (!natnetSource_ || !natnet_ || natnet_->framesDecoded() == 0)
        return QString();
    const QString problem = natnetSource_->cursorProblem(cursor);
    return problem.isEmpty() ? QString() : tr("%1: %2").arg(cursor, problem);
}

void DeviceServices::onServerInfo(const QString& appName) {
    motive_ = appName.contains(QLatin1String("Motive"), Qt::CaseInsensitive);
    if (!motive_)
        return;
    // Motive streams metres, Y up: cursors without a calibration of their own get that.
    for (const QString& cursor : trackedCursors())
        if (!hub_->hasCalibration(cursor))
            hub_->setCalibration(cursor, input::CursorCalibration::optiTrackYUpMetres());
    emit devicesChanged();
}

// --- Calibration ------------------------------------------------------------------------------

std::optional<Eigen::Vector3d> DeviceServices::trackingTip(const QString& cursor,
                                                           QString* error) const {
    const auto state = hub_->state(cursor);
    if (!state || !state->valid) {
        if (error)
            *error = tr("'%1' is not tracked: hold the body in view of the cameras.").arg(cursor);
        return std::nullopt;
    }
    // The hub's state is in scene mm; its calibration gives back the tip in tracking space.
    return hub_->calibration(cursor).toTracking(state->position);
}

bool DeviceServices::setOriginHere(const QString& cursor, QString* error) {
    const auto tip = trackingTip(cursor, error);
    if (!tip)
        return false;
    hub_->setCalibration(cursor, hub_->calibration(cursor).withOrigin(*tip));
    saveCalibration(cursor);
    emit devicesChanged();
    return true;
}

bool DeviceServices::captureAlignmentPoint(const QString& cursor, int index, QString* error) {
    if (index < 0 || index > 2) {
        if (error)
            *error = tr("There are three alignment points (origin, +x, +y).");
        return false;
    }
    const auto tip = trackingTip(cursor, error);
    if (!tip)
        return false;
    auto& points = alignment_[cursor];
    points[size_t(index)] = *tip;
    if (!points[0] || !points[1] || !points[2])
        return true;
    QString why;
    const auto c = input::CursorCalibration::fromThreePoints(*points[0], *points[1], *points[2],
                                                             hub_->calibration(cursor), &why);
    if (!c) {
        points[size_t(index)].reset(); // capture that one again
        if (error)
            *error = tr("Calibration unchanged: %1.").arg(why);
        return false;
    }
    hub_->setCalibration(cursor, *c);
    saveCalibration(cursor);
    alignment_.remove(cursor);
    emit devicesChanged();
    return true;
}

std::array<bool, 3> DeviceServices::alignmentPointsCaptured(const QString& cursor) const {
    const auto it = alignment_.constFind(cursor);
    if (it == alignment_.constEnd())
        return {false, false, false};
    return {bool((*it)[0]), bool((*it)[1]), bool((*it)[2])};
}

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
    natnetAddress_ = host.toString();
    natnetPort_ = port;
    motive_ = false;
    // Each cursor follows the body assigned to it for this server (by Motive name, falling back
    // to the id); defaults: body 1 the right hand, 2 the left, the head "head" or 3.
    restoreAssignments();
    connect(natnetSource_, &input::NatNetCursorSource::bodiesChanged, this,
            &DeviceServices::bodiesChanged);
    hub_->addSource(natnetSource_);
    natnet_ = &natnetSource_->client();
    connect(
        natnet_, &input::NatNetClient::connected, this,
        [this](const input::natnet::ServerDescription& server) { onServerInfo(server.appName); });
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

const QString DeviceServices::kRecordingSuffix = QStringLiteral(".cursors.jsonl");

bool DeviceServices::startRecording(const QString& path, QString* error) {
    if (path.trimmed().isEmpty()) {
        if (error)
            *error = tr("No file name given for the recording");
        return false;
    }
    // A name typed without an extension gets the one File → Replay Input lists.
    QString file = path;
    if (QFileInfo(file).suffix().isEmpty()) {
        if (file.endsWith(QLatin1Char('.')))
            file.chop(1);
        file += kRecordingSuffix;
    }
    if (!recorder_)
        recorder_ = new input::CursorRecorder(hub_, this);
    if (!recorder_->start(file, error))
        return false;
    recordingPath_ = file;
    recordingStartedMs_ = QDateTime::currentMSecsSinceEpoch();
    emit recordingChanged(true);
    emit devicesChanged();
    return true;
}

void DeviceServices::stopRecording() {
    const bool was = isRecording();
    if (recorder_)
        recorder_->stop();
    if (was)
        emit recordingChanged(false);
    emit devicesChanged();
}

bool DeviceServices::isRecording() const {
    return recorder_ && recorder_->isRecording();
}

quint64 DeviceServices::recordedCount() const {
    return recorder_ ? recorder_->recordedCount() : 0;
}

qint64 DeviceServices::recordingElapsedMs() const {
    return isRecording() ? QDateTime::currentMSecsSinceEpoch() - recordingStartedMs_ : 0;
}

QString DeviceServices::replayCursorName(const QString& recordedName) {
    return QStringLiteral("replay: ") + recordedName;
}

bool DeviceServices::replay(const QString& path, double speed, QString* error) {
    auto* source = new input::ReplayCursorSource;
    if (!source->load(path, error)) {
        delete source;
        return false;
    }
    if (source->updates().empty()) {
        if (error)
            *error = tr("%1 holds no cursor updates").arg(QFileInfo(path).fileName());
        delete source;
        return false;
    }
    stopReplay();
    // Cursors of its own: a live hand of the same name keeps its cursor. A recorded mouse's
    // buttons become the hands' draw and grasp buttons (only the live mouse has the mouse's).
    std::vector<input::RecordedUpdate> updates = source->updates();
    QStringList names;
    for (input::RecordedUpdate& u : updates) {
        if (u.state.name == QLatin1String("mouse")) {
            quint32 mapped = 0;
            if (u.state.buttons & input::buttons::Primary)
                mapped |= draw_;
            if (u.state.buttons & input::buttons::Secondary)
                mapped |= grasp_;
            u.state.buttons = mapped;
        }
        u.state.name = replayCursorName(u.state.name);
        if (!names.contains(u.state.name))
            names << u.state.name;
    }
    source->setUpdates(std::move(updates));
    replay_ = source;
    replayCursors_ = names;
    replayPath_ = path;
    hub_->addSource(source);
    connect(source, &input::ReplayCursorSource::finished, this, [this, source] {
        if (source == replay_)
            endReplay();
    });
    source->start(speed);
    emit replayChanged();
    return true;
}

bool DeviceServices::isReplaying() const {
    return replay_ != nullptr;
}

bool DeviceServices::replayPaused() const {
    return replay_ && replay_->isPaused();
}

void DeviceServices::setReplayPaused(bool paused) {
    if (!replay_ || paused == replay_->isPaused())
        return;
    if (paused)
        replay_->pause();
    else
        replay_->resume();
    emit replayChanged();
}

void DeviceServices::stopReplay() {
    if (!replay_)
        return;
    replay_->stop();
    endReplay();
}

int DeviceServices::replayPosition() const {
    return replay_ ? int(replay_->position()) : 0;
}

int DeviceServices::replayLength() const {
    return replay_ ? int(replay_->updates().size()) : 0;
}

void DeviceServices::endReplay() {
    input::ReplayCursorSource* source = replay_;
    replay_ = nullptr;
    // Its cursors are untracked now: whatever they held (a stroke, a grasp) ends, and no marker
    // stays in the views.
    for (const QString& name : std::as_const(replayCursors_)) {
        input::CursorState gone;
        gone.name = name;
        gone.valid = false;
        gone.fields = input::CursorState::All;
        hub_->submit(gone, input::CursorSource::Space::Scene);
    }
    replayCursors_.clear();
    if (source)
        hub_->removeSource(source);
    emit replayChanged();
}

} // namespace app
