// CursorFixtures: cursor updates as the input tests hand them to a CursorHub — a pose only, or
// buttons only, as a tracker and a WiiMote would send them.
#pragma once

#include <input/CursorState.h>

#include <Eigen/Core>
#include <QString>

namespace cursortest {

inline input::CursorState pose(const QString& name, const Eigen::Vector3d& p, bool valid = true) {
    input::CursorState s;
    s.name = name;
    s.position = p;
    s.valid = valid;
    s.fields = input::CursorState::Pose;
    return s;
}

inline input::CursorState buttonsOf(const QString& name, quint32 b, bool valid = true) {
    input::CursorState s;
    s.name = name;
    s.buttons = b;
    s.valid = valid;
    s.fields = input::CursorState::Buttons;
    return s;
}

} // namespace cursortest
