// NatNetTypes: plain data of the OptiTrack NatNet protocol — message ids, the protocol version,
// server info, model definitions (rigid-body names) and frames of data — shared by the decoder,
// the encoder (used by the simulator and test fixtures), the client and the cursor source.
#pragma once

#include <Eigen/Geometry>
#include <QString>
#include <QtGlobal>

#include <vector>

namespace input::natnet {

enum MessageId : quint16 {
    Connect = 0,
    ServerInfo = 1,
    Request = 2,
    Response = 3,
    RequestModelDef = 4,
    ModelDef = 5,
    RequestFrameOfData = 6,
    FrameOfData = 7,
    MessageString = 8,
    Disconnect = 9,
    KeepAlive = 10,
    UnrecognizedRequest = 100,
};

constexpr quint16 kDefaultCommandPort = 1510;
constexpr quint16 kDefaultDataPort = 1511;
constexpr const char* kDefaultMulticastGroup = "239.255.42.99";
/// Positions beyond this (in tracking units, metres or mm) are treated as hostile.
constexpr float kMaxAbsCoordinate = 1.0e5f;

struct Version {
    quint8 major = 0, minor = 0, build = 0, revision = 0;
    constexpr bool atLeast(int ma, int mi) const {
        return major > ma || (major == ma && minor >= mi);
    }
    /// The newest protocol whose layout the decoder knows (4.2: rigid-body descriptions carry a
    /// rotation). Anything newer is refused rather than misread.
    static constexpr Version newestKnown() { return Version{4, 2, 0, 0}; }
    /// 2.0 up to newestKnown() (its build and revision numbers do not change the layout).
    constexpr bool supported() const { return atLeast(2, 0) && !newerThanKnown(); }
    constexpr bool newerThanKnown() const {
        constexpr Version n = newestKnown();
        return major > n.major || (major == n.major && minor > n.minor);
    }
    QString toString() const { return QStringLiteral("%1.%2").arg(major).arg(minor); }
    /// "3.1" or "4.1.0.0"; returns an unsupported (0.0) version on bad text.
    static Version fromString(const QString& text);
    bool operator==(const Version&) const = default;
};

struct ServerDescription {
    QString appName;
    quint8 appVersion[4] = {0, 0, 0, 0};
    Version natnetVersion;
    quint64 highResClockFrequency = 0; ///< >= 3.0
    quint16 dataPort = 0;              ///< >= 3.0 (0 when not sent)
    bool isMulticast = false;          ///< >= 3.0
    quint8 multicastAddress[4] = {0, 0, 0, 0};
};

struct RigidBody {
    qint32 id = 0;
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
    float meanError = 0.0f;
    bool trackingValid = true; ///< params bit 0 from 2.6 on; assumed true before
};

struct LabeledMarker {
    qint32 id = 0; ///< from 3.0: asset id << 16 | marker id
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    float size = 0.0f;
    qint16 params = 0;
    float residual = 0.0f;
};

struct MarkerSet {
    QString name;
    std::vector<Eigen::Vector3f> markers;
};

struct Skeleton {
    qint32 id = 0;
    std::vector<RigidBody> rigidBodies;
};

/// A peripheral device of the frame (NatNet >= 2.11: NI-DAQ analog channels, a foot switch on
/// one of them; natnet-sim streams a scripted body's buttons as the device with the body's id,
/// one channel per button bit, 1 = pressed). The first sample of each channel is kept.
struct AnalogDevice {
    qint32 id = 0;
    std::vector<float> channels; ///< non-finite samples are read as 0
};

struct Frame {
    qint32 frameNumber = 0;
    std::vector<MarkerSet> markerSets;
    std::vector<Eigen::Vector3f> otherMarkers;
    std::vector<RigidBody> rigidBodies;
    std::vector<Skeleton> skeletons;
    std::vector<LabeledMarker> labeledMarkers;
    std::vector<AnalogDevice> devices; ///< >= 2.11
    float latency = 0.0f;              ///< < 3.0
    quint32 timecode = 0, timecodeSub = 0;
    double timestamp = 0.0;
    quint64 midExposureTimestamp = 0, dataReceivedTimestamp = 0, transmitTimestamp = 0; ///< >= 3.0
    quint32 precisionTimestampSecs = 0, precisionTimestampFraction = 0;                 ///< >= 4.1
    qint16 params = 0; ///< 0x01 recording, 0x02 models changed
    /// Tracked bodies left out of rigidBodies (and skeletons) because their orientation was a zero
    /// quaternion (pre-2.6 servers have no tracking flag and send zeros for a lost body): the
    /// other bodies of the frame are kept.
    int rigidBodiesDropped = 0;

    void clear(); ///< empties the lists but keeps their capacity (for decodeFrameInto)
};

struct RigidBodyDescription {
    QString name;
    qint32 id = 0;
    qint32 parentId = -1;
    Eigen::Vector3f offset = Eigen::Vector3f::Zero();
    /// Rotation offset, on the wire from NatNet 4.2 on (identity before).
    Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
};

struct ModelDefinitions {
    std::vector<RigidBodyDescription> rigidBodies;
    std::vector<QString> markerSetNames;
};

} // namespace input::natnet
