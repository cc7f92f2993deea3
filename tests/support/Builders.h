// Builders: the documents the tests build, in one place — hoops (a circular ring, a freehand loop),
// sectors, stringings and hooks added through the model's own commands, and whole small scenes
// (three stacked rings, two strung rings hanging from hooks, a large document). Header-only; every
// test folder's include path has tests/support (tests/CMakeLists.txt).
//
// Two styles, as the tests need them:
// - add*(Document&, …): through the undo stack, ids given by the commands (what a user does).
//   A command that reports problems is a mistake in the test: qFatal with the problems.
// - data::*(id, …): plain model values with ids chosen by hand, for tests that assemble a
//   model::DocumentData and reset() a Document with it (the physics scenes).
#pragma once

#include <model/Document.h>
#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>
#include <model/commands/SectorCommands.h>
#include <model/commands/StringingCommands.h>

#include <QColor>
#include <QString>
#include <QUndoStack>

#include <cmath>
#include <numbers>
#include <vector>

namespace testbuild {

using model::Vec3;

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// A pose at `position`, turned by `rotation`.
inline model::Pose at(const Vec3& position,
                      const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
    model::Pose p;
    p.position = position;
    p.rotation = rotation;
    return p;
}

// --- Values --------------------------------------------------------------------------------------

/// A circular hoop of centreline `diameter` (mm) at `position`; everything else the model's
/// defaults (its profile, sweep, colour, density).
inline model::Hoop circle(double diameter, const Vec3& position = Vec3::Zero()) {
    model::Hoop h;
    h.shape.curve.kind = sweep::CurveSpec::Kind::Circle;
    h.shape.curve.width = h.shape.curve.height = diameter;
    h.pose.position = position;
    return h;
}

/// A named ring as the examples draw them: round profile of `profileMm`, 16 profile segments, a
/// 0.2 mm chord tolerance.
inline model::Hoop ring(const QString& name, double diameter, double profileMm,
                        const model::Pose& pose, const QColor& colour = model::Hoop().colour,
                        double densityGPerCm3 = model::Hoop().densityGPerCm3) {
    model::Hoop h = circle(diameter);
    h.name = name;
    h.shape.profile.width = h.shape.profile.height = profileMm;
    h.shape.profile.segments = 16;
    h.shape.sweep.chordTolerance = 0.2;
    h.pose = pose;
    h.colour = colour;
    h.densityGPerCm3 = densityGPerCm3;
    return h;
}

/// The small test ring of the model tests: "Ring <diameter>", a 6 mm profile of 12 segments, a
/// 0.5 mm chord tolerance (coarse, so quick to sweep), at `position`.
inline model::Hoop smallRing(double diameter, const Vec3& position,
                             const QColor& colour = QColor("#3366cc")) {
    model::Hoop h = circle(diameter, position);
    h.name = QStringLiteral("Ring %1").arg(diameter);
    h.shape.profile.width = h.shape.profile.height = 6.0;
    h.shape.profile.segments = 12;
    h.shape.sweep.chordTolerance = 0.5;
    h.colour = colour;
    return h;
}

/// A closed freehand stroke of `points` points round a 100 mm radius, each point a little off the
/// circle (so the file holds many distinct numbers: a big document), at `position`.
inline model::Hoop freehandLoop(int points, const Vec3& position = Vec3::Zero()) {
    model::Hoop h;
    h.shape.curve.kind = sweep::CurveSpec::Kind::Freehand;
    h.shape.curve.closed = true;
    for (int i = 0; i < points; ++i) {
        const double t = 2 * std::numbers::pi * i / points;
        h.shape.curve.points.push_back(
            Vec3(100 * std::cos(t) + 0.123456789 * i, 100 * std::sin(t), 0.000987654321 * i));
    }
    h.fromFreehand = true;
    h.pose.position = position;
    return h;
}

/// A sector of `holes` anchor holes on `hoop` from normalised arc length `start` to `end`
/// (start == end: the whole loop).
inline model::Sector sector(model::HoopId hoop, int holes, double start = 0.0, double end = 0.0,
                            const QString& name = {}, double sideDeg = 0.0) {
    model::Sector s;
    s.name = name;
    s.hoop = hoop;
    s.anchorCount = holes;
    s.start = start;
    s.end = end;
    s.sideDeg = sideDeg;
    return s;
}

/// A stringing from sector `from` to `to` with the given pattern.
inline model::Stringing stringing(model::SectorId from, model::SectorId to,
                                  const model::PatternSpec& pattern = {},
                                  const QString& name = {}) {
    model::Stringing s;
    s.name = name;
    s.from = from;
    s.to = to;
    s.pattern = pattern;
    return s;
}

/// A hook at world `position` holding `hoop` by its hoop-local point `local`.
inline model::Hook hook(model::HoopId hoop, const Vec3& position, const Vec3& local,
                        double lengthMm, const QString& name = {},
                        model::HookKind kind = model::HookKind::Rope) {
    model::Hook k;
    k.name = name;
    k.hoop = hoop;
    k.position = position;
    k.localPoint = local;
    k.lengthMm = lengthMm;
    k.kind = kind;
    return k;
}

// --- Through the commands -----------------------------------------------------------------------

/// Pushes a new Command(document, args…) on the document's undo stack; returns it (owned by the
/// stack). The command is pushed whatever it reports (tests of refused edits look at problems()).
template <class Command, class... Args> Command* push(model::Document& document, Args&&... args) {
    auto* command = new Command(document, std::forward<Args>(args)...);
    document.undoStack().push(command);
    return command;
}

/// push(), but a command with problems is a mistake in the test: qFatal with them.
template <class Command, class... Args>
Command* pushValid(model::Document& document, Args&&... args) {
    auto* command = new Command(document, std::forward<Args>(args)...);
    if (!command->problems().isEmpty())
        qFatal("test document: %s", qPrintable(command->problems().join(QLatin1Char('\n'))));
    document.undoStack().push(command);
    return command;
}

inline model::HoopId addHoop(model::Document& d, const model::Hoop& hoop) {
    return pushValid<model::AddHoopCommand>(d, hoop)->hoopId();
}

/// A circle() of `diameter` at `position`, with a round profile of `profileMm` (0: the model's
/// default profile), the model's defaults otherwise.
inline model::HoopId addRing(model::Document& d, double diameter, const Vec3& position,
                             double profileMm = 0.0) {
    model::Hoop h = circle(diameter, position);
    if (profileMm > 0.0)
        h.shape.profile.width = h.shape.profile.height = profileMm;
    return addHoop(d, h);
}

inline model::SectorId addSector(model::Document& d, const model::Sector& sector) {
    return pushValid<model::AddSectorCommand>(d, sector)->sectorId();
}

inline model::SectorId addSector(model::Document& d, model::HoopId hoop, int holes,
                                 double start = 0.0, double end = 0.0) {
    return addSector(d, sector(hoop, holes, start, end));
}

inline model::StringingId addStringing(model::Document& d, const model::Stringing& stringing) {
    return pushValid<model::AddStringingCommand>(d, stringing)->stringingId();
}

inline model::StringingId addStringing(model::Document& d, model::SectorId from, model::SectorId to,
                                       const QString& pattern = "basic",
                                       QMap<QString, int> parameters = {}) {
    return addStringing(
        d, stringing(from, to,
                     model::PatternSpec{pattern, parameters, model::PatternKind::BuiltIn, {}, {}}));
}

inline model::HookId addHook(model::Document& d, const model::Hook& hook) {
    return pushValid<model::AddHookCommand>(d, hook)->hookId();
}

// --- Whole small scenes --------------------------------------------------------------------------

struct Sample {
    std::vector<model::HoopId> hoops;
    std::vector<model::SectorId> sectors;
    std::vector<model::StringingId> stringings;
    std::vector<model::HookId> hooks;
};

/// Three stacked smallRing()s (A ⌀300 at z 600, B ⌀200 at z 400, C ⌀250 at z 200), A-B strung
/// "shifted" k 3 and B-C "reversed" on part sectors, A hung from two hooks at x = ±150.
inline Sample stackedRings(model::Document& d) {
    Sample s;
    s.hoops.push_back(addHoop(d, smallRing(300, {0, 0, 600}, QColor("#cc3333"))));
    s.hoops.push_back(addHoop(d, smallRing(200, {0, 0, 400}, QColor("#33cc33"))));
    s.hoops.push_back(addHoop(d, smallRing(250, {0, 0, 200}, QColor("#3333cc"))));
    s.sectors.push_back(addSector(d, s.hoops[0], 12));
    s.sectors.push_back(addSector(d, s.hoops[1], 12));
    s.sectors.push_back(addSector(d, s.hoops[1], 8, 0.25, 0.75));
    s.sectors.push_back(addSector(d, s.hoops[2], 8, 0.9, 0.4));
    s.stringings.push_back(addStringing(d, s.sectors[0], s.sectors[1], "shifted", {{"k", 3}}));
    s.stringings.push_back(addStringing(d, s.sectors[2], s.sectors[3], "reversed"));
    for (double x : {-150.0, 150.0})
        s.hooks.push_back(addHook(d, hook(s.hoops[0], {x, 0, 900}, {x, 0, 0}, 300)));
    return s;
}

/// `count` circular rings of ⌀200 side by side along x (400 mm apart, z 300); with
/// `freehandPoints` > 0 each is a freehandLoop() of that many points instead (a big file).
inline std::vector<model::HoopId> ringsInARow(model::Document& d, int count,
                                              int freehandPoints = 0) {
    std::vector<model::HoopId> ids;
    for (int i = 0; i < count; ++i) {
        const Vec3 position(400.0 * i, 0, 300);
        ids.push_back(addHoop(d, freehandPoints > 0 ? freehandLoop(freehandPoints, position)
                                                    : circle(200, position)));
    }
    return ids;
}

// --- Values with ids by hand (model::DocumentData) ----------------------------------------------

namespace data {

inline model::Hoop ring(quint64 id, const QString& name, double diameter, double profile,
                        const Vec3& position,
                        const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity(),
                        double density = 1.2) {
    model::Hoop h = testbuild::ring(name, diameter, profile, at(position, rotation),
                                    model::Hoop().colour, density);
    h.id = model::HoopId(id);
    return h;
}

inline model::Hook hook(quint64 id, const QString& name, model::HoopId hoop, const Vec3& position,
                        const Vec3& local, double length) {
    model::Hook k = testbuild::hook(hoop, position, local, length, name);
    k.id = model::HookId(id);
    return k;
}

inline model::Sector sector(quint64 id, const QString& name, model::HoopId hoop, int anchors,
                            double start = 0.0, double end = 0.0,
                            model::SectorDirection direction = model::SectorDirection::Forward) {
    model::Sector s = testbuild::sector(hoop, anchors, start, end, name);
    s.id = model::SectorId(id);
    s.direction = direction;
    return s;
}

inline model::Stringing stringing(quint64 id, const QString& name, model::SectorId from,
                                  model::SectorId to, const QString& pattern = "basic",
                                  QMap<QString, int> parameters = {}, double ea = 2000.0,
                                  double breaking = 100.0) {
    model::Stringing s = testbuild::stringing(
        from, to, model::PatternSpec{pattern, parameters, model::PatternKind::BuiltIn, {}, {}},
        name);
    s.id = model::StringingId(id);
    s.material = {0.5, ea, breaking};
    return s;
}

} // namespace data

} // namespace testbuild
