// Curves: the exact parametric main curves (piecewise lines and arcs for polylines with fillets,
// cubic segments for Catmull-Rom and B-splines), the arc-length table, tolerance and count
// sampling, stroke smoothing and control-point editing declared in sweep/Curves.h.
#include "sweep/Curves.h"
#include "sweep/Shapes.h"

#include "CurvePieces.h"
#include "Validation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sweep {

using detail::fail;
using detail::kPi;
using detail::number;

Vec3 Curve::unitTangent(double t) const {
    const double end = parameterEnd();
    auto unit = [](const Vec3& d, bool& ok) {
        const double n = d.norm();
        ok = n > 1e-300 && std::isfinite(n);
        return ok ? Vec3(d / n) : Vec3(Vec3::UnitX());
    };
    bool okRight = false, okLeft = false;
    const bool atStart = t <= 0.0, atEnd = t >= end;
    Vec3 right = unit(derivative(atEnd && closed() ? 0.0 : t, false), okRight);
    Vec3 left = unit(derivative(atStart && closed() ? end : t, true), okLeft);
    if (okRight && okLeft) {
        const Vec3 sum = left + right;
        if (sum.norm() > 1e-9)
            return sum.normalized();
        return right; // a cusp: follow the outgoing piece
    }
    if (okRight)
        return right;
    if (okLeft)
        return left;
    // Derivative vanishes (a stationary point): use a short chord around t.
    for (double h = 1e-6 * end; h < end; h *= 10.0) {
        const double a = closed() ? t - h : std::max(0.0, t - h);
        const double b = closed() ? t + h : std::min(end, t + h);
        const Vec3 chord = point(b) - point(a);
        if (chord.norm() > 1e-12)
            return chord.normalized();
    }
    return Vec3::UnitX();
}

namespace detail {

// ---------- PiecewiseCurve: lines and circular arcs, one piece per unit of parameter ----------

PiecewiseCurve::PiecewiseCurve(std::vector<Piece> pieces, bool closed)
    : pieces_(std::move(pieces)), closed_(closed) {}

std::size_t PiecewiseCurve::pieceIndex(double t, bool fromLeft) const {
    const double n = double(pieces_.size());
    double k = fromLeft ? std::ceil(t) - 1.0 : std::floor(t);
    k = std::clamp(k, 0.0, n - 1.0);
    return std::size_t(k);
}

Vec3 PiecewiseCurve::point(double t) const {
    const std::size_t k = pieceIndex(t, false);
    const Piece& p = pieces_[k];
    const double local = std::clamp(t - double(k), 0.0, 1.0);
    if (!p.arc)
        return p.a + local * (p.b - p.a);
    const double phi = local * p.angle;
    return p.centre + p.radius * (std::cos(phi) * p.e1 + std::sin(phi) * p.e2);
}

Vec3 PiecewiseCurve::derivative(double t, bool fromLeft) const {
    const std::size_t k = pieceIndex(t, fromLeft);
    const Piece& p = pieces_[k];
    if (!p.arc)
        return p.b - p.a;
    const double phi = std::clamp(t - double(k), 0.0, 1.0) * p.angle;
    return p.radius * p.angle * (-std::sin(phi) * p.e1 + std::cos(phi) * p.e2);
}

std::vector<double> PiecewiseCurve::breakpoints() const {
    std::vector<double> b(pieces_.size() + 1);
    for (std::size_t i = 0; i < b.size(); ++i)
        b[i] = double(i);
    return b;
}

// ---------- CubicCurve: one cubic polynomial per unit of parameter ----------

CubicCurve::CubicCurve(std::vector<std::array<Vec3, 4>> coefficients, bool closed)
    : c_(std::move(coefficients)), closed_(closed) {}

std::size_t CubicCurve::segment(double t, bool fromLeft, double& local) const {
    const double n = double(c_.size());
    double k = fromLeft ? std::ceil(t) - 1.0 : std::floor(t);
    k = std::clamp(k, 0.0, n - 1.0);
    local = std::clamp(t - k, 0.0, 1.0);
    return std::size_t(k);
}

Vec3 CubicCurve::point(double t) const {
    double u = 0.0;
    const auto& c = c_[segment(t, false, u)];
    return ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
}

Vec3 CubicCurve::derivative(double t, bool fromLeft) const {
    double u = 0.0;
    const auto& c = c_[segment(t, fromLeft, u)];
    return (3.0 * c[3] * u + 2.0 * c[2]) * u + c[1];
}

std::vector<double> CubicCurve::breakpoints() const {
    std::vector<double> b(c_.size() + 1);
    for (std::size_t i = 0; i < b.size(); ++i)
        b[i] = double(i);
    return b;
}

} // namespace detail

// ---------- construction ----------

std::vector<Vec3> cleanCurvePoints(const std::vector<Vec3>& points, bool closed,
                                   std::size_t minimumCount, const char* what) {
    double extent = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!detail::isFinite(points[i]))
            fail(std::string("Point ") + std::to_string(i + 1) + " of the " + what +
                 " is not a finite number (NaN or infinity); fix or delete it.");
        extent = std::max(extent, points[i].cwiseAbs().maxCoeff());
    }
    if (extent > detail::kMaxSize)
        fail(std::string("The ") + what + " reaches " + number(extent) +
             " mm from the origin; the limit is " + number(detail::kMaxSize) + " mm.");
    const double eps = 1e-9 * std::max(1.0, extent);
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Vec3& p : points)
        if (out.empty() || (p - out.back()).norm() > eps)
            out.push_back(p);
    if (closed)
        while (out.size() > 1 && (out.back() - out.front()).norm() <= eps)
            out.pop_back();
    if (out.size() < minimumCount)
        fail(std::string("The ") + what + " needs at least " + std::to_string(minimumCount) +
             " distinct points" + (closed ? " to be closed" : "") + "; it has " +
             std::to_string(out.size()) + " (repeated points count once). Add points" +
             (closed ? " or make it open." : "."));
    return out;
}

CurvePtr makePolylineCurve(const std::vector<Vec3>& input, bool closed, double cornerRadius) {
    if (!std::isfinite(cornerRadius) || cornerRadius < 0.0)
        fail("The corner radius must be zero or a positive number (mm); got " +
             number(cornerRadius) + ".");
    const std::vector<Vec3> p = cleanCurvePoints(input, closed, closed ? 3 : 2, "polyline");
    const std::size_t n = p.size();
    using detail::Piece;

    struct Corner {
        bool filleted = false;
        Vec3 a, b; // tangent points (a on the incoming, b on the outgoing segment)
        Piece arc;
    };
    std::vector<Corner> corners(n);
    auto segmentLength = [&](std::size_t i) { return (p[(i + 1) % n] - p[i]).norm(); }; // i -> i+1
    for (std::size_t i = 0; i < n; ++i) {
        Corner& c = corners[i];
        c.a = c.b = p[i];
        const bool interior = closed || (i > 0 && i + 1 < n);
        if (!interior || cornerRadius <= 0.0)
            continue;
        const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
        const Vec3 dIn = (p[i] - p[prev]).normalized(), dOut = (p[next] - p[i]).normalized();
        const double cosTurn = std::clamp(dIn.dot(dOut), -1.0, 1.0);
        const double turn = std::acos(cosTurn);
        if (turn < 1e-9 || turn > kPi - 1e-6)
            continue; // straight on, or a reversal that no arc can round
        const double lenIn = segmentLength(prev), lenOut = segmentLength(i);
        const double availIn = (!closed && prev == 0) ? lenIn : 0.5 * lenIn;
        const double availOut = (!closed && next == n - 1) ? lenOut : 0.5 * lenOut;
        double d = cornerRadius * std::tan(0.5 * turn);
        d = std::min({d, availIn, availOut});
        const double r = d / std::tan(0.5 * turn);
        const Vec3 inward = (dOut - cosTurn * dIn).normalized();
        c.filleted = true;
        c.a = p[i] - d * dIn;
        c.b = p[i] + d * dOut;
        c.arc.arc = true;
        c.arc.radius = r;
        c.arc.centre = c.a + r * inward;
        c.arc.e1 = -inward;
        c.arc.e2 = dIn;
        c.arc.angle = turn;
    }
    const double eps = 1e-12;
    std::vector<Piece> pieces;
    auto addLine = [&](const Vec3& a, const Vec3& b) {
        if ((b - a).norm() > eps) {
            Piece l;
            l.a = a;
            l.b = b;
            pieces.push_back(l);
        }
    };
    if (closed) {
        Vec3 current = corners[0].b;
        for (std::size_t k = 1; k <= n; ++k) {
            const Corner& c = corners[k % n];
            addLine(current, c.a);
            if (c.filleted)
                pieces.push_back(c.arc);
            current = c.b;
        }
    } else {
        Vec3 current = p[0];
        for (std::size_t i = 1; i < n; ++i) {
            const Corner& c = corners[i];
            addLine(current, c.a);
            if (c.filleted)
                pieces.push_back(c.arc);
            current = c.b;
        }
    }
    if (pieces.empty())
        fail("The polyline has no length; move its points apart.");
    return std::make_shared<detail::PiecewiseCurve>(std::move(pieces), closed);
}

namespace {

std::array<Vec3, 4> hermite(const Vec3& p1, const Vec3& p2, const Vec3& m1, const Vec3& m2) {
    return {p1, m1, -3.0 * p1 + 3.0 * p2 - 2.0 * m1 - m2, 2.0 * p1 - 2.0 * p2 + m1 + m2};
}

} // namespace

CurvePtr makeCatmullRomCurve(const std::vector<Vec3>& input, bool closed) {
    const std::vector<Vec3> p =
        cleanCurvePoints(input, closed, closed ? 3 : 2, "Catmull-Rom curve");
    const std::size_t n = p.size();
    auto at = [&](long i) -> Vec3 {
        if (closed)
            return p[std::size_t(((i % long(n)) + long(n)) % long(n))];
        if (i < 0)
            return 2.0 * p[0] - p[1];
        if (i >= long(n))
            return 2.0 * p[n - 1] - p[n - 2];
        return p[std::size_t(i)];
    };
    const std::size_t segments = closed ? n : n - 1;
    std::vector<std::array<Vec3, 4>> c(segments);
    for (std::size_t k = 0; k < segments; ++k) {
        const Vec3 p0 = at(long(k) - 1), p1 = at(long(k)), p2 = at(long(k) + 1),
                   p3 = at(long(k) + 2);
        // Centripetal knot intervals (alpha = 1/2); cleaned points keep them positive.
        const double d0 = std::sqrt((p1 - p0).norm()), d1 = std::sqrt((p2 - p1).norm()),
                     d2 = std::sqrt((p3 - p2).norm());
        Vec3 m1 = (p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1;
        Vec3 m2 = (p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2;
        m1 *= d1;
        m2 *= d1;
        c[k] = hermite(p1, p2, m1, m2);
    }
    return std::make_shared<detail::CubicCurve>(std::move(c), closed);
}

CurvePtr makeBSplineCurve(const std::vector<Vec3>& input, bool closed) {
    const std::vector<Vec3> q = cleanCurvePoints(input, closed, closed ? 3 : 2, "B-spline");
    const std::size_t n = q.size();
    auto at = [&](long i) -> Vec3 {
        if (closed)
            return q[std::size_t(((i % long(n)) + long(n)) % long(n))];
        if (i < 0)
            return 2.0 * q[0] - q[1]; // phantom points make the spline end on the ends
        if (i >= long(n))
            return 2.0 * q[n - 1] - q[n - 2];
        return q[std::size_t(i)];
    };
    const std::size_t segments = closed ? n : n - 1;
    std::vector<std::array<Vec3, 4>> c(segments);
    for (std::size_t k = 0; k < segments; ++k) {
        const Vec3 p0 = at(long(k) - 1), p1 = at(long(k)), p2 = at(long(k) + 1),
                   p3 = at(long(k) + 2);
        c[k] = {(p0 + 4.0 * p1 + p2) / 6.0, (p2 - p0) / 2.0, (p0 - 2.0 * p1 + p2) / 2.0,
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) / 6.0};
    }
    return std::make_shared<detail::CubicCurve>(std::move(c), closed);
}

std::vector<Vec3> smoothStroke(const std::vector<Vec3>& input, bool closed, int iterations) {
    std::vector<Vec3> p = input;
    const std::size_t n = p.size();
    if (n < 3 || iterations <= 0)
        return p;
    std::vector<Vec3> next(n);
    auto pass = [&](double factor) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!closed && (i == 0 || i + 1 == n)) {
                next[i] = p[i];
                continue;
            }
            const Vec3& a = p[(i + n - 1) % n];
            const Vec3& b = p[(i + 1) % n];
            next[i] = p[i] + factor * (0.5 * (a + b) - p[i]);
        }
        p.swap(next);
    };
    for (int k = 0; k < iterations; ++k) {
        pass(0.6307);  // lambda: smooth
        pass(-0.6732); // mu: inflate back (Taubin, pass-band 0.1), so the stroke does not shrink
    }
    return p;
}

CurvePtr makeCurve(const CurveSpec& s) {
    using K = CurveSpec::Kind;
    switch (s.kind) {
    case K::Circle:
        return makeCircleCurve(s.width);
    case K::Ellipse:
        return makeEllipseCurve(s.width, s.height);
    case K::Rectangle:
        return makeRectangleCurve(s.width, s.height, s.cornerRadius);
    case K::Triangle:
        return makeTriangleCurve(s.width, s.height, s.cornerRadius);
    case K::RegularPolygon:
        return makeRegularPolygonCurve(s.sides, s.width, s.cornerRadius);
    case K::Superellipse:
        return makeSuperellipseCurve(s.width, s.height, s.exponent);
    case K::LineSegment:
        return makeLineSegmentCurve(s.width);
    case K::Polyline:
        return makePolylineCurve(s.points, s.closed, s.cornerRadius);
    case K::CatmullRom:
        return makeCatmullRomCurve(s.points, s.closed);
    case K::BSpline:
        return makeBSplineCurve(s.points, s.closed);
    case K::Freehand: {
        if (s.smoothingIterations < 0 || s.smoothingIterations > 1000)
            fail("Freehand smoothing iterations must be between 0 and 1000; got " +
                 std::to_string(s.smoothingIterations) + ".");
        const std::vector<Vec3> cleaned =
            cleanCurvePoints(s.points, s.closed, s.closed ? 3 : 2, "freehand stroke");
        // A hand held still leaves clusters of jittery points: keep one per kFreehandSpacing so
        // they cannot tie the spline into little loops.
        constexpr double kFreehandSpacing = 0.25; // mm
        std::vector<Vec3> spaced;
        for (const Vec3& p : cleaned)
            if (spaced.empty() || (p - spaced.back()).norm() >= kFreehandSpacing)
                spaced.push_back(p);
        if (!s.closed && (cleaned.back() - spaced.back()).norm() > 0.0) {
            if (spaced.size() > 1 && (cleaned.back() - spaced.back()).norm() < kFreehandSpacing)
                spaced.back() = cleaned.back(); // keep the true end point
            else
                spaced.push_back(cleaned.back());
        }
        if (s.closed && spaced.size() > 3 &&
            (spaced.back() - spaced.front()).norm() < kFreehandSpacing)
            spaced.pop_back();
        if (spaced.size() < (s.closed ? 3u : 2u))
            spaced = cleaned; // a tiny stroke: use what there is
        return makeCatmullRomCurve(smoothStroke(spaced, s.closed, s.smoothingIterations), s.closed);
    }
    }
    fail("Unknown curve kind.");
}

// ---------- arc length ----------

namespace {

// 5-point Gauss-Legendre on [a, b] of |P'(t)|.
double gaussLength(const Curve& c, double a, double b) {
    static constexpr std::array<double, 5> x = {0.0, -0.5384693101056831, 0.5384693101056831,
                                                -0.9061798459386640, 0.9061798459386640};
    static constexpr std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665,
                                                0.4786286704993665, 0.2369268850561891,
                                                0.2369268850561891};
    const double h = 0.5 * (b - a), m = 0.5 * (a + b);
    double sum = 0.0;
    for (int i = 0; i < 5; ++i)
        sum += w[std::size_t(i)] * c.derivative(m + h * x[std::size_t(i)], false).norm();
    return sum * h;
}

} // namespace

ArcLengthTable::ArcLengthTable(const Curve& curve) : curve_(&curve) {
    const std::vector<double> bps = curve.breakpoints();
    t_.push_back(bps.front());
    s_.push_back(0.0);
    struct Interval {
        double a, b, length;
        int depth;
    };
    std::vector<Interval> stack;
    for (std::size_t k = 0; k + 1 < bps.size(); ++k) {
        const double a0 = bps[k], b0 = bps[k + 1];
        if (!(b0 > a0))
            continue;
        constexpr int initial = 4;
        for (int i = initial - 1; i >= 0; --i) { // pushed in reverse: popped in order
            const double a = a0 + (b0 - a0) * i / initial, b = a0 + (b0 - a0) * (i + 1) / initial;
            stack.push_back({a, b, gaussLength(curve, a, b), 0});
        }
        while (!stack.empty()) {
            const Interval iv = stack.back();
            stack.pop_back();
            const double m = 0.5 * (iv.a + iv.b);
            const double left = gaussLength(curve, iv.a, m), right = gaussLength(curve, m, iv.b);
            if (std::abs(left + right - iv.length) > 1e-13 * std::max(1.0, iv.length) + 1e-14 &&
                iv.depth < 24) {
                stack.push_back({m, iv.b, right, iv.depth + 1});
                stack.push_back({iv.a, m, left, iv.depth + 1});
                continue;
            }
            t_.push_back(iv.b);
            s_.push_back(s_.back() + left + right);
        }
    }
}

double ArcLengthTable::arcLengthAt(double t) const {
    if (t <= t_.front())
        return 0.0;
    if (t >= t_.back())
        return s_.back();
    const std::size_t k = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    return s_[k] + gaussLength(*curve_, t_[k], t);
}

double ArcLengthTable::parameterAt(double s) const {
    if (s <= 0.0)
        return t_.front();
    if (s >= s_.back())
        return t_.back();
    const std::size_t k = std::size_t(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
    const double ta = t_[k], tb = t_[k + 1], sa = s_[k], sb = s_[k + 1];
    if (!(sb > sa))
        return ta;
    double lo = ta, hi = tb;
    double t = ta + (tb - ta) * (s - sa) / (sb - sa);
    for (int it = 0; it < 30; ++it) {
        const double f = sa + gaussLength(*curve_, ta, t) - s;
        if (std::abs(f) <= 1e-13 * std::max(1.0, s_.back()))
            break;
        (f > 0.0 ? hi : lo) = t;
        const double speed = curve_->derivative(t, false).norm();
        double next = speed > 1e-300 ? t - f / speed : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        t = next;
    }
    return t;
}

// ---------- sampling ----------

namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + f * ab)).norm();
}

struct Subdivider {
    const Curve& curve;
    double tolerance;
    double maxSpacing;
    std::size_t budget; // stop refining past this many samples (the caller falls back)
    std::vector<double>& out;

    void run(double a, const Vec3& pa, double b, const Vec3& pb, int depth) {
        if (out.size() > budget) {
            out.push_back(a);
            return;
        }
        bool split = (pb - pa).norm() > maxSpacing;
        if (!split) {
            for (double f : {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875}) {
                if (distanceToSegment(curve.point(a + f * (b - a)), pa, pb) > tolerance) {
                    split = true;
                    break;
                }
            }
        }
        if (split && depth < 40 && b - a > 1e-12 * std::max(1.0, curve.parameterEnd())) {
            const double m = 0.5 * (a + b);
            const Vec3 pm = curve.point(m);
            run(a, pa, m, pm, depth + 1);
            run(m, pm, b, pb, depth + 1);
            return;
        }
        out.push_back(a);
    }
};

CurveSamples samplesAt(const Curve& curve, const ArcLengthTable& table,
                       const std::vector<double>& params) {
    CurveSamples s;
    s.closed = curve.closed();
    s.length = table.length();
    const std::size_t n = params.size();
    s.points.resize(n);
    s.tangents.resize(n);
    s.parameters = params;
    s.arcLengths.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.points[i] = curve.point(params[i]);
        s.tangents[i] = curve.unitTangent(params[i]);
        s.arcLengths[i] = table.arcLengthAt(params[i]);
    }
    return s;
}

} // namespace

CurveSamples sampleByCount(const Curve& curve, const ArcLengthTable& table, int count) {
    const bool closed = curve.closed();
    count = std::max(count, closed ? 3 : 2);
    std::vector<double> params(static_cast<std::size_t>(count));
    const double L = table.length();
    const double step = L / (closed ? count : count - 1);
    for (int i = 0; i < count; ++i)
        params[std::size_t(i)] =
            (!closed && i == count - 1) ? curve.parameterEnd() : table.parameterAt(step * i);
    return samplesAt(curve, table, params);
}

CurveSamples sampleByTolerance(const Curve& curve, const ArcLengthTable& table,
                               double chordTolerance, int minSamples, int maxSamples,
                               double maxSpacing) {
    if (!std::isfinite(chordTolerance) || chordTolerance <= 0.0)
        fail("The chord tolerance must be a positive number (mm); got " + number(chordTolerance) +
             ".");
    if (!(maxSpacing > 0.0))
        maxSpacing = std::numeric_limits<double>::infinity();
    const bool closed = curve.closed();
    const std::vector<double> bps = curve.breakpoints();
    std::vector<double> params;
    const std::size_t budget = maxSamples > 0 ? std::size_t(maxSamples) + 1 : std::size_t(1) << 24;
    Subdivider sub{curve, chordTolerance, maxSpacing, budget, params};
    for (std::size_t k = 0; k + 1 < bps.size(); ++k) {
        const double a0 = bps[k], b0 = bps[k + 1];
        if (!(b0 > a0))
            continue;
        constexpr int initial = 1; // the 7-point chord test finds any bulge; pieces start whole
        Vec3 pa = curve.point(a0);
        for (int i = 0; i < initial; ++i) {
            const double a = a0 + (b0 - a0) * i / initial;
            const double b = i + 1 == initial ? b0 : a0 + (b0 - a0) * (i + 1) / initial;
            const Vec3 pb = curve.point(b);
            sub.run(a, pa, b, pb, 0);
            pa = pb;
        }
    }
    if (!closed)
        params.push_back(curve.parameterEnd());
    // Enough samples: split the longest spans until minSamples is reached.
    const std::size_t wanted = std::size_t(std::max(minSamples, closed ? 3 : 2));
    while (params.size() < wanted) {
        std::size_t best = 0;
        double bestLength = -1.0;
        const std::size_t spans = closed ? params.size() : params.size() - 1;
        for (std::size_t i = 0; i < spans; ++i) {
            const double b = i + 1 < params.size() ? params[i + 1] : curve.parameterEnd();
            const double len = table.arcLengthAt(b) - table.arcLengthAt(params[i]);
            if (len > bestLength) {
                bestLength = len;
                best = i;
            }
        }
        const double b = best + 1 < params.size() ? params[best + 1] : curve.parameterEnd();
        params.insert(params.begin() + long(best) + 1, 0.5 * (params[best] + b));
    }
    if (maxSamples > 0 && params.size() > std::size_t(maxSamples))
        return sampleByCount(curve, table, maxSamples);
    return samplesAt(curve, table, params);
}

// ---------- editing ----------

namespace {

void requirePointCurve(const CurveSpec& spec) {
    using K = CurveSpec::Kind;
    if (spec.kind != K::Polyline && spec.kind != K::CatmullRom && spec.kind != K::BSpline &&
        spec.kind != K::Freehand)
        fail("This curve is a predefined shape; only polylines, splines and freehand strokes have "
             "control points to edit.");
}

void requireFinitePoint(const Vec3& p) {
    if (!detail::isFinite(p))
        fail("The control point is not a finite number (NaN or infinity); it was not applied.");
}

} // namespace

void insertControlPoint(CurveSpec& spec, std::size_t index, const Vec3& point) {
    requirePointCurve(spec);
    requireFinitePoint(point);
    if (index > spec.points.size())
        fail("Cannot insert a control point at position " + std::to_string(index) +
             "; the curve has " + std::to_string(spec.points.size()) + " points.");
    spec.points.insert(spec.points.begin() + long(index), point);
}

std::size_t insertControlPointNear(CurveSpec& spec, const Vec3& point) {
    requirePointCurve(spec);
    requireFinitePoint(point);
    const std::size_t n = spec.points.size();
    if (n < 2) {
        spec.points.push_back(point);
        return n;
    }
    const std::size_t spans = spec.closed ? n : n - 1;
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < spans; ++i) {
        const double d = distanceToSegment(point, spec.points[i], spec.points[(i + 1) % n]);
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    // Beyond the ends of an open curve the point extends it instead.
    if (!spec.closed) {
        if (best == 0 && (spec.points[1] - spec.points[0]).dot(point - spec.points[0]) < 0.0) {
            spec.points.insert(spec.points.begin(), point);
            return 0;
        }
        if (best + 1 == spans &&
            (spec.points[n - 1] - spec.points[n - 2]).dot(point - spec.points[n - 1]) > 0.0) {
            spec.points.push_back(point);
            return n;
        }
    }
    spec.points.insert(spec.points.begin() + long(best) + 1, point);
    return best + 1;
}

void moveControlPoint(CurveSpec& spec, std::size_t index, const Vec3& point) {
    requirePointCurve(spec);
    requireFinitePoint(point);
    if (index >= spec.points.size())
        fail("There is no control point " + std::to_string(index) + "; the curve has " +
             std::to_string(spec.points.size()) + " points.");
    spec.points[index] = point;
}

void deleteControlPoint(CurveSpec& spec, std::size_t index) {
    requirePointCurve(spec);
    if (index >= spec.points.size())
        fail("There is no control point " + std::to_string(index) + "; the curve has " +
             std::to_string(spec.points.size()) + " points.");
    const std::size_t minimum = spec.closed ? 3 : 2;
    if (spec.points.size() <= minimum)
        fail(std::string("Cannot delete the point: a") + (spec.closed ? " closed" : "n open") +
             " curve needs at least " + std::to_string(minimum) + " points.");
    spec.points.erase(spec.points.begin() + long(index));
}

} // namespace sweep
