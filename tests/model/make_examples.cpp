// make_examples: writes the example sculptures of resources/examples/ through the model's own
// commands (so every file is valid by construction and byte-for-byte reproducible):
// hyperboloid, gabo_s, reversible_pair, freehand, the tensegrity prisms (tensegrity_demo standing,
// tensegrity_prism4, tensegrity_hanging), large, unstable_twisting_tower and mesh_part.
// Usage: make_examples SOURCE_DIR   (writes SOURCE_DIR/resources/examples/*.sculpt)
#include "Builders.h"

#include <model/Document.h>
#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>
#include <model/commands/ImportMeshPartCommand.h>
#include <model/commands/SceneCommands.h>
#include <model/commands/SectorCommands.h>
#include <model/commands/StringingCommands.h>
#include <physics/TensegrityTemplate.h>

#include <QCoreApplication>
#include <QDir>
#include <QTextStream>
#include <cmath>
#include <numbers>

using namespace model;

namespace {

using testbuild::addHoop;
using testbuild::at;
using testbuild::kDeg;
using testbuild::pushValid;
using testbuild::ring;

constexpr double kAluminium = 2.7; // g/cm³: every example hoop is an aluminium ring

/// The side angle (degrees, multiple of 15) whose surface normal at the seam points most along
/// `worldDirection` — e.g. holes on the underside of a ring.
double sideFacing(const Document& d, HoopId hoop, const Vec3& worldDirection) {
    const Eigen::Matrix3d rotation = d.hoopTransform(hoop).linear();
    double best = 0.0, bestDot = -2.0;
    for (int deg = 0; deg < 360; deg += 15) {
        const double dot =
            (rotation * d.solid(hoop).evaluate(0.0, deg * kDeg).normal).dot(worldDirection);
        if (dot > bestDot + 1e-9) {
            bestDot = dot;
            best = deg;
        }
    }
    return best;
}

/// A sector whose holes face `sideDeg` (profile angle).
SectorId addSector(Document& d, HoopId hoop, int holes, double sideDeg, double start = 0.0,
                   double end = 0.0, const QString& name = {}) {
    return testbuild::addSector(d, testbuild::sector(hoop, holes, start, end, name, sideDeg));
}

/// A stringing of the examples' thread (0.6 mm, EA 1500 N, breaking at 120 N) in `colour`.
StringingId string(Document& d, SectorId from, SectorId to, const PatternSpec& pattern,
                   const QColor& colour, const QString& name = {}, double diameterMm = 0.6) {
    Stringing s = testbuild::stringing(from, to, pattern, name);
    s.colour = colour;
    s.material = {diameterMm, 1500.0, 120.0};
    return testbuild::addStringing(d, s);
}

/// To 0.001 mm: keeps the files readable.
Vec3 rounded(const Vec3& p) {
    return Vec3(std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000,
                std::round(p.z() * 1000) / 1000);
}

/// Hooks straight above points of a hoop's centreline at the given normalised arc lengths.
void hang(Document& d, HoopId hoop, std::initializer_list<double> at, double lengthMm) {
    const sweep::HoopSolid& solid = d.solid(hoop);
    int n = 0;
    for (double t : at) {
        Hook h;
        h.name = QStringLiteral("Hook %1").arg(++n);
        h.hoop = hoop;
        h.localPoint = rounded(solid.frameAt(t * solid.length()).origin);
        h.position = rounded(d.hoopTransform(hoop) * h.localPoint + Vec3(0, 0, lengthMm));
        h.lengthMm = lengthMm;
        pushValid<AddHookCommand>(d, h);
    }
}

void hyperboloid(Document& d) {
    const HoopId top =
        addHoop(d, ring("Top ring", 400, 8, at({0, 0, 700}), QColor("#b5893c"), kAluminium));
    const HoopId bottom =
        addHoop(d, ring("Bottom ring", 400, 8, at({0, 0, 300}), QColor("#b5893c"), kAluminium));
    const SectorId upper =
        addSector(d, top, 48, sideFacing(d, top, -Vec3::UnitZ()), 0, 0, "Underside");
    const SectorId lower =
        addSector(d, bottom, 48, sideFacing(d, bottom, Vec3::UnitZ()), 0, 0, "Top side");
    // Both rulings of the hyperboloid (shifted +12 and -12 at once): the twists cancel, so the
    // bottom ring hangs as drawn (a single ruling would untwist it).
    string(d, upper, lower, {"self_reversible", {{"k", 12}}}, QColor("#d7263d"), "Hyperboloid");
    hang(d, top, {0.0, 1.0 / 3.0, 2.0 / 3.0}, 300);
}

void gaboS(Document& d) {
    // Two upright rings facing each other; their halves strung top-to-bottom / bottom-to-top.
    const Eigen::Quaterniond upright(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitX()));
    const HoopId left = addHoop(
        d, ring("Left ring", 360, 6, at({0, -120, 400}, upright), QColor("#2e4057"), kAluminium));
    const HoopId right = addHoop(
        d, ring("Right ring", 360, 6, at({0, 120, 400}, upright), QColor("#2e4057"), kAluminium));
    const SectorId a =
        addSector(d, left, 30, sideFacing(d, left, Vec3::UnitY()), 0.0, 0.5, "Upper half");
    const SectorId b =
        addSector(d, right, 30, sideFacing(d, right, -Vec3::UnitY()), 0.5, 1.0, "Lower half");
    const SectorId c =
        addSector(d, left, 30, sideFacing(d, left, Vec3::UnitY()), 0.5, 1.0, "Lower half");
    const SectorId e =
        addSector(d, right, 30, sideFacing(d, right, -Vec3::UnitY()), 0.0, 0.5, "Upper half");
    string(d, a, b, {"s", {}}, QColor("#f4d35e"), "S, first pass");
    string(d, c, e, {"s", {}}, QColor("#ee964b"), "S, second pass");
    hang(d, left, {0.25}, 250);
    hang(d, right, {0.25}, 250);
}

void reversiblePair(Document& d) {
    const HoopId top =
        addHoop(d, ring("Upper ring", 300, 6, at({0, 0, 650}), QColor("#5c6b73"), kAluminium));
    const HoopId bottom =
        addHoop(d, ring("Lower ring", 450, 8, at({0, 0, 250}), QColor("#5c6b73"), kAluminium));
    const double down = sideFacing(d, top, -Vec3::UnitZ()),
                 up = sideFacing(d, bottom, Vec3::UnitZ());
    const SectorId a1 = addSector(d, top, 36, down - 30, 0, 0, "Inner holes");
    const SectorId a2 = addSector(d, top, 36, down + 30, 0, 0, "Outer holes");
    const SectorId b1 = addSector(d, bottom, 36, up + 30, 0, 0, "Inner holes");
    const SectorId b2 = addSector(d, bottom, 36, up - 30, 0, 0, "Outer holes");
    string(d, a1, b1, {"shifted", {{"k", 8}}}, QColor("#e63946"), "Shifted +8");
    string(d, a2, b2, {"shifted_mirror", {{"k", 8}}}, QColor("#457b9d"), "Mirror, shifted -8");
    hang(d, top, {0.0, 1.0 / 3.0, 2.0 / 3.0}, 250);
}

void freehand(Document& d) {
    Hoop h;
    h.name = "Freehand loop";
    h.fromFreehand = true;
    h.shape.curve.kind = sweep::CurveSpec::Kind::Freehand;
    h.shape.curve.closed = true;
    h.shape.curve.smoothingIterations = 3;
    for (int i = 0; i < 40; ++i) { // a wobbly hand-drawn bean, rounded to 0.1 mm like a stroke
        const double t = i * 2 * std::numbers::pi / 40;
        const double r = 180 + 40 * std::sin(2 * t) + 12 * std::sin(5 * t + 1);
        h.shape.curve.points.push_back({std::round(r * std::cos(t) * 10) / 10,
                                        std::round(r * 0.8 * std::sin(t) * 10) / 10,
                                        std::round(15 * std::sin(3 * t) * 10) / 10});
    }
    h.shape.profile.width = h.shape.profile.height = 7;
    h.shape.sweep.chordTolerance = 0.2;
    h.pose = at({0, 0, 650});
    h.colour = QColor("#6a994e");
    h.densityGPerCm3 = 0.7; // a wooden rod
    const HoopId loop = pushValid<AddHoopCommand>(d, h)->hoopId();
    const HoopId base =
        addHoop(d, ring("Base ring", 260, 6, at({0, 0, 250}), QColor("#386641"), kAluminium));
    const SectorId a =
        addSector(d, loop, 40, sideFacing(d, loop, -Vec3::UnitZ()), 0, 0, "Stroke holes");
    const SectorId b =
        addSector(d, base, 40, sideFacing(d, base, Vec3::UnitZ()), 0, 0, "Ring holes");
    string(d, a, b, {"self_reversible", {{"k", 5}}}, QColor("#f2e8cf"), "Lattice");
    // Three hooks around the loop: two would leave its uneven bean shape tipping (1.7 % residual).
    hang(d, loop, {0.0, 1.0 / 3.0, 2.0 / 3.0}, 300);
}

/// Tensegrity prisms from the template (physics/TensegrityTemplate.h): form-found, so that they are
/// self-stressed for their real hole positions (12 mm struts, 10 N pretension).
void prism(Document& d, int struts, bool standing) {
    physics::PrismOptions o;
    o.struts = struts;
    o.standing = standing;
    const physics::PrismResult prism = physics::makeTensegrityPrism(o);
    if (!prism.ok)
        qFatal("%s", qPrintable(prism.message));
    d.reset(prism.data);
}
void tensegrity(Document& d) {
    prism(d, 3, true);
}
void tensegrityPrism4(Document& d) {
    prism(d, 4, true);
}
void tensegrityHanging(Document& d) {
    prism(d, 3, false);
}

/// A tower of 50 rings, ring i turned i · spinDeg about the vertical, each pair of neighbours
/// strung through `holes` holes a side with the pattern that `pattern(i)` gives for the i-th pair.
void tower(Document& d, int holes, double spinDeg, PatternSpec (*pattern)(int), int hooks = 3) {
    const int rings = 50;
    std::vector<HoopId> ids;
    for (int i = 0; i < rings; ++i) {
        const double diameter = std::round(350 + 150 * std::sin(i * 0.25));
        const QColor colour = QColor::fromHsv((i * 7) % 360, 120, 200);
        const Eigen::Quaterniond spin(Eigen::AngleAxisd(i * spinDeg * kDeg, Vec3::UnitZ()));
        ids.push_back(addHoop(d, ring(QStringLiteral("Ring %1").arg(i + 1), diameter, 4 + (i % 5),
                                      at({0, 0, 2100.0 - 40 * i}, spin), colour, kAluminium)));
    }
    const double down = sideFacing(d, ids[0], -Vec3::UnitZ()),
                 up = sideFacing(d, ids[0], Vec3::UnitZ());
    std::vector<SectorId> lower(rings), upper(rings);
    for (int i = 0; i < rings; ++i) {
        if (i > 0)
            upper[i] = addSector(d, ids[i], holes, up, 0, 0, "Top side");
        if (i + 1 < rings)
            lower[i] = addSector(d, ids[i], holes, down, 0, 0, "Underside");
    }
    for (int i = 0; i + 1 < rings; ++i)
        string(d, lower[i], upper[i + 1], pattern(i), QColor::fromHsv((200 + i * 3) % 360, 60, 250),
               QStringLiteral("Rings %1-%2").arg(i + 1).arg(i + 2));
    if (hooks == 6)
        hang(d, ids[0], {0.0, 1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0, 4.0 / 6.0, 5.0 / 6.0}, 300);
    else
        hang(d, ids[0], {0.0, 1.0 / 3.0, 2.0 / 3.0}, 300);
}

/// The big example that really hangs: every pair of rings strung with both rulings at once
/// (self_reversible k: shifted k and its mirror), so the twists cancel on every ring — the rings
/// are not turned against each other, which would make one ruling lean more than the other; 52
/// holes a side, 104 strings a pair, 5,096 in all; six hooks, so that the whole tower of 4.4 kg
/// sags less than 5 mm.
void large(Document& d) {
    tower(
        d, 52, 0.0,
        [](int i) {
            return PatternSpec{"self_reversible", {{"k", 1 + i % 3}}, PatternKind::BuiltIn, {}, {}};
        },
        6);
}

/// The example of the twist cause (large.sculpt until issue 14): every pair strung `shifted` the
/// same way (103 strings a pair, 5,047 in all), so the tower untwists and cannot hang as drawn.
void unstableTwistingTower(Document& d) {
    tower(d, 103, 7.2, [](int i) {
        return PatternSpec{"shifted", {{"k", 3 + i % 4}}, PatternKind::BuiltIn, {}, {}};
    });
}

/// The hyperboloid beside an imported mesh part: a ring weight (Ø 80 mm, Ø 24 mm section, the
/// mesh of a coarse sweep standing in for an imported file), upright, hung from its own hook at
/// its top (mesh parts carry no holes).
void meshPart(Document& d) {
    hyperboloid(d);
    sweep::CurveSpec curve;
    curve.width = curve.height = 80.0;
    sweep::ProfileSpec profile;
    profile.width = profile.height = 24.0;
    profile.segments = 12;
    sweep::SweepOptions options;
    options.chordTolerance = 0.5;
    sweep::TriangleMesh mesh = sweep::HoopSolid::build(curve, profile, options).mesh();
    mesh.normals.clear(); // as stored in the file
    mesh.uv.clear();
    MeshPartOptions part;
    part.name = QStringLiteral("Ring weight");
    part.source = QStringLiteral("ring_weight.stl");
    part.colour = QColor("#5b6770");
    part.densityGPerCm3 = 2.7;
    part.position = Vec3(450, 0, 300);
    const HoopId weight = pushValid<ImportMeshPartCommand>(d, mesh, part)->hoopId();
    Pose upright = d.hoop(weight)->pose;
    upright.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitX()));
    pushValid<MoveHoopCommand>(d, weight, upright, 0);
    Hook h;
    h.name = QStringLiteral("Weight hook");
    h.hoop = weight;
    h.localPoint = Vec3(0, 52, 0); // the top of the ring once upright
    h.position = rounded(d.hoopTransform(weight) * h.localPoint + Vec3(0, 0, 200));
    h.lengthMm = 200;
    pushValid<AddHookCommand>(d, h);
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QTextStream err(stderr);
    if (argc != 2) {
        err << "usage: make_examples SOURCE_DIR\n";
        return 2;
    }
    const QDir dir(QString::fromLocal8Bit(argv[1]) + "/resources/examples");
    const std::pair<const char*, void (*)(Document&)> examples[] = {
        {"hyperboloid", hyperboloid},
        {"gabo_s", gaboS},
        {"reversible_pair", reversiblePair},
        {"freehand", freehand},
        {"tensegrity_demo", tensegrity},
        {"large", large},
        {"tensegrity_prism4", tensegrityPrism4},
        {"tensegrity_hanging", tensegrityHanging},
        {"mesh_part", meshPart},
        {"unstable_twisting_tower", unstableTwistingTower},
    };
    for (const auto& [name, build] : examples) {
        Document d;
        build(d);
        QString error;
        const QString path = dir.filePath(QString::fromLatin1(name) + ".sculpt");
        if (!d.save(path, &error)) {
            err << error << "\n";
            return 1;
        }
        err << path << ": " << d.hoops().size() << " hoops, " << d.stringCount() << " strings\n";
    }
    return 0;
}
