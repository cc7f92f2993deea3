// NatNetCodec: pure, bounds-checked functions between NatNet packets and NatNetTypes.
// Decoding never trusts a count or a length: a malformed, truncated or hostile packet yields an
// error reason (never a crash, never a wild value: non-finite and absurd poses are rejected).
// The encoder writes the same layouts; the simulator and test fixtures use it.
// Version gates (see docs/INPUT.md): rigid-body markers < 3.0 (ids/sizes >= 2.0), mean error
// >= 2.0, params >= 2.6, skeletons >= 2.1, labelled markers >= 2.3 (params >= 2.6, residual
// >= 3.0), force plates >= 2.9, devices >= 2.11, latency < 3.0, f64 timestamp >= 2.7, exposure
// timestamps >= 3.0, assets and per-section byte counts >= 4.1, precision timestamp >= 4.1,
// rigid-body description rotation >= 4.2. Versions newer than Version::newestKnown() are refused.
#pragma once

#include "input/NatNetTypes.h"

#include <QByteArray>
#include <QByteArrayView>

#include <optional>

namespace input::natnet {

enum class DecodeError {
    None,
    Truncated,
    NegativeCount,
    HugeCount,
    NonFinite,
    AbsurdValue,
    UnsupportedVersion,
    BadLength,
    WrongMessage,
    BadString,
};
const char* toString(DecodeError error);

/// "NatNet 4.3 is not supported: the newest layout known is 4.2" (or "... older than 2.0").
QString unsupportedVersionText(Version version);

struct Packet {
    quint16 messageId = 0;
    QByteArrayView payload;
};

/// Splits `u16 id, u16 payloadBytes, payload`; the declared length must fit the datagram.
/// The payload is a view into `datagram`: keep the datagram alive while using it.
std::optional<Packet> splitPacket(QByteArrayView datagram, DecodeError* error = nullptr);

/// Frame of data payload (message 7, without the 4-byte header) for `version`.
std::optional<Frame> decodeFrame(QByteArrayView payload, Version version,
                                 DecodeError* error = nullptr);
/// Same, into an existing frame (reuses its capacity: the allocation-free path of the client).
DecodeError decodeFrameInto(QByteArrayView payload, Version version, Frame& frame);

std::optional<ServerDescription> decodeServerInfo(QByteArrayView payload,
                                                  DecodeError* error = nullptr);
/// The NatNet version a SERVERINFO payload announces, supported or not (nullopt when too short):
/// lets the client say which version it refused.
std::optional<Version> serverInfoVersion(QByteArrayView payload);
/// The version a CONNECT payload requests (SDK 4.x: bytes 265..268); nullopt for older clients,
/// which send just "Ping" (or zeros there).
std::optional<Version> decodeConnectVersion(QByteArrayView payload);
/// Rigid-body and marker-set names; unknown dataset types end parsing before 4.1 (their length is
/// unknown) and are skipped by their byte count from 4.1.
std::optional<ModelDefinitions> decodeModelDef(QByteArrayView payload, Version version,
                                               DecodeError* error = nullptr);

QByteArray encodePacket(quint16 messageId, QByteArrayView payload);
/// CONNECT as SDK 4.x clients send it: 270 bytes, "Ping" first, the requested version at 265..268.
QByteArray encodeConnect(Version requested);
QByteArray encodeServerInfo(const ServerDescription& info);
/// Whole packets (header included), ready to send.
QByteArray encodeFrame(const Frame& frame, Version version);
QByteArray encodeModelDef(const ModelDefinitions& defs, Version version);

} // namespace input::natnet
