// tst_natnet_decoder: the NatNet decoder against byte-by-byte fixtures for 2.5, 2.9, 3.1, 4.1 and a
// 4.2 MODELDEF; truncated packets at every length, garbage, huge and negative counts,
// NaN/inf/absurd poses (all rejected with a reason, never a crash), a zero quaternion that drops
// only its body; versions newer than the newest known refused; SERVERINFO/MODELDEF/CONNECT;
// encoder round trips.
#include "NatNetFixtures.h"

#include <input/NatNetClient.h>
#include <input/NatNetCodec.h>

#include <QRandomGenerator>
#include <QSignalSpy>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace input::natnet;

namespace {
constexpr Version v25{2, 5, 0, 0}, v29{2, 9, 0, 0}, v31{3, 1, 0, 0}, v40{4, 0, 0, 0},
    v41{4, 1, 0, 0}, v42{4, 2, 0, 0}, v43{4, 3, 0, 0};

QByteArray withI32(QByteArray b, qsizetype at, qint32 v) {
    std::memcpy(b.data() + at, &v, 4);
    return b;
}
QByteArray withF32(QByteArray b, qsizetype at, float v) {
    std::memcpy(b.data() + at, &v, 4);
    return b;
}
} // namespace

class TestNatNetDecoder : public QObject {
    Q_OBJECT
private slots:
    void decodes31() {
        const auto f = decodeFrame(fixtures::frame31().payload, v31);
        QVERIFY(f);
        QCOMPARE(f->frameNumber, 42);
        QCOMPARE(f->markerSets.size(), size_t(1));
        QCOMPARE(f->markerSets[0].name, QStringLiteral("hand"));
        QCOMPARE(f->markerSets[0].markers[0].z(), 3.0f);
        QCOMPARE(f->rigidBodies.size(), size_t(2));
        QCOMPARE(f->rigidBodies[0].id, 1);
        QCOMPARE(f->rigidBodies[0].position.y(), 1.2f);
        QVERIFY(f->rigidBodies[0].trackingValid);
        QVERIFY(!f->rigidBodies[1].trackingValid);
        QVERIFY(std::abs(f->rigidBodies[1].orientation.y() - 0.70710678f) < 1e-6f);
        QCOMPARE(f->labeledMarkers.size(), size_t(1));
        QCOMPARE(f->labeledMarkers[0].id, 0x00010003);
        QCOMPARE(f->labeledMarkers[0].residual, 0.0002f);
        QCOMPARE(f->timecode, 11u);
        QCOMPARE(f->timestamp, 3.5);
        QCOMPARE(f->transmitTimestamp, quint64(300));
    }

    void decodes29() {
        const auto f = decodeFrame(fixtures::frame29().payload, v29);
        QVERIFY(f);
        QCOMPARE(f->frameNumber, 7);
        QCOMPARE(f->otherMarkers.size(), size_t(1));
        QCOMPARE(f->rigidBodies.size(), size_t(1));
        QCOMPARE(f->rigidBodies[0].id, 3);
        QCOMPARE(f->rigidBodies[0].position.x(), 0.2f);
        QCOMPARE(f->rigidBodies[0].meanError, 0.0005f);
        QCOMPARE(f->skeletons.size(), size_t(1));
        QCOMPARE(f->skeletons[0].id, 5);
        QCOMPARE(f->skeletons[0].rigidBodies[0].id, 9);
        QCOMPARE(f->labeledMarkers.size(), size_t(1));
        QCOMPARE(f->labeledMarkers[0].id, 21);
        QCOMPARE(f->latency, 0.004f);
        QCOMPARE(f->timestamp, 1.25);
        // The same bytes do not parse as 3.1 (other layout): rejected, not misread.
        QVERIFY(!decodeFrame(fixtures::frame29().payload, v31));
    }

    void decodes41WithByteCounts() {
        const auto f = decodeFrame(fixtures::frame41().payload, v41);
        QVERIFY(f);
        QCOMPARE(f->frameNumber, 1000);
        QCOMPARE(f->rigidBodies.size(), size_t(1));
        QCOMPARE(f->rigidBodies[0].id, 4);
        QCOMPARE(f->rigidBodies[0].position.y(), 1.5f);
        QVERIFY(std::abs(f->rigidBodies[0].orientation.w() - 0.92387953f) < 1e-6f);
        QCOMPARE(f->precisionTimestampSecs, 1700000000u);
        QCOMPARE(f->precisionTimestampFraction, 123u);
        QCOMPARE(f->params, qint16(2));
        // A byte count beyond the packet is a bad length.
        DecodeError e{};
        QVERIFY(!decodeFrame(
            withI32(fixtures::frame41().payload, fixtures::frame41().rigidBodyCountAt + 4, 1 << 20),
            v41, &e));
        QCOMPARE(e, DecodeError::BadLength);
    }

    void truncatedAtEveryLength_data() {
        QTest::addColumn<int>("which");
        QTest::newRow("2.9") << 0;
        QTest::newRow("3.1") << 1;
        QTest::newRow("4.1") << 2;
    }
    void truncatedAtEveryLength() {
        QFETCH(int, which);
        const fixtures::Fixture fx = which == 0   ? fixtures::frame29()
                                     : which == 1 ? fixtures::frame31()
                                                  : fixtures::frame41();
        const Version v = which == 0 ? v29 : which == 1 ? v31 : v41;
        QVERIFY(decodeFrame(fx.payload, v));
        for (qsizetype n = 0; n < fx.payload.size(); ++n) {
            // A copy of exactly n bytes, so that a read past the end is a real overflow (ASan).
            const QByteArray cut(fx.payload.constData(), n);
            DecodeError e = DecodeError::None;
            QVERIFY2(!decodeFrame(cut, v, &e),
                     qPrintable(QStringLiteral("length %1 accepted").arg(n)));
            QVERIFY(e != DecodeError::None);
        }
        // Whole packets cut short: the header's length no longer fits.
        const QByteArray packet =
            fixtures::Bytes().i16(7).i16(qint16(fx.payload.size())).b + fx.payload;
        for (qsizetype n = 0; n < packet.size(); ++n)
            QVERIFY(!splitPacket(QByteArray(packet.constData(), n)));
        QVERIFY(splitPacket(packet));
    }

    void hostileCounts() {
        const fixtures::Fixture fx = fixtures::frame31();
        DecodeError e{};
        QVERIFY(!decodeFrame(withI32(fx.payload, fx.rigidBodyCountAt, 0x7fffffff), v31, &e));
        QCOMPARE(e, DecodeError::HugeCount);
        QVERIFY(!decodeFrame(withI32(fx.payload, fx.rigidBodyCountAt, -1), v31, &e));
        QCOMPARE(e, DecodeError::NegativeCount);
        QVERIFY(!decodeFrame(
            withI32(fx.payload, fx.rigidBodyCountAt, std::numeric_limits<qint32>::min()), v31, &e));
        QCOMPARE(e, DecodeError::NegativeCount);
        QVERIFY(!decodeFrame(withI32(fx.payload, 4, 100000000), v31, &e)); // marker sets
        QCOMPARE(e, DecodeError::HugeCount);
        const fixtures::Fixture old = fixtures::frame29(); // per-body marker count in 2.x
        QVERIFY(!decodeFrame(withI32(old.payload, old.firstBodyQxAt + 16, 0x40000000), v29, &e));
        QCOMPARE(e, DecodeError::HugeCount);
    }

    void nonFiniteAndAbsurdPoses() {
        const float nan = std::numeric_limits<float>::quiet_NaN(),
                    inf = std::numeric_limits<float>::infinity();
        for (const auto& fx : {fixtures::frame29(), fixtures::frame31(), fixtures::frame41()}) {
            const Version v = fx.payload == fixtures::frame29().payload   ? v29
                              : fx.payload == fixtures::frame31().payload ? v31
                                                                          : v41;
            DecodeError e{};
            QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyXAt, nan), v, &e));
            QCOMPARE(e, DecodeError::NonFinite);
            QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyXAt + 8, -inf), v, &e));
            QCOMPARE(e, DecodeError::NonFinite);
            QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyQxAt, inf), v, &e));
            QCOMPARE(e, DecodeError::NonFinite);
            QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyXAt, 3.0e9f), v, &e));
            QCOMPARE(e, DecodeError::AbsurdValue);
            QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyQxAt, 40.0f), v,
                                 &e)); // |q| far from 1
            QCOMPARE(e, DecodeError::AbsurdValue);
        }
    }

    void unsupportedVersions() {
        DecodeError e{};
        QVERIFY(!decodeFrame(fixtures::frame31().payload, Version{}, &e));
        QCOMPARE(e, DecodeError::UnsupportedVersion);
        QVERIFY(!decodeFrame(fixtures::frame31().payload, Version{9, 0, 0, 0}, &e));
        QCOMPARE(e, DecodeError::UnsupportedVersion);
        // Versions beyond the newest layout known: refused, not misread as 4.2 (4.1, 4.0).
        QCOMPARE(Version::newestKnown(), v42);
        QVERIFY(v42.supported() && (Version{4, 2, 1, 0}).supported() && v40.supported());
        QVERIFY(!v43.supported() && !(Version{5, 0, 0, 0}).supported());
        QVERIFY(!(Version{1, 9, 0, 0}).supported());
        QVERIFY(!decodeFrame(fixtures::frame41().payload, v43, &e));
        QCOMPARE(e, DecodeError::UnsupportedVersion);
        QVERIFY(!decodeModelDef(fixtures::modelDef42().payload, v43, &e));
        QCOMPARE(e, DecodeError::UnsupportedVersion);
        QCOMPARE(unsupportedVersionText(v43),
                 QStringLiteral("NatNet 4.3 is not supported: the newest layout known is 4.2"));
        QVERIFY(unsupportedVersionText(Version{1, 5, 0, 0}).contains("2.0"));

        // A SERVERINFO announcing 4.3: the client stays unconnected and says why.
        ServerDescription info;
        info.natnetVersion = v43;
        const QByteArray packet = encodeServerInfo(info);
        QVERIFY(!decodeServerInfo(splitPacket(packet)->payload, &e));
        QCOMPARE(e, DecodeError::UnsupportedVersion);
        QCOMPARE(serverInfoVersion(splitPacket(packet)->payload), std::optional<Version>(v43));
        QCOMPARE(serverInfoVersion(QByteArray(100, '\0')), std::nullopt);
        input::NatNetClient client;
        client.processDatagram(packet);
        QCOMPARE(client.state(), input::NatNetClient::State::Idle);
        QVERIFY(client.versionRefused());
        QVERIFY2(client.errorString().contains("newest layout known is 4.2"),
                 qPrintable(client.errorString()));
        info.natnetVersion = v42; // the same server, asked for 4.2, is fine
        client.processDatagram(encodeServerInfo(info));
        QCOMPARE(client.state(), input::NatNetClient::State::Connected);
        QVERIFY(!client.versionRefused());
        QCOMPARE(client.version(), v42);
    }

    void modelDef42ReadsTheRotation() {
        const fixtures::ModelDefFixture fx = fixtures::modelDef42();
        DecodeError e{};
        const auto defs = decodeModelDef(fx.payload, v42, &e);
        QVERIFY2(defs, toString(e));
        QCOMPARE(defs->markerSetNames, std::vector<QString>{QStringLiteral("wand")});
        QCOMPARE(defs->rigidBodies.size(), size_t(2));
        const RigidBodyDescription& a = defs->rigidBodies[0];
        QCOMPARE(a.name, QStringLiteral("right hand"));
        QCOMPARE(a.id, 1);
        QCOMPARE(a.parentId, -1);
        QCOMPARE(a.offset, Eigen::Vector3f(fx.offset0[0], fx.offset0[1], fx.offset0[2]));
        // Exactly as sent (x, y, z, w on the wire).
        QCOMPARE(a.rotation.x(), fx.rotation0[0]);
        QCOMPARE(a.rotation.y(), fx.rotation0[1]);
        QCOMPARE(a.rotation.z(), fx.rotation0[2]);
        QCOMPARE(a.rotation.w(), fx.rotation0[3]);
        const RigidBodyDescription& b = defs->rigidBodies[1];
        QCOMPARE(b.name, QStringLiteral("left hand"));
        QCOMPARE(b.id, 2);
        QCOMPARE(b.rotation.y(), fx.rotation1[1]);
        QCOMPARE(b.rotation.w(), fx.rotation1[3]);

        // The bug this fixes: read with the 4.1 layout, qx (0.5f = 0x3f000000) is taken for the
        // marker count and the whole MODELDEF is lost.
        QVERIFY(!decodeModelDef(fx.payload, v41, &e));
        // Cut anywhere: rejected or partial, never a crash.
        for (qsizetype n = 0; n < fx.payload.size(); ++n)
            decodeModelDef(QByteArray(fx.payload.constData(), n), v42);
        // A NaN rotation is refused.
        QByteArray bad = fx.payload;
        const qsizetype at = bad.indexOf("right hand") + 11 + 4 + 4 + 12;
        QVERIFY(decodeModelDef(withF32(bad, at, 0.5f), v42)); // the offset is right
        QVERIFY(
            !decodeModelDef(withF32(bad, at, std::numeric_limits<float>::quiet_NaN()), v42, &e));
        QCOMPARE(e, DecodeError::NonFinite);

        // Encoder round trip: the rotation is written from 4.2 on only.
        ModelDefinitions m;
        RigidBodyDescription d;
        d.name = QStringLiteral("wand");
        d.id = 5;
        d.offset = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
        d.rotation = Eigen::Quaternionf(0.5f, 0.5f, -0.5f, 0.5f);
        m.rigidBodies.push_back(d);
        for (Version v : {v29, v31, v40, v41, v42}) {
            const QByteArray encoded = encodeModelDef(m, v);
            const auto back = decodeModelDef(splitPacket(encoded)->payload, v, &e);
            QVERIFY2(back, qPrintable(v.toString() + ": " + toString(e)));
            QCOMPARE(back->rigidBodies.at(0).name, QStringLiteral("wand"));
            QCOMPARE(back->rigidBodies.at(0).offset, d.offset);
            QCOMPARE(back->rigidBodies.at(0).rotation.coeffs(),
                     v.atLeast(4, 2) ? d.rotation.coeffs()
                                     : Eigen::Quaternionf::Identity().coeffs());
        }
        QCOMPARE(encodeModelDef(m, v42).size(), encodeModelDef(m, v41).size() + 16);
    }

    void zeroQuaternionDropsOnlyThatBody() {
        // Before 2.6 there is no tracking flag: a lost body comes as a zero quaternion. The frame
        // and its other bodies are kept; the body is left out and counted.
        const fixtures::Fixture fx = fixtures::frame25ZeroQuaternion();
        DecodeError e{};
        const auto f = decodeFrame(fx.payload, v25, &e);
        QVERIFY2(f, toString(e));
        QCOMPARE(f->frameNumber, 3);
        QCOMPARE(f->rigidBodies.size(), size_t(2));
        QCOMPARE(f->rigidBodies[0].id, 1);
        QCOMPARE(f->rigidBodies[1].id, 3);
        QCOMPARE(f->rigidBodies[1].position.x(), -0.4f);
        QCOMPARE(f->rigidBodies[1].orientation.coeffs(), Eigen::Vector4f(0.5f, 0.5f, 0.5f, 0.5f));
        QCOMPARE(f->skeletons.size(), size_t(1));
        QCOMPARE(f->skeletons[0].rigidBodies.size(), size_t(1));
        QCOMPARE(f->skeletons[0].rigidBodies[0].id, 81);
        QCOMPARE(f->rigidBodiesDropped, 2);
        QCOMPARE(f->latency, 0.003f);
        QCOMPARE(f->timestamp, 2.5);
        // Into a reused frame: the count starts again.
        Frame reused = *f;
        QCOMPARE(decodeFrameInto(fixtures::frame31().payload, v31, reused), DecodeError::None);
        QCOMPARE(reused.rigidBodiesDropped, 0);
        // Truncated anywhere: still rejected.
        for (qsizetype n = 0; n < fx.payload.size(); ++n)
            QVERIFY(!decodeFrame(QByteArray(fx.payload.constData(), n), v25));
        // Still hostile: a quaternion far beyond unit length rejects the frame.
        QVERIFY(!decodeFrame(withF32(fx.payload, fx.firstBodyQxAt, 40.0f), v25, &e));
        QCOMPARE(e, DecodeError::AbsurdValue);
        // All zero: a frame with no bodies, all counted.
        QByteArray allZero = withF32(fx.payload, fx.firstBodyQxAt + 12, 0.0f);
        allZero = withF32(allZero, fx.firstBodyQxAt + 2 * 40 + 12, 0.0f);
        for (int k = 0; k < 4; ++k)
            allZero = withF32(allZero, fx.firstBodyQxAt + 2 * 40 + 4 * k, 0.0f);
        const auto none = decodeFrame(allZero, v25);
        QVERIFY(none);
        QVERIFY(none->rigidBodies.empty());
        QCOMPARE(none->rigidBodiesDropped, 4);

        // From 2.6 an untracked body with zeros is kept (flagged); a "tracked" zero is dropped.
        Frame g;
        RigidBody tracked, untracked, zero;
        tracked.id = 1;
        untracked.id = 2;
        untracked.trackingValid = false;
        untracked.orientation.coeffs().setZero();
        zero.id = 3;
        zero.orientation.coeffs().setZero();
        g.rigidBodies = {tracked, untracked, zero};
        for (Version v : {Version{2, 0, 0, 0}, v25, v29, v31, v41, v42}) {
            const auto back = decodeFrame(splitPacket(encodeFrame(g, v))->payload, v, &e);
            QVERIFY2(back, qPrintable(v.toString() + ": " + toString(e)));
            const bool flag = v.atLeast(2, 6);
            QCOMPARE(back->rigidBodies.size(), size_t(flag ? 2 : 1));
            QCOMPARE(back->rigidBodiesDropped, flag ? 1 : 2);
            QCOMPARE(back->rigidBodies[0].id, 1);
            if (flag) {
                QCOMPARE(back->rigidBodies[1].id, 2);
                QVERIFY(!back->rigidBodies[1].trackingValid);
                QCOMPARE(back->rigidBodies[1].orientation.coeffs(),
                         Eigen::Quaternionf::Identity().coeffs());
            }
        }

        // The client counts what was dropped and delivers the rest.
        input::NatNetClient client;
        ServerDescription info;
        info.natnetVersion = v25;
        client.processDatagram(encodeServerInfo(info));
        QSignalSpy frames(&client, &input::NatNetClient::frameReceived);
        client.processDatagram(encodePacket(FrameOfData, fx.payload));
        client.processDatagram(encodePacket(FrameOfData, fx.payload));
        QCOMPARE(frames.count(), 2);
        QCOMPARE(client.packetsDropped(), quint64(0));
        QCOMPARE(client.rigidBodiesDropped(), quint64(4));
        QCOMPARE(client.lastFrame().rigidBodies.size(), size_t(2));
    }

    void unitQuaternionsArriveExactly() {
        // Unit to float precision: passed on bit for bit (interop tests compare exactly); others
        // are normalised.
        Frame f;
        RigidBody rb;
        rb.id = 4;
        rb.orientation = Eigen::Quaternionf(0.8f, 0.0f, 0.6f, 0.0f); // |q| = 1 +- 1 ulp
        f.rigidBodies.push_back(rb);
        rb.id = 5;
        rb.orientation = Eigen::Quaternionf(1.2f, 0.0f, 0.0f, 0.0f); // 1.2: normalised
        f.rigidBodies.push_back(rb);
        for (Version v : {v29, v31, v41, v42}) {
            const auto back = decodeFrame(splitPacket(encodeFrame(f, v))->payload, v);
            QVERIFY(back);
            QCOMPARE(back->rigidBodies[0].orientation.coeffs(),
                     f.rigidBodies[0].orientation.coeffs());
            QCOMPARE(back->rigidBodies[1].orientation.coeffs(),
                     Eigen::Quaternionf::Identity().coeffs());
        }
    }

    void connectVersionRequest() {
        QCOMPARE(decodeConnectVersion(splitPacket(encodeConnect(v42))->payload),
                 std::optional<Version>(v42));
        QCOMPARE(decodeConnectVersion(splitPacket(encodeConnect(v31))->payload),
                 std::optional<Version>(v31));
        QCOMPARE(decodeConnectVersion(QByteArray("Ping\0", 5)), std::nullopt); // older SDKs
        QCOMPARE(decodeConnectVersion(QByteArray(270, '\0')), std::nullopt);
    }

    void garbageNeverCrashes() {
        QRandomGenerator rng(1234);
        int accepted = 0;
        for (int i = 0; i < 20000; ++i) {
            QByteArray junk(int(rng.bounded(600)), Qt::Uninitialized);
            for (char& c : junk)
                c = char(rng.bounded(256));
            if (i % 3 == 0 && junk.size() > 8) // plausible small counts make parsing go deeper
                for (int k = 0; k + 4 <= junk.size(); k += 4)
                    if (rng.bounded(2))
                        junk[k + 1] = junk[k + 2] = junk[k + 3] = 0;
            for (Version v : {v29, v31, v41, v42, Version{2, 0, 0, 0}, Version{2, 6, 0, 0}, v40}) {
                if (const auto f = decodeFrame(junk, v)) {
                    ++accepted;
                    for (const RigidBody& rb : f->rigidBodies) {
                        QVERIFY(rb.position.allFinite());
                        QVERIFY(rb.position.cwiseAbs().maxCoeff() <= kMaxAbsCoordinate);
                        QVERIFY(std::abs(rb.orientation.norm() - 1.0f) < 1e-3f);
                    }
                }
                decodeModelDef(junk, v);
            }
            decodeServerInfo(junk);
            splitPacket(junk);
        }
        qInfo("garbage frames accepted (all finite): %d", accepted);
    }

    void mutatedFixturesNeverCrash() {
        // Flip a few bytes of valid frames: the parser goes deep, then must accept sane values
        // only.
        QRandomGenerator rng(99);
        int accepted = 0, rejected = 0;
        const std::pair<fixtures::Fixture, Version> cases[] = {
            {fixtures::frame29(), v29}, {fixtures::frame31(), v31}, {fixtures::frame41(), v41}};
        for (const auto& [fx, v] : cases) {
            for (int i = 0; i < 5000; ++i) {
                QByteArray m = fx.payload;
                const int flips = 1 + int(rng.bounded(4));
                for (int k = 0; k < flips; ++k)
                    m[int(rng.bounded(int(m.size())))] = char(rng.bounded(256));
                if (rng.bounded(4) == 0)
                    m.truncate(int(rng.bounded(int(m.size()))));
                const QByteArray exact(m.constData(), m.size());
                if (const auto f = decodeFrame(exact, v)) {
                    ++accepted;
                    for (const RigidBody& rb : f->rigidBodies) {
                        QVERIFY(rb.position.allFinite());
                        QVERIFY(rb.position.cwiseAbs().maxCoeff() <= kMaxAbsCoordinate);
                        QVERIFY(std::abs(rb.orientation.norm() - 1.0f) < 1e-3f);
                    }
                } else {
                    ++rejected;
                }
            }
        }
        qInfo("mutated frames: %d accepted (sane), %d rejected", accepted, rejected);
        QVERIFY(accepted > 0 && rejected > 0);
    }

    void clientCountsAndDropsHostilePackets() {
        input::NatNetClient client;
        ServerDescription info;
        info.natnetVersion = v31;
        client.processDatagram(encodeFrame(Frame{}, v31)); // before SERVERINFO: dropped
        QCOMPARE(client.packetsDropped(), quint64(1));
        client.processDatagram(encodeServerInfo(info));
        QCOMPARE(client.version(), v31);
        QSignalSpy frames(&client, &input::NatNetClient::frameReceived);
        const QByteArray good = encodePacket(FrameOfData, fixtures::frame31().payload);
        client.processDatagram(good);
        client.processDatagram(good.left(good.size() - 3));
        client.processDatagram(QByteArray("\x07\x00\xff\xff", 4));
        client.processDatagram(
            encodePacket(FrameOfData, withI32(fixtures::frame31().payload,
                                              fixtures::frame31().rigidBodyCountAt, -5)));
        QCOMPARE(frames.count(), 1);
        QCOMPARE(client.framesDecoded(), quint64(1));
        QCOMPARE(client.packetsDropped(), quint64(4));
        QCOMPARE(client.lastDropReason(), DecodeError::NegativeCount);
    }

    void serverInfoLayout() {
        fixtures::Bytes w;
        QByteArray name("Motive");
        name.resize(256, '\0');
        w.b = name;
        for (int b : {3, 1, 0, 0, 4, 1, 0, 0})
            w.b.append(char(b));
        w.u64(10000000)
            .raw("\xf7\x05", 2)
            .raw("\x01", 1)
            .raw("\xef\xff\x2a\x63", 4); // port 1527, multicast
        const auto info = decodeServerInfo(w.b);
        QVERIFY(info);
        QCOMPARE(info->appName, QStringLiteral("Motive"));
        QCOMPARE(info->natnetVersion, v41);
        QCOMPARE(info->dataPort, quint16(1527));
        QVERIFY(info->isMulticast);
        QCOMPARE(info->multicastAddress[3], quint8(99));
        QVERIFY(!decodeServerInfo(w.b.left(200)));
        // Round trip through the encoder.
        const QByteArray encoded = encodeServerInfo(*info); // the packet views into it
        const auto packet = splitPacket(encoded);
        QVERIFY(packet && packet->messageId == ServerInfo);
        QCOMPARE(decodeServerInfo(packet->payload)->dataPort, quint16(1527));
    }

    void connectPacketLayout() {
        const QByteArray c = encodeConnect(v41);
        QCOMPARE(c.size(), 4 + 270);
        QCOMPARE(c.left(4), QByteArray("\x00\x00\x0e\x01", 4));
        QCOMPARE(c.mid(4, 4), QByteArray("Ping"));
        QCOMPARE(quint8(c[4 + 265]), quint8(4));
        QCOMPARE(quint8(c[4 + 266]), quint8(1));
    }

    void modelDefLayout() {
        // 3.1: one marker set and two rigid bodies, byte by byte.
        fixtures::Bytes w;
        w.i32(3);
        w.i32(0).str("wand").i32(2).str("m1").str("m2");
        w.i32(1)
            .str("right hand")
            .i32(1)
            .i32(-1)
            .f32(0)
            .f32(0)
            .f32(0)
            .i32(1)
            .f32(0)
            .f32(0.01f)
            .f32(0)
            .i32(0);
        w.i32(1).str("left hand").i32(2).i32(-1).f32(0).f32(0).f32(0).i32(0);
        const auto defs = decodeModelDef(w.b, v31);
        QVERIFY(defs);
        QCOMPARE(defs->markerSetNames.size(), size_t(1));
        QCOMPARE(defs->rigidBodies.size(), size_t(2));
        QCOMPARE(defs->rigidBodies[0].name, QStringLiteral("right hand"));
        QCOMPARE(defs->rigidBodies[1].id, 2);
        for (qsizetype n = 0; n < w.size(); ++n)
            decodeModelDef(QByteArray(w.b.constData(), n), v31); // never crashes
        // 4.1 round trip (byte counts) through the encoder.
        ModelDefinitions m;
        m.rigidBodies.push_back({QStringLiteral("right hand"), 7, -1, Eigen::Vector3f::Zero()});
        for (Version v : {v29, v31, v41}) {
            const QByteArray encoded = encodeModelDef(m, v);
            const auto p = splitPacket(encoded);
            QVERIFY(p);
            const auto back = decodeModelDef(p->payload, v);
            QVERIFY(back);
            QCOMPARE(back->rigidBodies.at(0).name, QStringLiteral("right hand"));
            QCOMPARE(back->rigidBodies.at(0).id, 7);
        }
    }

    // Found by fuzz_natnet (tests/fuzz): a marker-set name of 255 invalid UTF-8 bytes decodes (each
    // byte becomes U+FFFD, 3 bytes), and the encoder wrote the 765-byte name back, which no decoder
    // accepts (names are at most 256 bytes with the NUL): the simulator could send frames and model
    // definitions with long or non-ASCII names that every client drops. The encoder now cuts names
    // to 255 bytes at a character boundary.
    void fuzzFindingLongNamesStayDecodable() {
        const QByteArray input =
            QByteArray::fromHex("0907000f012a00000001000000ffffffffffffffffffffffffffffffffffffffff"
                                "ffffffffffffffffffffffffffffff"
                                "ffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffffff"
                                "ffffffffffffffffffffffffffffff"
                                "ffffffffffffffffffffffffffffffffffffffffffffffffffffffff77616e6400"
                                "02000000003b000001000000000080"
                                "3f000000000ad7233c0000803f00000000010000000000003f0000003f00000000"
                                "0100000001000000000000009a9999"
                                "3fcdccccbd00000000000000000000000000000000000000000000000000000000"
                                "000000000000000000000002000000"
                                "00000000000000000000000000000000833f6f12033a0100feffffff3233b3b89a"
                                "9999fe3fcdccccbd0000000077577d"
                                "3e00000000a50a04000000f80000000a000100000000000000");
        // Byte 0 picks the version in fuzz_natnet's table: 9 -> 3.0.
        const Version v30{3, 0, 0, 0};
        QCOMPARE(int(quint8(input[0])), 9);
        const auto packet = splitPacket(QByteArrayView(input).sliced(1));
        QVERIFY(packet && packet->messageId == FrameOfData);
        const auto frame = decodeFrame(packet->payload, v30);
        QVERIFY(frame);
        QCOMPARE(frame->markerSets.size(), size_t(1));
        QVERIFY(frame->markerSets[0].name.toUtf8().size() > 255);
        DecodeError error = DecodeError::None;
        const QByteArray again = encodeFrame(*frame, v30);
        const auto back = decodeFrame(splitPacket(again)->payload, v30, &error);
        QVERIFY2(back, toString(error));
        QCOMPARE(back->rigidBodies.size(), frame->rigidBodies.size());
        QVERIFY(back->markerSets[0].name.toUtf8().size() <= 255);
        QVERIFY(frame->markerSets[0].name.startsWith(back->markerSets[0].name));

        // The same for names the simulator's script may hold: long ASCII, long multi-byte, a NUL.
        const QString names[] = {QString(300, QLatin1Char('x')),
                                 QString(200, QChar(0x00e9)) /* é: 2 bytes */,
                                 QStringLiteral("left") + QChar(0) + QStringLiteral("hand")};
        for (const QString& name : names) {
            Frame f;
            f.markerSets.push_back({name, {Eigen::Vector3f(0, 1, 0)}});
            ModelDefinitions m;
            m.rigidBodies.push_back({name, 3, -1, Eigen::Vector3f::Zero()});
            m.markerSetNames.push_back(name);
            for (Version v : {Version{2, 9, 0, 0}, v30, Version{3, 1, 0, 0}, Version{4, 1, 0, 0}}) {
                const auto decoded =
                    decodeFrame(splitPacket(encodeFrame(f, v))->payload, v, &error);
                QVERIFY2(decoded, toString(error));
                const QString got = decoded->markerSets.at(0).name;
                QVERIFY(got.toUtf8().size() <= 255);
                QVERIFY(name.startsWith(got));
                QVERIFY(!got.isEmpty());
                QVERIFY(!got.contains(QChar(0xfffd))); // cut between characters, never inside one
                const auto defs =
                    decodeModelDef(splitPacket(encodeModelDef(m, v))->payload, v, &error);
                QVERIFY2(defs, toString(error));
                QVERIFY(name.startsWith(defs->rigidBodies.at(0).name));
                QCOMPARE(defs->rigidBodies.at(0).id, 3);
            }
        }
    }

    void encoderRoundTrip() {
        Frame f;
        f.frameNumber = 99;
        for (int i = 0; i < 10; ++i) {
            RigidBody rb;
            rb.id = i + 1;
            rb.position = Eigen::Vector3f(0.1f * i, 1.0f, -0.2f * i);
            rb.orientation =
                Eigen::Quaternionf(Eigen::AngleAxisf(0.3f * i, Eigen::Vector3f::UnitY()));
            rb.trackingValid = i % 2 == 0;
            f.rigidBodies.push_back(rb);
        }
        f.labeledMarkers.push_back({5, Eigen::Vector3f(1, 2, 3), 0.01f, 0, 0.001f});
        f.timestamp = 12.5;
        for (Version v : {Version{2, 0, 0, 0}, Version{2, 5, 0, 0}, Version{2, 6, 0, 0}, v29,
                          Version{2, 11, 0, 0}, Version{3, 0, 0, 0}, v31, v40, v41, v42}) {
            const QByteArray encoded = encodeFrame(f, v);
            const auto p = splitPacket(encoded);
            QVERIFY(p && p->messageId == FrameOfData);
            const auto back = decodeFrame(p->payload, v);
            QVERIFY2(back, qPrintable(v.toString()));
            QCOMPARE(back->rigidBodies.size(), size_t(10));
            QCOMPARE(back->rigidBodies[3].position, f.rigidBodies[3].position);
            QCOMPARE(back->rigidBodies[3].trackingValid, v.atLeast(2, 6) ? false : true);
            QCOMPARE(back->labeledMarkers.size(), size_t(v.atLeast(2, 3) ? 1 : 0));
        }
    }
};

QTEST_GUILESS_MAIN(TestNatNetDecoder)
#include "tst_natnet_decoder.moc"
