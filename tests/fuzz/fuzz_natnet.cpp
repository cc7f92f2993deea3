// fuzz_natnet: the NatNet decoder (input/NatNetCodec.h) on arbitrary datagrams, for every protocol
// version it knows and a few it must refuse. Input layout: byte 0 picks the version (kVersions),
// the rest is one datagram as it arrives on the socket. Checked beyond "no crash, no UB":
// - what decodes is sane: positions finite and within ±kMaxAbsCoordinate, tracked orientations
//   unit quaternions (docs/INPUT.md);
// - decodeFrameInto into a reused frame gives the same result as decodeFrame;
// - a decoded frame encodes and decodes again.
#include "input/NatNetCodec.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>

using namespace input::natnet;

namespace {

const Version kVersions[] = {
    {2, 0, 0, 0}, {2, 1, 0, 0},  {2, 3, 0, 0},  {2, 5, 0, 0}, {2, 6, 0, 0}, {2, 7, 0, 0},
    {2, 9, 0, 0}, {2, 10, 0, 0}, {2, 11, 0, 0}, {3, 0, 0, 0}, {3, 1, 0, 0}, {4, 0, 0, 0},
    {4, 1, 0, 0}, {4, 2, 0, 0},  {1, 0, 0, 0},  {5, 0, 0, 0},
};

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fuzz_natnet: %s\n", what);
    std::abort();
}

void checkPoint(const Eigen::Vector3f& p) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(p[i]) || std::fabs(p[i]) > kMaxAbsCoordinate)
            fail("decoded position is not finite or out of range");
}

void checkBody(const RigidBody& rb) {
    checkPoint(rb.position);
    const float n = rb.orientation.coeffs().norm();
    if (!std::isfinite(n) || std::fabs(n - 1.0f) > 1e-3f)
        fail("decoded orientation is not a unit quaternion");
}

void checkFrame(const Frame& f) {
    for (const RigidBody& rb : f.rigidBodies)
        checkBody(rb);
    for (const Skeleton& s : f.skeletons)
        for (const RigidBody& rb : s.rigidBodies)
            checkBody(rb);
    for (const MarkerSet& m : f.markerSets)
        for (const Eigen::Vector3f& p : m.markers)
            checkPoint(p);
    for (const Eigen::Vector3f& p : f.otherMarkers)
        checkPoint(p);
    for (const LabeledMarker& m : f.labeledMarkers)
        checkPoint(m.position);
}

bool sameBodies(const Frame& a, const Frame& b) {
    if (a.frameNumber != b.frameNumber || a.rigidBodies.size() != b.rigidBodies.size() ||
        a.labeledMarkers.size() != b.labeledMarkers.size() ||
        a.skeletons.size() != b.skeletons.size() || a.markerSets.size() != b.markerSets.size() ||
        a.otherMarkers.size() != b.otherMarkers.size())
        return false;
    for (size_t i = 0; i < a.rigidBodies.size(); ++i)
        if (a.rigidBodies[i].id != b.rigidBodies[i].id ||
            a.rigidBodies[i].position != b.rigidBodies[i].position)
            return false;
    return true;
}

void decodeAsFrame(QByteArrayView payload, Version v) {
    DecodeError error = DecodeError::None;
    const std::optional<Frame> frame = decodeFrame(payload, v, &error);
    // The client's path: one Frame reused across packets, so leftovers of a bigger one stay behind.
    static Frame reused;
    const DecodeError intoError = decodeFrameInto(payload, v, reused);
    if (bool(frame) != (intoError == DecodeError::None))
        fail("decodeFrame and decodeFrameInto disagree");
    if (!frame) {
        if (error == DecodeError::None)
            fail("decodeFrame failed without a reason");
        return;
    }
    if (!sameBodies(*frame, reused))
        fail("decodeFrameInto into a used frame differs from decodeFrame");
    checkFrame(*frame);
    if (!v.supported())
        fail("a frame decoded for an unsupported version");
    // What was decoded can be sent again (the simulator's encoder) and decodes to the same bodies.
    const QByteArray again = encodeFrame(*frame, v);
    const std::optional<Packet> packet = splitPacket(again);
    if (!packet)
        fail("encoded frame does not split");
    const std::optional<Frame> back = decodeFrame(packet->payload, v, &error);
    if (!back) {
        std::fprintf(stderr, "fuzz_natnet: re-encoded frame fails to decode: %s\n",
                     toString(error));
        std::abort();
    }
    if (!sameBodies(*frame, *back))
        fail("re-encoded frame decodes to different bodies");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1)
        return 0;
    const Version v = kVersions[data[0] % std::size(kVersions)];
    const QByteArrayView datagram(reinterpret_cast<const char*>(data + 1), qsizetype(size - 1));

    DecodeError error = DecodeError::None;
    if (const std::optional<Packet> packet = splitPacket(datagram, &error)) {
        if (packet->payload.size() > datagram.size() - 4)
            fail("payload larger than the datagram");
        switch (packet->messageId) {
        case FrameOfData:
            decodeAsFrame(packet->payload, v);
            break;
        case ServerInfo: {
            if (const auto info = decodeServerInfo(packet->payload, &error))
                (void)info->appName.size();
            break;
        }
        case ModelDef: {
            if (const auto defs = decodeModelDef(packet->payload, v, &error))
                for (const RigidBodyDescription& d : defs->rigidBodies)
                    checkPoint(d.offset);
            break;
        }
        default:
            // Any other message: every decoder must still cope with the bytes.
            decodeAsFrame(packet->payload, v);
            (void)decodeServerInfo(packet->payload);
            (void)decodeModelDef(packet->payload, v);
            break;
        }
    } else if (error == DecodeError::None) {
        fail("splitPacket failed without a reason");
    }
    return 0;
}
