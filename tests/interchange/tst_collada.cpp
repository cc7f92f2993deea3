// tst_interchange_collada: the project's own COLLADA reader (ColladaReader.h), called directly:
// what a closed cube gives, what makes COLLADA different (polygon kinds, input offsets, node
// transforms, instancing, units, mirroring, controllers), the fuzz seeds, hostile inputs that must
// stay fast, and the one-line errors, each naming its line and the offending text.
#include "ColladaReader.h"

#include "InterchangeTestSupport.h"

#include <interchange/MeshReader.h>

#include <Eigen/Geometry>

#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <optional>

using interchange::detail::ColladaMesh;
using interchange::detail::IndexedMesh;
using interchange::detail::looksLikeCollada;
using interchange::detail::parseCollada;
using testsupport::isOneLine;

namespace {

QByteArray document(const QByteArray& body, const QByteArray& asset = {}) {
    return QByteArray("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                      "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
                      "version=\"1.4.1\">\n") +
           asset + body + "</COLLADA>\n";
}

QByteArray geometries(const QByteArray& content) {
    return "  <library_geometries>\n" + content + "  </library_geometries>\n";
}

/// A source of `values` (count numbers, `stride` a element) named id.
QByteArray source(const QByteArray& id, const QByteArray& values, int stride) {
    const int count = int(values.simplified().split(' ').size());
    return "        <source id=\"" + id + "\">\n          <float_array id=\"" + id +
           "-array\" count=\"" + QByteArray::number(count) + "\">" + values +
           "</float_array>\n          <technique_common>\n            <accessor source=\"#" + id +
           "-array\" count=\"" + QByteArray::number(count / stride) + "\" stride=\"" +
           QByteArray::number(stride) + "\"/>\n          </technique_common>\n        </source>\n";
}

/// A geometry of `positions` (3 numbers a vertex) and the primitive elements `primitives` (which
/// name the vertices `#<id>-vertices`), `extraSources` beside.
QByteArray geometry(const QByteArray& id, const QByteArray& positions, const QByteArray& primitives,
                    const QByteArray& extraSources = {}) {
    return "    <geometry id=\"" + id + "\">\n      <mesh>\n" +
           source(id + "-positions", positions, 3) + extraSources + "        <vertices id=\"" + id +
           "-vertices\">\n          <input semantic=\"POSITION\" source=\"#" + id +
           "-positions\"/>\n        </vertices>\n" + primitives +
           "      </mesh>\n    </geometry>\n";
}

/// A unit cube, corners (0,0,0)-(1,1,1), six outward quads in a polylist, each face on its own
/// line of the <p>.
QByteArray cubeGeometry(const QByteArray& id = "cube") {
    return "    <geometry id=\"" + id + "\" name=\"" + id +
           "\">\n"
           "      <mesh>\n"
           "        <source id=\"" +
           id +
           "-positions\">\n"
           "          <float_array id=\"" +
           id +
           "-positions-array\" count=\"24\">\n"
           "            0 0 0  1 0 0  1 1 0  0 1 0\n"
           "            0 0 1  1 0 1  1 1 1  0 1 1\n"
           "          </float_array>\n"
           "          <technique_common>\n"
           "            <accessor source=\"#" +
           id +
           "-positions-array\" count=\"8\" stride=\"3\">\n"
           "              <param name=\"X\" type=\"float\"/>\n"
           "              <param name=\"Y\" type=\"float\"/>\n"
           "              <param name=\"Z\" type=\"float\"/>\n"
           "            </accessor>\n"
           "          </technique_common>\n"
           "        </source>\n"
           "        <vertices id=\"" +
           id +
           "-vertices\">\n"
           "          <input semantic=\"POSITION\" source=\"#" +
           id +
           "-positions\"/>\n"
           "        </vertices>\n"
           "        <polylist count=\"6\">\n"
           "          <input semantic=\"VERTEX\" source=\"#" +
           id +
           "-vertices\" offset=\"0\"/>\n"
           "          <vcount>4 4 4 4 4 4</vcount>\n"
           "          <p>\n"
           "            0 3 2 1\n"
           "            4 5 6 7\n"
           "            0 1 5 4\n"
           "            2 3 7 6\n"
           "            0 4 7 3\n"
           "            1 2 6 5\n"
           "          </p>\n"
           "        </polylist>\n"
           "      </mesh>\n"
           "    </geometry>\n";
}

QByteArray visualScene(const QByteArray& nodes) {
    return "  <library_visual_scenes>\n    <visual_scene id=\"scene\">\n" + nodes +
           "    </visual_scene>\n  </library_visual_scenes>\n  <scene>\n"
           "    <instance_visual_scene url=\"#scene\"/>\n  </scene>\n";
}

QByteArray node(const QByteArray& content, const QByteArray& id = "node") {
    return "      <node id=\"" + id + "\">\n" + content + "      </node>\n";
}

QByteArray instance(const QByteArray& geometryId = "cube") {
    return "        <instance_geometry url=\"#" + geometryId + "\"/>\n";
}

/// The cube in one node with `transforms` (and whatever else) before its instance.
QByteArray cubeDocument(const QByteArray& transforms = {}) {
    return document(geometries(cubeGeometry()) + visualScene(node(transforms + instance())));
}

std::optional<ColladaMesh> parse(const QByteArray& bytes, QString* error = nullptr,
                                 std::uint64_t maxTriangles = 1'000'000) {
    QString ignored;
    return parseCollada(bytes.constData(), std::size_t(bytes.size()), maxTriangles,
                        error ? error : &ignored);
}

Eigen::Vector3d vertex(const IndexedMesh& mesh, std::size_t v) {
    return {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
}

double signedVolume(const IndexedMesh& mesh) {
    double volume = 0.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        volume +=
            vertex(mesh, mesh.indices[t])
                .dot(vertex(mesh, mesh.indices[t + 1]).cross(vertex(mesh, mesh.indices[t + 2])));
    return volume / 6.0;
}

double area(const IndexedMesh& mesh) {
    double sum = 0.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Eigen::Vector3d a = vertex(mesh, mesh.indices[t]);
        sum += 0.5 * (vertex(mesh, mesh.indices[t + 1]) - a)
                         .cross(vertex(mesh, mesh.indices[t + 2]) - a)
                         .norm();
    }
    return sum;
}

Eigen::AlignedBox3d bounds(const IndexedMesh& mesh) {
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh.positions.size() / 3; ++v)
        box.extend(vertex(mesh, v));
    return box;
}

bool hasVertex(const IndexedMesh& mesh, const Eigen::Vector3d& p, double tolerance = 1e-5) {
    for (std::size_t v = 0; v < mesh.positions.size() / 3; ++v)
        if ((vertex(mesh, v) - p).norm() <= tolerance)
            return true;
    return false;
}

/// The 1-based line of the first occurrence of `marker`.
int lineOf(const QByteArray& text, const QByteArray& marker) {
    const qsizetype at = text.indexOf(marker);
    return at < 0 ? -1 : int(text.left(at).count('\n')) + 1;
}

QByteArray replaced(QByteArray text, const QByteArray& from, const QByteArray& to) {
    return text.replace(from, to);
}

QString sourceDir() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR");
}

/// A fuzz seed or finding without its first byte (the fuzzer's format selector).
QByteArray seedFile(const QString& path) {
    const QByteArray bytes = testsupport::readFile(path);
    return bytes.isEmpty() ? bytes : bytes.mid(1);
}

} // namespace

class TestCollada : public QObject {
    Q_OBJECT
private slots:
    void closedCube();
    void fuzzInputs_data();
    void fuzzInputs();
    void slowFindingFailsQuickly();
    void polylistMixedPolygons();
    void degeneratePolygonsSkipped();
    void trianglesWithOffsets();
    void normalsDroppedWhereAPositionHasSeveral();
    void normalsFromVertices();
    void nodeTransforms();
    void geometryInstancedTwice();
    void instanceNode();
    void noSceneReadsEveryGeometry();
    void unitAndUpAxis_data();
    void unitAndUpAxis();
    void mirroringKeepsOrientation_data();
    void mirroringKeepsOrientation();
    void stripsAndFans();
    void polygonsWithHoles();
    void linesSkipped();
    void skinReadInBindShape();
    void sharedNodesCountedOnce();
    void longChainsStayLinear();
    void sniffing();
    void errors_data();
    void errors();
    void publicApi_data();
    void publicApi();
    void publicApiFromFile();
    void publicApiErrors();
};

void TestCollada::closedCube() {
    QString error;
    const auto mesh = parse(cubeDocument(), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
    QCOMPARE(mesh->positions.size(), std::size_t(24)); // shared by POSITION index
    QVERIFY(mesh->normals.empty());
    QVERIFY(mesh->uv.empty());
    QCOMPARE(mesh->meshes, std::size_t(1));
    QCOMPARE(mesh->skippedPrimitives, std::size_t(0));
    QVERIFY2(mesh->warnings.isEmpty(), qPrintable(mesh->warnings.join(u'|')));
    QCOMPARE(mesh->metresPerUnit, 1.0);
    QCOMPARE(mesh->upAxis, 'Y');
    QVERIFY(std::abs(signedVolume(*mesh) - 1.0) < 1e-9); // outward, as the file winds it
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())));
}

void TestCollada::fuzzInputs_data() {
    QTest::addColumn<QString>("path");
    const QString corpus = sourceDir() + QStringLiteral("/tests/fuzz/corpus/fuzz_mesh/");
    QTest::newRow("cube_dae") << corpus + "cube_dae.seed";
    QTest::newRow("cube_dae_open") << corpus + "cube_dae_open.seed";
    const QStringList seeds =
        QDir(corpus).entryList({QStringLiteral("dae_*.seed")}, QDir::Files, QDir::Name);
    for (const QString& name : seeds)
        QTest::newRow(qPrintable(name)) << corpus + name;
}

void TestCollada::fuzzInputs() {
    // The seeds Assimp's importer read, the one it ran on for minutes, and this reader's own seeds
    // (each a feature): all read, quickly.
    QFETCH(QString, path);
    const QByteArray bytes = seedFile(path);
    QVERIFY2(!bytes.isEmpty(), qPrintable(path));
    QVERIFY(bytes.size() < 8192);
    QElapsedTimer timer;
    timer.start();
    QString error;
    const auto mesh = parse(bytes, &error, 200'000);
    QVERIFY2(timer.elapsed() < 1000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(mesh, qPrintable(error));
    QVERIFY(!mesh->indices.empty());
    for (std::uint32_t i : mesh->indices)
        QVERIFY(i < mesh->positions.size() / 3);
    QVERIFY(mesh->normals.empty() || mesh->normals.size() == mesh->positions.size());
    QVERIFY(mesh->uv.empty() || mesh->uv.size() == mesh->positions.size() / 3 * 2);
    if (path.contains(QLatin1String("cube_dae")))
        QCOMPARE(mesh->indices.size(), std::size_t(36));
    // Through the public API as fuzz_mesh reads it (the first byte: closed required or not).
    const QByteArray whole = testsupport::readFile(path);
    interchange::ReadMeshOptions options;
    options.allowOpen = (static_cast<unsigned char>(whole[0]) / 10) % 2 == 1;
    options.maxTriangles = 200'000;
    const auto result = interchange::readMeshFromMemory(
        bytes.constData(), std::size_t(bytes.size()), "dae", options, &error);
    QVERIFY2(result, qPrintable(error));
    QCOMPARE(result->triangleCount, mesh->indices.size() / 3);
}

void TestCollada::slowFindingFailsQuickly() {
    // The input Assimp ran on for minutes: the cube with a control character (0x1A) in its <p>,
    // which XML does not allow. It fails at once, naming the line and the character.
    const QByteArray bytes =
        seedFile(sourceDir() + QStringLiteral("/tests/fuzz/findings/fuzz_mesh/dae_slow.bin"));
    QVERIFY(!bytes.isEmpty());
    QElapsedTimer timer;
    timer.start();
    QString error;
    QVERIFY(!parse(bytes, &error, 200'000));
    QVERIFY2(timer.elapsed() < 1000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(isOneLine(error), qPrintable(error));
    QVERIFY2(error.startsWith(
                 QStringLiteral("line %1: not well-formed XML").arg(lineOf(bytes, "\x1a</p>"))),
             qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("control character 0x1a")), qPrintable(error));
    for (const QChar c : error)
        QVERIFY(c.unicode() >= 0x20);
}

void TestCollada::polylistMixedPolygons() {
    // A triangle, a square and a convex pentagon in z = 0, one polylist: 1 + 2 + 3 triangles that
    // cover each polygon (areas 0.5, 1 and 3), in the file's winding (+z).
    const QByteArray positions = "0 0 0  1 0 0  0 1 0   "
                                 "2 0 0  3 0 0  3 1 0  2 1 0   "
                                 "4 0 0  6 0 0  6 1 0  5 2 0  4 1 0";
    const QByteArray polylist = "        <polylist count=\"3\">\n"
                                "          <input semantic=\"VERTEX\" source=\"#g-vertices\" "
                                "offset=\"0\"/>\n"
                                "          <vcount>3 4 5</vcount>\n"
                                "          <p>0 1 2  3 4 5 6  7 8 9 10 11</p>\n"
                                "        </polylist>\n";
    QString error;
    const auto mesh = parse(
        document(geometries(geometry("g", positions, polylist)) + visualScene(node(instance("g")))),
        &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(18));
    QCOMPARE(mesh->positions.size(), std::size_t(36));
    QVERIFY(std::abs(area(*mesh) - 4.5) < 1e-9);
    // Each triangle within one polygon, facing +z.
    for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
        auto polygonOf = [](std::uint32_t v) { return v < 3 ? 0 : v < 7 ? 1 : 2; };
        QCOMPARE(polygonOf(mesh->indices[t]), polygonOf(mesh->indices[t + 1]));
        QCOMPARE(polygonOf(mesh->indices[t]), polygonOf(mesh->indices[t + 2]));
        const Eigen::Vector3d a = vertex(*mesh, mesh->indices[t]);
        const Eigen::Vector3d n = (vertex(*mesh, mesh->indices[t + 1]) - a)
                                      .cross(vertex(*mesh, mesh->indices[t + 2]) - a);
        QVERIFY(n.z() > 0.0);
    }
}

void TestCollada::degeneratePolygonsSkipped() {
    const QByteArray polylist = "        <polylist count=\"4\">\n"
                                "          <input semantic=\"VERTEX\" source=\"#g-vertices\" "
                                "offset=\"0\"/>\n"
                                "          <vcount>3 2 1 4</vcount>\n"
                                "          <p>0 1 2  0 1  2  0 1 3 2</p>\n"
                                "        </polylist>\n";
    QString error;
    const auto mesh =
        parse(document(geometries(geometry("g", "0 0 0  1 0 0  0 1 0  1 1 0", polylist)) +
                       visualScene(node(instance("g")))),
              &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(9));
    QCOMPARE(mesh->skippedPrimitives, std::size_t(2));
    QVERIFY2(
        mesh->warnings.join(u'|').contains(QLatin1String("2 polygons or strips have fewer than 3")),
        qPrintable(mesh->warnings.join(u'|')));
}

void TestCollada::trianglesWithOffsets() {
    // VERTEX, NORMAL and TEXCOORD at offsets 0, 1, 2 (a corner is three indices): a square of two
    // triangles whose corners all name normal 1 and each its own uv. Every position has one normal
    // and one uv: both are kept, per vertex.
    const QByteArray extra =
        source("g-normals", "0 0 -1  0 0 1", 3) + source("g-uv", "0 0  1 0  1 1  0 1", 2);
    const QByteArray triangles =
        "        <triangles count=\"2\">\n"
        "          <input semantic=\"VERTEX\" source=\"#g-vertices\" offset=\"0\"/>\n"
        "          <input semantic=\"NORMAL\" source=\"#g-normals\" offset=\"1\"/>\n"
        "          <input semantic=\"TEXCOORD\" source=\"#g-uv\" offset=\"2\" set=\"0\"/>\n"
        "          <input semantic=\"TEXCOORD\" source=\"#g-normals\" offset=\"1\" set=\"1\"/>\n"
        "          <p>0 1 3  1 1 2  2 1 1   0 1 3  2 1 1  3 1 0</p>\n"
        "        </triangles>\n";
    QString error;
    const auto mesh =
        parse(document(geometries(geometry("g", "0 1 0  1 1 0  1 0 0  0 0 0", triangles, extra)) +
                       visualScene(node(instance("g")))),
              &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->positions.size(), std::size_t(12));
    QCOMPARE(mesh->indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})); // the file's winding
    QCOMPARE(mesh->normals.size(), std::size_t(12));
    for (std::size_t v = 0; v < 4; ++v)
        QCOMPARE(Eigen::Vector3d(mesh->normals[3 * v], mesh->normals[3 * v + 1],
                                 mesh->normals[3 * v + 2]),
                 Eigen::Vector3d(0, 0, 1));
    // uv: position 0 -> uv 3 (0 1), 1 -> uv 2 (1 1), 2 -> uv 1 (1 0), 3 -> uv 0 (0 0).
    QCOMPARE(mesh->uv, (std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}));
    QVERIFY(hasVertex(*mesh, {1, 0, 0}));
}

void TestCollada::normalsDroppedWhereAPositionHasSeveral() {
    // A cube with a normal per face: each corner position has three different normals. The output
    // shares vertices by position, so the normals are dropped (the integrator computes them).
    QByteArray cube = cubeGeometry();
    cube.replace("offset=\"0\"/>\n", "offset=\"0\"/>\n          <input semantic=\"NORMAL\" "
                                     "source=\"#n\" offset=\"1\"/>\n");
    cube.replace("            0 3 2 1\n            4 5 6 7\n            0 1 5 4\n"
                 "            2 3 7 6\n            0 4 7 3\n            1 2 6 5\n",
                 "0 0 3 0 2 0 1 0  4 1 5 1 6 1 7 1  0 2 1 2 5 2 4 2\n"
                 "2 3 3 3 7 3 6 3  0 4 4 4 7 4 3 4  1 5 2 5 6 5 5 5\n");
    cube.replace("        <vertices",
                 source("n", "0 0 -1  0 0 1  0 -1 0  0 1 0  -1 0 0  1 0 0", 3) +
                     "        <vertices");
    QString error;
    const auto mesh = parse(document(geometries(cube) + visualScene(node(instance()))), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
    QCOMPARE(mesh->positions.size(), std::size_t(24));
    QVERIFY(mesh->normals.empty());
    QVERIFY(std::abs(signedVolume(*mesh) - 1.0) < 1e-9);
}

void TestCollada::normalsFromVertices() {
    // NORMAL in <vertices>: one per position by construction, kept (turned with the node).
    QByteArray g =
        geometry("g", "0 0 0  1 0 0  0 1 0",
                 "        <triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#g-vertices\" "
                 "offset=\"0\"/><p>0 1 2</p></triangles>\n",
                 source("g-normals", "0 0 1  0 0 1  0 0 1", 3));
    g.replace("-positions\"/>\n        </vertices>",
              "-positions\"/>\n          <input semantic=\"NORMAL\" source=\"#g-normals\"/>\n"
              "        </vertices>");
    QString error;
    const auto mesh =
        parse(document(geometries(g) +
                       visualScene(node("        <rotate>1 0 0 90</rotate>\n" + instance("g")))),
              &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->normals.size(), std::size_t(9));
    // z turned 90 degrees about x: -y.
    QVERIFY(std::abs(mesh->normals[0]) < 1e-6 && std::abs(mesh->normals[1] + 1.0) < 1e-6 &&
            std::abs(mesh->normals[2]) < 1e-6);
}

void TestCollada::nodeTransforms() {
    // A parent with translate, rotate and scale (applied in document order) over a child with a
    // matrix (written row by row): world = T R S M.
    const QByteArray g = geometry("g", "1 0 0  0 1 0  0 0 1",
                                  "        <triangles count=\"1\"><input semantic=\"VERTEX\" "
                                  "source=\"#g-vertices\" offset=\"0\"/><p>0 1 2</p>"
                                  "</triangles>\n");
    const QByteArray child = "        <node id=\"child\">\n"
                             "          <matrix>1 0 0 10  0 1 0 0  0 0 1 0  0 0 0 1</matrix>\n"
                             "          <instance_geometry url=\"#g\"/>\n"
                             "        </node>\n";
    const QByteArray parent = "        <translate>1 2 3</translate>\n"
                              "        <rotate>0 0 1 90</rotate>\n"
                              "        <scale>2 2 2</scale>\n" +
                              child;
    QString error;
    const auto mesh = parse(document(geometries(g) + visualScene(node(parent, "parent"))), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->positions.size(), std::size_t(9));
    // (1,0,0): M (11,0,0), S (22,0,0), R (0,22,0), T (1,24,3).
    QVERIFY(hasVertex(*mesh, {1, 24, 3}));
    // (0,1,0): M (10,1,0), S (20,2,0), R (-2,20,0), T (-1,22,3).
    QVERIFY(hasVertex(*mesh, {-1, 22, 3}));
    // (0,0,1): M (10,0,1), S (20,0,2), R (0,20,2), T (1,22,5).
    QVERIFY(hasVertex(*mesh, {1, 22, 5}));
    QCOMPARE(mesh->meshes, std::size_t(1));
}

void TestCollada::geometryInstancedTwice() {
    const QByteArray nodes =
        node(instance(), "a") + node("        <translate>5 0 0</translate>\n" + instance(), "b");
    QString error;
    const auto mesh = parse(document(geometries(cubeGeometry()) + visualScene(nodes)), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(72));
    QCOMPARE(mesh->positions.size(), std::size_t(48));
    QCOMPARE(mesh->meshes, std::size_t(2));
    QVERIFY(std::abs(signedVolume(*mesh) - 2.0) < 1e-9);
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(6, 1, 1))));
}

void TestCollada::instanceNode() {
    // A node of <library_nodes> (after the scene in the file) placed by <instance_node>, and a node
    // of the scene itself instanced by another.
    const QByteArray library = "  <library_nodes>\n"
                               "    <node id=\"lib\">\n"
                               "      <translate>0 0 10</translate>\n"
                               "      <instance_geometry url=\"#cube\"/>\n"
                               "    </node>\n"
                               "  </library_nodes>\n";
    const QByteArray nodes =
        node("        <translate>100 0 0</translate>\n"
             "        <instance_node url=\"#lib\"/>\n",
             "placed") +
        node("        <translate>0 50 0</translate>\n        <instance_node url=\"#placed\"/>\n",
             "again");
    QString error;
    const auto mesh =
        parse(document(geometries(cubeGeometry()) + visualScene(nodes) + library), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(72));
    QCOMPARE(mesh->meshes, std::size_t(2));
    QVERIFY(hasVertex(*mesh, {100, 0, 10}));
    QVERIFY(hasVertex(*mesh, {101, 51, 11}));
}

void TestCollada::noSceneReadsEveryGeometry() {
    QByteArray second = cubeGeometry("second");
    second.replace("0 0 0  1 0 0  1 1 0  0 1 0\n            0 0 1  1 0 1  1 1 1  0 1 1",
                   "3 0 0  4 0 0  4 1 0  3 1 0\n            3 0 1  4 0 1  4 1 1  3 1 1");
    // A scene element that instantiates no visual scene counts as none.
    QString error;
    const auto mesh =
        parse(document(geometries(cubeGeometry() + second) + "  <scene>\n  </scene>\n"), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(72));
    QCOMPARE(mesh->meshes, std::size_t(2));
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(4, 1, 1))));
}

void TestCollada::unitAndUpAxis_data() {
    QTest::addColumn<QByteArray>("asset");
    QTest::addColumn<double>("metres");
    QTest::addColumn<char>("up");
    QTest::newRow("none") << QByteArray() << 1.0 << 'Y';
    QTest::newRow("cm z-up") << QByteArray("  <asset>\n    <unit name=\"centimeter\" "
                                           "meter=\"0.01\"/>\n    <up_axis>Z_UP</up_axis>\n"
                                           "  </asset>\n")
                             << 0.01 << 'Z';
    QTest::newRow("inch x-up") << QByteArray("  <asset><unit meter=\"0.0254\"/><up_axis> X_UP "
                                             "</up_axis></asset>\n")
                               << 0.0254 << 'X';
    QTest::newRow("unit without meter")
        << QByteArray("  <asset><unit name=\"meter\"/></asset>\n") << 1.0 << 'Y';
    // A node's own asset is not the document's.
    QTest::newRow("node asset ignored")
        << QByteArray("  <asset><up_axis>Y_UP</up_axis></asset>\n  <library_nodes><node "
                      "id=\"x\"><asset><up_axis>Z_UP</up_axis><unit meter=\"7\"/></asset>"
                      "</node></library_nodes>\n")
        << 1.0 << 'Y';
}

void TestCollada::unitAndUpAxis() {
    QFETCH(QByteArray, asset);
    QFETCH(double, metres);
    QFETCH(char, up);
    QString error;
    const auto mesh =
        parse(document(geometries(cubeGeometry()) + visualScene(node(instance())), asset), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->metresPerUnit, metres);
    QCOMPARE(mesh->upAxis, up);
    // Positions stay in the file's unit and axes.
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())));
}

void TestCollada::mirroringKeepsOrientation_data() {
    QTest::addColumn<QByteArray>("transforms");
    QTest::addColumn<double>("volume"); // |det| of the transform: the cube's volume
    QTest::newRow("scale -1 1 1") << QByteArray("        <scale>-1 1 1</scale>\n") << 1.0;
    QTest::newRow("mirror matrix")
        << QByteArray("        <matrix>1 0 0 0  0 -1 0 0  0 0 1 0  0 0 0 1</matrix>\n") << 1.0;
    QTest::newRow("two mirrors") << QByteArray("        <scale>-1 1 1</scale>\n"
                                               "        <scale>1 -2 1</scale>\n")
                                 << 2.0;
    QTest::newRow("mirror and turn") << QByteArray("        <rotate>1 1 0 33</rotate>\n"
                                                   "        <scale>1 1 -3</scale>\n")
                                     << 3.0;
}

void TestCollada::mirroringKeepsOrientation() {
    // A mirroring transform turns the winding: the surface must stay outward (positive volume).
    QFETCH(QByteArray, transforms);
    QFETCH(double, volume);
    QString error;
    const auto mesh = parse(cubeDocument(transforms), &error);
    QVERIFY2(mesh, qPrintable(error));
    const double signedVolumeRead = signedVolume(*mesh);
    QVERIFY2(std::abs(signedVolumeRead - volume) < 1e-5,
             qPrintable(QString::number(signedVolumeRead)));
}

void TestCollada::stripsAndFans() {
    // A strip of four corners (a square, two triangles) and a fan of five (three triangles), all
    // wound to face +z, the strip's second triangle turned back as the format says.
    const QByteArray primitives =
        "        <tristrips count=\"2\">\n"
        "          <input semantic=\"VERTEX\" source=\"#g-vertices\" offset=\"0\"/>\n"
        "          <p>0 1 3 2</p>\n"
        "          <p>0 1</p>\n"
        "        </tristrips>\n"
        "        <trifans count=\"1\">\n"
        "          <input semantic=\"VERTEX\" source=\"#g-vertices\" offset=\"0\"/>\n"
        "          <p>4 5 6 7 8</p>\n"
        "        </trifans>\n";
    QString error;
    const auto mesh = parse(document(geometries(geometry("g",
                                                         "0 0 0  1 0 0  1 1 0  0 1 0   "
                                                         "5 0 0  7 0 0  7 1 0  6 2 0  5 1 0",
                                                         primitives)) +
                                     visualScene(node(instance("g")))),
                            &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(15));
    QCOMPARE(mesh->skippedPrimitives, std::size_t(1)); // the strip of two corners
    QVERIFY(std::abs(area(*mesh) - 4.0) < 1e-9);
    for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
        const Eigen::Vector3d a = vertex(*mesh, mesh->indices[t]);
        const Eigen::Vector3d n = (vertex(*mesh, mesh->indices[t + 1]) - a)
                                      .cross(vertex(*mesh, mesh->indices[t + 2]) - a);
        QVERIFY2(n.z() > 0.0, qPrintable(QString::number(t / 3)));
    }
}

void TestCollada::polygonsWithHoles() {
    const QByteArray primitives =
        "        <polygons count=\"2\">\n"
        "          <input semantic=\"VERTEX\" source=\"#g-vertices\" offset=\"0\"/>\n"
        "          <p>0 1 2 3</p>\n"
        "          <ph><p>4 5 6 7</p><h>8 9 10</h></ph>\n"
        "        </polygons>\n";
    QString error;
    const auto mesh = parse(document(geometries(geometry("g",
                                                         "0 0 0  1 0 0  1 1 0  0 1 0   "
                                                         "0 0 1  4 0 1  4 4 1  0 4 1   "
                                                         "1 1 1  2 1 1  1 2 1",
                                                         primitives)) +
                                     visualScene(node(instance("g")))),
                            &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(12));
    QVERIFY(std::abs(area(*mesh) - 17.0) < 1e-9); // the outer polygon whole
    QVERIFY2(mesh->warnings.join(u'|').contains(QLatin1String("holes")),
             qPrintable(mesh->warnings.join(u'|')));
}

void TestCollada::linesSkipped() {
    QByteArray cube = cubeGeometry();
    cube.replace("      </mesh>", "        <lines count=\"1\"><input semantic=\"VERTEX\" "
                                  "source=\"#cube-vertices\" offset=\"0\"/><p>0 6</p></lines>\n"
                                  "      </mesh>");
    QString error;
    const auto mesh = parse(document(geometries(cube) + visualScene(node(instance()))), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
    QCOMPARE(mesh->skippedPrimitives, std::size_t(1));
    QVERIFY2(mesh->warnings.join(u'|').contains(QLatin1String("<lines>")),
             qPrintable(mesh->warnings.join(u'|')));
}

void TestCollada::skinReadInBindShape() {
    // An <instance_controller>: its skin's source geometry, placed by its bind shape matrix (and
    // the node's transform); joints are not applied.
    const QByteArray controllers =
        "  <library_controllers>\n"
        "    <controller id=\"skin\">\n"
        "      <skin source=\"#cube\">\n"
        "        <bind_shape_matrix>1 0 0 0  0 1 0 0  0 0 1 10  0 0 0 1</bind_shape_matrix>\n"
        "        <joints><input semantic=\"JOINT\" source=\"#nothing\"/></joints>\n"
        "      </skin>\n"
        "    </controller>\n"
        "  </library_controllers>\n";
    const QByteArray nodes =
        node("        <translate>3 0 0</translate>\n"
             "        <instance_controller url=\"#skin\"><skeleton>#root</skeleton>"
             "</instance_controller>\n");
    QString error;
    const auto mesh =
        parse(document(geometries(cubeGeometry()) + controllers + visualScene(nodes)), &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(36));
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d(3, 0, 10), Eigen::Vector3d(4, 1, 11))));
    QVERIFY2(mesh->warnings.join(u'|').contains(QLatin1String("1 skin read in the bind shape")),
             qPrintable(mesh->warnings.join(u'|')));
}

void TestCollada::sharedNodesCountedOnce() {
    // 60 levels of nodes, each instancing the next twice: 2^60 instances of a cube. The count is
    // memoized, so the limit is found at once, before anything is built. The same tree over a
    // geometry of lines only: no triangles, also at once.
    auto tree = [](const QByteArray& geometryId) {
        QByteArray library = "  <library_nodes>\n";
        for (int level = 0; level < 60; ++level) {
            const QByteArray next =
                level == 59 ? QByteArray() : "n" + QByteArray::number(level + 1);
            library += "    <node id=\"n" + QByteArray::number(level) + "\">";
            if (next.isEmpty())
                library += "<instance_geometry url=\"#" + geometryId + "\"/>";
            else
                library += "<translate>1 0 0</translate><instance_node url=\"#" + next +
                           "\"/><instance_node url=\"#" + next + "\"/>";
            library += "</node>\n";
        }
        return library + "  </library_nodes>\n";
    };
    const QByteArray lines = geometry("lines", "0 0 0  1 0 0",
                                      "        <lines count=\"1\"><input semantic=\"VERTEX\" "
                                      "source=\"#lines-vertices\" offset=\"0\"/><p>0 1</p>"
                                      "</lines>\n");
    QElapsedTimer timer;
    timer.start();
    QString error;
    QVERIFY(!parse(document(geometries(cubeGeometry()) + tree("cube") +
                            visualScene(node("        <instance_node url=\"#n0\"/>\n"))),
                   &error, 20'000'000));
    QVERIFY2(error.contains(QLatin1String("more than 20000000 triangles")), qPrintable(error));
    QVERIFY(isOneLine(error));
    QVERIFY(!parse(document(geometries(lines) + tree("lines") +
                            visualScene(node("        <instance_node url=\"#n0\"/>\n"))),
                   &error));
    QVERIFY2(error.startsWith(QLatin1String("no triangles: ")), qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("1 line element or")), qPrintable(error));
    QVERIFY2(timer.elapsed() < 1000, qPrintable(QString::number(timer.elapsed())));
}

void TestCollada::longChainsStayLinear() {
    // 2^10 instances of a chain of 200 nodes that each hold only the next, over one triangle: the
    // emission jumps over the chain, so the work follows the 1024 triangles, not 1024 x 200 visits
    // (a fuzzer's slow input otherwise). The chain's transforms still apply: each adds 1 in x.
    QByteArray library = "  <library_nodes>\n";
    for (int level = 0; level < 10; ++level)
        library += "    <node id=\"d" + QByteArray::number(level) + "\"><instance_node url=\"#" +
                   (level == 9 ? QByteArray("c0") : "d" + QByteArray::number(level + 1)) +
                   "\"/><instance_node url=\"#" +
                   (level == 9 ? QByteArray("c0") : "d" + QByteArray::number(level + 1)) +
                   "\"/></node>\n";
    for (int link = 0; link < 200; ++link)
        library +=
            "    <node id=\"c" + QByteArray::number(link) + "\"><translate>1 0 0</translate>" +
            (link == 199 ? QByteArray("<instance_geometry url=\"#g\"/>")
                         : "<instance_node url=\"#c" + QByteArray::number(link + 1) + "\"/>") +
            "</node>\n";
    library += "  </library_nodes>\n";
    const QByteArray g = geometry("g", "0 0 0  1 0 0  0 1 0",
                                  "        <triangles count=\"1\"><input semantic=\"VERTEX\" "
                                  "source=\"#g-vertices\" offset=\"0\"/><p>0 1 2</p>"
                                  "</triangles>\n");
    QString error;
    const auto mesh = parse(document(geometries(g) + library +
                                     visualScene(node("        <instance_node url=\"#d0\"/>\n"))),
                            &error);
    QVERIFY2(mesh, qPrintable(error));
    QCOMPARE(mesh->indices.size(), std::size_t(3 * 1024));
    QCOMPARE(mesh->meshes, std::size_t(1024));
    QVERIFY(hasVertex(*mesh, {200, 0, 0}));
    QVERIFY(hasVertex(*mesh, {201, 0, 0}));
    QVERIFY(bounds(*mesh).isApprox(
        Eigen::AlignedBox3d(Eigen::Vector3d(200, 0, 0), Eigen::Vector3d(201, 1, 0))));
}

void TestCollada::sniffing() {
    const QByteArray cube = cubeDocument();
    QVERIFY(looksLikeCollada(cube.constData(), std::size_t(cube.size())));
    const QByteArray prefixed = "<?xml version=\"1.0\"?><c:COLLADA xmlns:c=\"x\"></c:COLLADA>";
    QVERIFY(looksLikeCollada(prefixed.constData(), std::size_t(prefixed.size())));
    const QByteArray x3d = "<?xml version=\"1.0\"?><X3D><Scene/></X3D>";
    QVERIFY(!looksLikeCollada(x3d.constData(), std::size_t(x3d.size())));
    const QByteArray text = "# COLLADA notes\nv 1 2 3\n";
    QVERIFY(!looksLikeCollada(text.constData(), std::size_t(text.size())));
    QVERIFY(!looksLikeCollada("", 0));
    QByteArray late(2000, ' ');
    late += "<COLLADA>";
    QVERIFY(!looksLikeCollada(late.constData(), std::size_t(late.size()))); // beyond the first KB
}

void TestCollada::errors_data() {
    // Each malformed input, the line (of `marker`; 0: none named) and the facts its one-line
    // message must name.
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QByteArray>("marker");
    QTest::addColumn<QStringList>("facts");
    QTest::addColumn<qulonglong>("maxTriangles");
    const QByteArray cube = cubeDocument();
    const qulonglong many = 1'000'000;
    auto row = [&](const char* name, const QByteArray& bytes, const QByteArray& marker,
                   const QStringList& facts, qulonglong maxTriangles = 1'000'000) {
        QTest::newRow(name) << bytes << marker << facts << maxTriangles;
    };

    row("not XML", "this is not XML at all\n", "this", {"not well-formed XML"});
    row("binary", QByteArray("\x00\x01\x02\xff\xfe", 5), {}, {"not well-formed XML"});
    row("empty", {}, {}, {"the file is empty"});
    row("no COLLADA root", "<?xml version=\"1.0\"?>\n<X3D>\n<Scene/>\n</X3D>\n", "<X3D>",
        {"<X3D>", "not a COLLADA file"});
    row("cut short", cube.left(cube.indexOf("<vcount>")), {}, {"not well-formed XML"});
    row("p index out of range", replaced(cube, "4 5 6 7\n", "4 5 6 9\n"), "4 5 6 9",
        {"index 9", "VERTEX", "8 elements", "'cube-positions'"});
    row("negative index", replaced(cube, "4 5 6 7\n", "4 5 -6 7\n"), "4 5 -6 7",
        {"'-6'", "negative"});
    row("index not a number", replaced(cube, "4 5 6 7\n", "4 5 six 7\n"), "4 5 six",
        {"'six'", "<p>", "not a whole number"});
    row("float_array shorter than its count", replaced(cube, "  0 1 1\n", "  0 1\n"),
        "<float_array", {"holds 23 numbers", "count says 24", "'cube-positions-array'"});
    row("accessor past its array",
        replaced(cube, "count=\"8\" stride=\"3\"", "count=\"9\" stride=\"3\""), "<accessor",
        {"reaches number 27", "holds 24", "'cube-positions'"});
    row("accessor offset past its array",
        replaced(cube, "count=\"8\" stride=\"3\"", "count=\"8\" stride=\"3\" offset=\"1\""),
        "<accessor", {"offset 1", "reaches number 25"});
    row("accessor stride too short",
        replaced(cube, "count=\"8\" stride=\"3\"", "count=\"8\" stride=\"2\""), "<accessor",
        {"stride 2", "POSITION"});
    row("non-numeric number", replaced(cube, "1 1 1  0 1 1", "1 abc 1  0 1 1"), "abc",
        {"'abc'", "'cube-positions-array'", "not a number"});
    row("infinite number", replaced(cube, "1 1 1  0 1 1", "1 1e39 1  0 1 1"), "1e39",
        {"'1e39'", "beyond the range of a float"});
    row("nan in float_array", replaced(cube, "1 1 1  0 1 1", "1 nan 1  0 1 1"), "nan",
        {"'nan'", "not a finite number"});
    row("instance url to nothing", replaced(cube, "url=\"#cube\"", "url=\"#nothing\""), "#nothing",
        {"'#nothing'", "names no <geometry>"});
    row("instance url to another file", replaced(cube, "url=\"#cube\"", "url=\"other.dae#cube\""),
        "other.dae", {"'other.dae#cube'", "another file"});
    row("visual scene to nothing", replaced(cube, "url=\"#scene\"", "url=\"#elsewhere\""),
        "#elsewhere", {"'#elsewhere'", "<visual_scene>"});
    row("instance_node to nothing",
        replaced(cube, "<instance_geometry url=\"#cube\"/>", "<instance_node url=\"#nobody\"/>"),
        "#nobody", {"'#nobody'", "names no <node>"});
    row("instance_controller to nothing",
        replaced(cube, "<instance_geometry url=\"#cube\"/>", "<instance_controller url=\"#rig\"/>"),
        "#rig", {"'#rig'", "names no <controller>"});
    {
        const QByteArray cycle =
            document(geometries(cubeGeometry()) +
                     "  <library_nodes>\n"
                     "    <node id=\"a\"><instance_node url=\"#b\"/></node>\n"
                     "    <node id=\"b\"><node id=\"c\"><instance_node url=\"#a\"/></node></node>\n"
                     "  </library_nodes>\n" +
                     visualScene(node("        <instance_node url=\"#a\"/>\n")));
        row("instance_node cycle", cycle, "url=\"#a\"/></node></node>", {"cycle", "'a'", "'#a'"});
    }
    {
        const QByteArray self =
            document(geometries(cubeGeometry()) +
                     "  <library_controllers>\n    <controller id=\"k\"><skin "
                     "source=\"#k\"/></controller>\n  </library_controllers>\n" +
                     visualScene(node("        <instance_controller url=\"#k\"/>\n")));
        row("controller cycle", self, "<skin", {"controller 'k'", "leads back to itself"});
    }
    row("geometry over maxTriangles", cube, "<geometry id=\"cube\"",
        {"geometry 'cube'", "more than 11 triangles"}, 11);
    row("scene over maxTriangles",
        document(geometries(cubeGeometry()) + visualScene(node(instance() + instance()))),
        "<instance_visual_scene", {"more than 20 triangles"}, 20);
    row("triangles count over its p",
        document(geometries(geometry("g", "0 0 0  1 0 0  0 1 0",
                                     "        <triangles count=\"1000000000\"><input "
                                     "semantic=\"VERTEX\" source=\"#g-vertices\" offset=\"0\"/>"
                                     "<p>0 1 2</p></triangles>\n")) +
                 visualScene(node(instance("g")))),
        "<triangles", {"count='1000000000'", "needs 3000000000 indices", "holds 3"}, many);
    row("vcount over its p", replaced(cube, "4 4 4 4 4 4", "4 4 4 4 4 5"), "<polylist",
        {"25 corners", "holds 24"});
    row("polygon p not whole corners",
        document(geometries(geometry("g", "0 0 0  1 0 0  0 1 0",
                                     "        <polygons count=\"1\">\n"
                                     "          <input semantic=\"VERTEX\" source=\"#g-vertices\" "
                                     "offset=\"0\"/>\n"
                                     "          <input semantic=\"NORMAL\" source=\"#g-positions\" "
                                     "offset=\"1\"/>\n"
                                     "          <p>0 0 1 1 2</p>\n"
                                     "        </polygons>\n")) +
                 visualScene(node(instance("g")))),
        "<p>0 0 1 1 2", {"holds 5 indices", "multiple of 2"});
    row("no VERTEX input", replaced(cube, "semantic=\"VERTEX\"", "semantic=\"VERTEXX\""),
        "<polylist", {"<polylist>", "no VERTEX input"});
    row("NaN in a matrix",
        cubeDocument("        <matrix>\n1 0 0 0\n0 nan 0 0\n0 0 1 0\n0 0 0 1</matrix>\n"), "0 nan",
        {"'nan'", "<matrix>", "not a finite number"});
    row("matrix of 15 numbers",
        cubeDocument("        <matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0</matrix>\n"), "<matrix>",
        {"<matrix>", "holds 15 numbers, not 16"});
    row("translate of 2 numbers", cubeDocument("        <translate>1 2</translate>\n"),
        "<translate>", {"<translate>", "holds 2 numbers, not 3"});
    row("transform beyond floats",
        cubeDocument("        <scale>1e300 1 1</scale>\n        <scale>1e300 1 1</scale>\n"),
        "<node id=\"node\"", {"'node'", "not finite"});
    row("vertex beyond floats",
        cubeDocument("        <scale>1e38 1 1</scale>\n        "
                     "<translate>10 0 0</translate>\n"),
        "<instance_geometry", {"'cube'", "beyond the range of a float"});
    row("unit meter zero",
        document(geometries(cubeGeometry()) + visualScene(node(instance())),
                 "  <asset>\n    <unit meter=\"0\"/>\n  </asset>\n"),
        "<unit", {"<unit meter='0'>", "positive"});
    row("unit meter not a number",
        document(geometries(cubeGeometry()) + visualScene(node(instance())),
                 "  <asset>\n    <unit meter=\"one\"/>\n  </asset>\n"),
        "<unit", {"'one'"});
    row("unit meter infinite",
        document(geometries(cubeGeometry()) + visualScene(node(instance())),
                 "  <asset>\n    <unit meter=\"inf\"/>\n  </asset>\n"),
        "<unit", {"'inf'"});
    row("unknown up axis",
        document(geometries(cubeGeometry()) + visualScene(node(instance())),
                 "  <asset>\n    <up_axis>W_UP</up_axis>\n  </asset>\n"),
        "<up_axis", {"'W_UP'", "X_UP, Y_UP or Z_UP"});
    row("count attribute not a number", replaced(cube, "count=\"8\"", "count=\"eight\""),
        "<accessor", {"<accessor count='eight'>", "not a whole number"});
    {
        QByteArray deep = cube;
        deep.replace("  <library_geometries>",
                     QByteArray("  ").append(QByteArray("<extra>").repeated(300)) +
                         QByteArray("</extra>").repeated(300) + "\n  <library_geometries>");
        row("elements nested too deeply", deep, "<extra>", {"deeper than 256 levels"});
    }
    {
        QByteArray library = "  <library_nodes>\n";
        for (int k = 0; k < 300; ++k)
            library += "    <node id=\"c" + QByteArray::number(k) + "\"><instance_node url=\"#c" +
                       QByteArray::number(k + 1) + "\"/></node>\n";
        library += "    <node id=\"c300\"><instance_geometry url=\"#cube\"/></node>\n"
                   "  </library_nodes>\n";
        const QByteArray chain =
            document(geometries(cubeGeometry()) + library +
                     visualScene(node("        <instance_node url=\"#c0\"/>\n")));
        row("instance_node chain too deep", chain, "<node id=\"c255\"",
            {"'c255'", "deeper than 256 levels"});
    }
    {
        QByteArray attributes;
        for (int k = 0; k < 300; ++k)
            attributes += " a" + QByteArray::number(k) + "=\"1\"";
        row("too many attributes",
            replaced(cube, "<node id=\"node\">", "<node id=\"node\"\n" + attributes + ">"),
            "<node id=\"node\"", {"more than 256 attributes"});
        QByteArray namespaces[2];
        for (int k = 0; k < 300; ++k)
            namespaces[k % 2] += " xmlns:n" + QByteArray::number(k) + "=\"urn:x\"";
        row("too many namespaces",
            replaced(replaced(cube, "<visual_scene id=\"scene\">",
                              "<visual_scene id=\"scene\"" + namespaces[0] + ">"),
                     "<node id=\"node\">", "<node id=\"node\"" + namespaces[1] + ">"),
            "<node id=\"node\"", {"more than 256 XML namespaces"});
        row("entities",
            "<?xml version=\"1.0\"?>\n<!DOCTYPE COLLADA [\n<!ENTITY a \"0 0 0 0 0 0 0 0\">\n"
            "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\">\n]>\n" +
                replaced(cube, "0 0 0  1 0 0  1 1 0  0 1 0", "&b;&b;&b;")
                    .mid(cube.indexOf('\n') + 1),
            "]>", {"entities", "<!ENTITY>"});
    }
    row("no triangles: lines only",
        document(geometries(geometry("g", "0 0 0  1 0 0",
                                     "        <lines count=\"1\"><input semantic=\"VERTEX\" "
                                     "source=\"#g-vertices\" offset=\"0\"/><p>0 1</p></lines>\n")) +
                 visualScene(node(instance("g")))),
        {},
        {"no triangles: ", "none in the 1 geometry the scene uses",
         "1 line element or degenerate"});
    row("no triangles: no geometry", document(visualScene(node({}))), {},
        {"no triangles: ", "no <geometry>"});
    row("no triangles: scene without geometry",
        document(geometries(cubeGeometry()) + visualScene(node({}))), {},
        {"no triangles: ", "visual scene 'scene'", "instantiates no geometry", "1 <geometry>"});
}

void TestCollada::errors() {
    QFETCH(QByteArray, bytes);
    QFETCH(QByteArray, marker);
    QFETCH(QStringList, facts);
    QFETCH(qulonglong, maxTriangles);
    QElapsedTimer timer;
    timer.start();
    QString error;
    const auto mesh = parse(bytes, &error, maxTriangles);
    QVERIFY2(!mesh, "read");
    QVERIFY2(timer.elapsed() < 1000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(isOneLine(error), qPrintable(error));
    if (!marker.isEmpty()) {
        const int line = lineOf(bytes, marker);
        QVERIFY2(line > 0, marker.constData());
        QVERIFY2(error.startsWith(QStringLiteral("line %1: ").arg(line)), qPrintable(error));
    }
    for (const QString& fact : facts)
        QVERIFY2(error.contains(fact),
                 qPrintable(QStringLiteral("'%1' not in: %2").arg(fact, error)));
}

void TestCollada::publicApi_data() {
    // The cube through readMeshFromMemory: placed in mm (the file's <unit>) and z-up (its
    // <up_axis>), then checked like every mesh.
    QTest::addColumn<QByteArray>("asset");
    QTest::addColumn<QByteArray>("transforms");
    QTest::addColumn<double>("volumeMm3");
    QTest::addColumn<double>("zMin");
    QTest::addColumn<double>("zMax");
    QTest::newRow("metres, y-up") << QByteArray() << QByteArray() << 1e9 << 0.0 << 1000.0;
    QTest::newRow("cm, z-up")
        << QByteArray("  <asset><unit meter=\"0.01\"/><up_axis>Z_UP</up_axis></asset>\n")
        << QByteArray("        <translate>0 0 5</translate>\n") << 1000.0 << 50.0 << 60.0;
    QTest::newRow("mm, y-up")
        << QByteArray("  <asset><unit meter=\"0.001\"/><up_axis>Y_UP</up_axis></asset>\n")
        << QByteArray("        <translate>0 5 0</translate>\n") << 1.0 << 5.0 << 6.0;
    QTest::newRow("mirrored")
        << QByteArray("  <asset><unit meter=\"0.001\"/><up_axis>Z_UP</up_axis></asset>\n")
        << QByteArray("        <scale>-2 1 1</scale>\n") << 2.0 << 0.0 << 1.0;
}

void TestCollada::publicApi() {
    QFETCH(QByteArray, asset);
    QFETCH(QByteArray, transforms);
    QFETCH(double, volumeMm3);
    QFETCH(double, zMin);
    QFETCH(double, zMax);
    const QByteArray bytes =
        document(geometries(cubeGeometry()) + visualScene(node(transforms + instance())), asset);
    QString error;
    const auto result =
        interchange::readMeshFromMemory(bytes.constData(), std::size_t(bytes.size()), "dae",
                                        interchange::ReadMeshOptions{}, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(result->closed);
    QVERIFY(result->consistentlyOriented);
    QVERIFY(!result->flipped); // outward as read, mirrored or not
    QCOMPARE(result->triangleCount, std::size_t(12));
    QCOMPARE(result->sourceMeshCount, std::size_t(1));
    QVERIFY2(std::abs(result->volumeMm3 - volumeMm3) < 1e-6 * volumeMm3,
             qPrintable(QString::number(result->volumeMm3)));
    double low = 1e300, high = -1e300;
    for (std::size_t v = 2; v < result->mesh.positions.size(); v += 3) {
        low = std::min(low, double(result->mesh.positions[v]));
        high = std::max(high, double(result->mesh.positions[v]));
    }
    QVERIFY2(std::abs(low - zMin) < 1e-4 && std::abs(high - zMax) < 1e-4,
             qPrintable(QStringLiteral("z %1..%2").arg(low).arg(high)));
}

void TestCollada::publicApiFromFile() {
    // readMesh by the .dae extension, and a file without one sniffed as COLLADA.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QByteArray bytes = cubeDocument();
    for (const QString& name : {QStringLiteral("cube.dae"), QStringLiteral("cube")}) {
        const QString path = dir.filePath(name);
        QVERIFY(testsupport::writeFile(path, bytes));
        interchange::ReadMeshOptions options;
        options.isolate = false;
        QString error;
        const auto result = interchange::readMesh(path, options, &error);
        QVERIFY2(result, qPrintable(name + ": " + error));
        QVERIFY(result->closed);
        QCOMPARE(result->triangleCount, std::size_t(12));
        QVERIFY(std::abs(result->volumeMm3 - 1e9) < 1e-3);
    }
}

void TestCollada::publicApiErrors() {
    // The parser's one-line reason reaches the caller; an open mesh is refused unless allowed.
    const QByteArray broken = replaced(cubeDocument(), "4 5 6 7\n", "4 5 6 9\n");
    QString error;
    QVERIFY(!interchange::readMeshFromMemory(broken.constData(), std::size_t(broken.size()), "dae",
                                             interchange::ReadMeshOptions{}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("line %1").arg(lineOf(broken, "4 5 6 9"))) &&
                 error.contains(QLatin1String("index 9")),
             qPrintable(error));
    const QByteArray open = replaced(cubeDocument(), "4 4 4 4 4 4", "4 4 4 4 4");
    QVERIFY(!interchange::readMeshFromMemory(open.constData(), std::size_t(open.size()), "dae",
                                             interchange::ReadMeshOptions{}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
    interchange::ReadMeshOptions allowOpen;
    allowOpen.allowOpen = true;
    const auto result = interchange::readMeshFromMemory(open.constData(), std::size_t(open.size()),
                                                        "dae", allowOpen, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY(!result->closed);
    QCOMPARE(result->triangleCount, std::size_t(10));
}

QTEST_GUILESS_MAIN(TestCollada)
#include "tst_collada.moc"
