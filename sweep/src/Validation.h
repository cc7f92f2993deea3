// Validation: internal helpers that turn bad input into SweepError messages a user can act on
// (what is wrong, with the offending value) and small numeric utilities shared by the sources.
#pragma once

#include "sweep/HoopSolid.h"

#include <cmath>
#include <sstream>
#include <string>

namespace sweep::detail {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] inline void fail(const std::string& message) {
    throw SweepError(message);
}

inline std::string number(double value) {
    std::ostringstream out;
    out.precision(6);
    out << value;
    return out.str();
}

inline bool isFinite(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
inline bool isFinite(const Vec2& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y());
}

/// Largest size or coordinate accepted (mm): 10 km, far beyond any sculpture, small enough that
/// nothing overflows.
constexpr double kMaxSize = 1e7;

/// Throws unless value is a finite number in (0, kMaxSize]. what: e.g. "Circle diameter (width)".
inline void requirePositive(double value, const std::string& what, const char* unit = "mm") {
    if (!std::isfinite(value) || value <= 0.0)
        fail(what + " must be a positive number (" + unit + "); got " + number(value) + ".");
    if (value > kMaxSize)
        fail(what + " is too large (" + number(value) + " " + unit + "); the limit is " +
             number(kMaxSize) + ".");
}

inline void requireFinite(double value, const std::string& what) {
    if (!std::isfinite(value))
        fail(what + " must be a finite number; got " + number(value) + ".");
}

/// Any unit vector perpendicular to v (v unit).
inline Vec3 anyPerpendicular(const Vec3& v) {
    const Vec3 axis = std::abs(v.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitY();
    return axis.cross(v).normalized();
}

} // namespace sweep::detail
