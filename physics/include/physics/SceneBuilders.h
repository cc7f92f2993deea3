// physics/SceneBuilders.h — helpers that build bodies with correct mass properties and capsule
// collision chains: a ring (a hoop of round tube) and a straight rod (a strut). Used by the
// tests, the benchmark and later by the document adapter for simple shapes.
#pragma once

#include "physics/Scene.h"

namespace physics {

/// A ring of major radius R (centre line) and tube radius a, centred at `centre`, its plane
/// perpendicular to `axis`; mass properties of a thin torus (I_axis = m(R² + ¾a²),
/// I_diameter = m(½R² + ⅝a²)); collision = `segments` capsules along the centre line.
Body makeRing(const std::string& name, double mass, const Eigen::Vector3d& centre,
              const Eigen::Vector3d& axis, double majorRadius, double tubeRadius,
              int segments = 24);

/// A point on that ring's centre line at angle `angle` (radians), measured from a fixed
/// reference direction perpendicular to `axis` (the same one makeRing uses).
Eigen::Vector3d ringPoint(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                          double majorRadius, double angle);

/// A solid rod (cylinder) from a to b of the given radius and mass; collision = one capsule.
Body makeRod(const std::string& name, double mass, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, double radius);

/// A cable between two body anchors (bodyB may be kWorld) with rest length = design length.
Cable makeCable(int bodyA, const Eigen::Vector3d& anchorA, int bodyB,
                const Eigen::Vector3d& anchorB, double EA, double breakingLoad = 100.0);

/// A synthetic test sculpture: `hoops` horizontal rings (radius 0.15 m, 50 g, 24 capsules each)
/// stacked 0.08 m apart, the top one hung from six vertical hooks, each ring joined to the one
/// below by cables spread evenly around the rim and slanted alternately ±10° (so the stack
/// resists twist). About `cables` cables in all (at least one per neighbour pair).
Scene makeHoopStack(int hoops, int cables, double EA = 2000.0);

} // namespace physics
