// Shapes: the predefined main curves of sweep/Shapes.h. Circles and ellipses are exact
// trigonometric curves, superellipses are parametrized by polar angle (smooth for exponents
// >= 1), and the cornered shapes are polylines with optional fillets.
#include "sweep/Shapes.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>

namespace sweep {

using detail::fail;
using detail::kPi;
using detail::number;
using detail::requirePositive;

namespace {

std::vector<double> quadrantBreakpoints() {
    return {0.0, 0.5 * kPi, kPi, 1.5 * kPi, 2.0 * kPi};
}

class EllipseCurve final : public Curve {
public:
    EllipseCurve(double a, double b) : a_(a), b_(b) {}
    double parameterEnd() const override { return 2.0 * kPi; }
    bool closed() const override { return true; }
    Vec3 point(double t) const override { return {a_ * std::cos(t), b_ * std::sin(t), 0.0}; }
    Vec3 derivative(double t, bool) const override {
        return {-a_ * std::sin(t), b_ * std::cos(t), 0.0};
    }
    std::vector<double> breakpoints() const override { return quadrantBreakpoints(); }

private:
    double a_, b_;
};

// r(theta) = f^(-1/n), f = |cos/a|^n + |sin/b|^n; point = r (cos, sin). Evaluated with the
// terms divided by their maximum so large exponents neither underflow nor overflow.
class SuperellipseCurve final : public Curve {
public:
    SuperellipseCurve(double a, double b, double n) : a_(a), b_(b), n_(n) {}
    double parameterEnd() const override { return 2.0 * kPi; }
    bool closed() const override { return true; }
    Vec3 point(double t) const override {
        double r = 0.0, dr = 0.0;
        radius(t, r, dr);
        return {r * std::cos(t), r * std::sin(t), 0.0};
    }
    Vec3 derivative(double t, bool) const override {
        double r = 0.0, dr = 0.0;
        radius(t, r, dr);
        const double c = std::cos(t), s = std::sin(t);
        return {dr * c - r * s, dr * s + r * c, 0.0};
    }
    std::vector<double> breakpoints() const override { return quadrantBreakpoints(); }

private:
    void radius(double t, double& r, double& dr) const {
        const double c = std::cos(t), s = std::sin(t);
        const double ac = std::abs(c) / a_, as = std::abs(s) / b_;
        const double m = std::max(ac, as);
        const double x = ac / m, y = as / m;
        const double g = std::pow(x, n_) + std::pow(y, n_);
        r = 1.0 / (m * std::pow(g, 1.0 / n_));
        const double sc = c >= 0.0 ? 1.0 : -1.0, ss = s >= 0.0 ? 1.0 : -1.0;
        const double ratio = (std::pow(x, n_ - 1.0) * sc * (-s) / (a_ * m) +
                              std::pow(y, n_ - 1.0) * ss * c / (b_ * m)) /
                             g;
        dr = -r * ratio;
    }
    double a_, b_, n_;
};

void requireCornerRadius(double r) {
    if (!std::isfinite(r) || r < 0.0)
        fail("The corner radius must be zero or a positive number (mm); got " + number(r) + ".");
}

} // namespace

CurvePtr makeCircleCurve(double diameter) {
    requirePositive(diameter, "The circle's diameter (width)");
    return std::make_shared<EllipseCurve>(0.5 * diameter, 0.5 * diameter);
}

CurvePtr makeEllipseCurve(double width, double height) {
    requirePositive(width, "The ellipse's width");
    requirePositive(height, "The ellipse's height");
    return std::make_shared<EllipseCurve>(0.5 * width, 0.5 * height);
}

CurvePtr makeRectangleCurve(double width, double height, double cornerRadius) {
    requirePositive(width, "The rectangle's width");
    requirePositive(height, "The rectangle's height");
    requireCornerRadius(cornerRadius);
    const double x = 0.5 * width, y = 0.5 * height;
    return makePolylineCurve({{x, -y, 0}, {x, y, 0}, {-x, y, 0}, {-x, -y, 0}}, true, cornerRadius);
}

CurvePtr makeTriangleCurve(double width, double height, double cornerRadius) {
    requirePositive(width, "The triangle's base (width)");
    requirePositive(height, "The triangle's height");
    requireCornerRadius(cornerRadius);
    const double x = 0.5 * width;
    return makePolylineCurve(
        {{-x, -height / 3.0, 0}, {x, -height / 3.0, 0}, {0, 2.0 * height / 3.0, 0}}, true,
        cornerRadius);
}

CurvePtr makeRegularPolygonCurve(int sides, double diameter, double cornerRadius) {
    if (sides < 3 || sides > 100000)
        fail("A regular polygon needs between 3 and 100000 sides; got " + std::to_string(sides) +
             ".");
    requirePositive(diameter, "The polygon's circumscribed diameter (width)");
    requireCornerRadius(cornerRadius);
    std::vector<Vec3> p(static_cast<std::size_t>(sides));
    const double r = 0.5 * diameter;
    const double start = -0.5 * kPi + kPi / sides; // bottom edge horizontal
    for (int i = 0; i < sides; ++i) {
        const double a = start + 2.0 * kPi * i / sides;
        p[std::size_t(i)] = {r * std::cos(a), r * std::sin(a), 0.0};
    }
    return makePolylineCurve(p, true, cornerRadius);
}

CurvePtr makeSuperellipseCurve(double width, double height, double exponent) {
    requirePositive(width, "The superellipse's width");
    requirePositive(height, "The superellipse's height");
    if (!std::isfinite(exponent) || exponent < 1.0 || exponent > 200.0)
        fail("The superellipse exponent must be between 1 and 200 (2 = ellipse); got " +
             number(exponent) + ".");
    return std::make_shared<SuperellipseCurve>(0.5 * width, 0.5 * height, exponent);
}

CurvePtr makeLineSegmentCurve(double length) {
    requirePositive(length, "The line segment's length (width)");
    return makePolylineCurve({{-0.5 * length, 0, 0}, {0.5 * length, 0, 0}}, false);
}

} // namespace sweep
