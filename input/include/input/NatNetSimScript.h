// NatNetSimScript: the scripted motion of the rigid bodies a simulated NatNet server streams —
// per body an id, a name and either a parametric circle or keyframes (linear position, slerped
// orientation, optionally looping). Units are the tracking system's (Motive: metres, Y up).
// JSON:
//   {"rigidBodies": [
//     {"id": 1, "name": "right hand",
//      "circle": {"center": [0, 1.2, 0], "radius": 0.2, "periodS": 4, "plane": "xz"}},
//     {"id": 2, "name": "left hand", "loop": true,
//      "keyframes": [{"t": 0, "position": [x, y, z], "orientation": [w, x, y, z]}, ...]}]}
#pragma once

#include "input/NatNetTypes.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace input {

struct SimKeyframe {
    double t = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct SimRigidBody {
    qint32 id = 1;
    QString name;
    bool isCircle = true;
    Eigen::Vector3d center = Eigen::Vector3d(0.0, 1.2, 0.0);
    double radius = 0.2;
    double periodS = 4.0;
    QString plane = QStringLiteral("xz"); ///< "xy", "xz" or "yz"
    std::vector<SimKeyframe> keyframes;   ///< sorted by t (when !isCircle)
    bool loop = true;

    /// Pose at time t (seconds since the start of streaming).
    natnet::RigidBody poseAt(double t) const;
};

struct NatNetSimScript {
    std::vector<SimRigidBody> rigidBodies;

    /// "right hand" (id 1) on a 0.2 m circle around (0, 1.2, 0) in the xz plane, 4 s a turn.
    static NatNetSimScript defaultCircle();
    static std::optional<NatNetSimScript> fromJson(const QByteArray& json,
                                                   QString* error = nullptr);
    static std::optional<NatNetSimScript> load(const QString& path, QString* error = nullptr);

    natnet::Frame frameAt(double t, qint32 frameNumber) const;
    natnet::ModelDefinitions modelDefinitions() const;
};

} // namespace input
