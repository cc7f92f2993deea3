// Profiles: builds the cross-section polygons of sweep/Profiles.h. Round profiles are sampled
// at equal parametric angles and scaled by sqrt(theta / sin(theta)) (theta = 2 pi / segments) so
// the polygon's area equals the exact ellipse's: the swept mesh then has the exact solid's
// volume to second order, and its vertices stay within the chord error of the true outline.
#include "sweep/Profiles.h"

#include "Validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sweep {

using detail::fail;
using detail::kPi;
using detail::number;
using detail::requirePositive;

namespace {

double wrapAngle(double a) {
    a = std::fmod(a, 2.0 * kPi);
    if (a < 0.0)
        a += 2.0 * kPi;
    if (a >= 2.0 * kPi)
        a = 0.0;
    return a;
}

double signedArea(const std::vector<Vec2>& p) {
    double area = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2& a = p[i];
        const Vec2& b = p[(i + 1) % p.size()];
        area += a.x() * b.y() - a.y() * b.x();
    }
    return 0.5 * area;
}

Vec2 edgeNormal(const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    return Vec2(e.y(), -e.x()).normalized(); // outward for a counter-clockwise polygon
}

void requireSegments(int segments) {
    if (segments < 3 || segments > 4096)
        fail("A round profile needs between 3 and 4096 segments; got " + std::to_string(segments) +
             ".");
}

} // namespace

Profile Profile::circle(double diameter, int segments) {
    requirePositive(diameter, "The profile's diameter (width)");
    requireSegments(segments);
    return ellipse(diameter, diameter, segments);
}

Profile Profile::ellipse(double width, double height, int segments) {
    requirePositive(width, "The profile's width");
    requirePositive(height, "The profile's height");
    requireSegments(segments);
    Profile p;
    p.round_ = true;
    p.a_ = 0.5 * width;
    p.b_ = 0.5 * height;
    const double step = 2.0 * kPi / segments;
    const double areaScale = std::sqrt(step / std::sin(step));
    for (int j = 0; j < segments; ++j) {
        const double phi = step * j;
        const double x = p.a_ * std::cos(phi), y = p.b_ * std::sin(phi);
        p.points_.push_back(areaScale * Vec2(x, y));
        p.normals_.push_back(Vec2(x / (p.a_ * p.a_), y / (p.b_ * p.b_)).normalized());
        p.angles_.push_back(wrapAngle(std::atan2(y, x)));
    }
    p.maxRadius_ = std::max(p.a_, p.b_);
    p.minRadius_ = std::min(p.a_, p.b_);
    p.finish();
    return p;
}

Profile Profile::rectangle(double width, double height) {
    requirePositive(width, "The profile's width");
    requirePositive(height, "The profile's height");
    const double x = 0.5 * width, y = 0.5 * height;
    return polygon({{x, y}, {-x, y}, {-x, -y}, {x, -y}});
}

Profile Profile::triangle(double width, double height) {
    requirePositive(width, "The profile's width");
    requirePositive(height, "The profile's height");
    const double x = 0.5 * width;
    return polygon({{-x, -height / 3.0}, {x, -height / 3.0}, {0.0, 2.0 * height / 3.0}});
}

Profile Profile::polygon(const std::vector<Vec2>& input) {
    std::vector<Vec2> pts;
    double extent = 0.0;
    for (std::size_t i = 0; i < input.size(); ++i) {
        if (!detail::isFinite(input[i]))
            fail("Profile point " + std::to_string(i + 1) +
                 " is not a finite number (NaN or infinity); fix or delete it.");
        extent = std::max(extent, input[i].cwiseAbs().maxCoeff());
    }
    const double eps = 1e-9 * std::max(1.0, extent);
    for (const Vec2& q : input)
        if (pts.empty() || (q - pts.back()).norm() > eps)
            pts.push_back(q);
    while (pts.size() > 1 && (pts.back() - pts.front()).norm() <= eps)
        pts.pop_back();
    if (pts.size() < 3)
        fail("A polyline profile needs at least 3 distinct points; it has " +
             std::to_string(pts.size()) + ".");
    const double area = signedArea(pts);
    if (std::abs(area) <= 1e-12 * std::max(1.0, extent * extent))
        fail(
            "The polyline profile encloses no area (its points are on one line); spread them out.");
    if (area < 0.0)
        std::reverse(pts.begin(), pts.end());
    Profile p;
    p.round_ = false;
    p.outline_ = pts;
    p.points_ = pts;
    const std::size_t n = pts.size();
    double maxR = 0.0, minR = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& prev = pts[(i + n - 1) % n];
        const Vec2& next = pts[(i + 1) % n];
        Vec2 normal = edgeNormal(prev, pts[i]) + edgeNormal(pts[i], next);
        normal = normal.norm() > 1e-12 ? Vec2(normal.normalized()) : edgeNormal(pts[i], next);
        p.normals_.push_back(normal);
        p.angles_.push_back(wrapAngle(std::atan2(pts[i].y(), pts[i].x())));
        maxR = std::max(maxR, pts[i].norm());
        // Distance from the origin to edge i -> i+1.
        const Vec2 e = next - pts[i];
        const double f = std::clamp(-pts[i].dot(e) / e.squaredNorm(), 0.0, 1.0);
        minR = std::min(minR, (pts[i] + f * e).norm());
    }
    p.maxRadius_ = maxR;
    p.minRadius_ = minR;
    p.finish();
    return p;
}

Profile Profile::fromSpec(const ProfileSpec& s) {
    using K = ProfileSpec::Kind;
    switch (s.kind) {
    case K::Circle:
        return circle(s.width, s.segments);
    case K::Ellipse:
        return ellipse(s.width, s.height, s.segments);
    case K::Rectangle:
        return rectangle(s.width, s.height);
    case K::Triangle:
        return triangle(s.width, s.height);
    case K::Polyline:
        return polygon(s.points);
    }
    fail("Unknown profile kind.");
}

void Profile::finish() {
    const std::size_t n = points_.size();
    double radiusSum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
        fx_.push_back(float(points_[j].x()));
        fy_.push_back(float(points_[j].y()));
        fnx_.push_back(float(normals_[j].x()));
        fny_.push_back(float(normals_[j].y()));
        fv_.push_back(float(angles_[j]));
        fdot_.push_back(float(points_[j].dot(normals_[j])));
        for (int c = 0; c < 3; ++c) {
            fx3_.push_back(fx_.back());
            fy3_.push_back(fy_.back());
            fnx3_.push_back(fnx_.back());
            fny3_.push_back(fny_.back());
        }
        fv2_.push_back(0.0f);
        fv2_.push_back(fv_.back());
        const std::uint32_t a = std::uint32_t(j), a1 = std::uint32_t((j + 1) % n),
                            m = std::uint32_t(n);
        for (std::uint32_t index : {a, a1, m + a, a1, m + a1, m + a})
            strip_.push_back(index);
        radiusSum += points_[j].norm();
        maxEdgeLength_ = std::max(maxEdgeLength_, (points_[(j + 1) % n] - points_[j]).norm());
    }
    capHeight_ = radiusSum / double(n);
}

double Profile::area() const {
    return round_ ? kPi * a_ * b_ : signedArea(outline_);
}

ProfilePoint Profile::boundaryAt(double v) const {
    const Vec2 d(std::cos(v), std::sin(v));
    ProfilePoint out;
    if (round_) {
        const double rho = 1.0 / std::sqrt(d.x() * d.x() / (a_ * a_) + d.y() * d.y() / (b_ * b_));
        out.point = rho * d;
        out.normal = Vec2(out.point.x() / (a_ * a_), out.point.y() / (b_ * b_)).normalized();
        out.tangent = Vec2(-out.normal.y(), out.normal.x());
        return out;
    }
    const std::size_t n = outline_.size();
    double bestLambda = -1.0;
    std::size_t bestEdge = 0;
    double bestMu = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = outline_[i];
        const Vec2 e = outline_[(i + 1) % n] - a;
        const double det = d.x() * (-e.y()) - d.y() * (-e.x()); // solve lambda d - mu e = a
        if (std::abs(det) < 1e-300)
            continue;
        const double lambda = (a.x() * (-e.y()) - a.y() * (-e.x())) / det;
        const double mu = (d.x() * a.y() - d.y() * a.x()) / det;
        if (lambda > 0.0 && mu >= -1e-12 && mu <= 1.0 + 1e-12 && lambda > bestLambda) {
            bestLambda = lambda;
            bestEdge = i;
            bestMu = std::clamp(mu, 0.0, 1.0);
        }
    }
    if (bestLambda < 0.0) {
        // The origin is outside a non-star-shaped outline: use the vertex nearest in angle.
        std::size_t best = 0;
        double bestGap = 1e300;
        for (std::size_t i = 0; i < n; ++i) {
            const double gap = std::abs(std::remainder(angles_[i] - v, 2.0 * kPi));
            if (gap < bestGap) {
                bestGap = gap;
                best = i;
            }
        }
        out.point = outline_[best];
        out.normal = normals_[best];
    } else {
        const Vec2& a = outline_[bestEdge];
        const Vec2& b = outline_[(bestEdge + 1) % n];
        out.point = a + bestMu * (b - a);
        out.normal = edgeNormal(a, b);
        if (bestMu < 1e-9)
            out.normal = normals_[bestEdge];
        else if (bestMu > 1.0 - 1e-9)
            out.normal = normals_[(bestEdge + 1) % n];
    }
    out.tangent = Vec2(-out.normal.y(), out.normal.x());
    return out;
}

} // namespace sweep
