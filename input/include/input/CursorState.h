// CursorState: the device-independent value every cursor source produces and every tool consumes —
// a pose in scene millimetres, a button bit mask, validity and a timestamp, for one named cursor
// ("left hand", "right hand", "mouse", ...).
#pragma once

#include <Eigen/Geometry>
#include <QMetaType>
#include <QString>
#include <QtGlobal>

namespace input {

struct CursorState {
    /// Which parts of the state an update carries. A WiiMote brings only buttons, the OptiTrack
    /// rigid body for the same hand only the pose; CursorHub joins them by cursor name.
    enum Field : quint8 { Pose = 0x1, Buttons = 0x2, All = 0x3 };

    QString name;
    Eigen::Vector3d position =
        Eigen::Vector3d::Zero(); ///< scene mm (tracking units before calibration)
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    quint32 buttons = 0;    ///< device button bits (see CursorHub's button mapping)
    bool valid = false;     ///< pose tracked / device connected
    qint64 timestampUs = 0; ///< monotonic microseconds (CursorHub::nowUs())
    quint8 fields = All;    ///< Field bits present in this update
};

/// Buttons of the built-in sources (ManualCursorSource uses them for the mouse).
namespace buttons {
constexpr quint32 Primary = 0x1;
constexpr quint32 Secondary = 0x2;
constexpr quint32 Middle = 0x4;
} // namespace buttons

} // namespace input

Q_DECLARE_METATYPE(input::CursorState)
