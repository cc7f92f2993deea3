// physics/Scene.h — the plain, self-contained problem description the physics core works on:
// rigid bodies (hoops, struts) at their design pose, tension-only cables between them or to
// fixed world points (hooks), gravity and an optional ground plane. SI units throughout
// (metres, kilograms, newtons, seconds); the caller converts from the document's mm and grams.
// Deliberately free of model/ types: an adapter maps the document onto these structs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace physics {

/// A collision capsule: the segment a–b swept by a sphere of the given radius (world frame at
/// the design pose). A hoop is a closed chain of capsules; a zero-length segment is a sphere.
struct Capsule {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    double radius = 0.0;
};

/// A rigid body at its design pose. All quantities are in the world frame at that pose.
struct Body {
    std::string name;
    double mass = 0.0;                                          ///< kg, > 0
    Eigen::Vector3d com = Eigen::Vector3d::Zero();              ///< centre of mass, m
    Eigen::Matrix3d inertiaWorld = Eigen::Matrix3d::Identity(); ///< about the COM, kg·m²
    std::vector<Capsule> collision;                             ///< empty: no collisions
};

/// Marks the world (a fixed hook point) as the other end of a cable.
inline constexpr int kWorld = -1;

/// A tension-only string from an anchor on bodyA to an anchor on bodyB (or a fixed world point
/// when bodyB == kWorld: a hook). A cable to the world swings freely (a pendulum), so it also
/// stands for a rope hook of that length. Force = EA/L0 · (L − L0) while L > L0, else zero.
struct Cable {
    std::string name;
    int bodyA = 0;
    Eigen::Vector3d anchorA = Eigen::Vector3d::Zero(); ///< world, design pose
    int bodyB = kWorld;
    Eigen::Vector3d anchorB = Eigen::Vector3d::Zero(); ///< world, design pose
    double restLength = -1.0;    ///< m; <= 0: the design distance (zero strain at the design)
    double EA = 1000.0;          ///< axial stiffness E·A, N (k = EA / restLength)
    double breakingLoad = 100.0; ///< N
    double dampingRatio = 0.05; ///< axial damping ratio ζ (c = 2ζ·sqrt(k·m_eff)), simulation only
};

struct Scene {
    std::vector<Body> bodies;
    std::vector<Cable> cables;
    Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81); ///< m/s²
    bool hasGround = false;
    double groundHeight = 0.0; ///< height of the ground plane along −gravity (along +z when g = 0)
    double groundFriction = 0.5; ///< Coulomb coefficient between bodies and the ground (statics)
    /// How far (m) an anchor may be from where it is drawn once built; the static analysis counts
    /// a self-stress when the geometry is within this of one (0: a bare relative 1e-6).
    double fabricationTolerance = 5e-5;
};

/// The rest length a string must be cut to so that it carries `tension` (N) when stretched to
/// `length` (m): L0 = L / (1 + T / EA).
double restLengthForTension(double length, double tension, double EA);

/// The length the cable has at the design pose.
double designLength(const Cable& cable);
/// The cable's rest length: restLength when given (> 0), else its design length.
double restLength(const Cable& cable);
/// Unit vector "up" (−gravity normalised; +z when gravity is zero).
Eigen::Vector3d upDirection(const Scene& scene);
/// A length that characterises the scene (RMS distance of anchors from their body COMs, at least
/// 1 mm): used to make torques and forces comparable in the solvers.
double characteristicLength(const Scene& scene);

/// Empty when the scene is usable; otherwise a human-readable list of problems (bad indices,
/// non-positive masses, non-finite numbers, non-positive-definite inertia, zero-length cables).
std::vector<std::string> validate(const Scene& scene);

} // namespace physics
