// DocumentScenes: small documents with known physical answers for the adapter, runner and check
// tests, built as model::DocumentData (ids by hand) and swapped into a Document with reset(); plus
// the physics example files of resources/examples/ (cannot_hang_as_drawn, stable_hanging_pair).
#pragma once

#include "Builders.h"

#include <model/Document.h>
#include <model/SculptFile.h>

#include <cmath>
#include <numbers>

namespace docscenes {

using model::Vec3;
using testbuild::kDeg;

// The parts, with ids by hand: the shared test builders (tests/support/Builders.h).
using testbuild::data::hook;
using testbuild::data::ring;
using testbuild::data::sector;
using testbuild::data::stringing;

/// An upright ring (diameter 200, tube 6 mm, 1.2 g/cm³, centre (0,0,500), in the xz plane) whose
/// top point (local (0,100,0) = world (0,0,600)) hangs from one vertical hook of 300 mm.
inline model::DocumentData oneHook(double hookLength = 300.0) {
    model::DocumentData d;
    const Eigen::Quaterniond upright(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitX()));
    d.hoops.push_back(ring(1, "Pendant", 200, 6, {0, 0, 500}, upright));
    d.hooks.push_back(
        hook(2, "Hook", model::HoopId(1), {0, 0, 600 + hookLength}, {0, 100, 0}, hookLength));
    d.nextId = 3;
    return d;
}

/// The same ring held at its top point by two hooks at ±theta from the vertical.
inline model::DocumentData vHooks(double thetaDeg, double length = 300.0) {
    model::DocumentData d;
    const Eigen::Quaterniond upright(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitX()));
    d.hoops.push_back(ring(1, "Pendant", 200, 6, {0, 0, 500}, upright));
    const double s = std::sin(thetaDeg * kDeg) * length, c = std::cos(thetaDeg * kDeg) * length;
    d.hooks.push_back(
        hook(2, "Left hook", model::HoopId(1), {-s, 0, 600 + c}, {0, 100, 0}, length));
    d.hooks.push_back(
        hook(3, "Right hook", model::HoopId(1), {s, 0, 600 + c}, {0, 100, 0}, length));
    d.nextId = 4;
    return d;
}

/// A horizontal top ring (diameter 300 at z 600) on three vertical hooks at 120°, and a bottom
/// ring (diameter 300 at z 400) hung from it by `strings` vertical strings (pattern basic: hole i
/// to hole i). `withStrings` false: the bottom ring is not strung at all. `reverse`: the stringing
/// runs from the bottom ring's sector to the top ring's.
inline model::DocumentData twoRings(int strings = 12, bool withStrings = true,
                                    bool reverse = false) {
    model::DocumentData d;
    d.hoops.push_back(ring(1, "Top ring", 300, 6, {0, 0, 600}));
    d.hoops.push_back(ring(2, "Bottom ring", 300, 6, {0, 0, 400}));
    d.sectors.push_back(sector(3, "Top holes", model::HoopId(1), strings));
    d.sectors.push_back(sector(4, "Bottom holes", model::HoopId(2), strings));
    if (withStrings) {
        if (reverse)
            d.stringings.push_back(stringing(5, "Drop", model::SectorId(4), model::SectorId(3)));
        else
            d.stringings.push_back(stringing(5, "Drop", model::SectorId(3), model::SectorId(4)));
    }
    for (int k = 0; k < 3; ++k) {
        const double a = k * 120.0 * kDeg;
        const Vec3 local(150 * std::cos(a), 150 * std::sin(a), 0);
        d.hooks.push_back(hook(6 + static_cast<quint64>(k), QStringLiteral("Hook %1").arg(k + 1),
                               model::HoopId(1), local + Vec3(0, 0, 600 + 300), local, 300));
    }
    d.nextId = 9;
    return d;
}

// --- Example files ------------------------------------------------------------------------------

/// A ring on three hooks and a second ring beside it at the same height, strung to it only
/// sideways (horizontal strings): nothing can carry the side ring's weight, so it cannot hang as
/// drawn ("Side ring" is the unsupported hoop).
inline model::DocumentData cannotHangAsDrawn() {
    model::DocumentData d;
    d.hoops.push_back(
        ring(1, "Hooked ring", 300, 8, {0, 0, 700}, Eigen::Quaterniond::Identity(), 2.7));
    d.hoops.push_back(
        ring(2, "Side ring", 300, 8, {450, 0, 700}, Eigen::Quaterniond::Identity(), 2.7));
    d.hoops[0].colour = QColor("#b5893c");
    d.hoops[1].colour = QColor("#2e86ab");
    // Holes around the facing sides: ring 1 around +x (t 0.9 → 0.1), ring 2 around −x (t 0.4 → 0.6,
    // numbered in reverse so that hole i faces hole i): every string is horizontal.
    d.sectors.push_back(sector(3, "Facing right", model::HoopId(1), 8, 0.9, 0.1));
    d.sectors.push_back(
        sector(4, "Facing left", model::HoopId(2), 8, 0.4, 0.6, model::SectorDirection::Reverse));
    d.stringings.push_back(
        stringing(5, "Sideways", model::SectorId(3), model::SectorId(4), "basic", {}, 1500, 120));
    d.stringings[0].colour = QColor("#d7263d");
    for (int k = 0; k < 3; ++k) {
        const double a = (60.0 + k * 120.0) * kDeg;
        const Vec3 local(std::round(150 * std::cos(a) * 1000) / 1000,
                         std::round(150 * std::sin(a) * 1000) / 1000, 0);
        d.hooks.push_back(hook(6 + static_cast<quint64>(k), QStringLiteral("Hook %1").arg(k + 1),
                               model::HoopId(1), local + Vec3(0, 0, 1000), local, 300));
    }
    d.nextId = 9;
    return d;
}

/// A stable design: a ring on three hooks and a second ring hung below it by 24 vertical strings.
inline model::DocumentData stableHangingPair() {
    model::DocumentData d = twoRings(24);
    d.hoops[0].densityGPerCm3 = d.hoops[1].densityGPerCm3 = 2.7;
    d.hoops[0].colour = QColor("#b5893c");
    d.hoops[1].colour = QColor("#b5893c");
    d.stringings[0].name = "Vertical strings";
    d.stringings[0].material = {0.6, 1500.0, 120.0};
    d.stringings[0].colour = QColor("#f4d35e");
    for (model::Hook& h : d.hooks) {
        h.position = Vec3(std::round(h.position.x() * 1000) / 1000,
                          std::round(h.position.y() * 1000) / 1000, h.position.z());
        h.localPoint = Vec3(std::round(h.localPoint.x() * 1000) / 1000,
                            std::round(h.localPoint.y() * 1000) / 1000, 0);
    }
    return d;
}

inline QString sourceDir() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", QStringLiteral("."));
}

} // namespace docscenes
