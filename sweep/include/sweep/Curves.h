// Curves: the main curves hoops are swept along, as exact parametric curves (polylines with
// filleted corners, centripetal Catmull-Rom and uniform cubic B-splines, ellipses,
// superellipses), plus what turns them into samples: an arc-length table, sampling to a chord
// tolerance or to a count, smoothing of jittery freehand strokes, and editing of the control
// points of a CurveSpec. Units are millimetres. Eigen only.
#pragma once

#include "sweep/HoopSolid.h"

#include <limits>
#include <memory>
#include <vector>

namespace sweep {

/// A parametric curve on [0, parameterEnd()]. Closed curves satisfy point(0) == point(end).
class Curve {
public:
    virtual ~Curve() = default;
    virtual double parameterEnd() const = 0;
    virtual bool closed() const = 0;
    virtual Vec3 point(double t) const = 0;
    /// dP/dt. At a breakpoint fromLeft selects the piece that ends there.
    virtual Vec3 derivative(double t, bool fromLeft = false) const = 0;
    /// Ascending parameters where the curve may have a corner or a curvature jump, including 0
    /// and parameterEnd(). Sampling always puts a sample on each.
    virtual std::vector<double> breakpoints() const = 0;
    /// Unit tangent; at an interior corner the bisector of the two one-sided tangents; never NaN.
    Vec3 unitTangent(double t) const;
};

using CurvePtr = std::shared_ptr<const Curve>;

/// The curve a spec describes (shapes, polylines, splines, freehand). Throws SweepError.
CurvePtr makeCurve(const CurveSpec& spec);

/// Polyline through points with corners rounded to cornerRadius (the radius shrinks where the
/// segments are too short for it). Repeated points are dropped.
CurvePtr makePolylineCurve(const std::vector<Vec3>& points, bool closed, double cornerRadius = 0.0);
/// Centripetal (alpha = 1/2) Catmull-Rom spline through the points.
CurvePtr makeCatmullRomCurve(const std::vector<Vec3>& points, bool closed);
/// Uniform cubic B-spline with the points as control points. Open splines start and end on the
/// first and last control point.
CurvePtr makeBSplineCurve(const std::vector<Vec3>& controlPoints, bool closed);

/// Drops non-finite input with a SweepError, removes repeated (zero-length) points, and, for
/// closed curves, a last point equal to the first. Throws when fewer than minimumCount remain.
std::vector<Vec3> cleanCurvePoints(const std::vector<Vec3>& points, bool closed,
                                   std::size_t minimumCount, const char* what = "curve");

/// Taubin (lambda/mu) smoothing of a noisy stroke: removes jitter without shrinking the stroke.
/// Open strokes keep their end points.
std::vector<Vec3> smoothStroke(const std::vector<Vec3>& points, bool closed, int iterations);

/// Arc length of a curve against its parameter (adaptive 5-point Gauss-Legendre). Keeps a
/// reference to the curve: the curve must outlive the table.
class ArcLengthTable {
public:
    explicit ArcLengthTable(const Curve& curve);
    double length() const { return s_.back(); }
    double arcLengthAt(double t) const;
    double parameterAt(double s) const;

private:
    const Curve* curve_;
    std::vector<double> t_; // interval boundaries
    std::vector<double> s_; // arc length at each boundary
};

/// Samples of a curve. Closed curves do not repeat the first sample at the end.
struct CurveSamples {
    std::vector<Vec3> points;
    std::vector<Vec3> tangents;     // unit, exact from the curve
    std::vector<double> parameters; // curve parameter of each sample
    std::vector<double> arcLengths; // from the start, mm
    double length = 0.0;            // whole curve (closed: including the closing span)
    bool closed = false;
    std::size_t size() const { return points.size(); }
};

/// Samples whose polyline stays within chordTolerance of the curve (curvature-adaptive, corners
/// always sampled), no two samples farther apart than maxSpacing. Falls back to sampleByCount
/// (maxSamples) when the tolerance needs more samples than maxSamples.
CurveSamples sampleByTolerance(const Curve& curve, const ArcLengthTable& table,
                               double chordTolerance, int minSamples = 2, int maxSamples = 1 << 20,
                               double maxSpacing = std::numeric_limits<double>::infinity());
/// count samples evenly spaced in arc length.
CurveSamples sampleByCount(const Curve& curve, const ArcLengthTable& table, int count);

/// Editing the control points of a point curve (Polyline, CatmullRom, BSpline, Freehand).
/// Each throws SweepError for a predefined shape, an index out of range, a non-finite point, or
/// a delete that would leave too few points (2 open, 3 closed).
void insertControlPoint(CurveSpec& spec, std::size_t index, const Vec3& point);
/// Inserts the point into the nearest segment of the control polygon; returns its index.
std::size_t insertControlPointNear(CurveSpec& spec, const Vec3& point);
void moveControlPoint(CurveSpec& spec, std::size_t index, const Vec3& point);
void deleteControlPoint(CurveSpec& spec, std::size_t index);

} // namespace sweep
