// RotationMinimizingFrames: frames along a sampled curve that do not twist about the tangent,
// by the double reflection method (Wang, Juettler, Zheng, Liu, ACM TOG 27(1), 2008), fourth
// order accurate with exact tangents. Incremental: append() extends the frames of a stroke being
// drawn without touching earlier ones; closeLoop() spreads a closed curve's closing angle along
// it so the swept solid has no seam. Also the tangent estimate used for bare point lists.
#pragma once

#include "sweep/HoopSolid.h"

#include <vector>

namespace sweep {

class RotationMinimizingFrames {
public:
    /// up: preferred binormal of the first frame (zero: Z, or Y for a tangent along Z).
    explicit RotationMinimizingFrames(const Vec3& up = Vec3::Zero()) : up_(up) {}

    void reserve(std::size_t n) { frames_.reserve(n); }
    void clear() { frames_.clear(); }
    /// Adds the frame at point with the given unit tangent; O(1), earlier frames unchanged.
    const Frame& append(const Vec3& point, const Vec3& unitTangent);
    std::size_t size() const { return frames_.size(); }
    const Frame& operator[](std::size_t i) const { return frames_[i]; }
    const std::vector<Frame>& frames() const { return frames_; }

    /// Angle (rad, about the first tangent) from the frame one more step carries back to the
    /// first sample, to the first frame: the twist a closed curve would have at its seam.
    double closingAngle() const;
    /// Turns frame i about its tangent by closingAngle() * arcLengths[i] / totalLength, so the
    /// frames close up. Returns the angle distributed.
    double closeLoop(const std::vector<double>& arcLengths, double totalLength);

    /// One double-reflection step from a frame to the next sample.
    static Frame step(const Frame& from, const Vec3& point, const Vec3& unitTangent);
    /// First frame at point with the given tangent: binormal = up made perpendicular.
    static Frame initial(const Vec3& point, const Vec3& unitTangent, const Vec3& up);
    /// Frames for a whole sampled curve; closed curves are seam-corrected with the arc lengths
    /// (chord lengths when none are given). up zero: the curve's plane normal (Newell).
    static std::vector<Frame> compute(const std::vector<Vec3>& points,
                                      const std::vector<Vec3>& tangents, bool closed,
                                      const std::vector<double>* arcLengths = nullptr,
                                      const Vec3& up = Vec3::Zero(), double* seamAngle = nullptr);

private:
    Vec3 up_;
    std::vector<Frame> frames_;
};

/// The double-reflection step on the normal alone: the normal at (x1, t1) carried from
/// (x0, t0, r0), made exactly perpendicular to t1; not normalized (length 1 up to round-off,
/// 0 only for degenerate input). Inline: the sweep hot path takes one step per ring.
inline Vec3 reflectNormal(const Vec3& x0, const Vec3& t0, const Vec3& r0, const Vec3& x1,
                          const Vec3& t1) {
    const Vec3 v1 = x1 - x0;
    const double c1 = v1.squaredNorm();
    Vec3 r = r0, t = t0;
    if (c1 > 1e-300) {
        r -= (2.0 / c1) * v1.dot(r) * v1;
        t -= (2.0 / c1) * v1.dot(t) * v1;
    }
    const Vec3 v2 = t1 - t;
    const double c2 = v2.squaredNorm();
    if (c2 > 1e-300)
        r -= (2.0 / c2) * v2.dot(r) * v2;
    // Reflections are orthogonal; keep r exactly perpendicular to the tangent against round-off.
    r -= r.dot(t1) * t1;
    return r;
}

inline Frame RotationMinimizingFrames::step(const Frame& from, const Vec3& point, const Vec3& t1) {
    const Vec3 r = reflectNormal(from.origin, from.tangent, from.normal, point, t1);
    const double rn = r.norm();
    Frame f;
    f.origin = point;
    f.tangent = t1;
    f.normal = rn > 1e-12 ? Vec3(r / rn) : initial(point, t1, from.binormal).normal;
    f.binormal = t1.cross(f.normal);
    return f;
}

/// The up vector compute() uses when given none: the Newell normal of the points when they span
/// a plane not containing firstTangent, else a world axis.
Vec3 automaticUp(const Vec3* points, std::size_t count, const Vec3& firstTangent);

/// Unit tangents of a bare point list: Bessel (chord-weighted quadratic) tangents inside, chord
/// directions at open ends; robust to repeated points (never NaN).
void estimateTangents(const Vec3* points, std::size_t count, bool closed, Vec3* tangents);

/// v rotated about unit axis by angle (Rodrigues).
Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double angle);

} // namespace sweep
