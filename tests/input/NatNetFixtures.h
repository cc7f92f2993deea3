// NatNetFixtures: FRAMEOFDATA payloads for NatNet 2.5, 2.9, 3.1 and 4.1 and a 4.2 MODELDEF written
// byte by byte from the protocol layout (docs/INPUT.md), independent of input's encoder, plus the
// offsets of fields that the hostile-packet tests overwrite.
#pragma once

#include <QByteArray>
#include <QtGlobal>

#include <cstring>

namespace fixtures {

struct Bytes {
    QByteArray b;
    Bytes& i32(qint32 v) { return raw(&v, 4); }
    Bytes& u32(quint32 v) { return raw(&v, 4); }
    Bytes& i16(qint16 v) { return raw(&v, 2); }
    Bytes& u64(quint64 v) { return raw(&v, 8); }
    Bytes& f32(float v) { return raw(&v, 4); }
    Bytes& f64(double v) { return raw(&v, 8); }
    Bytes& str(const char* s) {
        b.append(s, qsizetype(std::strlen(s)) + 1);
        return *this;
    }
    Bytes& raw(const void* p, int n) {
        // Little-endian by construction: write byte by byte from the value's numeric bits.
        quint64 bits = 0;
        std::memcpy(&bits, p, size_t(n));
        for (int i = 0; i < n; ++i)
            b.append(char((bits >> (8 * i)) & 0xFF));
        return *this;
    }
    qsizetype size() const { return b.size(); }
};

struct Fixture {
    QByteArray payload;
    qsizetype rigidBodyCountAt = 0; ///< offset of the i32 rigid-body count
    qsizetype firstBodyXAt = 0;     ///< offset of the first body's x
    qsizetype firstBodyQxAt = 0;    ///< offset of the first body's qx
};

/// NatNet 3.1: 1 marker set (1 marker), 2 rigid bodies (2nd untracked), 1 labelled marker,
/// 1 force plate (2 channels), 0 devices, 3.x suffix.
inline Fixture frame31() {
    Bytes w;
    Fixture f;
    w.i32(42);
    w.i32(1).str("hand").i32(1).f32(1).f32(2).f32(3);
    w.i32(0);
    f.rigidBodyCountAt = w.size();
    w.i32(2);
    f.firstBodyXAt = w.size() + 4;
    f.firstBodyQxAt = w.size() + 16;
    w.i32(1).f32(0.1f).f32(1.2f).f32(0.3f).f32(0).f32(0).f32(0).f32(1).f32(0.001f).i16(1);
    w.i32(2)
        .f32(-0.5f)
        .f32(1.0f)
        .f32(0.25f)
        .f32(0)
        .f32(0.70710678f)
        .f32(0)
        .f32(0.70710678f)
        .f32(0.002f)
        .i16(0);
    w.i32(0);                                                                      // skeletons
    w.i32(1).i32(0x00010003).f32(1).f32(1).f32(1).f32(0.014f).i16(0).f32(0.0002f); // labelled
    w.i32(1).i32(7).i32(2).i32(1).f32(5.0f).i32(0);                                // force plates
    w.i32(0);                                                                      // devices
    w.u32(11).u32(12).f64(3.5).u64(100).u64(200).u64(300).i16(0).i32(0);
    f.payload = w.b;
    return f;
}

/// NatNet 2.9: 1 unlabelled marker, 1 rigid body with 2 markers (ids, sizes), 1 skeleton with one
/// body, 1 labelled marker (params, no residual), 0 force plates, no devices (< 2.11), latency.
inline Fixture frame29() {
    Bytes w;
    Fixture f;
    w.i32(7);
    w.i32(0);
    w.i32(1).f32(0.5f).f32(0.5f).f32(0.5f);
    f.rigidBodyCountAt = w.size();
    w.i32(1);
    f.firstBodyXAt = w.size() + 4;
    f.firstBodyQxAt = w.size() + 16;
    w.i32(3).f32(0.2f).f32(1.1f).f32(-0.1f).f32(0).f32(0).f32(0).f32(1);
    w.i32(2).f32(0).f32(0).f32(0).f32(1).f32(1).f32(1).i32(10).i32(11).f32(0.01f).f32(0.01f);
    w.f32(0.0005f).i16(1);
    w.i32(1).i32(5).i32(1); // skeleton 5, one body
    w.i32(9).f32(0).f32(1).f32(0).f32(0).f32(0).f32(0).f32(1).i32(0).f32(0.0f).i16(1);
    w.i32(1).i32(21).f32(0.1f).f32(0.2f).f32(0.3f).f32(0.012f).i16(0); // labelled
    w.i32(0);                                                          // force plates
    w.f32(0.004f);                                                     // latency
    w.u32(1).u32(2).f64(1.25).i16(0).i32(0);
    f.payload = w.b;
    return f;
}

/// NatNet 4.1: byte counts after every section count; one rigid body; one asset section skipped.
inline Fixture frame41() {
    Bytes w;
    Fixture f;
    w.i32(1000);
    w.i32(0).i32(0); // marker sets, bytes
    w.i32(0).i32(0); // other markers, bytes
    f.rigidBodyCountAt = w.size();
    w.i32(1).i32(38);
    f.firstBodyXAt = w.size() + 4;
    f.firstBodyQxAt = w.size() + 16;
    w.i32(4)
        .f32(0.0f)
        .f32(1.5f)
        .f32(0.0f)
        .f32(0)
        .f32(0)
        .f32(0.38268343f)
        .f32(0.92387953f)
        .f32(0.0003f)
        .i16(1);
    w.i32(0).i32(0);                        // skeletons
    w.i32(1).i32(12).i32(77).i32(0).i32(0); // one asset: id, 0 bodies, 0 markers (12 bytes)
    w.i32(0).i32(0);                        // labelled markers
    w.i32(0).i32(0);                        // force plates
    w.i32(0).i32(0);                        // devices
    w.u32(5).u32(6).f64(10.0).u64(1).u64(2).u64(3).u32(1700000000).u32(123).i16(2).i32(0);
    f.payload = w.b;
    return f;
}

/// NatNet 2.5 (no tracking flag before 2.6): three rigid bodies, the second with a zero quaternion
/// (what such servers send for a lost body), one of them also in a skeleton whose second body has
/// a zero quaternion; f32 timestamp (< 2.7), latency.
inline Fixture frame25ZeroQuaternion() {
    Bytes w;
    Fixture f;
    w.i32(3);
    w.i32(0); // marker sets
    w.i32(0); // other markers
    f.rigidBodyCountAt = w.size();
    w.i32(3);
    f.firstBodyXAt = w.size() + 4;
    f.firstBodyQxAt = w.size() + 16;
    // id, x y z, qx qy qz qw, nMarkers (< 3.0), mean error (>= 2.0)
    w.i32(1).f32(0.1f).f32(1.0f).f32(0.2f).f32(0).f32(0).f32(0).f32(1).i32(0).f32(0.001f);
    w.i32(2).f32(0.5f).f32(1.1f).f32(0.3f).f32(0).f32(0).f32(0).f32(0).i32(0).f32(0.0f);
    w.i32(3).f32(-0.4f).f32(0.9f).f32(0.1f).f32(0.5f).f32(0.5f).f32(0.5f).f32(0.5f).i32(0).f32(
        0.002f);
    w.i32(1).i32(8).i32(2); // one skeleton (>= 2.1), id 8, two bodies
    w.i32(81).f32(0).f32(1).f32(0).f32(0).f32(0).f32(0).f32(1).i32(0).f32(0);
    w.i32(82).f32(0).f32(1).f32(0).f32(0).f32(0).f32(0).f32(0).i32(0).f32(0);
    w.i32(0);                                // labelled markers (>= 2.3, no params before 2.6)
    w.f32(0.003f);                           // latency (< 3.0)
    w.u32(9).u32(0).f32(2.5f).i16(0).i32(0); // timecode, sub, f32 timestamp, params, end
    f.payload = w.b;
    return f;
}

/// NatNet 4.2 MODELDEF payload: a marker set, then two rigid-body descriptions whose rotation
/// (qx, qy, qz, qw after the position offset) is not the identity, the first with two markers
/// (positions, active labels, names), each dataset with 4.1's byte count.
struct ModelDefFixture {
    QByteArray payload;
    float rotation0[4] = {0.5f, -0.5f, 0.5f, 0.5f}; ///< qx, qy, qz, qw of the first body
    float rotation1[4] = {0.0f, 0.6f, 0.0f, 0.8f};  ///< of the second
    float offset0[3] = {0.01f, -0.02f, 0.03f};
};
inline ModelDefFixture modelDef42() {
    ModelDefFixture m;
    Bytes w;
    w.i32(3);
    auto dataset = [&w](qint32 type, const Bytes& body) {
        w.i32(type).i32(qint32(body.size()));
        w.b.append(body.b);
    };
    dataset(0, Bytes().str("wand").i32(2).str("w1").str("w2"));
    Bytes rb1;
    rb1.str("right hand").i32(1).i32(-1);
    rb1.f32(m.offset0[0]).f32(m.offset0[1]).f32(m.offset0[2]);
    rb1.f32(m.rotation0[0]).f32(m.rotation0[1]).f32(m.rotation0[2]).f32(m.rotation0[3]);
    rb1.i32(2);
    rb1.f32(0.01f).f32(0).f32(0).f32(0).f32(0.01f).f32(0); // marker offsets
    rb1.i32(11).i32(12);                                   // active labels
    rb1.str("m1").str("m2");                               // marker names (>= 4.0)
    dataset(1, rb1);
    Bytes rb2;
    rb2.str("left hand").i32(2).i32(-1).f32(0).f32(0).f32(0);
    rb2.f32(m.rotation1[0]).f32(m.rotation1[1]).f32(m.rotation1[2]).f32(m.rotation1[3]);
    rb2.i32(0);
    dataset(1, rb2);
    m.payload = w.b;
    return m;
}

} // namespace fixtures
