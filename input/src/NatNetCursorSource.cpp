// NatNetCursorSource: rigid body -> cursor mapping over NatNetClient frames.
#include "input/NatNetCursorSource.h"

#include "input/CursorHub.h"
#include "input/MarkerPose.h"

#include <algorithm>

namespace input {

NatNetCursorSource::NatNetCursorSource(QObject* parent) : CursorSource(parent), client_(this) {
    connect(&client_, &NatNetClient::frameReceived, this, &NatNetCursorSource::onFrame);
    connect(&client_, &NatNetClient::modelsReceived, this, [this] {
        resolve();
        emit bodiesChanged();
    });
    connect(&client_, &NatNetClient::stateChanged, this, [this](NatNetClient::State s) {
        if (s != NatNetClient::State::Connected)
            invalidateAll();
        emit statusChanged(
            s == NatNetClient::State::Connected
                ? QStringLiteral("connected, NatNet %1").arg(client_.version().toString())
            : s == NatNetClient::State::Connecting ? QStringLiteral("connecting")
                                                   : QStringLiteral("stopped"));
    });
    // Frames stopped while the server is still there: the hands are lost now, not in 3 s.
    connect(&client_, &NatNetClient::staleChanged, this, [this](bool stale) {
        if (stale)
            invalidateAll();
        emit statusChanged(
            stale ? QStringLiteral("no data")
                  : QStringLiteral("connected, NatNet %1").arg(client_.version().toString()));
    });
}

NatNetCursorSource::~NatNetCursorSource() {
    client_.disconnect(this); // the client's last signals must not reach half-destroyed members
    client_.stop();
}

void NatNetCursorSource::assignBody(const QString& cursorName, const BodyRef& body) {
    if (cursorName.isEmpty())
        return;
    if (body.isNull())
        assigned_.remove(cursorName);
    else
        assigned_.insert(cursorName, body);
    resolve();
    emit bodiesChanged();
}

qint32 NatNetCursorSource::resolvedId(const QString& cursorName) const {
    const auto it = assigned_.constFind(cursorName);
    if (it == assigned_.constEnd())
        return -1;
    if (!it->name.isEmpty())
        for (const natnet::RigidBodyDescription& d : client_.models().rigidBodies)
            if (d.name == it->name)
                return d.id;
    return it->id;
}

void NatNetCursorSource::resolve() {
    resolved_.clear();
    for (auto it = assigned_.constBegin(); it != assigned_.constEnd(); ++it) {
        const qint32 id = resolvedId(it.key());
        if (id >= 0 && !resolved_.contains(id))
            resolved_.insert(id, it.key());
    }
}

QString NatNetCursorSource::cursorProblem(const QString& cursorName) const {
    const auto it = assigned_.constFind(cursorName);
    if (it == assigned_.constEnd())
        return QStringLiteral("no body assigned");
    const qint32 id = resolvedId(cursorName);
    const QString what = !it->name.isEmpty() ? QStringLiteral("body '%1'").arg(it->name)
                                             : QStringLiteral("body %1").arg(it->id);
    const auto s = stats_.constFind(id);
    if (id < 0 || s == stats_.constEnd() || !s->inStream)
        return QStringLiteral("%1 not in the stream").arg(what);
    if (!s->tracked)
        return QStringLiteral("%1 (%2) not tracked").arg(what).arg(id);
    if (resolved_.value(id) != cursorName)
        return QStringLiteral("%1 (%2) drives '%3'").arg(what).arg(id).arg(resolved_.value(id));
    return QString();
}

void NatNetCursorSource::mapRigidBodyId(qint32 id, const QString& cursorName) {
    byId_.insert(id, cursorName);
}

void NatNetCursorSource::mapRigidBodyName(const QString& rigidBodyName, const QString& cursorName) {
    byName_.insert(rigidBodyName, cursorName);
}

void NatNetCursorSource::mapMarkerTriangle(qint32 a, qint32 b, qint32 c,
                                           const QString& cursorName) {
    triangles_.append({{a, b, c}, cursorName});
}

void NatNetCursorSource::mapDeviceButtons(qint32 deviceId, const QString& cursorName) {
    deviceButtons_.insert(deviceId, cursorName);
}

QString NatNetCursorSource::cursorFor(qint32 id) const {
    const auto assigned = resolved_.constFind(id);
    if (assigned != resolved_.constEnd())
        return *assigned;
    const auto it = byId_.constFind(id);
    if (it != byId_.constEnd() && !assigned_.contains(*it))
        return *it;
    const QString name = client_.rigidBodyName(id);
    const QString cursor = name.isEmpty() ? QString() : byName_.value(name);
    return assigned_.contains(cursor) ? QString() : cursor;
}

QList<NatNetCursorSource::BodyInfo> NatNetCursorSource::bodies() const {
    QList<qint32> ids = stats_.keys();
    for (const natnet::RigidBodyDescription& d : client_.models().rigidBodies)
        if (!ids.contains(d.id))
            ids.append(d.id);
    std::sort(ids.begin(), ids.end());
    QList<BodyInfo> out;
    for (qint32 id : ids) {
        BodyInfo b;
        b.id = id;
        b.name = client_.rigidBodyName(id);
        const BodyStats s = stats_.value(id);
        b.inStream = s.inStream;
        b.tracked = s.tracked;
        b.meanError = s.meanError;
        b.rateHz = s.rateHz;
        b.frames = s.frames;
        b.cursor = cursorFor(id);
        out.append(b);
    }
    return out;
}

void NatNetCursorSource::onFrame(const natnet::Frame& frame) {
    const qint64 now = CursorHub::nowUs();
    bool listChanged = false;
    for (auto it = stats_.begin(); it != stats_.end(); ++it)
        it->inStream = it->tracked = false;
    for (const natnet::RigidBody& rb : frame.rigidBodies) {
        auto it = stats_.find(rb.id);
        if (it == stats_.end()) {
            it = stats_.insert(rb.id, BodyStats{});
            listChanged = true;
        }
        it->inStream = true;
        it->tracked = rb.trackingValid;
        it->meanError = rb.meanError;
        it->frames += 1;
        it->windowFrames += 1;
    }
    if (frame.rigidBodies.empty() && frame.frameNumber == 0 && frame.devices.empty())
        rateWindowStartUs_ = 0; // invalidateAll: a lost server
    if (rateWindowStartUs_ == 0)
        rateWindowStartUs_ = now;
    else if (now - rateWindowStartUs_ >= 1'000'000) {
        const double seconds = double(now - rateWindowStartUs_) * 1e-6;
        for (auto it = stats_.begin(); it != stats_.end(); ++it) {
            it->rateHz = double(it->windowFrames) / seconds;
            it->windowFrames = 0;
        }
        rateWindowStartUs_ = now;
    }

    QSet<QString> seen;
    for (const natnet::RigidBody& rb : frame.rigidBodies) {
        const QString cursor = cursorFor(rb.id);
        if (cursor.isEmpty() || seen.contains(cursor))
            continue;
        seen.insert(cursor);
        CursorState s;
        s.name = cursor;
        s.position = rb.position.cast<double>();
        s.orientation = rb.orientation.cast<double>();
        s.valid = rb.trackingValid;
        s.timestampUs = now;
        s.fields = CursorState::Pose;
        if (s.valid)
            live_.insert(cursor);
        else
            live_.remove(cursor);
        emit cursorChanged(s);
    }
    for (const Triangle& t : std::as_const(triangles_)) {
        if (seen.contains(t.cursor))
            continue;
        Eigen::Vector3d p[3];
        int found = 0;
        for (int k = 0; k < 3; ++k)
            for (const natnet::LabeledMarker& m : frame.labeledMarkers)
                if (m.id == t.ids[k]) {
                    p[k] = m.position.cast<double>();
                    ++found;
                    break;
                }
        const auto pose = found == 3 ? poseFromThreeMarkers(p[0], p[1], p[2]) : std::nullopt;
        if (!pose)
            continue; // reported lost below when it was live
        seen.insert(t.cursor);
        live_.insert(t.cursor);
        CursorState s;
        s.name = t.cursor;
        s.position = pose->position;
        s.orientation = pose->orientation;
        s.valid = true;
        s.timestampUs = now;
        s.fields = CursorState::Pose;
        emit cursorChanged(s);
    }
    const QSet<QString> lost = live_ - seen;
    for (const QString& cursor : lost) {
        live_.remove(cursor);
        CursorState s;
        s.name = cursor;
        s.valid = false;
        s.timestampUs = now;
        s.fields = CursorState::Pose;
        emit cursorChanged(s);
        lastButtons_.remove(cursor); // pressed again when it is back
    }
    // Buttons from devices: a device with the id of a cursor's body, or mapped explicitly. Only
    // changes are sent (the pose already updates the cursor every frame).
    for (const natnet::AnalogDevice& d : frame.devices) {
        QString cursor = deviceButtons_.value(d.id);
        if (cursor.isEmpty())
            cursor = cursorFor(d.id);
        if (cursor.isEmpty() || !seen.contains(cursor))
            continue;
        quint32 mask = 0;
        for (size_t k = 0; k < d.channels.size() && k < 32; ++k)
            if (d.channels[k] > 0.5f)
                mask |= 1u << k;
        const auto last = lastButtons_.constFind(cursor);
        if (last != lastButtons_.constEnd() && *last == mask)
            continue;
        lastButtons_.insert(cursor, mask);
        CursorState s;
        s.name = cursor;
        s.buttons = mask;
        s.valid = true;
        s.timestampUs = now;
        s.fields = CursorState::Buttons;
        emit cursorChanged(s);
    }
    if (listChanged)
        emit bodiesChanged();
}

void NatNetCursorSource::invalidateAll() {
    onFrame(natnet::Frame{});
}

} // namespace input
