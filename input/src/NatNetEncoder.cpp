// NatNetEncoder: writes NatNet packets in the layouts the decoder reads (SERVERINFO, CONNECT,
// MODELDEF, FRAMEOFDATA for 2.x/3.x/4.x, with 4.1's byte counts and 4.2's description rotation).
// Used by the simulator, the client's handshake and test fixtures (decoder tests also have
// independent byte-by-byte ones).
#include "input/NatNetCodec.h"

#include "ByteIo.h"

#include <cstring>

namespace input::natnet {

using detail::ByteWriter;

QByteArray encodePacket(quint16 messageId, QByteArrayView payload) {
    ByteWriter w;
    w.write<quint16>(messageId);
    w.write<quint16>(quint16(std::min<qsizetype>(payload.size(), 0xFFFF)));
    w.bytes().append(payload.data(), std::min<qsizetype>(payload.size(), 0xFFFF));
    return w.bytes();
}

QByteArray encodeConnect(Version requested) {
    QByteArray payload(270, '\0');
    std::memcpy(payload.data(), "Ping", 4);
    payload[265] = char(requested.major);
    payload[266] = char(requested.minor);
    payload[267] = char(requested.build);
    payload[268] = char(requested.revision);
    return encodePacket(Connect, payload);
}

QByteArray encodeServerInfo(const ServerDescription& info) {
    ByteWriter w;
    QByteArray name = info.appName.toUtf8().left(255);
    name.resize(256, '\0');
    w.bytes().append(name);
    for (quint8 b : info.appVersion)
        w.write(b);
    const Version& v = info.natnetVersion;
    for (quint8 b : {v.major, v.minor, v.build, v.revision})
        w.write(b);
    if (v.atLeast(3, 0)) {
        w.write<quint64>(info.highResClockFrequency);
        w.write<quint16>(info.dataPort);
        w.write<quint8>(info.isMulticast ? 1 : 0);
        for (quint8 b : info.multicastAddress)
            w.write(b);
    }
    return encodePacket(ServerInfo, w.bytes());
}

namespace {

void point(ByteWriter& w, const Eigen::Vector3f& p) {
    w.write(p.x());
    w.write(p.y());
    w.write(p.z());
}

void rigidBody(ByteWriter& w, Version v, const RigidBody& rb) {
    w.write<qint32>(rb.id);
    point(w, rb.position);
    w.write(rb.orientation.x());
    w.write(rb.orientation.y());
    w.write(rb.orientation.z());
    w.write(rb.orientation.w());
    if (!v.atLeast(3, 0))
        w.write<qint32>(0); // no per-body markers
    if (v.atLeast(2, 0))
        w.write(rb.meanError);
    if (v.atLeast(2, 6))
        w.write<qint16>(rb.trackingValid ? 1 : 0);
}

/// `count`, then from 4.1 a byte count patched after the section is written.
template <typename Fn> void section(ByteWriter& w, Version v, qint32 n, Fn&& body) {
    w.write<qint32>(n);
    const bool counted = v.atLeast(4, 1);
    const qsizetype at = counted ? w.placeholder() : 0;
    body();
    if (counted)
        w.patchByteCount(at);
}

} // namespace

QByteArray encodeFrame(const Frame& f, Version v) {
    ByteWriter w;
    w.bytes().reserve(64 + qsizetype(f.rigidBodies.size()) * 40 +
                      qsizetype(f.labeledMarkers.size()) * 30);
    w.write<qint32>(f.frameNumber);
    section(w, v, qint32(f.markerSets.size()), [&] {
        for (const MarkerSet& s : f.markerSets) {
            w.cstring(s.name);
            w.write<qint32>(qint32(s.markers.size()));
            for (const auto& p : s.markers)
                point(w, p);
        }
    });
    section(w, v, qint32(f.otherMarkers.size()), [&] {
        for (const auto& p : f.otherMarkers)
            point(w, p);
    });
    section(w, v, qint32(f.rigidBodies.size()), [&] {
        for (const RigidBody& rb : f.rigidBodies)
            rigidBody(w, v, rb);
    });
    if (v.atLeast(2, 1))
        section(w, v, qint32(f.skeletons.size()), [&] {
            for (const Skeleton& s : f.skeletons) {
                w.write<qint32>(s.id);
                w.write<qint32>(qint32(s.rigidBodies.size()));
                for (const RigidBody& rb : s.rigidBodies)
                    rigidBody(w, v, rb);
            }
        });
    if (v.atLeast(4, 1))
        section(w, v, 0, [] {}); // assets
    if (v.atLeast(2, 3))
        section(w, v, qint32(f.labeledMarkers.size()), [&] {
            for (const LabeledMarker& m : f.labeledMarkers) {
                w.write<qint32>(m.id);
                point(w, m.position);
                w.write(m.size);
                if (v.atLeast(2, 6))
                    w.write(m.params);
                if (v.atLeast(3, 0))
                    w.write(m.residual);
            }
        });
    if (v.atLeast(2, 9))
        section(w, v, 0, [] {}); // force plates
    if (v.atLeast(2, 11))
        section(w, v, qint32(f.devices.size()), [&] {
            for (const AnalogDevice& d : f.devices) {
                w.write<qint32>(d.id);
                w.write<qint32>(qint32(d.channels.size()));
                for (float value : d.channels) {
                    w.write<qint32>(1); // one sample per channel
                    w.write(value);
                }
            }
        });
    if (!v.atLeast(3, 0))
        w.write(f.latency);
    w.write(f.timecode);
    w.write(f.timecodeSub);
    if (v.atLeast(2, 7))
        w.write(f.timestamp);
    else
        w.write(float(f.timestamp));
    if (v.atLeast(3, 0)) {
        w.write(f.midExposureTimestamp);
        w.write(f.dataReceivedTimestamp);
        w.write(f.transmitTimestamp);
    }
    if (v.atLeast(4, 1)) {
        w.write(f.precisionTimestampSecs);
        w.write(f.precisionTimestampFraction);
    }
    w.write(f.params);
    w.write<qint32>(0); // end of data
    return encodePacket(FrameOfData, w.bytes());
}

QByteArray encodeModelDef(const ModelDefinitions& defs, Version v) {
    ByteWriter w;
    w.write<qint32>(qint32(defs.rigidBodies.size()));
    for (const RigidBodyDescription& d : defs.rigidBodies) {
        w.write<qint32>(1); // rigid body
        const bool counted = v.atLeast(4, 1);
        const qsizetype at = counted ? w.placeholder() : 0;
        if (v.atLeast(2, 0))
            w.cstring(d.name);
        w.write<qint32>(d.id);
        w.write<qint32>(d.parentId);
        point(w, d.offset);
        if (v.atLeast(4, 2)) {
            w.write(d.rotation.x());
            w.write(d.rotation.y());
            w.write(d.rotation.z());
            w.write(d.rotation.w());
        }
        if (v.atLeast(3, 0))
            w.write<qint32>(0); // no marker positions / labels (/ names from 4.0)
        if (counted)
            w.patchByteCount(at);
    }
    return encodePacket(ModelDef, w.bytes());
}

} // namespace input::natnet
