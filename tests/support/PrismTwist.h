// PrismTwist: the twist of a tensegrity prism document made by physics::makeTensegrityPrism — the
// mean angle, about the axis through the centres of the bottom and top node polygons, from each
// strut's bottom hole ("Bottom end" sector) to its top hole ("Top end"), in degrees. Shared by the
// physics and GUI tests of the form-finding.
#pragma once

#include <model/Document.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace testsupport {

inline double prismTwistDeg(const model::Document& d) {
    std::vector<Eigen::Vector3d> bottom, top;
    for (const model::Sector& s : d.sectors())
        (s.name == QLatin1String("Top end") ? top : bottom).push_back(d.anchorPoints(s.id).front());
    Eigen::Vector3d cb = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < bottom.size(); ++i) {
        cb += bottom[i] / double(bottom.size());
        ct += top[i] / double(top.size());
    }
    const Eigen::Vector3d axis = (ct - cb).normalized();
    double sum = 0.0;
    for (size_t i = 0; i < bottom.size(); ++i) {
        Eigen::Vector3d b = bottom[i] - cb, t = top[i] - ct;
        b -= axis * axis.dot(b);
        t -= axis * axis.dot(t);
        sum += std::atan2(axis.dot(b.cross(t)), b.dot(t));
    }
    return sum / double(bottom.size()) * 180.0 / std::numbers::pi;
}

} // namespace testsupport
