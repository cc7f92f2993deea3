// physics/Verdict.h — the combined answer "does this sculpture hold its shape": the static
// analysis (can it hang as drawn, elastic sag, stability) and a settled Bullet simulation,
// judged against tolerances, with the figures behind the judgement.
#pragma once

#include "physics/Simulation.h"
#include "physics/StaticAnalysis.h"

#include <string>
#include <vector>

namespace physics {

struct VerdictOptions {
    double maxDisplacement = 0.005; ///< m; a body moving more from the design fails
    double maxRotation = 0.035;     ///< rad (2°)
    double safetyFactor = 1.0;      ///< a cable fails at tension ≥ breakingLoad / safetyFactor
    SimulationOptions simulation;
    SettleOptions settle;
    StaticOptions statics;
};

struct BodyVerdict {
    double displacement = 0.0;       ///< m, settled simulation
    double rotation = 0.0;           ///< rad
    double staticDisplacement = 0.0; ///< m, elastic equilibrium
    bool hangsAsDesigned = false;    ///< static NNLS
    bool withinTolerance = false;
};

struct CableVerdict {
    double tension = 0.0;       ///< N, settled
    double peakTension = 0.0;   ///< N, during the whole run
    double staticTension = 0.0; ///< N, elastic equilibrium
    double breakingLoad = 0.0;
    double utilisation = 0.0; ///< peakTension / breakingLoad
    bool slack = false;
    bool overloaded = false;
};

struct Verdict {
    bool stable = false;
    std::vector<std::string> reasons; ///< why not (empty when stable)
    bool canHangAsDesigned = false;
    bool settled = false;
    bool diverged = false;
    double timeToSettle = 0.0;
    double maxDisplacement = 0.0; ///< m
    double maxRotation = 0.0;     ///< rad
    double peakTension = 0.0;     ///< N
    int peakTensionCable = -1;
    int slackCables = 0;
    std::vector<BodyVerdict> bodies;
    std::vector<CableVerdict> cables;
    std::vector<Contact> contacts; ///< pairs that touched during the run
    StaticAnalysis statics;
    SettleResult settle;
};

/// Judges a static analysis and a simulation that has been settled (result `settle`).
Verdict judge(const Scene& scene, const StaticAnalysis& statics, const Simulation& simulation,
              const SettleResult& settle, const VerdictOptions& options = {});

/// Runs both (analyse, then a fresh Simulation settled) and judges them.
Verdict checkStability(const Scene& scene, const VerdictOptions& options = {});

std::string summarise(const Verdict& verdict);

} // namespace physics
