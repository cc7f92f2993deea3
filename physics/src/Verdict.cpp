// Verdict.cpp — combines the static analysis and a settled simulation into one judgement.
#include "physics/Verdict.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace physics {

Verdict judge(const Scene& scene, const StaticAnalysis& statics, const Simulation& simulation,
              const SettleResult& settle, const VerdictOptions& options) {
    Verdict v;
    v.statics = statics;
    v.settle = settle;
    if (!statics.errors.empty() || !simulation.isValid()) {
        v.reasons.push_back("invalid scene");
        for (const std::string& e : statics.errors)
            v.reasons.push_back(e);
        return v;
    }
    v.canHangAsDesigned = statics.canHangAsDesigned;
    v.settled = settle.settled;
    v.diverged = settle.diverged;
    v.timeToSettle = settle.timeToSettle;
    v.contacts = simulation.contactsEver();

    const int nb = simulation.bodyCount();
    v.bodies.resize(static_cast<size_t>(nb));
    bool bodiesOk = true;
    for (int i = 0; i < nb; ++i) {
        BodyVerdict& b = v.bodies[static_cast<size_t>(i)];
        b.displacement = simulation.displacement(i).norm();
        b.rotation = simulation.rotationAngle(i);
        b.staticDisplacement = statics.bodies[static_cast<size_t>(i)].displacementNorm;
        b.hangsAsDesigned = statics.bodies[static_cast<size_t>(i)].hangsAsDesigned;
        b.withinTolerance =
            b.displacement <= options.maxDisplacement && b.rotation <= options.maxRotation;
        bodiesOk = bodiesOk && b.withinTolerance;
        v.maxDisplacement = std::max(v.maxDisplacement, b.displacement);
        v.maxRotation = std::max(v.maxRotation, b.rotation);
    }
    const int nc = simulation.cableCount();
    v.cables.resize(static_cast<size_t>(nc));
    int overloaded = 0;
    for (int j = 0; j < nc; ++j) {
        CableVerdict& c = v.cables[static_cast<size_t>(j)];
        c.tension = simulation.tension(j);
        c.peakTension = simulation.peakTension(j);
        c.staticTension = statics.cables[static_cast<size_t>(j)].elasticTension;
        c.breakingLoad = scene.cables[static_cast<size_t>(j)].breakingLoad;
        c.utilisation = c.breakingLoad > 0.0 ? c.peakTension / c.breakingLoad : 0.0;
        c.slack = c.tension <= 0.0;
        c.overloaded =
            c.breakingLoad > 0.0 && c.peakTension * options.safetyFactor >= c.breakingLoad;
        if (c.slack)
            ++v.slackCables;
        if (c.overloaded)
            ++overloaded;
        if (c.peakTension > v.peakTension) {
            v.peakTension = c.peakTension;
            v.peakTensionCable = j;
        }
    }

    auto mm = [](double m) {
        return std::to_string(std::lround(m * 1e4) / 10.0).substr(0, 8) + " mm";
    };
    if (!statics.heldAsDesigned) {
        std::ostringstream s;
        int count = 0;
        for (const BodyStatic& b : statics.bodies)
            count += !b.hangsAsDesigned && !b.heldByPrestress;
        s << count << " bodies cannot hang as designed";
        v.reasons.push_back(s.str());
    }
    if (statics.stability.evaluated && !statics.stability.stable)
        v.reasons.push_back("static equilibrium is unstable");
    if (settle.diverged)
        v.reasons.push_back(settle.reason);
    else if (!settle.settled)
        v.reasons.push_back("did not settle: " + settle.reason);
    if (!bodiesOk) {
        std::ostringstream s;
        s << "a body moved " << mm(v.maxDisplacement) << " / "
          << v.maxRotation * 180.0 / std::numbers::pi << " deg from the design (allowed "
          << mm(options.maxDisplacement) << ", " << options.maxRotation * 180.0 / std::numbers::pi
          << " deg)";
        v.reasons.push_back(s.str());
    }
    if (overloaded > 0)
        v.reasons.push_back(std::to_string(overloaded) + " cables reach their breaking load");
    v.stable = v.reasons.empty();
    return v;
}

Verdict checkStability(const Scene& scene, const VerdictOptions& options) {
    const StaticAnalysis statics = analyse(scene, options.statics);
    Simulation simulation(scene, options.simulation);
    const SettleResult settled =
        simulation.isValid() ? simulation.settle(options.settle) : SettleResult{};
    return judge(scene, statics, simulation, settled, options);
}

std::string summarise(const Verdict& v) {
    std::ostringstream s;
    s << (v.stable ? "STABLE" : "NOT STABLE") << "\n";
    for (const std::string& r : v.reasons)
        s << "  - " << r << "\n";
    s << "settled " << (v.settled ? "yes" : "no") << " after " << v.timeToSettle
      << " s; max displacement " << v.maxDisplacement * 1000.0 << " mm, max rotation "
      << v.maxRotation * 180.0 / std::numbers::pi << " deg\n";
    s << "peak tension " << v.peakTension << " N (cable " << v.peakTensionCable
      << "), slack cables " << v.slackCables << ", contacts " << v.contacts.size() << "\n";
    return s.str();
}

} // namespace physics
