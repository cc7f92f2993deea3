// Issue #18, STEP: exportDocument's STEP files read back with OpenCASCADE's own readers (not the
// writer's code path): one valid, closed solid per hoop whose volume is within 0.5 % of sweep/'s
// mass properties, hoop names and colours (XCAF), drilled holes counted, strings as wires, a helix
// hoop agreeing in shape with its OBJ export, the unit mm. STEP/IGES import of shapes made here
// with OCCT (a box, a torus, a file in metres) as closed meshes of the right volume. Progress and
// cancel (no file left), `stringsculpt-cli export --format step [--holes]` and `import` of STEP
// (whose mesh part exports back to STEP as a faceted solid).
#include "Builders.h"
#include "CliProcess.h"
#include "InterchangeTestSupport.h"
#include "SweepTestUtil.h" // pointTriangleDistance, shared with the sweep tests

#include <interchange/Export.h>
#include <interchange/MeshReader.h>
#include <model/commands/HoopCommands.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GProp_GProps.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace testsupport;
using model::Vec3;

namespace {

TopoDS_Shape readStep(const QString& path) {
    STEPControl_Reader reader;
    if (reader.ReadFile(QFile::encodeName(path).constData()) != IFSelect_RetDone)
        return {};
    reader.TransferRoots();
    return reader.OneShape();
}

std::vector<TopoDS_Shape> solidsOf(const TopoDS_Shape& shape) {
    std::vector<TopoDS_Shape> solids;
    for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
        solids.push_back(ex.Current());
    return solids;
}

double volumeOf(const TopoDS_Shape& shape) {
    GProp_GProps props;
    BRepGProp::VolumeProperties(shape, props);
    return props.Mass();
}

/// No free edges: the shell bounds a closed volume.
bool closedSolid(const TopoDS_Shape& solid) {
    ShapeAnalysis_FreeBounds bounds(solid, 1e-4);
    int free = 0;
    for (const TopoDS_Compound& c : {bounds.GetClosedWires(), bounds.GetOpenWires()})
        for (TopExp_Explorer ex(c, TopAbs_EDGE); ex.More(); ex.Next())
            ++free;
    return free == 0;
}

int cylindricalFaces(const TopoDS_Shape& shape) {
    int n = 0;
    for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next())
        if (BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() == GeomAbs_Cylinder)
            ++n;
    return n;
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind, TopAbs_ShapeEnum avoid = TopAbs_SHAPE) {
    int n = 0;
    for (TopExp_Explorer ex(shape, kind, avoid); ex.More(); ex.Next())
        ++n;
    return n;
}

double hoopVolume(const model::Document& d, model::HoopId id) {
    return d.solid(id).massProperties(1.0).volume;
}

/// A helix of `turns` turns, radius 60 mm, pitch 40 mm, as an open Catmull-Rom hoop with a round
/// 8 mm profile and round caps.
model::Hoop helix() {
    model::Hoop h;
    h.name = QStringLiteral("Helix");
    h.shape.curve.kind = sweep::CurveSpec::Kind::CatmullRom;
    h.shape.curve.closed = false;
    const int n = 25;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * std::numbers::pi * 2.0 * i / (n - 1);
        h.shape.curve.points.push_back(
            Vec3(60 * std::cos(t), 60 * std::sin(t), 40 * t / (2 * std::numbers::pi)));
    }
    h.shape.profile.width = h.shape.profile.height = 8.0;
    h.shape.profile.segments = 24;
    h.shape.sweep.chordTolerance = 0.05;
    h.colour = QColor("#2288aa");
    h.pose = testbuild::at({10, 20, 30},
                           Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())));
    return h;
}

} // namespace

class TestStep : public QObject {
    Q_OBJECT
private slots:
    void oneValidClosedSolidPerHoop();
    void namesColoursAndUnit();
    void holesDrilled();
    void stringsAsWiresAndTubes();
    void helixAgreesWithObj();
    void importStepAndIges();
    void badCadFilesRefused();
    void fuzzFindingsRefusedWithoutACrash();
    void progressAndCancel();
    void optionsChecked();
    void cliExportStep();
    void cliImportStep();
};

void TestStep::oneValidClosedSolidPerHoop() {
    model::Document d;
    std::vector<model::HoopId> ids;
    // A round ring, moved and turned.
    ids.push_back(testbuild::addHoop(
        d, testbuild::ring(QStringLiteral("Round"), 300, 10,
                           testbuild::at({100, -50, 400}, Eigen::Quaterniond(Eigen::AngleAxisd(
                                                              0.7, Vec3::UnitX()))))));
    // A rectangle profile, twisted and tapering, along an ellipse.
    model::Hoop twisted = testbuild::circle(250, {0, 0, 100});
    twisted.name = QStringLiteral("Twisted");
    twisted.shape.curve.kind = sweep::CurveSpec::Kind::Ellipse;
    twisted.shape.curve.height = 180;
    twisted.shape.profile.kind = sweep::ProfileSpec::Kind::Rectangle;
    twisted.shape.profile.width = 12;
    twisted.shape.profile.height = 5;
    twisted.shape.profile.twistEndDeg = 360; // a closed hoop's twist closes on itself
    ids.push_back(testbuild::addHoop(d, twisted));
    // An elliptic profile on a square with sharp corners (mitered rings).
    model::Hoop square = testbuild::circle(200, {0, 400, 0});
    square.name = QStringLiteral("Square");
    square.shape.curve.kind = sweep::CurveSpec::Kind::Rectangle;
    square.shape.curve.height = 150;
    square.shape.profile.kind = sweep::ProfileSpec::Kind::Ellipse;
    square.shape.profile.width = 10;
    square.shape.profile.height = 6;
    ids.push_back(testbuild::addHoop(d, square));
    // The helix: open, round caps.
    ids.push_back(testbuild::addHoop(d, helix()));
    // An open arc with flat caps and a triangle profile.
    model::Hoop open;
    open.name = QStringLiteral("Open");
    open.shape.curve.kind = sweep::CurveSpec::Kind::Polyline;
    open.shape.curve.closed = false;
    open.shape.curve.cornerRadius = 30;
    open.shape.curve.points = {Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 100, 50)};
    open.shape.profile.kind = sweep::ProfileSpec::Kind::Triangle;
    open.shape.profile.width = 9;
    open.shape.profile.height = 7;
    open.shape.sweep.caps = sweep::CapStyle::Flat;
    open.pose.position = Vec3(-300, 0, 0);
    ids.push_back(testbuild::addHoop(d, open));
    for (model::HoopId id : ids)
        QVERIFY2(d.solidError(id).isEmpty(), qPrintable(d.solidError(id)));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("hoops.step"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(d, options, path, &error), qPrintable(error));

    const std::vector<TopoDS_Shape> solids = solidsOf(readStep(path));
    QCOMPARE(int(solids.size()), int(ids.size()));
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const QString name = d.hoop(ids[i])->name;
        QVERIFY2(BRepCheck_Analyzer(solids[i]).IsValid(), qPrintable(name));
        QVERIFY2(closedSolid(solids[i]), qPrintable(name));
        const double expected = hoopVolume(d, ids[i]);
        const double got = volumeOf(solids[i]);
        qInfo("%s: STEP volume %.2f mm^3, sweep %.2f mm^3 (%+.3f %%)", qPrintable(name), got,
              expected, 100.0 * (got - expected) / expected);
        if (name == QLatin1String("Twisted")) {
            // The mesh's flat triangle pairs across each twisted face enclose up to 0.6 % more
            // than the swept solid; the STEP solid's ruled faces are the twisted faces: its
            // volume is the exact one, area x length (Pappus), 60 mm^2 x the ellipse's length.
            const double length = d.solid(ids[i]).length();
            QVERIFY2(std::abs(got - 60.0 * length) <= 2e-4 * 60.0 * length, qPrintable(name));
            QVERIFY2(std::abs(got - expected) <= 0.01 * expected, qPrintable(name));
        } else {
            QVERIFY2(std::abs(got - expected) <= 0.005 * expected, qPrintable(name));
        }
        // The pose is applied: the solid's centre is the hoop's world centre of mass.
        GProp_GProps props;
        BRepGProp::VolumeProperties(solids[i], props);
        const gp_Pnt c = props.CentreOfMass();
        const Vec3 world =
            d.hoopTransform(ids[i]) * d.solid(ids[i]).massProperties(1.0).centerOfMass;
        QVERIFY2((Vec3(c.X(), c.Y(), c.Z()) - world).norm() < 0.5, qPrintable(name));
    }
}

void TestStep::namesColoursAndUnit() {
    model::Document d;
    testbuild::addHoop(d, testbuild::ring(QStringLiteral("Big ring"), 300, 8,
                                          testbuild::at({0, 0, 300}), QColor("#cc3333")));
    testbuild::addHoop(d, testbuild::ring(QStringLiteral("Small ring"), 150, 6,
                                          testbuild::at({0, 0, 100}), QColor("#3366cc")));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("named.stp")); // .stp is STEP too
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(d, options, path, &error), qPrintable(error));
    const QByteArray text = readFile(path);
    QVERIFY(text.startsWith("ISO-10303-21;"));
    QVERIFY(text.contains("AUTOMOTIVE_DESIGN")); // AP214
    QVERIFY(text.contains("SI_UNIT(.MILLI.,.METRE.)"));

    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    STEPCAFControl_Reader reader;
    reader.SetNameMode(Standard_True);
    reader.SetColorMode(Standard_True);
    QCOMPARE(int(reader.ReadFile(QFile::encodeName(path).constData())), int(IFSelect_RetDone));
    QVERIFY(reader.Transfer(doc));
    Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
    TDF_LabelSequence labels;
    shapes->GetFreeShapes(labels);
    QCOMPARE(labels.Length(), 2);
    QStringList names;
    for (int i = 1; i <= labels.Length(); ++i) {
        Handle(TDataStd_Name) name;
        QVERIFY(labels.Value(i).FindAttribute(TDataStd_Name::GetID(), name));
        names << QString::fromUtf16(reinterpret_cast<const char16_t*>(name->Get().ToExtString()));
        Quantity_Color colour;
        const TopoDS_Shape shape = shapes->GetShape(labels.Value(i));
        QVERIFY(colours->GetColor(labels.Value(i), XCAFDoc_ColorSurf, colour) ||
                colours->GetColor(shape, XCAFDoc_ColorSurf, colour));
        Standard_Real r = 0, g = 0, b = 0;
        colour.Values(r, g, b, Quantity_TOC_sRGB);
        const QColor expected =
            names.last() == QLatin1String("Big ring") ? QColor("#cc3333") : QColor("#3366cc");
        QVERIFY2(std::abs(r - expected.redF()) < 0.01 && std::abs(g - expected.greenF()) < 0.01 &&
                     std::abs(b - expected.blueF()) < 0.01,
                 qPrintable(names.last()));
    }
    names.sort();
    QCOMPARE(names, QStringList({"Big ring", "Small ring"}));
    XCAFApp_Application::GetApplication()->Close(doc);
}

void TestStep::holesDrilled() {
    model::Document d;
    const model::HoopId hoop = testbuild::addHoop(
        d, testbuild::ring(QStringLiteral("Drilled"), 300, 10, testbuild::at({0, 0, 200})));
    const model::HoopId other = testbuild::addHoop(
        d, testbuild::ring(QStringLiteral("Other"), 200, 10, testbuild::at({0, 0, 0})));
    const model::SectorId a = testbuild::addSector(d, hoop, 12);
    testbuild::addSector(d, testbuild::sector(hoop, 5, 0.1, 0.4, {}, 90.0));
    const model::SectorId b = testbuild::addSector(d, other, 12);
    testbuild::addStringing(d, a, b);
    const int holes = 12 + 5 + 12;

    QTemporaryDir dir;
    QString error;
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    const QString plain = dir.filePath(QStringLiteral("plain.step"));
    QVERIFY2(interchange::exportDocument(d, options, plain, &error), qPrintable(error));
    options.holes = true;
    const QString drilled = dir.filePath(QStringLiteral("drilled.step"));
    QVERIFY2(interchange::exportDocument(d, options, drilled, &error), qPrintable(error));

    const std::vector<TopoDS_Shape> before = solidsOf(readStep(plain));
    const std::vector<TopoDS_Shape> after = solidsOf(readStep(drilled));
    QCOMPARE(int(before.size()), 2);
    QCOMPARE(int(after.size()), 2);
    QCOMPARE(cylindricalFaces(before[0]) + cylindricalFaces(before[1]), 0);
    // Each hole is one cylindrical face through the profile.
    QCOMPARE(cylindricalFaces(after[0]), 12 + 5);
    QCOMPARE(cylindricalFaces(after[1]), 12);
    QVERIFY(BRepCheck_Analyzer(after[0]).IsValid());
    QVERIFY(closedSolid(after[0]));
    // Volume lost: about n pi r^2 times the profile's diameter (holes through the whole profile).
    const double diameter = interchange::sectorHoleDiameterMm(d, a); // 0.5 mm string + 0.5
    QCOMPARE(diameter, 1.0);
    const double lost =
        volumeOf(before[0]) + volumeOf(before[1]) - volumeOf(after[0]) - volumeOf(after[1]);
    const double expected = holes * std::numbers::pi * 0.25 * diameter * diameter * 10.0;
    qInfo("volume drilled out %.2f mm^3, expected about %.2f", lost, expected);
    QVERIFY(std::abs(lost - expected) < 0.05 * expected);

    // A given drill diameter.
    options.holeDiameterMm = 3.0;
    QVERIFY2(interchange::exportDocument(d, options, drilled, &error), qPrintable(error));
    const std::vector<TopoDS_Shape> wide = solidsOf(readStep(drilled));
    const double lostWide =
        volumeOf(before[0]) + volumeOf(before[1]) - volumeOf(wide[0]) - volumeOf(wide[1]);
    QVERIFY(std::abs(lostWide - 9.0 * expected) < 0.08 * 9.0 * expected);
}

void TestStep::stringsAsWiresAndTubes() {
    model::Document d;
    const testbuild::Sample s = testbuild::stackedRings(d);
    QTemporaryDir dir;
    QString error;
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    const QString lines = dir.filePath(QStringLiteral("lines.step"));
    QVERIFY2(interchange::exportDocument(d, options, lines, &error), qPrintable(error));
    const TopoDS_Shape shape = readStep(lines);
    QCOMPARE(int(solidsOf(shape).size()), 3);
    // Free edges (not on any face): one per string, plus the two hook ropes.
    const int strings = d.stringCount();
    QVERIFY(strings > 0);
    QCOMPARE(count(shape, TopAbs_EDGE, TopAbs_FACE), strings + 2);

    options.strings = interchange::StringsAs::Tubes;
    const QString tubes = dir.filePath(QStringLiteral("tubes.step"));
    QVERIFY2(interchange::exportDocument(d, options, tubes, &error), qPrintable(error));
    QCOMPARE(int(solidsOf(readStep(tubes)).size()), 3 + strings + 2);
}

void TestStep::helixAgreesWithObj() {
    model::Document d;
    const model::HoopId id = testbuild::addHoop(d, helix());
    QVERIFY(d.solidError(id).isEmpty());
    QTemporaryDir dir;
    QString error;
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    const QString step = dir.filePath(QStringLiteral("helix.step"));
    QVERIFY2(interchange::exportDocument(d, options, step, &error), qPrintable(error));
    options.up = interchange::UpAxis::Z;
    const QString obj = dir.filePath(QStringLiteral("helix.obj"));
    QVERIFY2(interchange::exportDocument(d, options, obj, &error), qPrintable(error));

    interchange::ReadMeshOptions readOptions;
    readOptions.up = interchange::UpAxis::Z;
    const auto mesh = interchange::readMesh(obj, readOptions, &error);
    QVERIFY2(mesh, qPrintable(error));
    const sweep::TriangleMesh& m = mesh->mesh;
    std::vector<Vec3> p(m.vertexCount());
    for (std::size_t v = 0; v < p.size(); ++v)
        p[v] = Vec3(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    struct Tri {
        Vec3 a, b, c, centre;
        double radius;
    };
    std::vector<Tri> tris;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        Tri tri{p[m.indices[3 * t]], p[m.indices[3 * t + 1]], p[m.indices[3 * t + 2]], {}, 0};
        tri.centre = (tri.a + tri.b + tri.c) / 3.0;
        tri.radius = std::max({(tri.a - tri.centre).norm(), (tri.b - tri.centre).norm(),
                               (tri.c - tri.centre).norm()});
        tris.push_back(tri);
    }
    auto distance = [&](const Vec3& q) {
        double best = std::numeric_limits<double>::infinity();
        for (const Tri& t : tris)
            if ((q - t.centre).norm() - t.radius < best)
                best = std::min(best, sweeptest::pointTriangleDistance(q, t.a, t.b, t.c));
        return best;
    };

    const std::vector<TopoDS_Shape> solids = solidsOf(readStep(step));
    QCOMPARE(int(solids.size()), 1);
    double worst = 0.0;
    int samples = 0;
    for (TopExp_Explorer ex(solids[0], TopAbs_FACE); ex.More(); ex.Next()) {
        const BRepAdaptor_Surface surface(TopoDS::Face(ex.Current()));
        const double u0 = surface.FirstUParameter(), u1 = surface.LastUParameter();
        const double v0 = surface.FirstVParameter(), v1 = surface.LastVParameter();
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 3; ++j) {
                const gp_Pnt q =
                    surface.Value(u0 + (u1 - u0) * (i + 0.5) / 4, v0 + (v1 - v0) * (j + 0.5) / 3);
                worst = std::max(worst, distance(Vec3(q.X(), q.Y(), q.Z())));
                ++samples;
            }
    }
    // The mesh's profile is a 24-gon of the circle's area: its vertices lie 0.0057 r outside the
    // circle and its edge midpoints 0.0029 r inside; plus the sweep's chord tolerance.
    const double bound = 0.05 + 0.0057 * 4.0 + 0.01;
    qInfo("%d STEP surface samples: farthest %.4f mm from the OBJ mesh (bound %.4f)", samples,
          worst, bound);
    QVERIFY(samples > 100);
    QVERIFY(worst < bound);
}

void TestStep::importStepAndIges() {
    QTemporaryDir dir;
    // A 10 x 20 x 30 mm box in a STEP file in metres: OCCT 7.6's writer only labels the unit
    // (write.step.unit), so the box is written in mm with metre numbers and the label changed.
    const QString box = dir.filePath(QStringLiteral("box.step"));
    {
        STEPControl_Writer writer;
        writer.Transfer(BRepPrimAPI_MakeBox(gp_Pnt(0.005, 0.005, 0.005), 0.01, 0.02, 0.03).Shape(),
                        STEPControl_AsIs);
        QCOMPARE(int(writer.Write(QFile::encodeName(box).constData())), int(IFSelect_RetDone));
        QByteArray text = readFile(box);
        QVERIFY(text.contains("SI_UNIT(.MILLI.,.METRE.)"));
        QVERIFY(writeFile(box, text.replace("SI_UNIT(.MILLI.,.METRE.)", "SI_UNIT($,.METRE.)")));
    }
    QString error;
    auto result = interchange::readMesh(box, {}, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(result->closed);
    QVERIFY(result->consistentlyOriented);
    qInfo("STEP box in metres: volume %.3f mm^3, %zu triangles", result->volumeMm3,
          result->triangleCount);
    QVERIFY(std::abs(result->volumeMm3 - 6000.0) < 1e-3 * 6000.0);
    QVERIFY(result->format.contains(QLatin1String("STEP")));
    float maxZ = 0;
    for (std::size_t v = 0; v < result->mesh.vertexCount(); ++v)
        maxZ = std::max(maxZ, result->mesh.positions[3 * v + 2]);
    QVERIFY(std::abs(maxZ - 35.0f) < 1e-3f); // mm, z-up as written

    // A torus R 30, r 8 as IGES (in mm).
    const QString torus = dir.filePath(QStringLiteral("torus.igs"));
    {
        IGESControl_Controller::Init();
        IGESControl_Writer writer("MM", 0);
        writer.AddShape(BRepPrimAPI_MakeTorus(30, 8).Shape());
        writer.ComputeModel();
        QVERIFY(writer.Write(QFile::encodeName(torus).constData()));
    }
    result = interchange::readMesh(torus, {}, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(result->closed);
    const double exact = 2.0 * std::numbers::pi * std::numbers::pi * 30.0 * 8.0 * 8.0;
    qInfo("IGES torus: %zu triangles, volume %.1f mm^3 (exact %.1f)", result->triangleCount,
          result->volumeMm3, exact);
    QVERIFY(std::abs(result->volumeMm3 - exact) < 0.005 * exact);

    // A coarser chord tolerance gives fewer triangles and a volume still near.
    interchange::ReadMeshOptions coarse;
    coarse.chordToleranceMm = 0.5;
    const auto rough = interchange::readMesh(torus, coarse, &error);
    QVERIFY2(rough, qPrintable(error));
    QVERIFY(rough->triangleCount < result->triangleCount);
    QVERIFY(std::abs(rough->volumeMm3 - exact) < 0.05 * exact);

    // A STEP export of a sculpture imports back as one closed mesh of its volume.
    model::Document d;
    const model::HoopId id = testbuild::addHoop(
        d, testbuild::ring(QStringLiteral("R"), 200, 10, testbuild::at({0, 0, 0})));
    const QString ring = dir.filePath(QStringLiteral("ring.step"));
    QVERIFY2(interchange::exportDocument(d, {}, ring, &error), qPrintable(error));
    result = interchange::readMesh(ring, {}, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(result->closed);
    QVERIFY(std::abs(result->volumeMm3 - hoopVolume(d, id)) < 0.005 * hoopVolume(d, id));
}

void TestStep::badCadFilesRefused() {
    QTemporaryDir dir;
    QString error;
    const QString junk = dir.filePath(QStringLiteral("junk.step"));
    QVERIFY(writeFile(junk, "ISO-10303-21;\nHEADER;\nthis is not STEP\n"));
    QVERIFY(!interchange::readMesh(junk, {}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
    QVERIFY(error.contains(junk));
    const QString empty = dir.filePath(QStringLiteral("empty.igs"));
    QVERIFY(writeFile(empty, "garbage\n"));
    QVERIFY(!interchange::readMesh(empty, {}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
    // An open face (no solid) is refused unless allowOpen.
    const QString face = dir.filePath(QStringLiteral("face.step"));
    {
        STEPControl_Writer writer;
        TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
        TopExp_Explorer ex(box, TopAbs_FACE);
        writer.Transfer(ex.Current(), STEPControl_AsIs);
        QCOMPARE(int(writer.Write(QFile::encodeName(face).constData())), int(IFSelect_RetDone));
    }
    QVERIFY(!interchange::readMesh(face, {}, &error));
    QVERIFY2(error.contains(QLatin1String("not closed")), qPrintable(error));
    interchange::ReadMeshOptions open;
    open.allowOpen = true;
    QVERIFY2(interchange::readMesh(face, open, &error), qPrintable(error));
    // From memory: refused with a sentence, never a crash.
    const QByteArray bytes = readFile(face);
    QVERIFY(!interchange::readMeshFromMemory(bytes.constData(), std::size_t(bytes.size()), "step",
                                             {}, &error));
    QVERIFY(error.contains(QLatin1String("from a file")));
}

// The two files fuzz_step found that made OpenCASCADE dereference a null handle (a crash of the
// editor until the reader turned the fault into an error): refused with a sentence, and the
// reader still works afterwards.
void TestStep::fuzzFindingsRefusedWithoutACrash() {
    const QString findings = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                             QStringLiteral("/tests/fuzz/findings/fuzz_step/");
    QTemporaryDir dir;
    const struct {
        const char* seed;
        const char* extension;
    } cases[] = {{"finding_step_null_direction.seed", "step"},
                 {"finding_iges_null_face.seed", "iges"}};
    for (const auto& c : cases) {
        const QByteArray seed = readFile(findings + QLatin1String(c.seed));
        QVERIFY2(seed.size() > 1, c.seed);
        // The fuzz input's first byte picks the extension; the rest is the file.
        const QString path = dir.filePath(QStringLiteral("finding.") + QLatin1String(c.extension));
        QVERIFY(writeFile(path, seed.mid(1)));
        for (const bool allowOpen : {false, true}) {
            interchange::ReadMeshOptions options;
            options.allowOpen = allowOpen;
            options.maxTriangles = 20'000;
            options.chordToleranceMm = 0.2;
            QString error;
            const auto mesh = interchange::readMesh(path, options, &error);
            if (!mesh) {
                QVERIFY2(!error.isEmpty(), c.seed);
                QVERIFY2(isOneLine(error), qPrintable(error));
            }
        }
    }
    // A good file still reads after the faults.
    QTemporaryDir good;
    const QString box = good.filePath(QStringLiteral("box.step"));
    {
        STEPControl_Writer writer;
        writer.Transfer(BRepPrimAPI_MakeBox(10, 10, 10).Shape(), STEPControl_AsIs);
        QCOMPARE(int(writer.Write(QFile::encodeName(box).constData())), int(IFSelect_RetDone));
    }
    QString error;
    QVERIFY2(interchange::readMesh(box, {}, &error), qPrintable(error));
}

void TestStep::progressAndCancel() {
    model::Document d;
    testbuild::ringsInARow(d, 3);
    QTemporaryDir dir;
    for (const QString& name : {QStringLiteral("a.step"), QStringLiteral("a.obj")}) {
        std::vector<double> seen;
        interchange::ExportOptions options;
        options.progress = [&](double f) {
            seen.push_back(f);
            return true;
        };
        QString error;
        QVERIFY2(interchange::exportDocument(d, options, dir.filePath(name), &error),
                 qPrintable(error));
        QVERIFY(seen.size() >= 2);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(seen.front(), 0.0);
        QCOMPARE(seen.back(), 1.0);
        if (name.endsWith(QLatin1String("step")))
            QVERIFY(seen.size() >= 3 + 2); // per hoop
        QVERIFY(QFile::remove(dir.filePath(name)));
        QFile::remove(dir.filePath(QStringLiteral("a.mtl")));

        // Cancel at each call in turn: never a file, never a staging folder left.
        for (std::size_t stop = 0; stop < seen.size(); ++stop) {
            std::size_t calls = 0;
            options.progress = [&](double) { return calls++ < stop; };
            QVERIFY(!interchange::exportDocument(d, options, dir.filePath(name), &error));
            QCOMPARE(error, QStringLiteral("cancelled"));
            QVERIFY(QDir(dir.path())
                        .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot)
                        .isEmpty());
        }
    }
}

void TestStep::optionsChecked() {
    model::Document d;
    testbuild::ringsInARow(d, 1);
    QTemporaryDir dir;
    QString error;
    interchange::ExportOptions options;
    options.holes = true;
    QVERIFY(
        !interchange::exportDocument(d, options, dir.filePath(QStringLiteral("a.stl")), &error));
    QVERIFY(error.contains(QLatin1String("STEP")));
    options.holes = false;
    options.scale = 0.001;
    QVERIFY(
        !interchange::exportDocument(d, options, dir.filePath(QStringLiteral("a.step")), &error));
    QVERIFY(error.contains(QLatin1String("millimetres")));
    options.scale = 0.0;
    options.up = interchange::UpAxis::Y;
    QVERIFY(
        !interchange::exportDocument(d, options, dir.filePath(QStringLiteral("a.step")), &error));
    options.up.reset();
    options.holeDiameterMm = -1;
    QVERIFY(
        !interchange::exportDocument(d, options, dir.filePath(QStringLiteral("a.step")), &error));
    QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty());
    QCOMPARE(interchange::formatFromName(QStringLiteral("stp")), interchange::ExportFormat::Step);
    QCOMPARE(interchange::formatFromPath(QStringLiteral("x/y.STP")),
             interchange::ExportFormat::Step);
    QVERIFY(interchange::formatNameList().contains(QLatin1String("step")));
}

void TestStep::cliExportStep() {
    QTemporaryDir dir;
    const QString example = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                            QStringLiteral("/resources/examples/hyperboloid.sculpt");
    model::Document d;
    QString error;
    QVERIFY2(d.load(example, &error), qPrintable(error));
    const QString out = dir.filePath(QStringLiteral("h.step"));
    clitest::Result r = clitest::runCli({QStringLiteral("export"), example, QStringLiteral("--out"),
                                         out, QStringLiteral("--format"), QStringLiteral("step"),
                                         QStringLiteral("--holes")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const TopoDS_Shape shape = readStep(out);
    const std::vector<TopoDS_Shape> solids = solidsOf(shape);
    QCOMPARE(int(solids.size()), int(d.hoops().size()));
    int holes = 0;
    for (const model::Sector& s : d.sectors())
        holes += s.anchorCount;
    int cylinders = 0;
    for (const TopoDS_Shape& s : solids)
        cylinders += cylindricalFaces(s);
    QCOMPARE(cylinders, holes);
    // STEP's default strings are wires: one free edge per string.
    int ropes = 0;
    for (const model::Hook& h : d.hooks())
        ropes += h.kind == model::HookKind::Rope ? 1 : 0;
    QCOMPARE(count(shape, TopAbs_EDGE, TopAbs_FACE), d.stringCount() + ropes);

    r = clitest::runCli({QStringLiteral("export"), example, QStringLiteral("--out"),
                         dir.filePath(QStringLiteral("h.obj")), QStringLiteral("--holes")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(isOneLine(r.err));
}

void TestStep::cliImportStep() {
    QTemporaryDir dir;
    const QString box = dir.filePath(QStringLiteral("box.stp"));
    {
        STEPControl_Writer writer;
        writer.Transfer(BRepPrimAPI_MakeBox(40, 50, 60).Shape(), STEPControl_AsIs);
        QCOMPARE(int(writer.Write(QFile::encodeName(box).constData())), int(IFSelect_RetDone));
    }
    const QString out = dir.filePath(QStringLiteral("part.sculpt"));
    clitest::Result r = clitest::runCli({QStringLiteral("import"), box, QStringLiteral("--out"),
                                         out, QStringLiteral("--chord"), QStringLiteral("0.05"),
                                         QStringLiteral("--units"), QStringLiteral("m")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("120.00 cm³")), qPrintable(r.out)); // 40 x 50 x 60 mm
    QVERIFY2(r.err.contains(QStringLiteral("carry their unit")), qPrintable(r.err));
    model::Document d;
    QString error;
    QVERIFY2(d.load(out, &error), qPrintable(error));
    QCOMPARE(int(d.hoops().size()), 1);
    QVERIFY(d.hoops().front().shape.isMesh());
    // The mesh part goes back to STEP as a faceted solid of the same volume.
    const QString again = dir.filePath(QStringLiteral("again.step"));
    QVERIFY2(interchange::exportDocument(d, {}, again, &error), qPrintable(error));
    const std::vector<TopoDS_Shape> solids = solidsOf(readStep(again));
    QCOMPARE(int(solids.size()), 1);
    QVERIFY(BRepCheck_Analyzer(solids[0]).IsValid());
    QVERIFY(closedSolid(solids[0]));
    QVERIFY(std::abs(volumeOf(solids[0]) - 120000.0) < 1e-3 * 120000.0);
    r = clitest::runCli({QStringLiteral("import"), box, QStringLiteral("--out"), out,
                         QStringLiteral("--chord"), QStringLiteral("0")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(isOneLine(r.err));
}

QTEST_GUILESS_MAIN(TestStep)
#include "tst_step.moc"
