// NatNetDecoder: bounds-checked parsing of NatNet packets (header, SERVERINFO, MODELDEF and
// FRAMEOFDATA for protocol 2.x, 3.x and 4.x). Every read checks the remaining length; every count
// is checked against the bytes that could possibly hold it before anything is allocated.
#include "input/NatNetCodec.h"

#include "ByteIo.h"

#include <QStringList>

#include <cmath>

namespace input::natnet {

using detail::ByteReader;

const char* toString(DecodeError e) {
    switch (e) {
    case DecodeError::None:
        return "none";
    case DecodeError::Truncated:
        return "truncated";
    case DecodeError::NegativeCount:
        return "negative count";
    case DecodeError::HugeCount:
        return "count larger than the packet";
    case DecodeError::NonFinite:
        return "non-finite value";
    case DecodeError::AbsurdValue:
        return "absurd value";
    case DecodeError::UnsupportedVersion:
        return "unsupported NatNet version";
    case DecodeError::BadLength:
        return "bad length field";
    case DecodeError::WrongMessage:
        return "wrong message id";
    case DecodeError::BadString:
        return "unterminated string";
    }
    return "unknown";
}

QString unsupportedVersionText(Version v) {
    if (!v.atLeast(2, 0))
        return QStringLiteral("NatNet %1 is not supported: the oldest layout known is 2.0")
            .arg(v.toString());
    return QStringLiteral("NatNet %1 is not supported: the newest layout known is %2")
        .arg(v.toString(), Version::newestKnown().toString());
}

Version Version::fromString(const QString& text) {
    const QStringList parts = text.split(QLatin1Char('.'));
    Version v;
    if (parts.isEmpty() || parts.size() > 4)
        return {};
    quint8* fields[4] = {&v.major, &v.minor, &v.build, &v.revision};
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const uint n = parts[i].toUInt(&ok);
        if (!ok || n > 255)
            return {};
        *fields[i] = quint8(n);
    }
    return v;
}

void Frame::clear() {
    frameNumber = 0;
    markerSets.clear();
    otherMarkers.clear();
    rigidBodies.clear();
    skeletons.clear();
    labeledMarkers.clear();
    devices.clear();
    latency = 0.0f;
    timecode = timecodeSub = 0;
    timestamp = 0.0;
    midExposureTimestamp = dataReceivedTimestamp = transmitTimestamp = 0;
    precisionTimestampSecs = precisionTimestampFraction = 0;
    params = 0;
    rigidBodiesDropped = 0;
}

namespace {

#define NN_TRY(expr)                                                                               \
    do {                                                                                           \
        const DecodeError e_ = (expr);                                                             \
        if (e_ != DecodeError::None)                                                               \
            return e_;                                                                             \
    } while (0)

template <typename T> DecodeError get(ByteReader& r, T& out) {
    return r.read(out) ? DecodeError::None : DecodeError::Truncated;
}

/// A count followed by elements of at least `minElementBytes` each.
DecodeError count(ByteReader& r, qint32& n, qsizetype minElementBytes) {
    NN_TRY(get(r, n));
    if (n < 0)
        return DecodeError::NegativeCount;
    if (qsizetype(n) > r.remaining() / minElementBytes)
        return DecodeError::HugeCount;
    return DecodeError::None;
}

/// From 4.1 an i32 byte count follows each section's count.
DecodeError byteCount(ByteReader& r, Version v, qint32* out = nullptr) {
    if (!v.atLeast(4, 1))
        return DecodeError::None;
    qint32 bc = 0;
    NN_TRY(get(r, bc));
    if (bc < 0 || bc > r.remaining())
        return DecodeError::BadLength;
    if (out)
        *out = bc;
    return DecodeError::None;
}

DecodeError point(ByteReader& r, Eigen::Vector3f& p) {
    float xyz[3];
    NN_TRY(get(r, xyz));
    p = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
    if (!p.allFinite())
        return DecodeError::NonFinite;
    if (p.cwiseAbs().maxCoeff() > kMaxAbsCoordinate)
        return DecodeError::AbsurdValue;
    return DecodeError::None;
}

qsizetype rigidBodyMinBytes(Version v) {
    return 32 + (v.atLeast(3, 0) ? 0 : 4) + (v.atLeast(2, 0) ? 4 : 0) + (v.atLeast(2, 6) ? 2 : 0);
}

/// One rigid body. `keep` is false for a tracked body whose orientation is a zero quaternion (what
/// pre-2.6 servers, which have no tracking flag, send for a lost body): the caller leaves it out
/// and keeps the rest of the frame.
DecodeError rigidBody(ByteReader& r, Version v, RigidBody& rb, bool& keep) {
    keep = true;
    NN_TRY(get(r, rb.id));
    NN_TRY(point(r, rb.position));
    float q[4]; // qx, qy, qz, qw
    NN_TRY(get(r, q));
    if (!v.atLeast(3, 0)) {
        qint32 nMarkers = 0;
        const qsizetype perMarker = v.atLeast(2, 0) ? 20 : 12;
        NN_TRY(count(r, nMarkers, perMarker));
        if (!r.skip(qsizetype(nMarkers) * perMarker))
            return DecodeError::Truncated;
    }
    if (v.atLeast(2, 0))
        NN_TRY(get(r, rb.meanError));
    rb.trackingValid = true;
    if (v.atLeast(2, 6)) {
        qint16 params = 0;
        NN_TRY(get(r, params));
        rb.trackingValid = (params & 0x01) != 0;
    }
    const Eigen::Quaternionf quat(q[3], q[0], q[1], q[2]);
    if (!quat.coeffs().allFinite() || !std::isfinite(rb.meanError))
        return DecodeError::NonFinite;
    const float norm = quat.norm();
    if (norm < 0.5f || norm > 1.5f) {
        if (rb.trackingValid && norm > 1.5f)
            return DecodeError::AbsurdValue;             // hostile: no tracker sends that
        rb.orientation = Eigen::Quaternionf::Identity(); // untracked bodies may carry zeros
        keep = !rb.trackingValid; // a "tracked" zero quaternion: leave this body out
    } else if (std::abs(norm - 1.0f) <= 1e-5f) {
        rb.orientation = quat; // unit to float precision: exactly as sent
    } else {
        rb.orientation = quat.normalized();
    }
    return DecodeError::None;
}

/// `n` rigid bodies into `out` (resized; bodies left out by rigidBody() are counted in `dropped`).
DecodeError rigidBodies(ByteReader& r, Version v, qint32 n, std::vector<RigidBody>& out,
                        int& dropped) {
    out.resize(size_t(n));
    size_t kept = 0;
    for (qint32 i = 0; i < n; ++i) {
        bool keep = true;
        NN_TRY(rigidBody(r, v, out[kept], keep));
        if (keep)
            ++kept;
        else
            ++dropped;
    }
    out.resize(kept);
    return DecodeError::None;
}

DecodeError rigidBodyList(ByteReader& r, Version v, std::vector<RigidBody>& out, int& dropped) {
    qint32 n = 0;
    NN_TRY(count(r, n, rigidBodyMinBytes(v)));
    return rigidBodies(r, v, n, out, dropped);
}

/// Force plates and devices share a shape: i32 id; i32 nChannels; per channel i32 n; n x f32.
DecodeError skipAnalogSection(ByteReader& r, Version v) {
    qint32 n = 0;
    NN_TRY(count(r, n, 8));
    NN_TRY(byteCount(r, v));
    for (qint32 i = 0; i < n; ++i) {
        qint32 id = 0, channels = 0;
        NN_TRY(get(r, id));
        NN_TRY(count(r, channels, 4));
        for (qint32 c = 0; c < channels; ++c) {
            qint32 frames = 0;
            NN_TRY(count(r, frames, 4));
            if (!r.skip(qsizetype(frames) * 4))
                return DecodeError::Truncated;
        }
    }
    return DecodeError::None;
}

/// The devices section, with the first sample of each channel kept (see AnalogDevice).
DecodeError deviceSection(ByteReader& r, Version v, std::vector<AnalogDevice>& out) {
    qint32 n = 0;
    NN_TRY(count(r, n, 8));
    NN_TRY(byteCount(r, v));
    out.resize(size_t(n));
    for (AnalogDevice& d : out) {
        qint32 channels = 0;
        NN_TRY(get(r, d.id));
        NN_TRY(count(r, channels, 4));
        d.channels.assign(size_t(channels), 0.0f);
        for (qint32 c = 0; c < channels; ++c) {
            qint32 frames = 0;
            NN_TRY(count(r, frames, 4));
            for (qint32 k = 0; k < frames; ++k) {
                float value = 0.0f;
                NN_TRY(get(r, value));
                if (k == 0 && std::isfinite(value))
                    d.channels[size_t(c)] = value;
            }
        }
    }
    return DecodeError::None;
}

DecodeError frameBody(ByteReader& r, Version v, Frame& f) {
    if (!v.supported())
        return DecodeError::UnsupportedVersion;
    NN_TRY(get(r, f.frameNumber));

    qint32 n = 0;
    NN_TRY(count(r, n, 5)); // marker sets: name (>= 1 byte) + count
    NN_TRY(byteCount(r, v));
    f.markerSets.resize(size_t(n));
    for (MarkerSet& set : f.markerSets) {
        if (!r.cstring(set.name))
            return r.remaining() < 256 ? DecodeError::Truncated : DecodeError::BadString;
        qint32 m = 0;
        NN_TRY(count(r, m, 12));
        set.markers.resize(size_t(m));
        for (Eigen::Vector3f& p : set.markers)
            NN_TRY(point(r, p));
    }

    NN_TRY(count(r, n, 12)); // other (unlabelled) markers
    NN_TRY(byteCount(r, v));
    f.otherMarkers.resize(size_t(n));
    for (Eigen::Vector3f& p : f.otherMarkers)
        NN_TRY(point(r, p));

    {
        // Rigid bodies: count, [byte count], bodies.
        qint32 nBodies = 0;
        NN_TRY(count(r, nBodies, rigidBodyMinBytes(v)));
        NN_TRY(byteCount(r, v));
        NN_TRY(rigidBodies(r, v, nBodies, f.rigidBodies, f.rigidBodiesDropped));
    }

    if (v.atLeast(2, 1)) {
        NN_TRY(count(r, n, 8));
        NN_TRY(byteCount(r, v));
        f.skeletons.resize(size_t(n));
        for (Skeleton& s : f.skeletons) {
            NN_TRY(get(r, s.id));
            NN_TRY(rigidBodyList(r, v, s.rigidBodies, f.rigidBodiesDropped));
        }
    }

    if (v.atLeast(4, 1)) { // assets: skipped as a whole by their byte count
        qint32 bc = 0;
        NN_TRY(count(r, n, 1));
        NN_TRY(byteCount(r, v, &bc));
        if (n == 0 && bc != 0)
            return DecodeError::BadLength;
        if (!r.skip(bc))
            return DecodeError::Truncated;
    }

    if (v.atLeast(2, 3)) {
        const qsizetype perMarker = 20 + (v.atLeast(2, 6) ? 2 : 0) + (v.atLeast(3, 0) ? 4 : 0);
        NN_TRY(count(r, n, perMarker));
        NN_TRY(byteCount(r, v));
        f.labeledMarkers.resize(size_t(n));
        for (LabeledMarker& m : f.labeledMarkers) {
            NN_TRY(get(r, m.id));
            NN_TRY(point(r, m.position));
            NN_TRY(get(r, m.size));
            if (v.atLeast(2, 6))
                NN_TRY(get(r, m.params));
            if (v.atLeast(3, 0))
                NN_TRY(get(r, m.residual));
            if (!std::isfinite(m.size) || !std::isfinite(m.residual))
                return DecodeError::NonFinite;
        }
    }

    if (v.atLeast(2, 9))
        NN_TRY(skipAnalogSection(r, v)); // force plates
    if (v.atLeast(2, 11))
        NN_TRY(deviceSection(r, v, f.devices));

    if (!v.atLeast(3, 0))
        NN_TRY(get(r, f.latency));
    NN_TRY(get(r, f.timecode));
    NN_TRY(get(r, f.timecodeSub));
    if (v.atLeast(2, 7)) {
        NN_TRY(get(r, f.timestamp));
    } else {
        float t = 0.0f;
        NN_TRY(get(r, t));
        f.timestamp = t;
    }
    if (v.atLeast(3, 0)) {
        NN_TRY(get(r, f.midExposureTimestamp));
        NN_TRY(get(r, f.dataReceivedTimestamp));
        NN_TRY(get(r, f.transmitTimestamp));
    }
    if (v.atLeast(4, 1)) {
        NN_TRY(get(r, f.precisionTimestampSecs));
        NN_TRY(get(r, f.precisionTimestampFraction));
    }
    NN_TRY(get(r, f.params));
    qint32 endOfData = 0;
    NN_TRY(get(r, endOfData));
    if (!std::isfinite(f.timestamp) || !std::isfinite(f.latency))
        return DecodeError::NonFinite;
    return DecodeError::None;
}

template <typename T> std::optional<T> fail(DecodeError* error, DecodeError e) {
    if (error)
        *error = e;
    return std::nullopt;
}

} // namespace

std::optional<Packet> splitPacket(QByteArrayView datagram, DecodeError* error) {
    ByteReader r(datagram);
    quint16 id = 0, length = 0;
    if (!r.read(id) || !r.read(length))
        return fail<Packet>(error, DecodeError::Truncated);
    if (length > r.remaining())
        return fail<Packet>(error, DecodeError::BadLength);
    if (error)
        *error = DecodeError::None;
    return Packet{id, QByteArrayView(r.data(), length)};
}

DecodeError decodeFrameInto(QByteArrayView payload, Version version, Frame& frame) {
    frame.clear();
    ByteReader r(payload);
    const DecodeError e = frameBody(r, version, frame);
    if (e != DecodeError::None)
        frame.clear();
    return e;
}

std::optional<Frame> decodeFrame(QByteArrayView payload, Version version, DecodeError* error) {
    Frame f;
    const DecodeError e = decodeFrameInto(payload, version, f);
    if (error)
        *error = e;
    if (e != DecodeError::None)
        return std::nullopt;
    return f;
}

std::optional<ServerDescription> decodeServerInfo(QByteArrayView payload, DecodeError* error) {
    ByteReader r(payload);
    ServerDescription info;
    if (r.remaining() < 256 + 8)
        return fail<ServerDescription>(error, DecodeError::Truncated);
    const char* name = r.data();
    info.appName = QString::fromUtf8(name, qsizetype(strnlen(name, 256)));
    r.skip(256);
    quint8 nn[4];
    r.read(info.appVersion);
    r.read(nn);
    info.natnetVersion = Version{nn[0], nn[1], nn[2], nn[3]};
    if (info.natnetVersion.atLeast(3, 0) && r.remaining() >= 8 + 2 + 1 + 4) {
        quint8 multicast = 0;
        r.read(info.highResClockFrequency);
        r.read(info.dataPort);
        r.read(multicast);
        r.read(info.multicastAddress);
        info.isMulticast = multicast != 0;
    }
    if (!info.natnetVersion.supported())
        return fail<ServerDescription>(error, DecodeError::UnsupportedVersion);
    if (error)
        *error = DecodeError::None;
    return info;
}

std::optional<Version> serverInfoVersion(QByteArrayView payload) {
    if (payload.size() < 256 + 8)
        return std::nullopt;
    const auto* b = reinterpret_cast<const quint8*>(payload.data()) + 260;
    return Version{b[0], b[1], b[2], b[3]};
}

std::optional<Version> decodeConnectVersion(QByteArrayView payload) {
    if (payload.size() < 269)
        return std::nullopt;
    const auto* b = reinterpret_cast<const quint8*>(payload.data()) + 265;
    const Version v{b[0], b[1], b[2], b[3]};
    if (v == Version{})
        return std::nullopt;
    return v;
}

namespace {

DecodeError rigidBodyDescription(ByteReader& r, Version v, RigidBodyDescription& d) {
    if (v.atLeast(2, 0) && !r.cstring(d.name))
        return DecodeError::BadString;
    NN_TRY(get(r, d.id));
    NN_TRY(get(r, d.parentId));
    NN_TRY(point(r, d.offset));
    if (v.atLeast(4, 2)) { // qx, qy, qz, qw after the offset
        float q[4];
        NN_TRY(get(r, q));
        const Eigen::Quaternionf quat(q[3], q[0], q[1], q[2]);
        if (!quat.coeffs().allFinite())
            return DecodeError::NonFinite;
        const float norm = quat.norm();
        if (norm > 1.5f)
            return DecodeError::AbsurdValue;
        d.rotation = norm < 0.5f                      ? Eigen::Quaternionf::Identity()
                     : std::abs(norm - 1.0f) <= 1e-5f ? quat
                                                      : quat.normalized();
    }
    if (v.atLeast(3, 0)) {
        qint32 n = 0;
        NN_TRY(count(r, n, 16));
        if (!r.skip(qsizetype(n) * 16))
            return DecodeError::Truncated;
        if (v.atLeast(4, 0)) {
            QString markerName;
            for (qint32 i = 0; i < n; ++i)
                if (!r.cstring(markerName))
                    return DecodeError::BadString;
        }
    }
    return DecodeError::None;
}

DecodeError modelDefBody(ByteReader& r, Version v, ModelDefinitions& defs) {
    if (!v.supported())
        return DecodeError::UnsupportedVersion;
    qint32 n = 0;
    NN_TRY(count(r, n, 4));
    for (qint32 i = 0; i < n; ++i) {
        qint32 type = 0, bc = 0;
        NN_TRY(get(r, type));
        NN_TRY(byteCount(r, v, &bc));
        const char* start = r.data();
        if (type == 0) { // marker set: name, count, names
            QString name, markerName;
            if (!r.cstring(name))
                return DecodeError::BadString;
            qint32 m = 0;
            NN_TRY(count(r, m, 1));
            for (qint32 k = 0; k < m; ++k)
                if (!r.cstring(markerName))
                    return DecodeError::BadString;
            defs.markerSetNames.push_back(name);
        } else if (type == 1) {
            RigidBodyDescription d;
            NN_TRY(rigidBodyDescription(r, v, d));
            defs.rigidBodies.push_back(d);
        } else if (type == 2) { // skeleton: name, id, bodies (their names are useful as well)
            QString name;
            qint32 id = 0, bodies = 0;
            if (!r.cstring(name))
                return DecodeError::BadString;
            NN_TRY(get(r, id));
            NN_TRY(count(r, bodies, 4));
            for (qint32 k = 0; k < bodies; ++k) {
                RigidBodyDescription d;
                NN_TRY(rigidBodyDescription(r, v, d));
            }
        } else if (!v.atLeast(4, 1)) {
            return DecodeError::None; // unknown layout and no byte count: keep what we have
        }
        if (v.atLeast(4, 1)) { // resynchronise on the declared length
            const qsizetype used = r.data() - start;
            if (used > bc || !r.skip(bc - used))
                return DecodeError::BadLength;
        }
    }
    return DecodeError::None;
}

} // namespace

std::optional<ModelDefinitions> decodeModelDef(QByteArrayView payload, Version version,
                                               DecodeError* error) {
    ByteReader r(payload);
    ModelDefinitions defs;
    const DecodeError e = modelDefBody(r, version, defs);
    if (e != DecodeError::None)
        return fail<ModelDefinitions>(error, e);
    if (error)
        *error = DecodeError::None;
    return defs;
}

} // namespace input::natnet
