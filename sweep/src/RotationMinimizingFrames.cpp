// RotationMinimizingFrames: the double reflection method (Wang et al. 2008). Each step reflects
// the frame in the bisector plane of the chord to the next sample, then in the plane that maps
// the reflected tangent onto the next tangent. Closed curves get the residual closing angle
// spread linearly in arc length. Also Newell's plane normal for the first frame and the Bessel
// tangent estimate for bare point lists.
#include "sweep/RotationMinimizingFrames.h"

#include "Validation.h"

#include <cmath>

namespace sweep {

Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * axis.cross(v) + (1.0 - c) * axis.dot(v) * axis;
}

Frame RotationMinimizingFrames::initial(const Vec3& point, const Vec3& t, const Vec3& up) {
    Vec3 b = up - up.dot(t) * t;
    if (!(b.norm() > 1e-6 * std::max(1.0, up.norm())))
        b = detail::anyPerpendicular(t).cross(t);
    b.normalize();
    Frame f;
    f.origin = point;
    f.tangent = t;
    f.binormal = b;
    f.normal = b.cross(t);
    return f;
}

const Frame& RotationMinimizingFrames::append(const Vec3& point, const Vec3& unitTangent) {
    if (frames_.empty()) {
        const Vec3 up = up_.norm() > 0.0
                            ? up_
                            : Vec3(std::abs(unitTangent.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY());
        frames_.push_back(initial(point, unitTangent, up));
    } else {
        frames_.push_back(step(frames_.back(), point, unitTangent));
    }
    return frames_.back();
}

double RotationMinimizingFrames::closingAngle() const {
    if (frames_.size() < 2)
        return 0.0;
    const Frame& first = frames_.front();
    const Frame back = step(frames_.back(), first.origin, first.tangent);
    return std::atan2(back.normal.cross(first.normal).dot(first.tangent),
                      back.normal.dot(first.normal));
}

double RotationMinimizingFrames::closeLoop(const std::vector<double>& arcLengths,
                                           double totalLength) {
    const double angle = closingAngle();
    if (angle == 0.0 || !(totalLength > 0.0))
        return angle;
    for (std::size_t i = 1; i < frames_.size(); ++i) {
        Frame& f = frames_[i];
        const double a = angle * arcLengths[i] / totalLength;
        f.normal = rotateAbout(f.normal, f.tangent, a);
        f.binormal = f.tangent.cross(f.normal);
    }
    return angle;
}

Vec3 automaticUp(const Vec3* points, std::size_t count, const Vec3& firstTangent) {
    Vec3 centre = Vec3::Zero();
    for (std::size_t i = 0; i < count; ++i)
        centre += points[i];
    centre /= double(std::max<std::size_t>(count, 1));
    Vec3 newell = Vec3::Zero();
    double extent2 = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const Vec3 a = points[i] - centre, b = points[(i + 1) % count] - centre;
        newell += a.cross(b);
        extent2 = std::max(extent2, a.squaredNorm());
    }
    const double n = newell.norm();
    if (n > 1e-9 * extent2 && n > 0.0) {
        const Vec3 up = newell / n;
        if (up.cross(firstTangent).norm() > 0.1)
            return up;
    }
    return std::abs(firstTangent.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY();
}

std::vector<Frame> RotationMinimizingFrames::compute(const std::vector<Vec3>& points,
                                                     const std::vector<Vec3>& tangents, bool closed,
                                                     const std::vector<double>* arcLengths,
                                                     const Vec3& up, double* seamAngle) {
    const std::size_t n = points.size();
    if (seamAngle)
        *seamAngle = 0.0;
    if (n == 0)
        return {};
    RotationMinimizingFrames rmf(up.norm() > 0.0 ? up : automaticUp(points.data(), n, tangents[0]));
    rmf.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        rmf.append(points[i], tangents[i]);
    if (closed && n > 1) {
        std::vector<double> chord;
        double total = 0.0;
        if (!arcLengths) {
            chord.resize(n);
            for (std::size_t i = 1; i < n; ++i)
                chord[i] = chord[i - 1] + (points[i] - points[i - 1]).norm();
            total = chord.back() + (points.front() - points.back()).norm();
            arcLengths = &chord;
        } else {
            // Arc lengths given: the total is the last plus the closing span, by chord.
            total = arcLengths->back() + (points.front() - points.back()).norm();
        }
        const double angle = rmf.closeLoop(*arcLengths, total);
        if (seamAngle)
            *seamAngle = angle;
    }
    return std::move(rmf.frames_);
}

void estimateTangents(const Vec3* p, std::size_t n, bool closed, Vec3* t) {
    if (n == 0)
        return;
    if (n == 1) {
        t[0] = Vec3::UnitX();
        return;
    }
    auto unitOr = [](const Vec3& v, const Vec3& fallback) {
        const double len = v.norm();
        return len > 1e-300 ? Vec3(v / len) : fallback;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const bool first = i == 0, last = i + 1 == n;
        const Vec3 fallback = i > 0 ? t[i - 1] : Vec3::UnitX();
        if (!closed && (first || last)) {
            t[i] = unitOr(first ? Vec3(p[1] - p[0]) : Vec3(p[n - 1] - p[n - 2]), fallback);
            continue;
        }
        const Vec3 d1 = p[i] - p[first ? n - 1 : i - 1];
        const Vec3 d2 = p[last ? 0 : i + 1] - p[i];
        const double h1 = d1.norm(), h2 = d2.norm();
        Vec3 d;
        if (h1 > 1e-300 && h2 > 1e-300)
            d = (h2 / h1) * d1 + (h1 / h2) * d2; // derivative of the chord-length quadratic
        else
            d = h1 > 1e-300 ? d1 : d2;
        t[i] = unitOr(d, unitOr(d2, fallback));
    }
}

} // namespace sweep
