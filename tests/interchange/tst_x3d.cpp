// tst_interchange_x3d: the project's X3D (XML encoding) reader (X3dReader.h), called directly and
// through the public MeshReader API: transforms, DEF/USE, every triangle geometry and primitive,
// Switch/LOD, the length unit, mirroring, the project's own export, and an error table naming the
// line and the offending token of each malformed input.
#include "Builders.h"
#include "InterchangeTestSupport.h"
#include "TorusFixture.h"
#include "X3dReader.h"

#include <interchange/Export.h>
#include <interchange/MeshReader.h>
#include <model/Document.h>
#include <sweep/MassProperties.h>

#include <QDir>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

using interchange::detail::looksLikeX3d;
using interchange::detail::parseX3d;
using interchange::detail::X3dMesh;

namespace {

/// An X3D file around `scene`: the scene's first line is line 5 of the file.
QByteArray x3d(const QByteArray& scene, const QByteArray& head = {}) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<X3D profile='Interchange' version='3.3'>\n"
           "<head>" +
           head +
           "</head>\n"
           "<Scene>\n" +
           scene + "\n</Scene>\n</X3D>\n";
}

std::optional<X3dMesh> parse(const QByteArray& bytes, QString* error,
                             std::uint64_t maxTriangles = 1'000'000) {
    return parseX3d(bytes.constData(), std::size_t(bytes.size()), maxTriangles, error);
}

/// A closed unit cube as quads (counter-clockwise seen from outside), as an IndexedFaceSet.
const char* kCubeShape =
    "<Shape><IndexedFaceSet coordIndex='0 3 2 1 -1 4 5 6 7 -1 0 1 5 4 -1 1 2 6 5 -1 2 3 7 6 -1 "
    "3 0 4 7 -1'><Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1'/>"
    "</IndexedFaceSet></Shape>";

Eigen::Vector3d vertex(const interchange::detail::IndexedMesh& mesh, std::size_t v) {
    return {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
}

/// The signed volume of the triangles (positive: outward), and whether they close, with the
/// vertices welded by position: every edge used once in each direction.
struct Solid {
    double volume = 0.0;
    bool closed = false;
};

Solid solidOf(const interchange::detail::IndexedMesh& mesh) {
    std::map<std::array<float, 3>, int> welded;
    std::vector<int> id(mesh.positions.size() / 3);
    for (std::size_t v = 0; v < id.size(); ++v) {
        const std::array<float, 3> p = {mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                        mesh.positions[3 * v + 2]};
        id[v] = welded.emplace(p, int(welded.size())).first->second;
    }
    Solid s;
    std::map<std::pair<int, int>, int> edges;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Eigen::Vector3d a = vertex(mesh, mesh.indices[t]),
                              b = vertex(mesh, mesh.indices[t + 1]),
                              c = vertex(mesh, mesh.indices[t + 2]);
        s.volume += a.dot(b.cross(c)) / 6.0;
        for (int k = 0; k < 3; ++k)
            ++edges[{id[mesh.indices[t + std::size_t(k)]],
                     id[mesh.indices[t + std::size_t(k + 1) % 3]]}];
    }
    s.closed = !edges.empty();
    for (const auto& [edge, count] : edges) {
        const auto back = edges.find({edge.second, edge.first});
        if (count != 1 || back == edges.end() || back->second != 1)
            s.closed = false;
    }
    return s;
}

/// The unit normal of triangle t.
Eigen::Vector3d normalOf(const interchange::detail::IndexedMesh& mesh, std::size_t t) {
    const Eigen::Vector3d a = vertex(mesh, mesh.indices[3 * t]),
                          b = vertex(mesh, mesh.indices[3 * t + 1]),
                          c = vertex(mesh, mesh.indices[3 * t + 2]);
    return (b - a).cross(c - a).normalized();
}

QByteArray seed(const QString& name, QString* where = nullptr) {
    const QString dir = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", QStringLiteral(".")) +
                        QStringLiteral("/tests/fuzz/");
    if (where)
        *where = dir + name;
    return testsupport::readFile(dir + name);
}

/// True when the public API reads X3D through this reader already (MeshReader.cpp's side).
bool publicApiReadsX3d(QString* why) {
    const QByteArray bytes = x3d(kCubeShape);
    QString error;
    const auto result =
        interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "x3d", {}, &error);
    if (!result && why)
        *why = error;
    return bool(result);
}

} // namespace

class TestX3d : public QObject {
    Q_OBJECT
private slots:
    void cube();
    void projectSeedsAndFindings();
    void transformTree_data();
    void transformTree();
    void defUseInstancesAShape();
    void indexedFaceSetPolygons_data();
    void indexedFaceSetPolygons();
    void indexedTriangleSet();
    void stripsAndFans_data();
    void stripsAndFans();
    void primitivesAreClosed_data();
    void primitivesAreClosed();
    void primitiveWithoutACapIsOpen();
    void switchAndLodChoose_data();
    void switchAndLodChoose();
    void lengthUnit();
    void mirroringKeepsOutward_data();
    void mirroringKeepsOutward();
    void normalsAndUvOnlyPerVertex_data();
    void normalsAndUvOnlyPerVertex();
    void numberSeparators();
    void declaredEncodingIsRead();
    void skippedNodesAreCounted();
    void projectExportOfATorus();
    void errorsNameTheLineAndToken_data();
    void errorsNameTheLineAndToken();
    void instancingBombIsRefusedQuickly();
    void mutatedBytesNeverCrash();
    void sniffing();
    void publicApiReadsAClosedCube();
    void publicApiUsesTheFileUnit();
    void publicApiReadsTheSeeds();
};

void TestX3d::cube() {
    QString error;
    const auto mesh = parse(x3d(kCubeShape), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
    QCOMPARE(mesh->positions.size(), std::size_t(24));
    QCOMPARE(mesh->shapes, std::size_t(1));
    QCOMPARE(mesh->metresPerUnit, 0.0);
    QVERIFY(mesh->normals.empty());
    QVERIFY(mesh->uv.empty());
    QVERIFY(mesh->warnings.isEmpty());
    const Solid s = solidOf(*mesh);
    QVERIFY(s.closed);
    QVERIFY2(std::abs(s.volume - 1.0) < 1e-9, qPrintable(QString::number(s.volume)));
}

void TestX3d::projectSeedsAndFindings() {
    // The corpus' cubes (Assimp's X3D export, 24 corners) read closed with volume 1; the finding
    // on which Assimp freed memory twice fails at once with a one-line reason.
    for (const char* name :
         {"corpus/fuzz_mesh/cube_x3d.seed", "corpus/fuzz_mesh/cube_x3d_open.seed"}) {
        QString path;
        const QByteArray bytes = seed(QString::fromLatin1(name), &path).mid(1);
        QVERIFY2(!bytes.isEmpty(), qPrintable(path));
        QString error;
        const auto mesh = parse(bytes, &error);
        QVERIFY2(mesh, qPrintable(error));
        QCOMPARE(mesh->indices.size(), std::size_t(36));
        const Solid s = solidOf(*mesh);
        QVERIFY(s.closed);
        QVERIFY(std::abs(s.volume - 1.0) < 1e-6);
    }
    QString path;
    const QByteArray finding =
        seed(QStringLiteral("findings/fuzz_mesh/x3d_double_free.bin"), &path);
    QVERIFY2(!finding.isEmpty(), qPrintable(path));
    QString error;
    QElapsedTimer timer;
    timer.start();
    const auto mesh = parse(finding.mid(1), &error);
    QVERIFY(timer.elapsed() < 1000);
    QVERIFY(!mesh); // its bytes from 0xE0 on line 15 are not UTF-8
    QVERIFY2(testsupport::isOneLine(error), qPrintable(error));
    QVERIFY2(error.startsWith(QLatin1String("line 15: byte 0xE0")), qPrintable(error));
    // The seeds written for this reader each read.
    const QDir corpus(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", QStringLiteral(".")) +
                      QStringLiteral("/tests/fuzz/corpus/fuzz_mesh"));
    const QStringList seeds = corpus.entryList({QStringLiteral("x3d_*.seed")}, QDir::Files);
    QVERIFY2(seeds.size() >= 3, qPrintable(corpus.path()));
    for (const QString& name : seeds) {
        const QByteArray bytes = testsupport::readFile(corpus.filePath(name));
        QVERIFY2(bytes.size() < 4096, qPrintable(name));
        QVERIFY(bytes.at(0) == '\x08' || bytes.at(0) == '\x12');
        const auto read = parse(bytes.mid(1), &error);
        QVERIFY2(read, qPrintable(name + QStringLiteral(": ") + error));
    }
}

void TestX3d::transformTree_data() {
    QTest::addColumn<QByteArray>("transforms"); // opening tags, outermost first
    QTest::addColumn<Eigen::Vector3d>("point");
    QTest::addColumn<Eigen::Vector3d>("expected");
    // (2,0,0): -C (1,0,0), S (2,0,0), R 90° about z (0,2,0), C (1,2,0), T (2,4,3).
    QTest::newRow("T C R S") << QByteArray("<Transform translation='1 2 3' rotation='0 0 1 "
                                           "1.5707963267948966' scale='2 3 4' center='1 0 0'>")
                             << Eigen::Vector3d(2, 0, 0) << Eigen::Vector3d(2, 4, 3);
    // (1,1,0): -SR (45° back) (√2,0,0), S (2√2,0,0), SR (2,2,0).
    QTest::newRow("scaleOrientation")
        << QByteArray("<Transform scale='2 1 1' scaleOrientation='0 0 1 0.7853981633974483'>")
        << Eigen::Vector3d(1, 1, 0) << Eigen::Vector3d(2, 2, 0);
    // Nested: the inner one first: (1,0,0) -> rotated 90° about y (0,0,-1) -> scaled 2 (0,0,-2)
    // -> moved (10,0,-2), within a Group.
    QTest::newRow("nested") << QByteArray("<Transform translation='10 0 0'><Group><Transform "
                                          "scale='2 2 2'><Transform rotation='0 1 0 "
                                          "1.5707963267948966'>")
                            << Eigen::Vector3d(1, 0, 0) << Eigen::Vector3d(10, 0, -2);
    // The CAD component's nodes: CADPart transforms as a Transform, the others group.
    QTest::newRow("CAD nodes") << QByteArray("<CADAssembly><CADLayer><CADPart translation='0 0 "
                                             "7'><CADFace>")
                               << Eigen::Vector3d(1, 2, 3) << Eigen::Vector3d(1, 2, 10);
    // The axis need not be a unit vector.
    QTest::newRow("unnormalised axis")
        << QByteArray("<Transform rotation='0 0 5 3.141592653589793'>") << Eigen::Vector3d(1, 2, 3)
        << Eigen::Vector3d(-1, -2, 3);
}

void TestX3d::transformTree() {
    QFETCH(QByteArray, transforms);
    QFETCH(Eigen::Vector3d, point);
    QFETCH(Eigen::Vector3d, expected);
    QByteArray scene = transforms;
    scene += QStringLiteral("<Shape><TriangleSet><Coordinate point='%1 %2 %3 5 5 5 5 6 5'/>"
                            "</TriangleSet></Shape>")
                 .arg(point.x(), 0, 'g', 17)
                 .arg(point.y(), 0, 'g', 17)
                 .arg(point.z(), 0, 'g', 17)
                 .toUtf8();
    // Close the opened elements, innermost first.
    QStringList names;
    const QRegularExpression tag(QStringLiteral("<(\\w+)"));
    for (auto it = tag.globalMatch(QString::fromUtf8(transforms)); it.hasNext();)
        names.prepend(it.next().captured(1));
    for (const QString& name : names)
        scene += QStringLiteral("</%1>").arg(name).toUtf8();
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->positions.size(), std::size_t(9));
    const Eigen::Vector3d got = vertex(*mesh, 0);
    QVERIFY2((got - expected).norm() < 1e-5,
             qPrintable(QStringLiteral("%1 %2 %3").arg(got.x()).arg(got.y()).arg(got.z())));
}

void TestX3d::defUseInstancesAShape() {
    const QByteArray scene =
        QByteArray("<Transform DEF='left'><Shape DEF='cube'>") + QByteArray(kCubeShape).mid(7) +
        "</Transform>\n<Transform translation='5 0 0'><Shape USE='cube'/></Transform>\n"
        "<Transform translation='0 5 0'><Transform USE='left'/></Transform>";
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->shapes, std::size_t(3));
    QCOMPARE(mesh->indices.size(), std::size_t(3 * 36));
    QCOMPARE(mesh->positions.size(), std::size_t(3 * 24));
    // The second instance is the first moved by 5 along x, the third by 5 along y.
    for (std::size_t v = 0; v < 8; ++v) {
        QVERIFY((vertex(*mesh, 8 + v) - vertex(*mesh, v) - Eigen::Vector3d(5, 0, 0)).norm() < 1e-6);
        QVERIFY((vertex(*mesh, 16 + v) - vertex(*mesh, v) - Eigen::Vector3d(0, 5, 0)).norm() <
                1e-6);
    }
    QVERIFY(std::abs(solidOf(*mesh).volume - 3.0) < 1e-9);
}

void TestX3d::indexedFaceSetPolygons_data() {
    QTest::addColumn<bool>("ccw");
    QTest::newRow("ccw") << true;
    QTest::newRow("ccw false") << false;
}

void TestX3d::indexedFaceSetPolygons() {
    QFETCH(bool, ccw);
    // In the plane z = 0, counter-clockwise seen from +z: a quad, a pentagon (concave), a
    // triangle, a two-corner "polygon" (skipped), and a quad without the closing -1.
    const QByteArray scene =
        QStringLiteral("<Shape><IndexedFaceSet ccw='%1' coordIndex='0 1 2 3 -1 4 5 6 7 8 -1 0 1 "
                       "2 -1 0 1 -1 -1 0 1 2 3'><Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0 10 0 "
                       "0 12 0 0 12 2 0 11 0.5 0 10 2 0'/></IndexedFaceSet></Shape>")
            .arg(ccw ? QStringLiteral("true") : QStringLiteral("false"))
            .toUtf8();
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size() / 3, std::size_t(2 + 3 + 1 + 2));
    QCOMPARE(mesh->skippedPrimitives, std::size_t(1));
    QVERIFY(!mesh->warnings.isEmpty());
    // Every triangle faces +z as written, -z with ccw false (the file says its polygons are
    // clockwise seen from their front: the reader turns them so that +z is behind).
    double area = 0.0;
    for (std::size_t t = 0; t < mesh->indices.size() / 3; ++t) {
        const Eigen::Vector3d a = vertex(*mesh, mesh->indices[3 * t]),
                              b = vertex(*mesh, mesh->indices[3 * t + 1]),
                              c = vertex(*mesh, mesh->indices[3 * t + 2]);
        const double z = (b - a).cross(c - a).z() / 2.0;
        QVERIFY2(ccw ? z > 0.0 : z < 0.0, qPrintable(QString::number(t)));
        area += std::abs(z);
    }
    // The concave pentagon (2.5) is cut by ear clipping, not fanned over its notch: quad, pentagon,
    // triangle and the last quad.
    QVERIFY2(std::abs(area - (1.0 + 2.5 + 0.5 + 1.0)) < 1e-9, qPrintable(QString::number(area)));

    // A closed cube written clockwise with ccw='false' is as outward as the counter-clockwise one.
    QByteArray clockwise = kCubeShape;
    clockwise.replace(
        "coordIndex='0 3 2 1 -1 4 5 6 7 -1 0 1 5 4 -1 1 2 6 5 -1 2 3 7 6 -1 3 0 4 7 -1'",
        "ccw='false' coordIndex='1 2 3 0 -1 7 6 5 4 -1 4 5 1 0 -1 5 6 2 1 -1 6 7 3 "
        "2 -1 7 4 0 3 -1'");
    QVERIFY(clockwise.contains("ccw='false'"));
    const auto cube = parse(x3d(clockwise), &error);
    QVERIFY2(cube, qPrintable(error));
    const Solid s = solidOf(*cube);
    QVERIFY(s.closed);
    QVERIFY(std::abs(s.volume - 1.0) < 1e-9);
}

void TestX3d::indexedTriangleSet() {
    // A tetrahedron, outward, sharing its 4 vertices; a fifth point no triangle uses is left out.
    const QByteArray scene =
        "<Shape><IndexedTriangleSet index='0 2 1 0 1 3 0 3 2 1 2 3'>"
        "<Coordinate point='0 0 0 1 0 0 0 1 0 0 0 1 9 9 9'/></IndexedTriangleSet></Shape>";
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(12));
    QCOMPARE(mesh->positions.size(), std::size_t(12));
    const Solid s = solidOf(*mesh);
    QVERIFY(s.closed);
    QVERIFY(std::abs(s.volume - 1.0 / 6.0) < 1e-9);
}

void TestX3d::stripsAndFans_data() {
    QTest::addColumn<QByteArray>("geometry");
    QTest::addColumn<int>("triangles");
    QTest::addColumn<int>("skipped");
    // A 3 x 1 row of unit squares in z = 0: points 0..3 along y = 0, 4..7 along y = 1.
    const QByteArray points =
        "<Coordinate point='0 0 0 1 0 0 2 0 0 3 0 0 0 1 0 1 1 0 2 1 0 3 1 0'/>";
    QTest::newRow("TriangleStripSet")
        << QByteArray("<TriangleStripSet stripCount='4 3 2'>"
                      "<Coordinate point='0 0 0 1 0 0 0 1 0 1 1 0 5 0 0 6 0 "
                      "0 5 1 0 7 7 7 8 8 8'/></TriangleStripSet>")
        << 3 << 1;
    QTest::newRow("IndexedTriangleStripSet")
        << "<IndexedTriangleStripSet index='4 0 5 1 6 2 7 3 -1 0 1'>" + points +
               "</IndexedTriangleStripSet>"
        << 6 << 1;
    QTest::newRow("IndexedTriangleStripSet joined by repeats")
        << "<IndexedTriangleStripSet index='4 0 5 1 1 5 5 1 6 2'>" + points +
               "</IndexedTriangleStripSet>"
        << 4 << 0;
    QTest::newRow("IndexedTriangleFanSet")
        << "<IndexedTriangleFanSet index='0 1 5 4 -1 2 3 7 6 -1'>" + points +
               "</IndexedTriangleFanSet>"
        << 4 << 0;
    QTest::newRow("IndexedQuadSet")
        << "<IndexedQuadSet index='0 1 5 4 1 2 6 5 2 3'>" + points + "</IndexedQuadSet>" << 4 << 1;
    QTest::newRow("QuadSet") << QByteArray("<QuadSet><Coordinate point='0 0 0 1 0 0 1 1 0 0 1 "
                                           "0'/></QuadSet>")
                             << 2 << 0;
    QTest::newRow("TriangleFanSet")
        << QByteArray("<TriangleFanSet fanCount='5'><Coordinate point='0 0 0 1 0 "
                      "0 1 1 0 0 1 0 -1 0.5 0'/></TriangleFanSet>")
        << 3 << 0;
    QTest::newRow("TriangleSet")
        << QByteArray("<TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0 5 0 0 6 0 "
                      "0 5 1 0 9 9 9'/></TriangleSet>")
        << 2 << 1;
}

void TestX3d::stripsAndFans() {
    QFETCH(QByteArray, geometry);
    QFETCH(int, triangles);
    QFETCH(int, skipped);
    QString error;
    const auto mesh = parse(x3d("<Shape>" + geometry + "</Shape>"), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(int(mesh->indices.size() / 3), triangles);
    QCOMPARE(int(mesh->skippedPrimitives), skipped);
    // Strips alternate their corners' order: every triangle still faces +z.
    for (std::size_t t = 0; t < mesh->indices.size() / 3; ++t)
        QVERIFY2(normalOf(*mesh, t).z() > 0.999, qPrintable(QString::number(t)));
}

void TestX3d::primitivesAreClosed_data() {
    QTest::addColumn<QByteArray>("geometry");
    QTest::addColumn<double>("volume");
    QTest::addColumn<double>("tolerance"); // relative
    QTest::addColumn<Eigen::Vector3d>("extent");
    const double pi = std::numbers::pi;
    QTest::newRow("Box") << QByteArray("<Box size='2 3 4'/>") << 24.0 << 1e-12
                         << Eigen::Vector3d(2, 3, 4);
    QTest::newRow("Box default") << QByteArray("<Box/>") << 8.0 << 1e-12
                                 << Eigen::Vector3d(2, 2, 2);
    QTest::newRow("Sphere") << QByteArray("<Sphere radius='2'/>") << 4.0 / 3.0 * pi * 8.0 << 0.02
                            << Eigen::Vector3d(4, 4, 4);
    QTest::newRow("Cylinder") << QByteArray("<Cylinder height='3' radius='1'/>") << pi * 3.0 << 0.02
                              << Eigen::Vector3d(2, 3, 2);
    QTest::newRow("Cone") << QByteArray("<Cone height='3' bottomRadius='1'/>") << pi << 0.02
                          << Eigen::Vector3d(2, 3, 2);
}

void TestX3d::primitivesAreClosed() {
    QFETCH(QByteArray, geometry);
    QFETCH(double, volume);
    QFETCH(double, tolerance);
    QFETCH(Eigen::Vector3d, extent);
    QString error;
    const auto mesh = parse(x3d("<Shape>" + geometry + "</Shape>"), &error);
    QVERIFY2(mesh, qPrintable(error));
    const Solid s = solidOf(*mesh);
    QVERIFY(s.closed);
    QVERIFY2(std::abs(s.volume - volume) <= tolerance * volume,
             qPrintable(QStringLiteral("%1 vs %2").arg(s.volume).arg(volume)));
    // X3D's axes: centred at the origin, the cylinder and cone along +y.
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh->positions.size() / 3; ++v)
        box.extend(vertex(*mesh, v));
    QVERIFY2((box.sizes() - extent).norm() < 1e-6, qPrintable(QStringLiteral("%1 %2 %3")
                                                                  .arg(box.sizes().x())
                                                                  .arg(box.sizes().y())
                                                                  .arg(box.sizes().z())));
    QVERIFY(box.center().norm() < 1e-6 || geometry.startsWith("<Cone") ||
            geometry.startsWith("<Sphere"));
    QVERIFY(std::abs(box.center().y()) < 1e-6);
    if (geometry.startsWith("<Cone"))
        QVERIFY(std::abs(box.max().y() - 1.5) < 1e-12); // the apex at +height/2
}

void TestX3d::primitiveWithoutACapIsOpen() {
    QString error;
    const auto open = parse(x3d("<Shape><Cylinder top='false'/></Shape>"), &error);
    QVERIFY2(open, qPrintable(error));
    QVERIFY(!solidOf(*open).closed);
    QCOMPARE(open->indices.size() / 3, std::size_t(3 * 32));
    const auto nothing = parse(x3d("<Shape><Cone side='false' bottom='false'/></Shape>"), &error);
    QVERIFY(!nothing);
    QVERIFY2(error.startsWith(QLatin1String("no triangles")), qPrintable(error));
}

void TestX3d::switchAndLodChoose_data() {
    QTest::addColumn<QByteArray>("scene");
    QTest::addColumn<double>("volume"); // 0: no triangles
    const QByteArray three = "<Shape><Box size='1 1 1'/></Shape><Shape><Box size='2 2 2'/></Shape>"
                             "<Shape><Box size='3 3 3'/></Shape>";
    QTest::newRow("Switch 1") << "<Switch whichChoice='1'>" + three + "</Switch>" << 8.0;
    QTest::newRow("Switch 0") << "<Switch whichChoice='0'>" + three + "</Switch>" << 1.0;
    QTest::newRow("Switch -1") << "<Switch whichChoice='-1'>" + three + "</Switch>" << 0.0;
    QTest::newRow("Switch default") << "<Switch>" + three + "</Switch>" << 0.0;
    QTest::newRow("Switch beyond") << "<Switch whichChoice='3'>" + three + "</Switch>" << 0.0;
    QTest::newRow("Switch metadata not a choice")
        << "<Switch whichChoice='1'><MetadataString name='a' value='\"b\"'/>" + three + "</Switch>"
        << 8.0;
    QTest::newRow("Switch USE child")
        << QByteArray(
               "<Group DEF='big'><Shape><Box size='3 3 3'/></Shape></Group><Switch whichChoice='1'>"
               "<Shape><Box/></Shape><Group USE='big'/></Switch>")
        << 54.0; // 27 for the Group, 27 for its USE
    QTest::newRow("LOD") << "<LOD range='10 100'>" + three + "</LOD>" << 1.0;
}

void TestX3d::switchAndLodChoose() {
    QFETCH(QByteArray, scene);
    QFETCH(double, volume);
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    if (volume == 0.0) {
        QVERIFY(!mesh);
        QVERIFY2(error.startsWith(QLatin1String("no triangles")), qPrintable(error));
        return;
    }
    QVERIFY2(mesh, qPrintable(error));
    QVERIFY2(std::abs(solidOf(*mesh).volume - volume) < 1e-9,
             qPrintable(QString::number(solidOf(*mesh).volume)));
}

void TestX3d::lengthUnit() {
    QString error;
    const auto mm = parse(x3d(kCubeShape, "<meta name='a' content='b'/><unit category='length' "
                                          "name='millimetre' conversionFactor='0.001'/>"),
                          &error);
    QVERIFY2(mm, qPrintable(error));
    QCOMPARE(mm->metresPerUnit, 0.001);
    // Positions stay in the file's unit: the integrator scales them.
    QVERIFY(std::abs(solidOf(*mm).volume - 1.0) < 1e-9);
    // Another category is not the length; the first length unit counts.
    const auto other = parse(x3d(kCubeShape, "<unit category='angle' name='degree' "
                                             "conversionFactor='0.0174533'/><unit "
                                             "category='length' conversionFactor='0.0254'/><unit "
                                             "category='length' conversionFactor='2'/>"),
                             &error);
    QVERIFY2(other, qPrintable(error));
    QCOMPARE(other->metresPerUnit, 0.0254);
    const auto none = parse(x3d(kCubeShape), &error);
    QVERIFY2(none, qPrintable(error));
    QCOMPARE(none->metresPerUnit, 0.0);
}

void TestX3d::mirroringKeepsOutward_data() {
    QTest::addColumn<QByteArray>("transform");
    QTest::newRow("scale -1 1 1") << QByteArray("<Transform scale='-1 1 1'>");
    QTest::newRow("scale -2 -3 -4") << QByteArray("<Transform scale='-2 -3 -4'>");
    QTest::newRow("scale -1 -1 1 (a turn, not a mirror)")
        << QByteArray("<Transform scale='-1 -1 1'>");
}

void TestX3d::mirroringKeepsOutward() {
    QFETCH(QByteArray, transform);
    QString error;
    const auto mesh =
        parse(x3d(transform + kCubeShape + "<Shape><Sphere/></Shape></Transform>"), &error);
    QVERIFY2(mesh, qPrintable(error));
    const Solid s = solidOf(*mesh);
    QVERIFY(s.closed);
    QVERIFY2(s.volume > 0.0, qPrintable(QString::number(s.volume)));
}

void TestX3d::normalsAndUvOnlyPerVertex_data() {
    QTest::addColumn<QByteArray>("attributes");
    QTest::addColumn<bool>("normals");
    QTest::addColumn<bool>("uv");
    QTest::newRow("per vertex") << QByteArray() << true << true;
    QTest::newRow("index fields equal to coordIndex")
        << QByteArray("normalIndex='0 1 2 3 -1' texCoordIndex='0 1 2 3 -1'") << true << true;
    QTest::newRow("normalIndex of their own")
        << QByteArray("normalIndex='0 0 0 0 -1'") << false << true;
    QTest::newRow("texCoordIndex of its own")
        << QByteArray("texCoordIndex='3 2 1 0 -1'") << true << false;
    QTest::newRow("per face") << QByteArray("normalPerVertex='false'") << false << true;
}

void TestX3d::normalsAndUvOnlyPerVertex() {
    QFETCH(QByteArray, attributes);
    QFETCH(bool, normals);
    QFETCH(bool, uv);
    const QByteArray scene = "<Shape><IndexedFaceSet coordIndex='0 1 2 3 -1' " + attributes +
                             "><Coordinate point='0 0 0 1 0 0 1 1 0 0 1 0'/><Normal vector='0 0 1 "
                             "0 0 1 0 0 1 0 0 1'/><TextureCoordinate point='0 0 1 0 1 1 0 1'/>"
                             "</IndexedFaceSet></Shape>";
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->normals.size(), normals ? mesh->positions.size() : std::size_t(0));
    QCOMPARE(mesh->uv.size(), uv ? mesh->positions.size() / 3 * 2 : std::size_t(0));
    if (normals)
        QCOMPARE(mesh->normals[2], 1.0f);
    if (uv) // vertex 2 is (1, 1, 0) with texture coordinate (1, 1)
        for (std::size_t v = 0; v < 4; ++v)
            QCOMPARE(mesh->uv[2 * v], mesh->positions[3 * v]);
}

void TestX3d::numberSeparators() {
    // MFVec3f with commas between the vectors, newlines and tabs; +1 and 1e0 are numbers.
    const QByteArray scene = "<Shape><IndexedTriangleSet index='0,1,2'><Coordinate point='0 0 0, "
                             "+1 0 0,\n\t0 1e0 0,'/></IndexedTriangleSet></Shape>";
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(3));
    QCOMPARE(vertex(*mesh, 1), Eigen::Vector3d(1, 0, 0));
    QCOMPARE(vertex(*mesh, 2), Eigen::Vector3d(0, 1, 0));
}

void TestX3d::declaredEncodingIsRead() {
    // Latin-1 bytes (é as 0xE9) are text in a file that says it is ISO-8859-1.
    QByteArray bytes = x3d(QByteArray(kCubeShape).replace("<Shape>", "<Shape DEF='cub\xE9'>"));
    QString error;
    QVERIFY(!parse(bytes, &error));
    QVERIFY2(error.contains(QLatin1String("0xE9")), qPrintable(error));
    bytes.replace("encoding=\"UTF-8\"", "encoding=\"ISO-8859-1\"");
    const auto mesh = parse(bytes, &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
}

void TestX3d::skippedNodesAreCounted() {
    const QByteArray scene =
        "<WorldInfo title='w'/><Viewpoint position='0 0 10'/><DirectionalLight/>\n"
        "<Shape><Appearance><Material/></Appearance><IndexedLineSet coordIndex='0 1'>"
        "<Coordinate point='0 0 0 1 0 0'/></IndexedLineSet></Shape>\n"
        "<Shape><PointSet><Coordinate point='0 0 0'/></PointSet></Shape>\n"
        "<Shape><Text string='\"hi\"'/></Shape><Shape><Extrusion/></Shape>"
        "<Shape><ElevationGrid xDimension='2' zDimension='2' height='0 0 0 0'/></Shape>\n"
        "<Inline url='\"http://example.com/other.x3d\"'/><HAnimHumanoid><Shape><Box/></Shape>"
        "</HAnimHumanoid><HAnimHumanoid/>\n"
        "<Shape><Appearance/><GeoElevationGrid/></Shape><Shape><NurbsTextureCoordinate/>"
        "<Superellipsoid/></Shape>\n"
        "<ProtoInstance name='P'/><ROUTE fromNode='a' fromField='b' toNode='c' toField='d'/>\n" +
        QByteArray(kCubeShape);
    QString error;
    const auto mesh = parse(x3d(scene), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));   // the cube only
    QCOMPARE(mesh->skippedPrimitives, std::size_t(2)); // the lines and the points
    const QString all = mesh->warnings.join(QLatin1Char('\n'));
    for (const char* fact :
         {"2 line or point", "IndexedLineSet", "PointSet", "4 geometry nodes", "Text", "Extrusion",
          "ElevationGrid", "GeoElevationGrid", "1 Inline", "never fetched", "3 unknown nodes",
          "HAnimHumanoid ×2", "NurbsTextureCoordinate", "ProtoInstance"})
        QVERIFY2(all.contains(QString::fromUtf8(fact)),
                 qPrintable(fact + QStringLiteral(": ") + all));
    for (const QString& warning : mesh->warnings)
        QVERIFY2(testsupport::isOneLine(warning), qPrintable(warning));
    QVERIFY(!all.contains(QLatin1String("WorldInfo"))); // no geometry: not worth a warning
    QVERIFY(!all.contains(QLatin1String("ROUTE")));
}

void TestX3d::projectExportOfATorus() {
    model::DocumentData data;
    const model::HoopId id = testsupport::addTorus(data);
    model::Document torus;
    torus.reset(data);
    const double volumeMm3 = torus.solid(id).massProperties(1.0).volume;
    const std::size_t triangles = torus.solid(id).mesh().triangleCount();
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (const double scale : {0.0, 1.0}) { // metres (the default), then mm with a UNIT statement
        interchange::ExportOptions options;
        options.format = interchange::ExportFormat::X3d;
        options.strings = interchange::StringsAs::None;
        options.scale = scale;
        const QString path = dir.filePath(QStringLiteral("torus_%1.x3d").arg(scale));
        QString error;
        QVERIFY2(interchange::exportDocument(torus, options, path, &error), qPrintable(error));
        const auto mesh = parse(testsupport::readFile(path), &error);
        QVERIFY2(mesh, qPrintable(error));
        QVERIFY2(mesh->warnings.isEmpty(), qPrintable(mesh->warnings.join(';')));
        QCOMPARE(mesh->indices.size() / 3, triangles);
        QCOMPARE(mesh->metresPerUnit, scale == 0.0 ? 0.0 : 0.001);
        const double toMm = scale == 0.0 ? 1000.0 : 1.0;
        const Solid s = solidOf(*mesh);
        QVERIFY(s.closed);
        const double read = s.volume * toMm * toMm * toMm;
        QVERIFY2(std::abs(read - volumeMm3) < 0.01 * volumeMm3,
                 qPrintable(QStringLiteral("%1 vs %2").arg(read).arg(volumeMm3)));
        QCOMPARE(mesh->normals.size(), mesh->positions.size());
    }
}

void TestX3d::errorsNameTheLineAndToken_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QStringList>("facts"); // each in the message
    QTest::addColumn<qulonglong>("maxTriangles");
    const qulonglong many = 1'000'000;
    auto shape = [](const QByteArray& geometry) {
        return x3d("\n\n<Shape>\n" + geometry + "\n</Shape>");
    };
    // The scene's lines start at 5: shape()'s geometry is on line 8.
    QTest::newRow("not XML") << QByteArray("solid cube\nfacet normal 0 0 1\n")
                             << QStringList{"line 1", "not an XML file"} << many;
    QTest::newRow("empty") << QByteArray() << QStringList{"empty"} << many;
    QTest::newRow("no X3D root") << QByteArray("<?xml version='1.0'?>\n<COLLADA version='1.4'/>")
                                 << QStringList{"line 2", "<COLLADA>", "not <X3D>"} << many;
    QTest::newRow("VRML encoding #X3D")
        << QByteArray("#X3D V3.0 utf8\nPROFILE Interchange\nShape { geometry Box {} }\n")
        << QStringList{"line 1", "classic VRML", "#X3D"} << many;
    QTest::newRow("VRML encoding #VRML") << QByteArray("#VRML V2.0 utf8\nShape {}\n")
                                         << QStringList{"classic VRML", "#VRML"} << many;
    QTest::newRow("not UTF-8") << shape("<TriangleSet>\n<Coordinate point='0 0 0 1 0 0 0 1 \xFF'/>"
                                        "</TriangleSet>")
                               << QStringList{"line 9", "0xFF", "not UTF-8"} << many;
    QTest::newRow("malformed XML")
        << x3d("<Group>\n<Shape>\n</Group>") << QStringList{"line 7", "not well-formed"} << many;
    QTest::newRow("coordIndex out of range")
        << shape("<IndexedFaceSet coordIndex='0 1 2 -1 0 2 9'><Coordinate point='0 0 0 1 0 0 0 1 "
                 "0 1 1 0'/></IndexedFaceSet>")
        << QStringList{"line 8", "coordIndex 9", "4 points"} << many;
    QTest::newRow("coordIndex negative")
        << shape("<IndexedFaceSet coordIndex='0 1 -2'><Coordinate point='0 0 0 1 0 0 0 1 "
                 "0'/></IndexedFaceSet>")
        << QStringList{"line 8", "coordIndex -2"} << many;
    QTest::newRow("index out of range")
        << shape("<IndexedTriangleSet index='0 1 3'><Coordinate point='0 0 0 1 0 0 0 1 "
                 "0'/></IndexedTriangleSet>")
        << QStringList{"line 8", "index 3", "3 points"} << many;
    QTest::newRow("odd-length coordinates")
        << shape("<TriangleSet>\n<Coordinate point='0 0 0 1 0 0 0 1'/></TriangleSet>")
        << QStringList{"line 9", "Coordinate point", "8 numbers"} << many;
    QTest::newRow("non-numeric number")
        << shape("<TriangleSet>\n<Coordinate point='0 0 0 1 0 0 0 1 zero'/></TriangleSet>")
        << QStringList{"line 9", "'zero'", "not a number"} << many;
    QTest::newRow("NaN") << shape("<TriangleSet>\n<Coordinate point='0 0 0 1 0 0 0 1 "
                                  "NaN'/></TriangleSet>")
                         << QStringList{"line 9", "'NaN'", "not a finite number"} << many;
    QTest::newRow("infinite") << shape("<TriangleSet>\n<CoordinateDouble point='0 0 0 1 0 0 0 1 "
                                       "1e999'/></TriangleSet>")
                              << QStringList{"line 9", "CoordinateDouble point", "'1e999'"} << many;
    QTest::newRow("non-integer index")
        << shape("<IndexedTriangleSet index='0 1 2.5'><Coordinate point='0 0 0 1 0 0 0 1 "
                 "0'/></IndexedTriangleSet>")
        << QStringList{"line 8", "'2.5'", "whole number"} << many;
    QTest::newRow("bad boolean") << shape("<Cylinder top='maybe'/>")
                                 << QStringList{"line 8", "Cylinder top", "'maybe'"} << many;
    QTest::newRow("non-positive size")
        << shape("<Box size='1 0 1'/>") << QStringList{"line 8", "Box size", "positive"} << many;
    QTest::newRow("Transform field short")
        << x3d("<Transform\n translation='1 2'>" + QByteArray(kCubeShape) + "</Transform>")
        << QStringList{"line 6", "Transform translation", "needs 3 numbers", "has 2"} << many;
    QTest::newRow("USE of an unknown name")
        << x3d("<Group>\n<Shape USE='ghost'/>\n</Group>" + QByteArray(kCubeShape))
        << QStringList{"line 6", "'ghost'", "USE"} << many;
    QTest::newRow("USE before DEF")
        << x3d("<Shape USE='later'/>\n<Shape DEF='later'><Box/></Shape>")
        << QStringList{"line 5", "'later'"} << many;
    QTest::newRow("USE cycle") << x3d("<Group DEF='loop'>\n<Transform>\n<Group USE='loop'/>\n"
                                      "</Transform>\n</Group>")
                               << QStringList{"line 7", "'loop'", "cycle"} << many;
    QByteArray deep;
    for (int k = 0; k < 300; ++k) // <X3D> and <Scene> count: the 255th Group is one too many
        deep += "<Group>\n";
    QTest::newRow("nesting deeper than the limit")
        << x3d(deep) << QStringList{"line 259", "deeper than 256"} << many;
    QTest::newRow("triangles over the limit")
        << x3d(kCubeShape) << QStringList{"line 5", "IndexedFaceSet", "more than 11 triangles"}
        << qulonglong(11);
    QTest::newRow("instances over the limit")
        << x3d("<Shape DEF='c'><Box/></Shape><Shape USE='c'/>")
        << QStringList{"line 5", "more than 20 triangles"} << qulonglong(20);
    QTest::newRow("stripCount beyond the points")
        << shape("<TriangleStripSet stripCount='3 2000000000'><Coordinate point='0 0 0 1 0 0 0 1 "
                 "0 1 1 0'/></TriangleStripSet>")
        << QStringList{"line 8", "stripCount", "2000000003 points", "has 4"} << many;
    QTest::newRow("negative fanCount")
        << shape("<TriangleFanSet fanCount='-3'><Coordinate point='0 0 0'/></TriangleFanSet>")
        << QStringList{"line 8", "fanCount -3"} << many;
    QTest::newRow("bad length unit")
        << x3d(kCubeShape, "\n<unit category='length' conversionFactor='-0.001'/>")
        << QStringList{"line 4", "conversionFactor", "'-0.001'"} << many;
    QTest::newRow("length unit not a number")
        << x3d(kCubeShape, "\n<unit category='length' conversionFactor='mm'/>")
        << QStringList{"line 4", "'mm'"} << many;
    QTest::newRow("no triangles")
        << x3d("<Shape><IndexedLineSet coordIndex='0 1'><Coordinate point='0 0 0 1 0 0'/>"
               "</IndexedLineSet></Shape>")
        << QStringList{"no triangles", "1 shape", "IndexedLineSet"} << many;
    QTest::newRow("no Scene") << QByteArray("<X3D><head/></X3D>")
                              << QStringList{"no triangles", "<Scene>"} << many;
}

void TestX3d::errorsNameTheLineAndToken() {
    QFETCH(QByteArray, bytes);
    QFETCH(QStringList, facts);
    QFETCH(qulonglong, maxTriangles);
    QString error;
    const auto mesh = parse(bytes, &error, maxTriangles);
    QVERIFY(!mesh);
    QVERIFY2(testsupport::isOneLine(error), qPrintable(error));
    for (const QString& fact : facts)
        QVERIFY2(error.contains(fact), qPrintable(fact + QStringLiteral(" not in: ") + error));
}

void TestX3d::instancingBombIsRefusedQuickly() {
    // Each group holds its predecessor twice: 2^40 boxes from a few lines.
    QByteArray scene = "<Group DEF='g0'><Shape><Box/></Shape></Group>\n";
    for (int k = 1; k <= 40; ++k)
        scene += QStringLiteral("<Group DEF='g%1'><Group USE='g%2'/><Group USE='g%2'/></Group>\n")
                     .arg(k)
                     .arg(k - 1)
                     .toUtf8();
    QString error;
    QElapsedTimer timer;
    timer.start();
    QVERIFY(!parse(x3d(scene), &error, std::uint64_t(1) << 62));
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(error.contains(QLatin1String("instancing")), qPrintable(error));
    // Empty groups: no triangles to stop at, the node count refuses them.
    scene = "<Group DEF='g0'/>\n";
    for (int k = 1; k <= 40; ++k)
        scene += QStringLiteral("<Group DEF='g%1'><Group USE='g%2'/><Group USE='g%2'/></Group>\n")
                     .arg(k)
                     .arg(k - 1)
                     .toUtf8();
    timer.restart();
    QVERIFY(!parse(x3d(scene + kCubeShape), &error));
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(testsupport::isOneLine(error), qPrintable(error));
    // Many USEs side by side stop at the triangle limit, in time linear in them.
    scene = "<Shape DEF='s'><Box/></Shape>\n";
    for (int k = 0; k < 20000; ++k)
        scene += "<Shape USE='s'/>";
    timer.restart();
    QVERIFY(!parse(x3d(scene), &error, 200'000));
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(error.contains(QLatin1String("more than 200000 triangles")), qPrintable(error));
    // A large Coordinate shared by many small geometries is parsed once.
    QByteArray points;
    for (int k = 0; k < 20000; ++k)
        points += QByteArray::number(k) + " 0 0 " + QByteArray::number(k) + " 1 0 ";
    scene = "<Shape><IndexedTriangleSet index='0 1 2'><Coordinate DEF='p' point='" + points +
            "'/></IndexedTriangleSet></Shape>\n";
    for (int k = 1; k < 2000; ++k)
        scene += QStringLiteral("<Shape><IndexedTriangleSet index='%1 %2 %3'><Coordinate "
                                "USE='p'/></IndexedTriangleSet></Shape>\n")
                     .arg(2 * k)
                     .arg(2 * k + 1)
                     .arg(2 * k + 2)
                     .toUtf8();
    timer.restart();
    const auto shared = parse(x3d(scene), &error);
    QVERIFY2(shared, qPrintable(error));
    QCOMPARE(shared->indices.size(), std::size_t(3 * 2000));
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
}

void TestX3d::mutatedBytesNeverCrash() {
    // Random bytes changed in a file that holds every node kind: read or a one-line error.
    const QByteArray base = x3d(
        "<Transform DEF='t' translation='1 0 0' rotation='0 1 0 1'><Shape DEF='s'>"
        "<IndexedFaceSet coordIndex='0 1 2 3 -1 0 2 1'><Coordinate DEF='c' point='0 0 0 1 0 0 1 1 "
        "0 0 1 0'/><Normal vector='0 0 1 0 0 1 0 0 1 0 0 1'/></IndexedFaceSet></Shape></Transform>"
        "<Switch whichChoice='0'><Shape><IndexedTriangleStripSet index='0 1 2 3 -1'><Coordinate "
        "USE='c'/></IndexedTriangleStripSet></Shape></Switch><LOD><Transform USE='t'/></LOD>"
        "<Shape><TriangleFanSet fanCount='4'><Coordinate USE='c'/></TriangleFanSet></Shape>"
        "<Shape><Sphere radius='1'/></Shape><Shape><Cone/></Shape><Shape><Cylinder/></Shape>",
        "<unit category='length' conversionFactor='0.01'/>");
    QRandomGenerator random(20240601);
    const char alphabet[] = "<>/='\" -019eE.,xDEFUSE\n";
    for (int round = 0; round < 3000; ++round) {
        QByteArray bytes = base;
        const int changes = 1 + int(random.bounded(4));
        for (int c = 0; c < changes; ++c) {
            const auto at = qsizetype(random.bounded(quint32(bytes.size())));
            switch (random.bounded(3)) {
            case 0:
                bytes[at] = alphabet[random.bounded(quint32(sizeof(alphabet) - 1))];
                break;
            case 1:
                bytes.remove(at, qsizetype(random.bounded(8)));
                break;
            default:
                bytes.insert(at, bytes.mid(qsizetype(random.bounded(quint32(bytes.size()))), 12));
            }
        }
        QString error;
        const auto mesh = parse(bytes, &error, 100000);
        if (!mesh)
            QVERIFY2(testsupport::isOneLine(error), qPrintable(error));
        else
            QVERIFY(!mesh->indices.empty() &&
                    *std::max_element(mesh->indices.begin(), mesh->indices.end()) <
                        mesh->positions.size() / 3);
    }
}

void TestX3d::sniffing() {
    const QByteArray file = x3d(kCubeShape);
    QVERIFY(looksLikeX3d(file.constData(), std::size_t(file.size())));
    const QByteArray bare = "<X3D>";
    QVERIFY(looksLikeX3d(bare.constData(), std::size_t(bare.size())));
    const QByteArray collada = "<?xml version='1.0'?><COLLADA><X3DNot/></COLLADA>";
    QVERIFY(!looksLikeX3d(collada.constData(), std::size_t(collada.size())));
    const QByteArray late = QByteArray(2000, ' ') + "<X3D>";
    QVERIFY(!looksLikeX3d(late.constData(), std::size_t(late.size())));
    QVERIFY(!looksLikeX3d("<X3D", 4));
}

void TestX3d::publicApiReadsAClosedCube() {
    QString why;
    if (!publicApiReadsX3d(&why))
        QSKIP(qPrintable(QStringLiteral("the public API does not read X3D yet: ") + why));
    // A 1 m cube by the spec's metres: 1e9 mm³, the cube's 12 triangles.
    const QByteArray bytes = x3d(kCubeShape);
    QString error;
    const auto result =
        interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "x3d", {}, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(result->closed);
    QVERIFY(result->consistentlyOriented);
    QVERIFY(!result->flipped);
    QCOMPARE(result->triangleCount, std::size_t(12));
    QVERIFY2(std::abs(result->volumeMm3 - 1e9) < 1e-3 * 1e9,
             qPrintable(QString::number(result->volumeMm3)));
    // A mirrored cube and a sphere keep outward; an error stays one line.
    const QByteArray mirrored =
        x3d("<Transform scale='-1 1 1'>" + QByteArray(kCubeShape) + "</Transform>");
    const auto flipped =
        interchange::readMeshFromMemory(mirrored.constData(), mirrored.size(), "x3d", {}, &error);
    QVERIFY2(flipped, qPrintable(error));
    QVERIFY(flipped->closed);
    QVERIFY(!flipped->flipped);
    const QByteArray bad = x3d("<Shape USE='ghost'/>");
    QVERIFY(!interchange::readMeshFromMemory(bad.constData(), bad.size(), "x3d", {}, &error));
    QVERIFY2(error.contains(QLatin1String("'ghost'")) && testsupport::isOneLine(error),
             qPrintable(error));
}

void TestX3d::publicApiUsesTheFileUnit() {
    QString why;
    if (!publicApiReadsX3d(&why))
        QSKIP(qPrintable(QStringLiteral("the public API does not read X3D yet: ") + why));
    // A box 10 x 20 x 30 in a file in millimetres: 6000 mm³, through a file and from memory.
    const QByteArray bytes =
        x3d("<Shape><Box size='10 20 30'/></Shape>",
            "<unit category='length' name='millimetre' conversionFactor='0.001'/>");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("box.x3d"));
    QVERIFY(testsupport::writeFile(path, bytes));
    QString error;
    interchange::ReadMeshOptions options;
    options.isolate = false;
    const auto file = interchange::readMesh(path, options, &error);
    QVERIFY2(file, qPrintable(error));
    const auto memory =
        interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "x3d", {}, &error);
    QVERIFY2(memory, qPrintable(error));
    for (const auto* result : {&*file, &*memory}) {
        QVERIFY(result->closed);
        QCOMPARE(result->triangleCount, std::size_t(12));
        QVERIFY2(std::abs(result->volumeMm3 - 6000.0) < 1e-6 * 6000.0,
                 qPrintable(QString::number(result->volumeMm3)));
    }
}

void TestX3d::publicApiReadsTheSeeds() {
    QString why;
    if (!publicApiReadsX3d(&why))
        QSKIP(qPrintable(QStringLiteral("the public API does not read X3D yet: ") + why));
    // As fuzz_mesh reads them: the first byte picks x3d (8) and whether open meshes are allowed.
    const QDir corpus(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", QStringLiteral(".")) +
                      QStringLiteral("/tests/fuzz/corpus/fuzz_mesh"));
    const QStringList seeds =
        corpus.entryList({QStringLiteral("x3d_*.seed"), QStringLiteral("cube_x3d*.seed")});
    QVERIFY(seeds.size() >= 5);
    for (const QString& name : seeds) {
        const QByteArray bytes = testsupport::readFile(corpus.filePath(name));
        QVERIFY(!bytes.isEmpty());
        const auto selector = static_cast<unsigned char>(bytes.at(0));
        QCOMPARE(selector % 10, 8u);
        interchange::ReadMeshOptions options;
        options.allowOpen = (selector / 10) % 2 == 1;
        options.maxTriangles = 200'000;
        QString error;
        const auto result = interchange::readMeshFromMemory(
            bytes.constData() + 1, std::size_t(bytes.size() - 1), "x3d", options, &error);
        QVERIFY2(result, qPrintable(name + QStringLiteral(": ") + error));
        QVERIFY(result->triangleCount > 0);
    }
}

QTEST_GUILESS_MAIN(TestX3d)
#include "tst_x3d.moc"
