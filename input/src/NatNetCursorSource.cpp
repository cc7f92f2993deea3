// NatNetCursorSource: rigid body -> cursor mapping over NatNetClient frames.
#include "input/NatNetCursorSource.h"

#include "input/CursorHub.h"
#include "input/MarkerPose.h"

namespace input {

NatNetCursorSource::NatNetCursorSource(QObject* parent) : CursorSource(parent), client_(this) {
    connect(&client_, &NatNetClient::frameReceived, this, &NatNetCursorSource::onFrame);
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

QString NatNetCursorSource::cursorFor(qint32 id) const {
    const auto it = byId_.constFind(id);
    if (it != byId_.constEnd())
        return *it;
    const QString name = client_.rigidBodyName(id);
    return name.isEmpty() ? QString() : byName_.value(name);
}

void NatNetCursorSource::onFrame(const natnet::Frame& frame) {
    const qint64 now = CursorHub::nowUs();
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
    }
}

void NatNetCursorSource::invalidateAll() {
    onFrame(natnet::Frame{});
}

} // namespace input
