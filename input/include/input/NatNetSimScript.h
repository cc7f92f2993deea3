// NatNetSimScript: the scripted motion of the rigid bodies a simulated NatNet server streams —
// per body an id, a name and either a parametric circle or keyframes (linear position, slerped
// orientation, optionally looping). Units are the tracking system's (Motive: metres, Y up).
// JSON:
//   {"rigidBodies": [
//     {"id": 1, "name": "right hand",
//      "circle": {"center": [0, 1.2, 0], "radius": 0.2, "periodS": 4, "plane": "xz"}},
//     {"id": 2, "name": "left hand", "loop": true,
//      "keyframes": [{"t": 0, "position": [x, y, z], "orientation": [w, x, y, z]}, ...]}],
//    "events": [{"t": 1.0, "body": 1, "button": "A", "state": "down"},
//               {"t": 3.5, "body": "right hand", "button": "trigger", "state": "up"}]}
// Events press and release a body's buttons at a time (seconds since streaming began): `body`
// is an id or a name of the script, `button` a WiiMote button name (A, B, One, Two, Plus,
// Minus, Home, Up, Down, Left, Right; "trigger" is B) or a bit number 0..15, `state` "down" or
// "up". A body with events streams its buttons as the NatNet device with the body's id, one
// channel per button bit (1 = pressed), so clients see them in the frame's devices section.
#pragma once

#include "input/NatNetTypes.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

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

struct SimButtonEvent {
    double t = 0.0;
    qint32 bodyId = 1;
    quint32 mask = 0; ///< one button bit
    bool down = true;
};

struct NatNetSimScript {
    std::vector<SimRigidBody> rigidBodies;
    std::vector<SimButtonEvent> events; ///< sorted by t

    /// Bit of a button name ("A", "trigger", "7"); 0 when unknown.
    static quint32 buttonBit(const QString& name);
    /// The buttons of a body held at time t (events up to and including t).
    quint32 buttonsAt(qint32 bodyId, double t) const;

    /// "right hand" (id 1) on a 0.2 m circle around (0, 1.2, 0) in the xz plane, 4 s a turn.
    static NatNetSimScript defaultCircle();
    static std::optional<NatNetSimScript> fromJson(const QByteArray& json,
                                                   QString* error = nullptr);
    static std::optional<NatNetSimScript> load(const QString& path, QString* error = nullptr);

    natnet::Frame frameAt(double t, qint32 frameNumber) const;
    natnet::ModelDefinitions modelDefinitions() const;
};

} // namespace input
