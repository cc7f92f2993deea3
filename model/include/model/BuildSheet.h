// BuildSheet: everything needed to fabricate a sculpture for real, computed from a document as
// plain data — every anchor hole (arc length from the hoop's datum, profile angle, world and
// hoop-local position), every string (its two holes, design length, tension, cut length), the
// threading order of each stringing (the fewest continuous threads, by Hierholzer's algorithm), the
// hook strings and totals per string colour. Qt Core only; the files (CSV, SVG/PDF templates,
// summary) are written by app/src/BuildSheetWriter. Units: millimetres, newtons, degrees. See
// docs/BUILD_SHEETS.md.
#pragma once

#include "model/Ids.h"
#include "model/Types.h"

#include <QColor>
#include <QHash>
#include <QString>
#include <vector>

namespace model {

class Document;

/// Default knot allowance per string end (mm): enough for a stopper knot and a short tail.
inline constexpr double kDefaultKnotAllowanceMm = 30.0;

struct BuildSheetOptions {
    /// Extra thread per string end for the knot (mm, >= 0). A string is cut with 2x this.
    double knotAllowanceMm = kDefaultKnotAllowanceMm;
    /// Optional tensions (N) per stringing, indexed like Document::strings(id) (e.g. from
    /// physics::analyseDocument). A string without a finite tension > 0 gets no stretch correction.
    QHash<StringingId, std::vector<double>> tensionsN;
    /// Optional tensions (N) of hook strings, for the listing only.
    QHash<HookId, double> hookTensionsN;
};

/// One hole: (sector, index) names it; hoop is the sector's hoop.
struct HoleRef {
    SectorId sector;
    int index = -1;
    friend bool operator==(const HoleRef&, const HoleRef&) = default;
};

struct BuildSheetHole {
    HoopId hoop;
    SectorId sector;
    int index = 0;            ///< hole number within its sector (0 first, as in the patterns)
    double arcLengthMm = 0.0; ///< along the centreline from the hoop's datum (arc length 0)
    double sideDeg = 0.0;     ///< angle on the profile (Sector::sideDeg)
    Vec3 world = Vec3::Zero();
    Vec3 local = Vec3::Zero(); ///< hoop-local coordinates
};

struct BuildSheetSector {
    SectorId id;
    QString name;         ///< the sector's name, or "sector <id>"
    double startMm = 0.0; ///< extent along the centreline from the datum; endMm < startMm
    double endMm = 0.0;   ///< when the sector wraps past the datum (closed hoops)
    double sideDeg = 0.0;
    int holeCount = 0;
    bool reverse = false; ///< holes numbered from the sector's end
};

struct BuildSheetHoop {
    HoopId id;
    QString name;          ///< the hoop's name, or "hoop <id>"
    double lengthMm = 0.0; ///< true centreline length
    bool closed = false;
    bool meshPart = false;          ///< an imported mesh part: no centreline, no holes, no template
    Vec3 datumWorld = Vec3::Zero(); ///< world position of the datum (centreline at arc length 0)
    std::vector<BuildSheetSector> sectors; ///< in order of addition
    std::vector<BuildSheetHole> holes;     ///< sector by sector, hole 0 first
};

struct BuildSheetString {
    StringingId stringing;
    int index = 0;               ///< index into Document::strings(stringing)
    HoleRef a;                   ///< the hole on the stringing's `from` sector
    HoleRef b;                   ///< the hole on its `to` sector
    double designLengthMm = 0.0; ///< distance between the holes' world positions
    bool hasTension = false;
    double tensionN = 0.0;
    double unstretchedLengthMm =
        0.0; ///< designLength / (1 + T / EA); T the physics tension, else the pretension
    double cutLengthMm = 0.0; ///< unstretched + 2 * knot allowance
};

/// One string of a thread, in the direction the thread passes it: from hole `enter` to `exit`.
struct ThreadStep {
    int string = 0; ///< index into the stringing's strings
    HoleRef enter;
    HoleRef exit;
};

/// An Euler trail: strings one after another, each starting at the hole the previous one ended
/// at. The trails of a stringing are the fewest that visit every string exactly once.
struct ThreadPath {
    std::vector<ThreadStep> steps;
};

/// A continuous thread: trails joined end to start by runs along a hoop (between the last hole of
/// one trail and the first hole of the next, both on the same hoop).
struct Thread {
    std::vector<int> paths; ///< indices into StringingThreading::paths, in order
    std::vector<double>
        runsMm;             ///< runs[k]: along the hoop from paths[k]'s end to paths[k+1]'s start
    double stringsMm = 0.0; ///< sum of the unstretched lengths of its strings
    double runMm = 0.0;     ///< sum of runsMm
    double lengthMm = 0.0;  ///< stringsMm + runMm + 2 * knot allowance
};

struct StringingThreading {
    StringingId stringing;
    std::vector<ThreadPath> paths; ///< minimum number of Euler trails
    std::vector<Thread> threads;   ///< the trails joined by hoop runs where they meet on a hoop
};

struct BuildSheetStringing {
    StringingId id;
    QString name; ///< the stringing's name, or "stringing <id>"
    QColor colour;
    SectorId from;
    SectorId to;
    QString pattern;
    StringMaterial material;
    std::vector<BuildSheetString> strings;
    StringingThreading threading;
};

struct BuildSheetHookString {
    HookId id;
    QString name; ///< the hook's name, or "hook <id>"
    HoopId hoop;
    HookKind kind = HookKind::Rope;
    Vec3 hookWorld = Vec3::Zero();
    Vec3 attachmentWorld = Vec3::Zero();
    Vec3 attachmentLocal = Vec3::Zero();
    double documentLengthMm = 0.0; ///< Hook::lengthMm (the rope's rest length)
    double designDistanceMm = 0.0; ///< hook point to attachment point at the design pose
    bool hasTension = false;
    double tensionN = 0.0;
    double cutLengthMm =
        0.0; ///< rope: documentLength / (1 + pretension / EA) + 2 * allowance; pin: 0
};

/// Totals of the strings of one colour (stringings with the same colour are added up).
struct ColourTotal {
    QColor colour;
    int stringings = 0;
    int strings = 0;
    double designLengthMm = 0.0;   ///< sum of design lengths
    double cutLengthMm = 0.0;      ///< sum of cut lengths: every string cut and knotted alone
    int paths = 0;                 ///< Euler trails
    int threads = 0;               ///< continuous threads
    double runLengthMm = 0.0;      ///< thread running along hoops between trails
    double threadedLengthMm = 0.0; ///< sum of Thread::lengthMm: the whole colour laced
};

struct BuildSheet {
    double knotAllowanceMm = kDefaultKnotAllowanceMm;
    bool withTensions = false;
    std::vector<BuildSheetHoop> hoops; ///< in order of addition
    std::vector<BuildSheetStringing> stringings;
    std::vector<BuildSheetHookString> hooks;
    std::vector<ColourTotal> totals; ///< by first appearance of the colour
    int holeCount() const;
    int stringCount() const;
    const BuildSheetHoop* hoop(HoopId id) const;
    const BuildSheetHole* hole(const HoleRef& ref) const;
};

/// Unstretched length of a string that must reach designLengthMm under tensionN with axial
/// stiffness eaN: L / (1 + T / EA). No correction when T or EA is not finite and > 0.
double unstretchedLength(double designLengthMm, double tensionN, double eaN);

/// Hoop-side run between two arc lengths on one hoop: |s1 - s2|, or the shorter way round a closed
/// hoop of length L: min(d, L - d).
double hoopRunLength(double s1Mm, double s2Mm, double lengthMm, bool closed);

/// The fewest Euler trails that together pass every edge exactly once (Hierholzer's algorithm on
/// each connected component, with the odd-degree vertices paired by virtual edges that split the
/// circuit into trails). Edges are (vertex, vertex) pairs over vertices 0..vertexCount-1; each
/// trail lists (edge index, reversed) steps: reversed means the edge is walked from .second to
/// .first.
struct TrailStep {
    int edge = 0;
    bool reversed = false;
};
std::vector<std::vector<TrailStep>> eulerTrails(int vertexCount,
                                                const std::vector<std::pair<int, int>>& edges);

/// Computes the build sheet. Invalid options (negative or non-finite allowance) are clamped to 0.
BuildSheet makeBuildSheet(const Document& document, const BuildSheetOptions& options = {});

} // namespace model
