// Shapes: the predefined main curves (circle, ellipse, rectangle, triangle, regular polygon,
// superellipse, line segment) with their size parameters, in the XY plane, centred on the
// origin, counter-clockwise seen from +Z. Units are millimetres. Eigen only.
#pragma once

#include "sweep/Curves.h"

namespace sweep {

CurvePtr makeCircleCurve(double diameter);
CurvePtr makeEllipseCurve(double width, double height);
CurvePtr makeRectangleCurve(double width, double height, double cornerRadius = 0.0);
/// Isosceles triangle: base of length width along X, apex height above it, centroid at origin.
CurvePtr makeTriangleCurve(double width, double height, double cornerRadius = 0.0);
/// Regular polygon with the given circumscribed diameter and a horizontal bottom edge.
CurvePtr makeRegularPolygonCurve(int sides, double diameter, double cornerRadius = 0.0);
/// |x/a|^n + |y/b|^n = 1 with a = width/2, b = height/2, n = exponent (>= 1).
CurvePtr makeSuperellipseCurve(double width, double height, double exponent);
/// Open segment of the given length along X, centred on the origin.
CurvePtr makeLineSegmentCurve(double length);

} // namespace sweep
