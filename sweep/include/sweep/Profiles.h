// Profiles: the cross-sections swept along a main curve, in the frame's (normal, binormal)
// plane: circle, ellipse, rectangle, triangle, any closed polyline. A Profile keeps both the
// exact outline (for evaluation on the surface) and the polygon the mesh is made of; round
// profiles use an area-preserving polygon so the mesh volume matches the exact solid.
// Units are millimetres, angles radians. Eigen only.
#pragma once

#include "sweep/HoopSolid.h"

#include <cstdint>
#include <vector>

namespace sweep {

/// A point on a profile outline with its outward normal and counter-clockwise tangent (unit).
struct ProfilePoint {
    Vec2 point = Vec2::Zero();
    Vec2 normal = Vec2::UnitX();
    Vec2 tangent = Vec2::UnitY();
};

class Profile {
public:
    /// Throws SweepError for non-positive sizes, fewer than 3 segments, or a degenerate polyline.
    static Profile fromSpec(const ProfileSpec& spec);
    static Profile circle(double diameter, int segments = 24);
    static Profile ellipse(double width, double height, int segments = 24);
    static Profile rectangle(double width, double height);
    /// Isosceles triangle, base along the normal axis, centroid at the origin.
    static Profile triangle(double width, double height);
    /// Closed polygon; clockwise input is reversed. Repeated points are dropped.
    static Profile polygon(const std::vector<Vec2>& points);

    /// Mesh polygon, counter-clockwise, one mesh vertex per point around each ring.
    std::size_t size() const { return points_.size(); }
    const std::vector<Vec2>& points() const { return points_; }
    const std::vector<Vec2>& normals() const { return normals_; } // unit, outward, per vertex
    const std::vector<double>& angles() const { return angles_; } // v of each vertex, [0, 2pi)

    /// Exact outline where the ray from the origin at angle v meets it (outermost crossing).
    ProfilePoint boundaryAt(double v) const;
    bool round() const { return round_; }
    double area() const;                                    // of the exact outline, mm^2
    double maxRadius() const { return maxRadius_; }         // of the exact outline from the origin
    double minRadius() const { return minRadius_; }         // distance from origin to the outline
    double capHeight() const { return capHeight_; }         // dome height of round caps
    double maxEdgeLength() const { return maxEdgeLength_; } // longest mesh polygon edge

    /// Single-precision copies for the mesh writer: x, y, normal x, normal y, v, point.normal.
    const std::vector<float>& fx() const { return fx_; }
    const std::vector<float>& fy() const { return fy_; }
    const std::vector<float>& fnx() const { return fnx_; }
    const std::vector<float>& fny() const { return fny_; }
    const std::vector<float>& fv() const { return fv_; }
    const std::vector<float>& fdot() const { return fdot_; }
    /// The same interleaved for the mesh writer's contiguous loops: x, y, normal x and normal y
    /// each repeated three times per vertex (matching xyz output), and (0, v) per vertex.
    const std::vector<float>& fx3() const { return fx3_; }
    const std::vector<float>& fy3() const { return fy3_; }
    const std::vector<float>& fnx3() const { return fnx3_; }
    const std::vector<float>& fny3() const { return fny3_; }
    const std::vector<float>& fv2() const { return fv2_; }
    /// Triangle indices of one strip between ring 0 and ring 1 (6 per profile edge).
    const std::vector<std::uint32_t>& stripTemplate() const { return strip_; }

private:
    Profile() = default;
    void finish();

    bool round_ = false;
    double a_ = 0.0, b_ = 0.0;  // semi-axes of a round profile
    std::vector<Vec2> outline_; // exact outline of a polygon profile (CCW)
    std::vector<Vec2> points_, normals_;
    std::vector<double> angles_;
    double maxRadius_ = 0.0, minRadius_ = 0.0, capHeight_ = 0.0, maxEdgeLength_ = 0.0;
    std::vector<float> fx_, fy_, fnx_, fny_, fv_, fdot_;
    std::vector<float> fx3_, fy3_, fnx3_, fny3_, fv2_;
    std::vector<std::uint32_t> strip_;
};

} // namespace sweep
