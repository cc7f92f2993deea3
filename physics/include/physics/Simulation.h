// physics/Simulation.h — a Bullet rigid-body simulation of the scene: hoops fall under gravity,
// held by tension-only cables integrated implicitly (backward Euler, solved exactly) every substep,
// so even the stiffest string is stable; hoop–hoop and ground contacts are handled by Bullet and
// reported. Not threaded itself: one owner calls step()/settle(); a worker thread may own it.
// Bullet types stay behind the pimpl.
#pragma once

#include "physics/Scene.h"

#include <memory>
#include <string>
#include <vector>

namespace physics {

struct SimulationOptions {
    double substepHz = 1000.0;  ///< fixed substep rate
    double linearDamping = 0.3; ///< Bullet body damping (fraction of velocity lost per second)
    double angularDamping = 0.3;
    bool collideBodies =
        true; ///< hoop–hoop collisions (pairs overlapping at the design are ignored)
    double friction = 0.5;
    /// Rolling and spinning resistance of contacts (m: the lever arm of the contact patch). A
    /// capsule end on the ground is a point contact that Bullet lets roll and spin freely, so a
    /// prestressed strut standing on it creeps round for ever; a real strut end touches on a
    /// patch of about a millimetre.
    double rollingFriction = 0.001;
    double maxSpeed = 500.0;         ///< m/s; faster is reported as "diverged"
    double maxDisplacement = 1000.0; ///< m from the design; farther is reported as "diverged"
};

enum class StepStatus { Ok, Diverged, BudgetExceeded, Invalid };

/// A pair of bodies in contact (bodyB == kWorld: the ground).
struct Contact {
    int bodyA = 0;
    int bodyB = kWorld;
    double depth = 0.0; ///< m, deepest penetration of the pair (≥ 0)
    bool operator==(const Contact& o) const { return bodyA == o.bodyA && bodyB == o.bodyB; }
};

struct Energy {
    double kinetic = 0.0;       ///< J
    double gravitational = 0.0; ///< J, relative to the design pose
    double elastic = 0.0;       ///< J, stored in the stretched cables
    double total() const { return kinetic + gravitational + elastic; }
};

struct SettleOptions {
    double maxSeconds = 30.0;     ///< simulated time limit
    double speedTolerance = 1e-4; ///< m/s, every body slower than this (COM and rim: ω·size)…
    double holdSeconds = 0.25;    ///< …for this long counts as settled
    double wallClockBudget = 0.0; ///< s of wall time; 0 = none
};

struct SettleResult {
    bool settled = false;
    bool diverged = false;
    bool budgetExceeded = false;
    std::string reason;        ///< why it did not settle (empty when settled)
    double timeToSettle = 0.0; ///< simulated s until the hold window began
    double simulatedSeconds = 0.0;
    double wallSeconds = 0.0;
    double maxDisplacement = 0.0; ///< m, largest COM displacement from the design at the end
    double maxRotation = 0.0;     ///< rad
    double maxSpeed = 0.0;        ///< m/s at the end
    double kineticEnergy = 0.0;   ///< J at the end
};

class Simulation {
public:
    explicit Simulation(const Scene& scene, const SimulationOptions& options = {});
    ~Simulation();
    Simulation(Simulation&&) noexcept;
    Simulation& operator=(Simulation&&) noexcept;
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    bool isValid() const; ///< false: the scene was rejected (see errors)
    const std::vector<std::string>& errors() const;

    /// Advances by `seconds` (rounded to whole substeps). Stops early when the state diverges or
    /// when wallClockBudget (s, 0 = none) is spent.
    StepStatus step(double seconds, double wallClockBudget = 0.0);
    /// Back to the design pose at rest, time 0, no divergence.
    void reset();
    SettleResult settle(const SettleOptions& options = {});

    double time() const; ///< simulated s
    long long substeps() const;
    double substepSeconds() const;
    int bodyCount() const;
    int cableCount() const;

    Eigen::Isometry3d pose(int body) const;       ///< design → current, world frame
    Eigen::Vector3d comPosition(int body) const;  ///< m, world
    Eigen::Vector3d displacement(int body) const; ///< m, COM from the design
    double rotationAngle(int body) const;         ///< rad, from the design
    Eigen::Vector3d linearVelocity(int body) const;
    Eigen::Vector3d angularVelocity(int body) const;
    void setVelocity(int body, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);

    double kineticEnergy() const;
    Energy energy() const;
    double tension(int cable) const;     ///< N, during the last substep
    double peakTension(int cable) const; ///< N, max since construction/reset
    double cableLength(int cable) const; ///< m, current anchor distance

    std::vector<Contact> contacts() const;       ///< pairs touching after the last substep
    std::vector<Contact> contactsEver() const;   ///< every pair that touched since reset
    std::vector<Contact> designOverlaps() const; ///< pairs overlapping at the design (ignored)

    bool diverged() const;
    std::string divergenceReason() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace physics
