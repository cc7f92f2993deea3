// Shared by the interchange tests: the torus they export and read back (one hoop, a 200 mm circle
// swept with a 20 mm round profile, turned and moved off the origin).
#pragma once

#include "Builders.h"

#include <model/Document.h>

#include <QColor>

namespace testsupport {

inline model::HoopId addTorus(model::DocumentData& data,
                              const model::Vec3& position = model::Vec3(30, -20, 150)) {
    model::Hoop hoop = testbuild::circle(200.0, position);
    hoop.id = model::HoopId(data.nextId++);
    hoop.name = QStringLiteral("Torus");
    hoop.shape.profile.kind = sweep::ProfileSpec::Kind::Circle;
    hoop.shape.profile.width = 20.0;
    hoop.shape.profile.segments = 16;
    hoop.shape.sweep.chordTolerance = 0.5;
    hoop.pose.rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.4, model::Vec3(1, 0.5, 0).normalized()));
    hoop.colour = QColor(200, 40, 30);
    data.hoops.push_back(hoop);
    return hoop.id;
}

} // namespace testsupport
