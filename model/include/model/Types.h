// Types: the plain data of a sculpture document — hoops, sectors, stringings, hooks and the scene
// settings — as value types without behaviour, plus DocumentData which holds them all in order of
// addition. The Document (Document.h) owns one DocumentData, validates edits, caches derived
// geometry and emits change signals; the file reader builds a DocumentData before swapping it in.
// Units: millimetres for lengths, degrees for the sector side angle, g/cm^3 for hoop density,
// newtons for string stiffness (EA) and breaking load.
#pragma once

#include "model/Ids.h"

#include <sweep/HoopSolid.h>

#include <Eigen/Geometry>
#include <QColor>
#include <QMap>
#include <QString>
#include <memory>
#include <vector>

namespace model {

using Vec3 = Eigen::Vector3d;

/// Where a hoop is: a translation (mm) and a rotation. The rotation is kept as the quaternion
/// stored in the file (not re-normalised) so that save -> load -> save is byte-identical.
struct Pose {
    Vec3 position = Vec3::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

    Eigen::Isometry3d isometry() const;
    static Pose fromIsometry(const Eigen::Isometry3d& transform);
    friend bool operator==(const Pose& a, const Pose& b) {
        return a.position == b.position && a.rotation.coeffs() == b.rotation.coeffs();
    }
};

/// The shape of a hoop, in the hoop's local coordinates (all from the sweep library): a profile
/// swept along a curve, or — when `mesh` is set — an imported mesh part: that closed triangle
/// mesh (mm), rigid, with no centreline; curve, profile and sweep are then unused (kept at their
/// defaults). The mesh is immutable and shared between copies (undo states, the cache).
struct HoopShape {
    sweep::CurveSpec curve;
    sweep::ProfileSpec profile;
    sweep::SweepOptions sweep;
    std::shared_ptr<const sweep::TriangleMesh> mesh; // non-null: an imported mesh part
    QString meshSource; // the file it was imported from (information only)
    QString
        meshUnits; // that file's unit before conversion to mm, e.g. "m", "inch" (information only)
    bool isMesh() const { return mesh != nullptr; }
};

struct Hoop {
    HoopId id;
    QString name;
    HoopShape shape;
    Pose pose;
    QColor colour = QColor(0xc0, 0x8a, 0x4b);
    double densityGPerCm3 = 1.2; // hoop material; sweep wants g/mm^3 (divide by 1000)
    bool fromFreehand = false;   // drawn as a freehand stroke (curve kind is then Freehand)
    /// How the hoop looks when rendered: a finish id of the library in model/Finishes.h ("brass",
    /// "steel", ...); empty = the plain colour above.
    QString finish;
};

enum class SectorDirection { Forward, Reverse };

/// The part of a hoop that carries anchor holes. start/end are normalised arc lengths in [0, 1];
/// holes run forward from start to end, wrapping past the seam when end < start; start == end
/// means the whole loop. Hole i sits in the middle of the i-th of `anchorCount` equal cells.
struct Sector {
    SectorId id;
    QString name;
    HoopId hoop;
    double start = 0.0;
    double end = 1.0;
    int anchorCount = 24;
    double sideDeg = 0.0; // profile angle of the holes (0 = frame normal, towards binormal)
    SectorDirection direction = SectorDirection::Forward; // Reverse numbers holes from end to start
};

/// One string: hole `from` of the first sector joined to hole `to` of the second.
struct AnchorPair {
    int from = 0;
    int to = 0;
    friend bool operator==(const AnchorPair&, const AnchorPair&) = default;
};

/// What a PatternSpec holds: a built-in rule of the PatternRegistry, a formula written by the
/// artist (PatternFormula.h), or pairs drawn by hand.
enum class PatternKind { BuiltIn, Formula, Drawn };

/// A stringing's pattern (see Patterns.h, docs/PATTERNS.md). BuiltIn: `name` is the registry
/// key. Formula and Drawn: `name` is the pattern's own name (its pattern-library name, or
/// "custom") and the rule is `formula` or `pairs`. `parameters` are the integer parameters of
/// a built-in or formula pattern.
struct PatternSpec {
    QString name = QStringLiteral("basic");
    QMap<QString, int> parameters;
    PatternKind kind = PatternKind::BuiltIn;
    QString formula{};               // kind == Formula: the formula text
    std::vector<AnchorPair> pairs{}; // kind == Drawn: the pairs in string order
    friend bool operator==(const PatternSpec&, const PatternSpec&) = default;
};

struct StringMaterial {
    double diameterMm = 0.5;
    double stiffnessEaN = 2000.0; // axial stiffness E*A, newtons
    double breakingLoadN = 100.0;
    /// Tension (N) each string of the stringing carries at the design pose (prestress, >= 0). The
    /// string is cut to its rest length L0 = L / (1 + pretension / EA); 0 = cut to the design
    /// length.
    double pretensionN = 0.0;
    friend bool operator==(const StringMaterial&, const StringMaterial&) = default;
};

/// Two sectors joined by a pattern: string k joins hole pairs()[k].from of `from` to .to of `to`.
struct Stringing {
    StringingId id;
    QString name;
    SectorId from;
    SectorId to;
    PatternSpec pattern;
    QColor colour = QColor(0xf0, 0xf0, 0xf0);
    StringMaterial material;
    /// How the strings look when rendered: a finish id of model/Finishes.h ("nylon", "cotton",
    /// ...); empty = the plain colour above.
    QString finish;
};

/// A fixed point in the world holding a hoop by a string tied to a point given in hoop coordinates.
/// Rope: the hoop hangs on a string from the fixed point and can swing. Pin: the hoop's point is
/// held where it is, in every direction (a post or a ball joint); position and length then only
/// place the glyph.
enum class HookKind { Rope, Pin };

/// Hook strings carry no material of their own: a strong cord of this axial stiffness (N) stands
/// in (physics and build sheets).
inline constexpr double kHookStringEaN = 2000.0;

struct Hook {
    HookId id;
    QString name;
    Vec3 position = Vec3::Zero(); // world, mm
    HoopId hoop;
    Vec3 localPoint = Vec3::Zero(); // hoop-local, mm
    double lengthMm = 100.0;
    HookKind kind = HookKind::Rope;
    /// Rope hooks: the hook string's tension (N) at the design pose (prestress, >= 0); its rest
    /// length is then lengthMm / (1 + pretension / EA). 0 = rest length lengthMm.
    double pretensionN = 0.0;
};

struct Scene {
    Vec3 gravityMmPerS2 = Vec3(0.0, 0.0, -9810.0); // z is up
    double groundHeightMm = 0.0;
    /// How far (mm) a hole may be from where it is drawn once made: the static analysis counts a
    /// self-stress (a tensegrity) when the geometry is within this of one.
    double fabricationToleranceMm = 0.05;
    /// Coulomb friction coefficient between the parts and the ground (static analysis).
    double groundFriction = 0.5;
    friend bool operator==(const Scene& a, const Scene& b) {
        return a.gravityMmPerS2 == b.gravityMmPerS2 && a.groundHeightMm == b.groundHeightMm &&
               a.fabricationToleranceMm == b.fabricationToleranceMm &&
               a.groundFriction == b.groundFriction;
    }
    static constexpr double defaultFabricationToleranceMm = 0.05;
    static constexpr double defaultGroundFriction = 0.5;
};

/// Everything a `.sculpt` file holds, each list in order of addition.
struct DocumentData {
    Scene scene;
    std::vector<Hoop> hoops;
    std::vector<Sector> sectors;
    std::vector<Stringing> stringings;
    std::vector<Hook> hooks;
    quint64 nextId = 1; // next id to hand out (always greater than every id in use)
};

} // namespace model
