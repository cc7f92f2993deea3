// CurvePieces: internal concrete curve classes shared by Curves.cpp and Shapes.cpp: piecewise
// lines and circular arcs (polylines, fillets, circles) and piecewise cubics (splines).
#pragma once

#include "sweep/Curves.h"

#include <array>
#include <vector>

namespace sweep::detail {

/// A line from a to b, or an arc centre + radius (cos(phi) e1 + sin(phi) e2), phi in [0, angle].
struct Piece {
    bool arc = false;
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    Vec3 centre = Vec3::Zero(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
    double radius = 0.0, angle = 0.0;
};

class PiecewiseCurve final : public Curve {
public:
    PiecewiseCurve(std::vector<Piece> pieces, bool closed);
    double parameterEnd() const override { return double(pieces_.size()); }
    bool closed() const override { return closed_; }
    Vec3 point(double t) const override;
    Vec3 derivative(double t, bool fromLeft = false) const override;
    std::vector<double> breakpoints() const override;

private:
    std::size_t pieceIndex(double t, bool fromLeft) const;
    std::vector<Piece> pieces_;
    bool closed_;
};

/// c[0] + c[1] u + c[2] u^2 + c[3] u^3 on each unit of parameter.
class CubicCurve final : public Curve {
public:
    CubicCurve(std::vector<std::array<Vec3, 4>> coefficients, bool closed);
    double parameterEnd() const override { return double(c_.size()); }
    bool closed() const override { return closed_; }
    Vec3 point(double t) const override;
    Vec3 derivative(double t, bool fromLeft = false) const override;
    std::vector<double> breakpoints() const override;

private:
    std::size_t segment(double t, bool fromLeft, double& local) const;
    std::vector<std::array<Vec3, 4>> c_;
    bool closed_;
};

} // namespace sweep::detail
