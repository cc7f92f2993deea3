// interchange::readMesh: round trips of a torus through every export format (closed, volume within
// 1 %), open and badly oriented meshes, unit scales, and hostile files (truncated, NaN, missing
// MTL, a binary STL claiming 2^27 triangles, empty, not a mesh, random bytes) — a clear one-line
// error and no crash.
#include "Builders.h"
#include "InterchangeTestSupport.h"
#include "TorusFixture.h"

#include <interchange/Export.h>
#include <interchange/MeshCheck.h>
#include <interchange/MeshReader.h>
#include <model/Document.h>
#include <sweep/MassProperties.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cstring>
#include <functional>

#include <cmath>
#include <numbers>

using namespace testsupport;

namespace {

// A unit tetrahedron (counter-clockwise seen from outside), faces as OBJ lines.
const char* kTetraVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
const char* kTetraFaces[4] = {"f 1 3 2\n", "f 1 2 4\n", "f 1 4 3\n", "f 2 3 4\n"};
const char* kTetraFacesReversed[4] = {"f 1 2 3\n", "f 1 4 2\n", "f 1 3 4\n", "f 2 4 3\n"};

/// A closed box a x b x c (mm) from the origin as an OBJ (outward quads) or an ASCII PLY.
QByteArray boxFile(double a, double b, double c, bool ply = false) {
    const double v[8][3] = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0},
                            {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
    const int f[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5},
                         {3, 4, 8, 7}, {1, 5, 8, 4}, {2, 3, 7, 6}};
    QByteArray out;
    if (ply)
        out = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
              "property float z\nelement face 6\nproperty list uchar int vertex_indices\n"
              "end_header\n";
    for (const auto& p : v)
        out += QStringLiteral("%1%2 %3 %4\n")
                   .arg(ply ? "" : "v ")
                   .arg(p[0], 0, 'g', 10)
                   .arg(p[1], 0, 'g', 10)
                   .arg(p[2], 0, 'g', 10)
                   .toLatin1();
    for (const auto& q : f)
        out += ply ? QStringLiteral("4 %1 %2 %3 %4\n")
                         .arg(q[0] - 1)
                         .arg(q[1] - 1)
                         .arg(q[2] - 1)
                         .arg(q[3] - 1)
                         .toLatin1()
                   : QStringLiteral("f %1 %2 %3 %4\n")
                         .arg(q[0])
                         .arg(q[1])
                         .arg(q[2])
                         .arg(q[3])
                         .toLatin1();
    return out;
}

/// The box of boxFile as a PLY in the given format ("ascii", "binary_little_endian",
/// "binary_big_endian"), with what real files carry beside the geometry: comments, a colour per
/// vertex, double coordinates, an element the reader does not use (edges) between the vertices
/// and the faces, and one face split into two triangles.
QByteArray boxPly(const QByteArray& format) {
    const double v[8][3] = {{0, 0, 0},  {10, 0, 0},  {10, 20, 0},  {0, 20, 0},
                            {0, 0, 30}, {10, 0, 30}, {10, 20, 30}, {0, 20, 30}};
    const std::vector<std::vector<int>> faces = {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6, 5}};
    QByteArray out = "ply\nformat " + format +
                     " 1.0\ncomment made by hand\nelement vertex 8\nproperty double x\n"
                     "property double y\nproperty double z\nproperty uchar red\n"
                     "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
                     "element face 7\nproperty list uchar int vertex_indices\nend_header\n";
    const bool ascii = format == "ascii";
    const bool big = format == "binary_big_endian";
    auto put = [&](const auto value) {
        char bytes[sizeof(value)];
        std::memcpy(bytes, &value, sizeof(value));
        if (big)
            std::reverse(bytes, bytes + sizeof(value));
        out.append(bytes, sizeof(value));
    };
    for (const auto& p : v) {
        if (ascii) {
            out += QStringLiteral("%1 %2 %3 200\n").arg(p[0]).arg(p[1]).arg(p[2]).toLatin1();
        } else {
            put(p[0]);
            put(p[1]);
            put(p[2]);
            put(std::uint8_t(200));
        }
    }
    for (int e = 0; e < 2; ++e) {
        if (ascii)
            out += QStringLiteral("%1 %2\n").arg(e).arg(e + 1).toLatin1();
        else {
            put(std::int32_t(e));
            put(std::int32_t(e + 1));
        }
    }
    for (const auto& f : faces) {
        if (ascii) {
            out += QByteArray::number(qsizetype(f.size()));
            for (int i : f)
                out += ' ' + QByteArray::number(i);
            out += '\n';
        } else {
            put(std::uint8_t(f.size()));
            for (int i : f)
                put(std::int32_t(i));
        }
    }
    return out;
}

Eigen::AlignedBox3d boundsOf(const sweep::TriangleMesh& mesh) {
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
        box.extend(Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                   mesh.positions[3 * v + 2]));
    return box;
}

bool hasUnitsWarning(const QStringList& warnings) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [](const QString& w) { return w.contains(QStringLiteral("--units")); });
}

QByteArray tetra(int faces = 4, bool reversed = false, int flipOne = -1) {
    QByteArray obj = kTetraVertices;
    for (int f = 0; f < faces; ++f)
        obj += (reversed != (f == flipOne)) ? kTetraFacesReversed[f] : kTetraFaces[f];
    return obj;
}

} // namespace

class TestReader : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void roundTripTorus_data();
    void roundTripTorus();
    void tubeIsClosed();
    void tetraVolumeAndUnits();
    void openMeshIsReported();
    void openMeshAllowed();
    void scaledPreviewEqualsReadInUnit();
    void solidProblemMatchesTheRefusal();
    void sharedVerticesAreJoined();
    void joinFallsBackToPositions();
    void insideOutIsFlipped();
    void inconsistentOrientationIsReported();
    void truncatedObj();
    void nonFiniteVertices_data();
    void nonFiniteVertices();
    void objWithMissingMtlLoadsWithWarning();
    void objStatementsAndConcavePolygons();
    void objErrorsNameTheLine_data();
    void objErrorsNameTheLine();
    void plyEncodingsReadTheSame();
    void plyNonFiniteAttributesAreDropped();
    void plyErrorsNameTheLineOrRecord_data();
    void plyErrorsNameTheLineOrRecord();
    void stlClaimingHugeTriangleCount();
    void stlEncodingsReadTheSame();
    void stlErrorsNameTheLineOrSize_data();
    void stlErrorsNameTheLineOrSize();
    void offVariantsRead_data();
    void offVariantsRead();
    void offErrorsNameTheLine_data();
    void offErrorsNameTheLine();
    void threeDsObjectsAndTexture();
    void threeDsErrorsNameTheChunk_data();
    void threeDsErrorsNameTheChunk();
    void headersClaimingHugeCounts_data();
    void headersClaimingHugeCounts();
    void onlyKnownFormatsUnlessAsked();
    void emptyAndMissingFiles();
    void nonMeshFile();
    void limits();
    void randomBytesNeverCrash();
    void fuzzSeedsReadOrFailWithAReason();
    void isolatedReadEqualsInProcess();
    void faultingReaderIsContained_data();
    void faultingReaderIsContained();
    void importerFindingsAreContained();
    void childMemoryLimitIsTheOption();
    void gltfNodesStripsAndFans();
    void gltfErrorsSayWhat_data();
    void gltfSeedsReadOrFailWithAReason();
    void gltfErrorsSayWhat();
    void formatDefaultUnits();
    void upAxis();
    void sizeWarnsAndNamesUnits();

private:
    QTemporaryDir tmp_;
    double torusVolume_ = 0.0;
    model::Document torus_;
};

void TestReader::initTestCase() {
    QVERIFY(tmp_.isValid());
    model::DocumentData data;
    const model::HoopId id = addTorus(data);
    torus_.reset(data);
    torusVolume_ = torus_.solid(id).massProperties(1.0).volume;
    const double exact =
        std::numbers::pi * 10.0 * 10.0 * 2.0 * std::numbers::pi * 100.0; // pi r^2 * 2 pi R
    QVERIFY2(std::abs(torusVolume_ - exact) < 0.01 * exact,
             qPrintable(QString::number(torusVolume_)));
}

void TestReader::roundTripTorus_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<QString>("units");
    QTest::newRow("obj") << "obj"
                         << "mm";
    QTest::newRow("stl") << "stl"
                         << "mm";
    QTest::newRow("ply") << "ply"
                         << "mm";
    QTest::newRow("ply-ascii") << "ply-ascii"
                               << "mm";
    // glTF and X3D are metres by spec: read so without being told (issue #18).
    QTest::newRow("glb (metres by default)") << "glb" << QString();
    QTest::newRow("3ds") << "3ds"
                         << "mm";
    QTest::newRow("x3d (metres by default)") << "x3d" << QString();
}

void TestReader::roundTripTorus() {
    QFETCH(QString, extension);
    QFETCH(QString, units);
    interchange::ExportOptions options;
    options.format = interchange::formatFromName(extension);
    if (extension == QLatin1String("ply-ascii"))
        extension = QStringLiteral("ply");
    const QString path =
        tmp_.filePath(QStringLiteral("torus_%1.%2")
                          .arg(QString::fromLatin1(QTest::currentDataTag()).left(3), extension));
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(torus_, options, path, &error), qPrintable(error));

    interchange::ReadMeshOptions read;
    if (!units.isEmpty())
        read.units = *interchange::lengthUnitFromName(units);
    const auto result = interchange::readMesh(path, read, &error);
    QVERIFY2(result, qPrintable(error));
    QVERIFY2(result->warnings.isEmpty(), qPrintable(result->warnings.join(QLatin1Char(';'))));
    QVERIFY(result->closed);
    QVERIFY(result->consistentlyOriented);
    QVERIFY(!result->flipped);
    QCOMPARE(result->triangleCount, torus_.solid(torus_.hoops().front().id).mesh().triangleCount());
    QVERIFY2(std::abs(result->volumeMm3 - torusVolume_) < 0.01 * torusVolume_,
             qPrintable(QStringLiteral("%1 vs %2").arg(result->volumeMm3).arg(torusVolume_)));
    // World placement survives (glb: y-up in the file, z-up again after reading).
    Eigen::AlignedBox3d box;
    for (std::size_t v = 0; v < result->mesh.vertexCount(); ++v)
        box.extend(Eigen::Vector3d(result->mesh.positions[3 * v], result->mesh.positions[3 * v + 1],
                                   result->mesh.positions[3 * v + 2]));
    const Eigen::AlignedBox3d expected = torus_.bounds();
    QVERIFY2((box.center() - expected.center()).norm() < 1.0,
             qPrintable(QStringLiteral("centre %1 %2 %3")
                            .arg(box.center().x())
                            .arg(box.center().y())
                            .arg(box.center().z())));
    QCOMPARE(result->mesh.normals.size(), result->mesh.positions.size());
    QCOMPARE(result->mesh.uv.size(), result->mesh.vertexCount() * 2);

    // The same bytes through the memory entry point (the fuzz target's path).
    const QByteArray bytes = readFile(path);
    if (extension != QLatin1String("obj")) { // OBJ's MTL is a side file
        const auto fromMemory = interchange::readMeshFromMemory(
            bytes.constData(), bytes.size(), extension.toLatin1().constData(), read, &error);
        QVERIFY2(fromMemory, qPrintable(error));
        QCOMPARE(fromMemory->triangleCount, result->triangleCount);
        QVERIFY(std::abs(fromMemory->volumeMm3 - result->volumeMm3) < 1e-6 * result->volumeMm3);
    }
}

void TestReader::tubeIsClosed() {
    sweep::TriangleMesh mesh;
    interchange::appendTube(mesh, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(11, 2, 3), 0.5, 6);
    QCOMPARE(mesh.vertexCount(), interchange::tubeVertexCount(6));
    QCOMPARE(mesh.triangleCount(), interchange::tubeTriangleCount(6));
    const interchange::MeshTopology t = interchange::checkTopology(mesh);
    QVERIFY(t.closed());
    QVERIFY(t.consistentlyOriented());
    QCOMPARE(t.weldedVertexCount, std::size_t(12));
    const double hexagon =
        3.0 * std::sqrt(3.0) / 2.0 * 0.25; // area of a regular hexagon of radius 0.5
    QVERIFY(std::abs(sweep::computeMassProperties(mesh, 1.0).volume - hexagon * 10.0) < 1e-4);
}

void TestReader::tetraVolumeAndUnits() {
    const QString path = tmp_.filePath(QStringLiteral("tetra.obj"));
    QVERIFY(writeFile(path, tetra()));
    QString error;
    interchange::ReadMeshOptions options;
    auto mm = interchange::readMesh(path, options, &error);
    QVERIFY2(mm, qPrintable(error));
    QCOMPARE(mm->triangleCount, std::size_t(4));
    QCOMPARE(mm->topology.weldedVertexCount, std::size_t(4));
    QVERIFY(std::abs(mm->volumeMm3 - 1.0 / 6.0) < 1e-6);
    const std::pair<const char*, double> units[] = {{"cm", 10.0}, {"m", 1000.0}, {"in", 25.4}};
    for (const auto& [name, factor] : units) {
        options.units = *interchange::lengthUnitFromName(QString::fromLatin1(name));
        auto r = interchange::readMesh(path, options, &error);
        QVERIFY2(r, qPrintable(error));
        QVERIFY(std::abs(r->volumeMm3 - factor * factor * factor / 6.0) <
                1e-6 * factor * factor * factor);
    }
    options.scale = 2.0; // explicit factor wins over units
    auto r = interchange::readMesh(path, options, &error);
    QVERIFY(r && std::abs(r->volumeMm3 - 8.0 / 6.0) < 1e-6);
    QVERIFY(!interchange::lengthUnitFromName(QStringLiteral("furlong")));
}

void TestReader::openMeshIsReported() {
    const QString path = tmp_.filePath(QStringLiteral("open.obj"));
    QVERIFY(writeFile(path, tetra(3)));
    QString error;
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("mesh is not closed: 3 open edges")), qPrintable(error));
    QVERIFY(isOneLine(error));
}

void TestReader::openMeshAllowed() {
    const QString path = tmp_.filePath(QStringLiteral("open.obj"));
    QVERIFY(writeFile(path, tetra(3)));
    interchange::ReadMeshOptions options;
    options.allowOpen = true;
    QString error;
    const auto r = interchange::readMesh(path, options, &error);
    QVERIFY2(r, qPrintable(error));
    QVERIFY(!r->closed);
    QCOMPARE(r->topology.openEdges, std::size_t(3));
    QCOMPARE(r->volumeMm3, 0.0);
}

void TestReader::scaledPreviewEqualsReadInUnit() {
    // File -> Import Mesh... reads once in mm and scales to the unit the user picks.
    const QString path = tmp_.filePath(QStringLiteral("tetra.obj"));
    QVERIFY(writeFile(path, tetra()));
    QString error;
    interchange::ReadMeshOptions options;
    options.allowOpen = true;
    auto preview = interchange::readMesh(path, options, &error);
    QVERIFY2(preview, qPrintable(error));
    options.units = interchange::LengthUnit::Inch;
    const auto direct = interchange::readMesh(path, options, &error);
    QVERIFY2(direct, qPrintable(error));
    interchange::scaleMeshRead(*preview,
                               interchange::millimetresPer(interchange::LengthUnit::Inch));
    QCOMPARE(preview->mesh.positions.size(), direct->mesh.positions.size());
    for (std::size_t i = 0; i < direct->mesh.positions.size(); ++i)
        QVERIFY(std::abs(preview->mesh.positions[i] - direct->mesh.positions[i]) <= 1e-5f * 25.4f);
    QVERIFY(std::abs(preview->volumeMm3 - direct->volumeMm3) <
            1e-6 * direct->volumeMm3);   // float positions
    QVERIFY(direct->volumeMm3 > 2000.0); // 25.4^3 / 6
    const double before = preview->volumeMm3;
    interchange::scaleMeshRead(*preview, -1.0); // ignored, as is NaN
    interchange::scaleMeshRead(*preview, std::nan(""));
    QCOMPARE(preview->volumeMm3, before);
}

void TestReader::solidProblemMatchesTheRefusal() {
    struct Case {
        QByteArray obj;
        const char* name;
    };
    const Case cases[] = {
        {tetra(3), "open.obj"}, {tetra(4, false, 2), "mixed.obj"}, {tetra(), "tetra.obj"}};
    for (const Case& c : cases) {
        const QString path = tmp_.filePath(QString::fromLatin1(c.name));
        QVERIFY(writeFile(path, c.obj));
        interchange::ReadMeshOptions options;
        options.allowOpen = true;
        QString error;
        const auto described = interchange::readMesh(path, options, &error);
        QVERIFY2(described, qPrintable(error));
        options.allowOpen = false;
        QString refusal;
        const bool read = interchange::readMesh(path, options, &refusal).has_value();
        const QString problem = interchange::solidProblem(*described);
        QCOMPARE(read, problem.isEmpty()); // empty exactly when it reads
        QCOMPARE(read, refusal.isEmpty());
        QVERIFY2(refusal == path + QStringLiteral(": ") + problem || read,
                 qPrintable(refusal + " / " + problem));
    }
}

void TestReader::sharedVerticesAreJoined() {
    // Assimp's OBJ reader hands over one vertex per face corner; corners that repeat a vertex bit
    // for bit (position, normal, uv) are one again. A smooth tetrahedron with one normal per
    // vertex: 4 vertices, not 12.
    const QByteArray obj =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
        "vn -1 -1 -1\nvn 1 0 0\nvn 0 1 0\nvn 0 0 1\n"
        "f 1//1 3//3 2//2\nf 1//1 2//2 4//4\nf 1//1 4//4 3//3\nf 2//2 3//3 4//4\n";
    const QString path = tmp_.filePath(QStringLiteral("smooth.obj"));
    QVERIFY(writeFile(path, obj));
    QString error;
    const auto r = interchange::readMesh(path, {}, &error);
    QVERIFY2(r, qPrintable(error));
    QCOMPARE(r->mesh.vertexCount(), std::size_t(4));
    QCOMPARE(r->mesh.triangleCount(), std::size_t(4));
    QCOMPARE(r->mesh.normals.size(), std::size_t(12));
    QVERIFY(r->warnings.isEmpty());
    QVERIFY(std::abs(r->volumeMm3 - 1.0 / 6.0) < 1e-6);
    // Without normals in the file each corner gets its face's normal: nothing to join, as before.
    const QString flat = tmp_.filePath(QStringLiteral("flat.obj"));
    QVERIFY(writeFile(flat, tetra()));
    const auto f = interchange::readMesh(flat, {}, &error);
    QVERIFY2(f, qPrintable(error));
    QCOMPARE(f->mesh.vertexCount(), std::size_t(12));
}

void TestReader::joinFallsBackToPositions() {
    // A soup of 2 triangles x 6 faces of a cube, each corner with its face's normal: 36 corners,
    // 24 distinct with normals, 8 positions.
    sweep::TriangleMesh cube;
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    auto corner = [](int i) {
        return Eigen::Vector3f(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1));
    };
    for (const auto& q : faces) {
        const Eigen::Vector3f n =
            (corner(q[1]) - corner(q[0])).cross(corner(q[2]) - corner(q[0])).normalized();
        for (int t : {0, 1, 2, 0, 2, 3}) {
            const Eigen::Vector3f p = corner(q[t]);
            cube.positions.insert(cube.positions.end(), {p.x(), p.y(), p.z()});
            cube.normals.insert(cube.normals.end(), {n.x(), n.y(), n.z()});
            cube.uv.insert(cube.uv.end(), {0.0f, 0.0f});
            cube.indices.push_back(std::uint32_t(cube.indices.size()));
        }
    }
    const double volume = sweep::computeMassProperties(cube, 1.0).volume;
    QVERIFY(std::abs(volume - 1.0) < 1e-6);

    sweep::TriangleMesh withNormals = cube;
    interchange::VertexJoin j = interchange::joinIdenticalVertices(withNormals, 100);
    QCOMPARE(j.before, std::size_t(36));
    QCOMPARE(j.after, std::size_t(24));
    QVERIFY(!j.attributesDropped);
    QCOMPARE(withNormals.normals.size(), std::size_t(72));
    QCOMPARE(withNormals.uv.size(), std::size_t(48));

    sweep::TriangleMesh byPosition = cube;
    j = interchange::joinIdenticalVertices(byPosition, 20); // 24 > 20: positions only
    QCOMPARE(j.after, std::size_t(8));
    QVERIFY(j.attributesDropped);
    QVERIFY(byPosition.normals.empty());
    QVERIFY(byPosition.uv.empty());
    QCOMPARE(byPosition.triangleCount(), std::size_t(12));
    // Same surface: the same volume and a closed, consistently oriented mesh.
    QVERIFY(std::abs(sweep::computeMassProperties(byPosition, 1.0).volume - volume) < 1e-9);
    const interchange::MeshTopology t = interchange::checkTopology(byPosition);
    QVERIFY(t.closed());
    QVERIFY(t.consistentlyOriented());
    for (std::uint32_t i : byPosition.indices)
        QVERIFY(i < 8);
}

void TestReader::insideOutIsFlipped() {
    const QString path = tmp_.filePath(QStringLiteral("inside_out.obj"));
    QVERIFY(writeFile(path, tetra(4, true)));
    QString error;
    const auto r = interchange::readMesh(path, {}, &error);
    QVERIFY2(r, qPrintable(error));
    QVERIFY(r->flipped);
    QVERIFY(r->warnings.join(' ').contains(QStringLiteral("inside out")));
    QVERIFY(std::abs(r->volumeMm3 - 1.0 / 6.0) < 1e-6);
    QVERIFY(sweep::computeMassProperties(r->mesh, 1.0).volume > 0.0);
}

void TestReader::inconsistentOrientationIsReported() {
    const QString path = tmp_.filePath(QStringLiteral("mixed.obj"));
    QVERIFY(writeFile(path, tetra(4, false, 2)));
    QString error;
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("not consistently oriented: 3 edges")),
             qPrintable(error));
    QVERIFY(isOneLine(error));
}

void TestReader::truncatedObj() {
    const QString full = tmp_.filePath(QStringLiteral("whole.obj"));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(torus_, options, full, &error), qPrintable(error));
    const QByteArray bytes = readFile(full);
    for (double fraction : {0.9, 0.5, 0.1}) {
        const QString path = tmp_.filePath(QStringLiteral("truncated.obj"));
        QVERIFY(writeFile(path, bytes.left(static_cast<int>(bytes.size() * fraction))));
        error.clear();
        const auto r = interchange::readMesh(path, {}, &error);
        QVERIFY2(!r, qPrintable(QString::number(fraction)));
        QVERIFY2(isOneLine(error), qPrintable(error));
        QVERIFY(error.startsWith(path));
    }
}

void TestReader::nonFiniteVertices_data() {
    QTest::addColumn<QByteArray>("obj");
    QByteArray nan = tetra();
    nan.replace("v 1 0 0", "v nan 0 0");
    QTest::newRow("nan") << nan;
    QByteArray inf = tetra();
    inf.replace("v 0 1 0", "v 0 inf 0");
    QTest::newRow("inf") << inf;
    QByteArray overflow = tetra();
    overflow.replace("v 0 0 1", "v 0 0 1e999");
    QTest::newRow("overflow") << overflow;
}

void TestReader::nonFiniteVertices() {
    QFETCH(QByteArray, obj);
    const QString path = tmp_.filePath(QStringLiteral("nan.obj"));
    QVERIFY(writeFile(path, obj));
    QString error;
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("finite")), qPrintable(error));
    QVERIFY(isOneLine(error));
}

void TestReader::objWithMissingMtlLoadsWithWarning() {
    const QString path = tmp_.filePath(QStringLiteral("with_mtl.obj"));
    QVERIFY(writeFile(path, "mtllib nowhere.mtl\nusemtl red\n" + tetra()));
    QString error;
    const auto r = interchange::readMesh(path, {}, &error);
    QVERIFY2(r, qPrintable(error));
    QVERIFY(r->closed);
    QVERIFY2(
        r->warnings.join(' ').contains(QStringLiteral("material library 'nowhere.mtl' not found")),
        qPrintable(r->warnings.join(' ')));
}

void TestReader::objStatementsAndConcavePolygons() {
    // The L-shaped hexagon (area 3) written from its reflex side, so a fan from the first corner
    // would fold a triangle over: ear clipping keeps every triangle facing +z inside the L. The
    // corners use all four forms, negative indices, a forward reference (vertex 6 is defined after
    // the face), a continued line and comments; points and lines are skipped.
    const QByteArray obj = "# an L\n"
                           "o L\n"
                           "v 2 1 0\nv 1 1 0 # reflex\nv 1 2 0\nv 0 2 0\nv 0 0 0\n"
                           "vt 0.5 0.5\nvn 0 0 1\n"
                           "f 1/1/1 2//1 3/1 -2 \\\n"
                           "  -1 6\n"
                           "v +2 0 0 1.0 # w is ignored\n"
                           "p 1\nl 1 2\nf 1 2\n"
                           "usemtl nothing\ns off\n";
    interchange::ReadMeshOptions options;
    options.allowOpen = true;
    options.up = interchange::UpAxis::Z;
    QString error;
    const auto r = interchange::readMeshFromMemory(obj.constData(), std::size_t(obj.size()), "obj",
                                                   options, &error);
    QVERIFY2(r, qPrintable(error));
    QCOMPARE(r->triangleCount, std::size_t(4));
    QCOMPARE(r->sourceMeshCount, std::size_t(1));
    QCOMPARE(r->format, QStringLiteral("Wavefront OBJ"));
    double area = 0.0;
    const sweep::TriangleMesh& m = r->mesh;
    for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = m.indices[3 * t + k];
            p[k] =
                Eigen::Vector3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
        }
        const double z = (p[1] - p[0]).cross(p[2] - p[0]).z();
        QVERIFY2(z > 0.0, qPrintable(QStringLiteral("triangle %1 faces down").arg(t)));
        area += 0.5 * z;
        const Eigen::Vector3d centre = (p[0] + p[1] + p[2]) / 3.0;
        QVERIFY2(!(centre.x() > 1.0 && centre.y() > 1.0),
                 qPrintable(QStringLiteral("triangle %1 lies outside the L").arg(t)));
    }
    QVERIFY(std::abs(area - 3.0) < 1e-9);
    for (std::size_t v = 0; v < m.vertexCount();
         ++v) // vn 1 for three corners, the face's for the rest
        QVERIFY(std::abs(m.normals[3 * v + 2] - 1.0f) < 1e-6f);

    // Without an extension the content says OBJ; the same triangles.
    const QString path = tmp_.filePath(QStringLiteral("l_shape"));
    QVERIFY(writeFile(path, obj));
    const auto sniffed = interchange::readMesh(path, options, &error);
    QVERIFY2(sniffed && sniffed->triangleCount == 4, qPrintable(error));
    QVERIFY(interchange::readMeshFromMemory(obj.constData(), std::size_t(obj.size()), "", options,
                                            &error));
}

void TestReader::objErrorsNameTheLine_data() {
    QTest::addColumn<QByteArray>("obj");
    QTest::addColumn<QString>("message");
    const QByteArray v = kTetraVertices;
    QTest::newRow("index out of range")
        << QByteArray(v + "f 1 2 9\n") << QString("line 5: face names vertex 9, the file has 4");
    QTest::newRow("index zero") << QByteArray(v + "f 0 1 2\n")
                                << QString("line 5: vertex index 0 (OBJ counts from 1)");
    QTest::newRow("negative before the first")
        << QByteArray(v + "f -1 -2 -5\n") << QString("line 5: vertex index -5 reaches back");
    QTest::newRow("not a number") << QByteArray("v 1 2 x\n")
                                  << QString("line 1: 'x' is not a number");
    QTest::newRow("too few coordinates")
        << QByteArray("v 0 0 0\nv 1 2\n")
        << QString("line 2: a vertex (v) needs 3 numbers, the line has 2");
    QTest::newRow("texture coordinate missing")
        << QByteArray(v + "vt 0 0\nf 1/1 2/2 3/1\n")
        << QString("line 6: face names texture coordinate 2, the file has 1");
    QTest::newRow("normal missing") << QByteArray(v + "f 1//1 2//1 3//1\n")
                                    << QString("line 5: face names normal 1, the file has 0");
    QTest::newRow("corner with four parts")
        << QByteArray(v + "f 1/1/1/1 2 3\n")
        << QString("line 5: face corner '1/1/1/1' has more than three parts");
    QTest::newRow("no faces") << v << QString("file holds no triangles");
}

void TestReader::objErrorsNameTheLine() {
    QFETCH(QByteArray, obj);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!interchange::readMeshFromMemory(obj.constData(), std::size_t(obj.size()), "obj", {},
                                             &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(isOneLine(error));
    const QString path = tmp_.filePath(QStringLiteral("broken.obj"));
    QVERIFY(writeFile(path, obj));
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QCOMPARE(error.left(path.size() + 2), path + QStringLiteral(": "));
    QVERIFY2(error.contains(message), qPrintable(error));
}

void TestReader::plyEncodingsReadTheSame() {
    // The project's PLY reader (interchange/src/PlyReader.cpp): ASCII and both binary byte
    // orders give the same closed box; read in this process, from memory and from a file.
    std::optional<interchange::MeshReadResult> first;
    for (const QByteArray format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        const QByteArray bytes = boxPly(format);
        QString error;
        const auto memory = interchange::readMeshFromMemory(
            bytes.constData(), std::size_t(bytes.size()), "ply", {}, &error);
        QVERIFY2(memory, qPrintable(format + ": " + error));
        QCOMPARE(memory->format, QStringLiteral("Stanford PLY"));
        QCOMPARE(memory->triangleCount, std::size_t(12));
        QVERIFY2(memory->closed, qPrintable(format));
        const auto sniffed = interchange::readMeshFromMemory(
            bytes.constData(), std::size_t(bytes.size()), nullptr, {}, &error);
        QVERIFY2(sniffed && sniffed->format == memory->format, qPrintable(error));
        const QString path = tmp_.filePath(QStringLiteral("box_%1.ply").arg(QString(format)));
        QVERIFY(writeFile(path, bytes));
        interchange::ReadMeshOptions isolated; // the default: PLY stays in this process anyway
        const auto file = interchange::readMesh(path, isolated, &error);
        QVERIFY2(file, qPrintable(error));
        QCOMPARE(file->mesh.positions, memory->mesh.positions);
        if (!first) {
            first = memory;
            // 10 x 20 x 30 mm: every corner where the box has one.
            const auto& q = memory->mesh.positions;
            float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
            for (std::size_t i = 0; i < q.size(); ++i) {
                lo[i % 3] = std::min(lo[i % 3], q[i]);
                hi[i % 3] = std::max(hi[i % 3], q[i]);
            }
            QCOMPARE(hi[0] - lo[0], 10.0f);
            QCOMPARE(hi[1] - lo[1], 20.0f);
            QCOMPARE(hi[2] - lo[2], 30.0f);
        } else {
            QCOMPARE(memory->mesh.positions, first->mesh.positions);
            QCOMPARE(memory->mesh.indices, first->mesh.indices);
        }
    }
}

void TestReader::plyNonFiniteAttributesAreDropped() {
    // A normal or texture coordinate that is not a finite number (as `nan`, `inf` in ASCII) is
    // not a reason to refuse the file, and must not reach the mesh: such normals are recomputed,
    // such coordinates read as 0.
    const QByteArray ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                           "property float y\nproperty float z\nproperty float nx\nproperty "
                           "float ny\nproperty float nz\nproperty float s\nproperty float t\n"
                           "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0 nan 0 1 inf 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n"
                           "0 0 1 0 0 1 -inf nan\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    QString error;
    const auto r = interchange::readMeshFromMemory(ply.constData(), std::size_t(ply.size()), "ply",
                                                   {}, &error);
    QVERIFY2(r, qPrintable(error));
    QCOMPARE(r->triangleCount, std::size_t(4));
    QVERIFY(r->closed);
    for (const float n : r->mesh.normals)
        QVERIFY(std::isfinite(n));
    for (const float t : r->mesh.uv)
        QVERIFY(std::isfinite(t));
}

void TestReader::plyErrorsNameTheLineOrRecord_data() {
    QTest::addColumn<QByteArray>("ply");
    QTest::addColumn<QString>("message");
    const QByteArray ascii = boxPly("ascii");
    QByteArray badToken = ascii;
    badToken.replace("10 20 30 200", "10 2x0 30 200");
    QTest::newRow("ascii, not a number")
        << badToken << QString("line 21: vertex 7's y is '2x0', not a number");
    QByteArray outOfRange = ascii;
    outOfRange.replace("3 0 4 7", "3 0 4 9");
    QTest::newRow("ascii, index out of range")
        << outOfRange << QString("line 29: face 5 names vertex 9, the file has 8");
    QTest::newRow("ascii, ends early")
        << ascii.left(ascii.size() - 10)
        << QString("line 30: the file ends before face 7's vertex_indices");
    const QByteArray binary = boxPly("binary_little_endian");
    QTest::newRow("binary, ends early")
        << binary.left(binary.size() - 3)
        << QString("face 7: the file ends before face 7's vertex_indices");
    QTest::newRow("no magic") << QByteArray("Ply\nformat ascii 1.0\nend_header\n")
                              << QString("does not start with 'ply'");
    QTest::newRow("unknown format")
        << QByteArray("ply\nformat utf8 1.0\nend_header\n") << QString("unknown PLY format 'utf8'");
    QTest::newRow("property before element")
        << QByteArray("ply\nformat ascii 1.0\nproperty float x\nend_header\n")
        << QString("line 3: a property before any element line");
    QTest::newRow("vertex without z")
        << QByteArray("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty "
                      "float y\nend_header\n0 0\n")
        << QString("line 3: the vertex element has no x, y and z");
    QTest::newRow("point cloud")
        << QByteArray("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty "
                      "float y\nproperty float z\nend_header\n0 0 0\n")
        << QString("no faces");
    QTest::newRow("list count beyond the file")
        << QByteArray("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\nproperty list int int "
                      "vertex_indices\nend_header\n\xff\xff\xff\x7f")
        << QString(
               "face 1: face 1's vertex_indices has 2147483647 items, more than the file holds");
    // fuzz_ply's finding of 18 Dec (undefined behaviour under UBSan: faces of no corners and no
    // indices at all): refused in one line.
    QTest::newRow("faces of no corners")
        << QByteArray("ply\nformat ascii 1.0\nelement face 4\nproperty list uchar int "
                      "vertex_index\nend_header\n0 0 0\n0 1 0\n")
        << QString("no face of the file has three corners");
    QTest::newRow("records beyond the file")
        << QByteArray("ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n0 0 0\n")
        << QString("over the limit");
}

void TestReader::plyErrorsNameTheLineOrRecord() {
    QFETCH(QByteArray, ply);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!interchange::readMeshFromMemory(ply.constData(), std::size_t(ply.size()), "ply", {},
                                             &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(isOneLine(error));
}

void TestReader::stlClaimingHugeTriangleCount() {
    QByteArray stl(80, 'x');
    const quint32 count = 1u << 27; // 134 217 728 triangles: 6.4 GB of facets claimed
    stl.append(reinterpret_cast<const char*>(&count), 4);
    stl.append(QByteArray(100, '\0')); // two triangles' worth, no more
    const QString path = tmp_.filePath(QStringLiteral("liar.stl"));
    QVERIFY(writeFile(path, stl));
    QString error;
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("claims 134217728 triangles")), qPrintable(error));
    QVERIFY(isOneLine(error));
    error.clear();
    QVERIFY(!interchange::readMeshFromMemory(stl.constData(), stl.size(), "stl", {}, &error));
    QVERIFY2(error.contains(QStringLiteral("claims")), qPrintable(error));
}

namespace {
// A closed tetrahedron as STL facets: (normal, three corners) each, outward winding.
struct StlFacet {
    float n[3];
    float v[3][3];
};
std::vector<StlFacet> tetraFacets() {
    const float a[3] = {0, 0, 0}, b[3] = {10, 0, 0}, c[3] = {0, 10, 0}, d[3] = {0, 0, 10};
    const float* faces[4][3] = {{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}};
    std::vector<StlFacet> out;
    for (const auto& f : faces) {
        StlFacet facet{{0, 0, 0}, {}};
        for (int k = 0; k < 3; ++k)
            std::copy(f[k], f[k] + 3, facet.v[k]);
        out.push_back(facet);
    }
    return out;
}

/// The bytes, read from memory with the format hint, are refused with a one-line message that
/// contains `message`.
void verifyRefusedFromMemory(const QByteArray& bytes, const char* hint, const QString& message) {
    QString error;
    QVERIFY(!interchange::readMeshFromMemory(bytes.constData(), std::size_t(bytes.size()), hint, {},
                                             &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(isOneLine(error));
}

QByteArray binaryStl(const std::vector<StlFacet>& facets, const QByteArray& header) {
    QByteArray out = header.leftJustified(80, ' ', true);
    const quint32 count = quint32(facets.size());
    out.append(reinterpret_cast<const char*>(&count), 4);
    for (const StlFacet& f : facets) {
        out.append(reinterpret_cast<const char*>(f.n), 12);
        out.append(reinterpret_cast<const char*>(f.v), 36);
        out.append(2, '\0');
    }
    return out;
}
QByteArray asciiStl(const std::vector<StlFacet>& facets) {
    QByteArray out = "solid tetra\n";
    for (const StlFacet& f : facets) {
        out += "  facet normal 0 0 0\n    outer loop\n";
        for (const auto& v : f.v)
            out += QByteArray("      vertex ") + QByteArray::number(v[0]) + ' ' +
                   QByteArray::number(v[1]) + ' ' + QByteArray::number(v[2]) + '\n';
        out += "    endloop\n  endfacet\n";
    }
    return out + "endsolid tetra\n";
}
} // namespace

// STL is read by the project's own parser (StlReader.h), in this process: ASCII, binary, and a
// binary one whose header begins with "solid" (as many exporters write it) read the same.
void TestReader::stlEncodingsReadTheSame() {
    const std::vector<StlFacet> facets = tetraFacets();
    const QByteArray forms[] = {asciiStl(facets), binaryStl(facets, "binary tetra"),
                                binaryStl(facets, "solid tetra, but binary")};
    std::optional<interchange::MeshReadResult> first;
    for (const QByteArray& bytes : forms) {
        QString error;
        const auto read = interchange::readMeshFromMemory(
            bytes.constData(), std::size_t(bytes.size()), "stl", {}, &error);
        QVERIFY2(read, qPrintable(error));
        QCOMPARE(read->format, QStringLiteral("STL"));
        QCOMPARE(read->mesh.triangleCount(), std::size_t(4));
        QVERIFY(read->closed);
        QVERIFY(std::abs(read->volumeMm3 - 1000.0 / 6.0) < 1e-3);
        if (!first)
            first = read;
        else
            QCOMPARE(read->mesh.positions, first->mesh.positions);
    }
    // A file on disk reads in this process: the reader's child is never asked (its fault switch
    // would make it fail).
    const QString path = tmp_.filePath(QStringLiteral("tetra.stl"));
    QVERIFY(writeFile(path, forms[1]));
    qputenv("STRINGSCULPT_TEST_READER_FAULT", "crash");
    QString error;
    const auto read = interchange::readMesh(path, {}, &error);
    qunsetenv("STRINGSCULPT_TEST_READER_FAULT");
    QVERIFY2(read, qPrintable(error));
    QCOMPARE(read->mesh.triangleCount(), std::size_t(4));
    // A zero normal in the file gets the facet's own, outward.
    const Eigen::Vector3f n(read->mesh.normals[0], read->mesh.normals[1], read->mesh.normals[2]);
    QVERIFY(std::abs(n.norm() - 1.0f) < 1e-4f);
}

void TestReader::stlErrorsNameTheLineOrSize_data() {
    QTest::addColumn<QByteArray>("stl");
    QTest::addColumn<QString>("message");
    const QByteArray head = "solid x\nfacet normal 0 0 1\nouter loop\n";
    QTest::newRow("short vertex") << head + "vertex 1 2\n"
                                  << "line 4: expected \"vertex\"";
    QTest::newRow("word for number") << head + "vertex 1 two 3\n"
                                     << "line 4: expected";
    QTest::newRow("unknown statement") << QByteArray("solid x\nfacett normal 0 0 1\n")
                                       << "line 2: 'facett' is not an STL statement";
    QTest::newRow("vertex outside loop")
        << QByteArray("solid x\nvertex 0 0 0\n") << "line 2: \"vertex\" outside";
    QTest::newRow("ends in facet") << head + "vertex 0 0 0\n"
                                   << "ends inside a facet";
    QTest::newRow("no facets") << QByteArray("solid x\nendsolid x\n") << "holds no facets";
    QTest::newRow("nested solid") << QByteArray("solid x\nsolid y\n") << "line 2: \"solid\"";
    QTest::newRow("overflowing vertex")
        << head + "vertex 1e39 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid\n"
        << "not finite";
    QTest::newRow("binary cut short")
        << binaryStl(tetraFacets(), "cut").left(84 + 50 * 3 + 10)
        << "claims 4 triangles (0.0 MB) but the file has only 244 bytes";
    QTest::newRow("binary empty") << binaryStl({}, "empty") << "holds no triangles";
    QTest::newRow("too short") << QByteArray("stl?") << "shorter than a binary STL's 84-byte";
}

void TestReader::stlErrorsNameTheLineOrSize() {
    QFETCH(QByteArray, stl);
    QFETCH(QString, message);
    verifyRefusedFromMemory(stl, "stl", message);
}

// OFF is read by the project's own parser (OffReader.h), in this process. A unit cube of six
// quads (outward) in each of the header's variants reads as the same closed solid.
namespace {
const char* const kCubeCorners[8] = {"0 0 0", "1 0 0", "1 1 0", "0 1 0",
                                     "0 0 1", "1 0 1", "1 1 1", "0 1 1"};
const char* const kCubeQuads = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

/// The cube as OFF, each vertex line `corner` + `extra(corner index)`.
QByteArray offCube(const QByteArray& header, const std::function<QByteArray(int)>& extra,
                   bool countsOnHeaderLine = false) {
    QByteArray out = header;
    out += countsOnHeaderLine ? " 8 6 12\n" : "\n# a comment line\n\n8 6 12 # counts\n";
    for (int v = 0; v < 8; ++v)
        out += QByteArray(kCubeCorners[v]) + extra(v) + '\n';
    return out + kCubeQuads;
}
} // namespace

void TestReader::offVariantsRead_data() {
    QTest::addColumn<QByteArray>("off");
    QTest::addColumn<bool>("normals"); // the file's normals, pointing out of the cube
    QTest::addColumn<bool>("texture");
    auto none = [](int) { return QByteArray(); };
    auto outward = [](int v) {
        const QByteArray c = kCubeCorners[v];
        QByteArray n;
        for (int i = 0; i < 3; ++i)
            n += c[2 * i] == '1' ? " 0.577" : " -0.577";
        return n;
    };
    QTest::newRow("OFF") << offCube("OFF", none) << false << false;
    QTest::newRow("counts on the header line") << offCube("OFF", none, true) << false << false;
    QTest::newRow("no header") << offCube("", none).mid(1) << false << false;
    QTest::newRow("COFF (colours of 3 and 4)")
        << offCube("COFF", [](int v) { return v % 2 ? QByteArray(" 1 0 0") : " 0 1 0 1"; }) << false
        << false;
    QTest::newRow("NOFF") << offCube("NOFF", outward) << true << false;
    QTest::newRow("STCNOFF") << offCube("STCNOFF", [&](int v) {
        return outward(v) + " 0.5 0.5 0.5 0.25 0.75";
    }) << true << true;
    QTest::newRow("4OFF (w = 2)")
        << QByteArray("4OFF\n8 6 0\n0 0 0 2\n2 0 0 2\n2 2 0 2\n0 2 0 2\n0 0 2 2\n2 0 2 2\n"
                      "2 2 2 2\n0 2 2 2\n") +
               kCubeQuads
        << false << false;
    QTest::newRow("nOFF 3") << "nOFF 3\n" + offCube("", none).mid(1) << false << false;
}

void TestReader::offVariantsRead() {
    QFETCH(QByteArray, off);
    QFETCH(bool, normals);
    QFETCH(bool, texture);
    QString error;
    const auto read = interchange::readMeshFromMemory(off.constData(), std::size_t(off.size()),
                                                      "off", {}, &error);
    QVERIFY2(read, qPrintable(error));
    QCOMPARE(read->format, QStringLiteral("Object File Format (OFF)"));
    QCOMPARE(read->mesh.vertexCount(), std::size_t(8)); // shared, as the file has them
    QCOMPARE(read->mesh.triangleCount(), std::size_t(12));
    QVERIFY(read->closed && read->consistentlyOriented && !read->flipped);
    QVERIFY2(std::abs(read->volumeMm3 - 1.0) < 1e-5, qPrintable(QString::number(read->volumeMm3)));
    // The corner (1, 1, 1): its normal the file's (normalised) or the faces' average, outward.
    for (std::size_t v = 0; v < 8; ++v) {
        const float* p = &read->mesh.positions[3 * v];
        if (p[0] != 1.0f || p[1] != 1.0f || p[2] != 1.0f)
            continue;
        const float* n = &read->mesh.normals[3 * v];
        QVERIFY(n[0] > 0.2f && n[1] > 0.2f && n[2] > 0.2f);
        if (texture) {
            QCOMPARE(read->mesh.uv[2 * v], 0.25f);
            QCOMPARE(read->mesh.uv[2 * v + 1], 0.75f);
        }
    }
    Q_UNUSED(normals);
    // Without its extension the content is recognised by the header keyword.
    if (off.startsWith("OFF") || off.startsWith("NOFF")) {
        const auto sniffed = interchange::readMeshFromMemory(
            off.constData(), std::size_t(off.size()), "", {}, &error);
        QVERIFY2(sniffed && sniffed->triangleCount == 12, qPrintable(error));
    }
}

void TestReader::offErrorsNameTheLine_data() {
    QTest::addColumn<QByteArray>("off");
    QTest::addColumn<QString>("message");
    QTest::newRow("index out of range") << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
                                        << "line 6: face 1: corner 3 is '7', not a vertex of the 3";
    QTest::newRow("word for a number") << QByteArray("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n")
                                       << "line 4: 'x' in vertex 2 is not a number";
    QTest::newRow("short vertex") << QByteArray("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n")
                                  << "line 4: vertex 2 has 2 numbers";
    QTest::newRow("normals missing") << QByteArray("NOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
                                     << "line 3: vertex 1 has 3 numbers; this OFF's vertices "
                                        "need at least 6";
    QTest::newRow("face lists too few") << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n")
                                        << "line 6: face 1 names 4 corners but lists 3";
    QTest::newRow("ends in the vertices")
        << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n# a comment that pads the file out\n")
        << "the file ends after 2 of its 3 vertices";
    QTest::newRow("ends in the faces") << QByteArray("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
                                       << "the file ends after 1 of its 2 faces";
    QTest::newRow("not a count") << QByteArray("OFF\n3 one 0\n") << "line 2: 'one' is not a count";
    QTest::newRow("fractional count")
        << QByteArray("OFF\n2.5 1 0\n") << "line 2: the vertex count 2.5 is not a whole number";
    QTest::newRow("more than the file holds")
        << QByteArray("OFF\n100 1 0\n0 0 0\n")
        << "line 2: the file declares 100 vertices and 1 faces, more than the file's 18 bytes";
    QTest::newRow("not OFF") << QByteArray("hello world\n")
                             << "line 1: 'hello' is neither an OFF header nor a count";
    QTest::newRow("binary") << QByteArray("OFF BINARY\n") << "binary OFF is not read here";
    QTest::newRow("nOFF 4") << QByteArray("nOFF\n4\n1 0 0\n")
                            << "only three-dimensional nOFF is read";
    QTest::newRow("w = 0") << QByteArray("4OFF\n3 1 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n3 0 1 2\n")
                           << "line 3: vertex 1 has the homogeneous coordinate 0";
    QTest::newRow("only lines") << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")
                                << "no triangles: the OFF holds 3 vertices and 1 faces";
    QTest::newRow("only comments") << QByteArray("# nothing\n\n") << "nothing but comments";
    QTest::newRow("overflowing vertex")
        << QByteArray("OFF\n3 1 0\n1e39 0 0\n1 0 0\n0 1 0\n3 0 1 2\n") << "not finite";
}

void TestReader::offErrorsNameTheLine() {
    QFETCH(QByteArray, off);
    QFETCH(QString, message);
    verifyRefusedFromMemory(off, "off", message);
}

// 3DS is read by the project's own parser (ThreeDsReader.h), in this process, z-up as 3D Studio
// writes it.
namespace {
QByteArray chunk(quint16 id, const QByteArray& body) {
    QByteArray out;
    const quint32 length = quint32(body.size() + 6);
    out.append(reinterpret_cast<const char*>(&id), 2);
    out.append(reinterpret_cast<const char*>(&length), 4);
    return out + body;
}
template <typename T> QByteArray bytesOf(std::initializer_list<T> values) {
    QByteArray out;
    for (const T& v : values)
        out.append(reinterpret_cast<const char*>(&v), sizeof(T));
    return out;
}
/// A tetrahedron (outward faces) shifted by `dx` as a 3DS trimesh, with texture coordinates when
/// asked; `firstCorner` is the first face's first vertex (0; another to break it), `vertexCount`
/// the count the vertex list announces (4).
QByteArray tetraMesh(float dx, bool texture, quint16 firstCorner = 0, quint16 vertexCount = 4) {
    QByteArray vertices = bytesOf<quint16>({vertexCount}) +
                          bytesOf<float>({dx, 0, 0, dx + 10, 0, 0, dx, 10, 0, dx, 0, 10});
    QByteArray faces =
        bytesOf<quint16>({4, firstCorner, 2, 1, 0, 0, 1, 3, 0, 0, 3, 2, 0, 1, 2, 3, 0});
    faces += chunk(0x4150, bytesOf<quint32>({1, 1, 1, 1})); // smoothing groups: skipped
    QByteArray mesh = chunk(0x4110, vertices) + chunk(0x4120, faces);
    if (texture)
        mesh +=
            chunk(0x4140, bytesOf<quint16>({4}) + bytesOf<float>({0, 0, 1, 0, 0, 1, 0.5f, 0.5f}));
    mesh += chunk(0x4160, QByteArray(48, '\0')); // the local matrix: not applied
    return chunk(0x4100, mesh);
}
QByteArray threeDs(const QByteArray& objects) {
    return chunk(0x4D4D, chunk(0x0002, bytesOf<quint32>({3})) +
                             chunk(0x3D3D, chunk(0x3D3E, bytesOf<quint32>({3})) +
                                               chunk(0xAFFF, QByteArray(20, 'm')) + objects));
}
} // namespace

void TestReader::threeDsObjectsAndTexture() {
    const QByteArray file =
        threeDs(chunk(0x4000, QByteArray("left\0", 5) + tetraMesh(0, true)) +
                chunk(0x4000, QByteArray("light\0", 6) + chunk(0x4600, QByteArray(12, '\0'))) +
                chunk(0x4000, QByteArray("right\0", 6) + tetraMesh(20, false)));
    QString error;
    const auto read = interchange::readMeshFromMemory(file.constData(), std::size_t(file.size()),
                                                      "3ds", {}, &error);
    QVERIFY2(read, qPrintable(error));
    QCOMPARE(read->format, QStringLiteral("3D Studio (3DS)"));
    QCOMPARE(read->sourceMeshCount, std::size_t(2)); // the light gives no mesh
    QCOMPARE(read->mesh.vertexCount(), std::size_t(8));
    QCOMPARE(read->mesh.triangleCount(), std::size_t(8));
    QVERIFY(read->consistentlyOriented && !read->flipped);
    QVERIFY(std::abs(read->volumeMm3 - 2 * 1000.0 / 6.0) < 1e-3);
    // z-up as written: the apex (0, 0, 10) stays up; the second mesh keeps its place.
    QCOMPARE(read->mesh.positions[3 * 3 + 2], 10.0f);
    QCOMPARE(read->mesh.positions[3 * 4 + 0], 20.0f);
    // The first mesh's texture coordinates, (0, 0) for the second's.
    QCOMPARE(read->mesh.uv[2 * 3], 0.5f);
    QCOMPARE(read->mesh.uv[2 * 7 + 1], 0.0f);
    // Without an extension the main chunk is recognised.
    const auto sniffed =
        interchange::readMeshFromMemory(file.constData(), std::size_t(file.size()), "", {}, &error);
    QVERIFY2(sniffed && sniffed->triangleCount == 8, qPrintable(error));
}

void TestReader::threeDsErrorsNameTheChunk_data() {
    QTest::addColumn<QByteArray>("file");
    QTest::addColumn<QString>("message");
    const QByteArray good = threeDs(chunk(0x4000, QByteArray("t\0", 2) + tetraMesh(0, false)));
    QTest::newRow("not 3DS") << QByteArray("MZ\x90\0\3\0\0\0", 8)
                             << "does not begin with a 3DS main chunk";
    QTest::newRow("cut short") << good.left(good.size() - 7)
                               << "at byte 0: chunk 0x4d4d says it is";
    QTest::newRow("index out of range")
        << threeDs(chunk(0x4000, QByteArray("t\0", 2) + tetraMesh(0, false, 9)))
        << "face 1 of object 1 names vertex 9, but the mesh has 4";
    QTest::newRow("count past the chunk")
        << threeDs(chunk(0x4000, QByteArray("t\0", 2) + tetraMesh(0, false, 0, 100)))
        << "chunk 0x4110 announces 100 entries";
    QTest::newRow("no mesh") << threeDs(chunk(0x4000, QByteArray("cam\0", 4)))
                             << "no triangles: the 3DS holds 1 named objects";
    QTest::newRow("name without end")
        << threeDs(chunk(0x4000, QByteArray(80, 'n'))) << "the object's name is not a string";
    QByteArray tinyChild = threeDs(chunk(0x4000, QByteArray("t\0", 2) + QByteArray(3, '\0')));
    QTest::newRow("chunk header cut") << tinyChild << "fewer than a chunk header's 6";
}

void TestReader::threeDsErrorsNameTheChunk() {
    QFETCH(QByteArray, file);
    QFETCH(QString, message);
    verifyRefusedFromMemory(file, "3ds", message);
}

void TestReader::headersClaimingHugeCounts_data() {
    // Tiny files whose headers declare a billion vertices: Assimp would reserve gigabytes for them.
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("extension");
    QTest::addColumn<QString>("message");
    const QByteArray plyHeader =
        "element vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_index\nend_header\n";
    QTest::newRow("binary ply") << QByteArray("ply\nformat binary_little_endian 1.0\n" + plyHeader +
                                              QByteArray(16, '\0'))
                                << "ply"
                                << "over the limit";
    QByteArray small = "ply\nformat ascii 1.0\nelement vertex 5000\nproperty float x\nproperty "
                       "float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_index\nend_header\n0 0 0\n";
    QTest::newRow("ascii ply, short") << small << "ply"
                                      << "more data";
    QTest::newRow("off") << QByteArray("OFF\n1000000000 1000000000 0\n0 0 0\n") << "off"
                         << "over the limit";
    QTest::newRow("off, short") << QByteArray("OFF\n# c\n400 10 0\n0 0 0\n") << "off"
                                << "more than the file";
}

void TestReader::headersClaimingHugeCounts() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, extension);
    QFETCH(QString, message);
    const QString path = tmp_.filePath(QStringLiteral("claims.") + extension);
    QVERIFY(writeFile(path, bytes));
    QElapsedTimer timer;
    timer.start();
    QString error;
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(isOneLine(error));
    QVERIFY(!interchange::readMeshFromMemory(bytes.constData(), bytes.size(),
                                             extension.toLatin1().constData(), {}, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(!interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "", {}, &error));
    QVERIFY(timer.elapsed() < 5000);
}

void TestReader::onlyKnownFormatsUnlessAsked() {
    // An ASCII OFF tetrahedron: a format on the list, read by name and by content.
    const QByteArray off =
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    QString error;
    auto r = interchange::readMeshFromMemory(off.constData(), off.size(), "off", {}, &error);
    QVERIFY2(r && r->closed && std::abs(r->volumeMm3 - 1.0 / 6.0) < 1e-6, qPrintable(error));
    // The same bytes named as a format off the list: refused by default, read when asked.
    const QString path = tmp_.filePath(QStringLiteral("tetra.nff"));
    QVERIFY(writeFile(path, tetra()));
    QVERIFY(!interchange::readMesh(path, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("not a mesh format read here")), qPrintable(error));
    QVERIFY(isOneLine(error));
    interchange::ReadMeshOptions any;
    any.anyFormat = true;
    error.clear();
    if (!interchange::readMesh(path, any, &error)) // Assimp's NFF reader decides; never the list
        QVERIFY2(!error.contains(QStringLiteral("not a mesh format read here")) && isOneLine(error),
                 qPrintable(error));
    const QString objNamed = tmp_.filePath(QStringLiteral("tetra_no_extension"));
    QVERIFY(writeFile(objNamed, tetra()));
    r = interchange::readMesh(objNamed, {}, &error); // no extension: the enabled importers sniff it
    QVERIFY2(r && r->triangleCount == 4, qPrintable(error));
}

void TestReader::emptyAndMissingFiles() {
    const QString empty = tmp_.filePath(QStringLiteral("empty.obj"));
    QVERIFY(writeFile(empty, {}));
    QString error;
    QVERIFY(!interchange::readMesh(empty, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("empty")), qPrintable(error));
    QVERIFY(!interchange::readMesh(tmp_.filePath(QStringLiteral("absent.stl")), {}, &error));
    QVERIFY2(error.contains(QStringLiteral("no such file")), qPrintable(error));
    QVERIFY(!interchange::readMesh(tmp_.path(), {}, &error));
    QVERIFY2(error.contains(QStringLiteral("folder")), qPrintable(error));
    QVERIFY(!interchange::readMeshFromMemory(nullptr, 0, "obj", {}, &error));
    QVERIFY(error.contains(QStringLiteral("empty")));
}

void TestReader::nonMeshFile() {
    const QString sculpt = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                           QStringLiteral("/resources/examples/hyperboloid.sculpt");
    QVERIFY(QFileInfo::exists(sculpt));
    QString error;
    QVERIFY(!interchange::readMesh(sculpt, {}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
    const QString text = tmp_.filePath(QStringLiteral("notes.obj"));
    QVERIFY(writeFile(text, "Dear diary,\nthis is not a mesh at all.\n"));
    error.clear();
    QVERIFY(!interchange::readMesh(text, {}, &error));
    QVERIFY2(isOneLine(error), qPrintable(error));
}

void TestReader::limits() {
    const QString path = tmp_.filePath(QStringLiteral("tetra.obj"));
    QVERIFY(writeFile(path, tetra()));
    interchange::ReadMeshOptions options;
    options.maxFileBytes = 16;
    QString error;
    QVERIFY(!interchange::readMesh(path, options, &error));
    QVERIFY2(error.contains(QStringLiteral("limit")), qPrintable(error));
    options = {};
    options.maxTriangles = 3;
    QVERIFY(!interchange::readMesh(path, options, &error));
    QVERIFY2(error.contains(QStringLiteral("more than 3 triangles")), qPrintable(error));
    const QByteArray bytes = tetra();
    QVERIFY(
        !interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "obj", options, &error));
}

void TestReader::randomBytesNeverCrash() {
    QRandomGenerator random(8);
    const char* hints[] = {"obj", "stl", "ply", "glb", "gltf", "3ds", "dae", "x3d", "off", ""};
    for (int round = 0; round < 20; ++round) {
        QByteArray bytes(64 + static_cast<int>(random.bounded(4000)), '\0');
        for (char& c : bytes)
            c = static_cast<char>(random.bounded(256));
        if (round % 4 == 1)
            bytes.replace(0, 5, "solid");
        if (round % 4 == 2)
            bytes.replace(0, 4, "ply\n");
        if (round % 4 == 3)
            bytes.replace(0, 4, "glTF");
        for (const char* hint : hints) {
            QString error;
            const auto r =
                interchange::readMeshFromMemory(bytes.constData(), bytes.size(), hint, {}, &error);
            QVERIFY(r || isOneLine(error));
        }
    }
}

void TestReader::fuzzSeedsReadOrFailWithAReason() {
    // Every seed and finding of fuzz_mesh (first byte: the format hint, as in fuzz_mesh.cpp), in
    // the normal build: each reads, or fails with a reason; the PLY leak finding among them.
    const char* const hints[] = {"obj", "stl",  "ply", "off", "3ds",
                                 "glb", "gltf", "dae", "x3d", ""};
    const QDir dir(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                   QStringLiteral("/tests/fuzz/corpus/fuzz_mesh"));
    const QStringList seeds = dir.entryList(QDir::Files);
    QVERIFY2(seeds.size() >= 10, qPrintable(dir.path()));
    QVERIFY(seeds.contains(QStringLiteral("finding_ply_leak.seed")));
    int closed = 0;
    for (const QString& name : seeds) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        QVERIFY(!bytes.isEmpty());
        const unsigned char first = static_cast<unsigned char>(bytes[0]);
        interchange::ReadMeshOptions options;
        options.allowOpen = (first / 10) % 2 == 1;
        QString error;
        const auto result =
            interchange::readMeshFromMemory(bytes.constData() + 1, std::size_t(bytes.size() - 1),
                                            hints[first % 10], options, &error);
        if (!result) {
            QVERIFY2(!error.isEmpty(), qPrintable(name));
            continue;
        }
        for (std::uint32_t i : result->mesh.indices)
            QVERIFY(i < result->mesh.vertexCount());
        if (result->closed && name.startsWith(QLatin1String("cube")))
            ++closed;
    }
    // The cube seeds in formats that hold everything in one file read as closed solids.
    QVERIFY2(closed >= 8, qPrintable(QString::number(closed)));
}

namespace {
/// A fuzz_mesh seed or finding (first byte: the hint index of fuzz_mesh.cpp) as a file named with
/// its format's extension; empty path when the file cannot be written.
QString writeFuzzInput(const QString& folder, const QString& source, const QString& name) {
    const char* const hints[] = {"obj", "stl",  "ply", "off", "3ds",
                                 "glb", "gltf", "dae", "x3d", ""};
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = in.readAll();
    if (bytes.isEmpty())
        return {};
    const QString extension = QString::fromLatin1(hints[static_cast<unsigned char>(bytes[0]) % 10]);
    const QString path = folder + QLatin1Char('/') + name +
                         (extension.isEmpty() ? QString() : QLatin1Char('.') + extension);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes.mid(1)) != bytes.size() - 1)
        return {};
    return path;
}

/// A fuzz_step seed (first byte: the extension index of fuzz_step.cpp) as a file named with its
/// extension; empty path when the file cannot be written.
QString writeStepFuzzInput(const QString& folder, const QString& source, const QString& name) {
    const char* const extensions[] = {"step", "iges", "stp", "igs"};
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = in.readAll();
    if (bytes.isEmpty())
        return {};
    const QString path = folder + QLatin1Char('/') + name + QLatin1Char('.') +
                         QLatin1String(extensions[static_cast<unsigned char>(bytes[0]) % 4]);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(bytes.mid(1)) != bytes.size() - 1)
        return {};
    return path;
}

QString sourceDir() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR");
}
} // namespace

void TestReader::isolatedReadEqualsInProcess() {
    // The same file read in a child process (the default for STEP and IGES, read by
    // OpenCASCADE) and in this one: the same result. (Every mesh format is read by the project's
    // own parsers, in this process.)
    for (const char* seed : {"box_step.seed", "cylinder_iges.seed"}) {
        const QString path =
            writeStepFuzzInput(tmp_.path(), sourceDir() + "/tests/fuzz/corpus/fuzz_step/" + seed,
                               QStringLiteral("isolated"));
        QVERIFY2(!path.isEmpty(), seed);
        interchange::ReadMeshOptions options;
        QVERIFY(options.isolate); // the default
        QString error;
        const auto child = interchange::readMesh(path, options, &error);
        QVERIFY2(child, qPrintable(error));
        options.isolate = false;
        const auto here = interchange::readMesh(path, options, &error);
        QVERIFY2(here, qPrintable(error));
        QCOMPARE(child->mesh.positions, here->mesh.positions);
        QCOMPARE(child->mesh.normals, here->mesh.normals);
        QCOMPARE(child->mesh.uv, here->mesh.uv);
        QCOMPARE(child->mesh.indices, here->mesh.indices);
        QCOMPARE(child->triangleCount, here->triangleCount);
        QCOMPARE(child->sourceMeshCount, here->sourceMeshCount);
        QCOMPARE(child->format, here->format);
        QCOMPARE(child->source, path);
        QCOMPARE(child->topology.edgeCount, here->topology.edgeCount);
        QCOMPARE(child->topology.weldedVertexCount, here->topology.weldedVertexCount);
        QCOMPARE(child->closed, here->closed);
        QVERIFY(child->closed);
        QCOMPARE(child->consistentlyOriented, here->consistentlyOriented);
        QCOMPARE(child->flipped, here->flipped);
        QCOMPARE(child->volumeMm3, here->volumeMm3);
        QCOMPARE(child->warnings, here->warnings);
        // And the child's own refusal comes back as it is.
        options = {};
        options.maxTriangles = 2;
        QVERIFY(!interchange::readMesh(path, options, &error));
        QString hereError;
        options.isolate = false;
        QVERIFY(!interchange::readMesh(path, options, &hereError));
        QVERIFY2(error.startsWith(path + QStringLiteral(": ")), qPrintable(error));
        QCOMPARE(error, hereError);
    }
}

void TestReader::faultingReaderIsContained_data() {
    QTest::addColumn<QByteArray>("fault");
    QTest::addColumn<QString>("message");
    QTest::newRow("crash") << QByteArray("crash")
                           << QString("the importer crashed on this file (SIGSEGV");
    QTest::newRow("abort") << QByteArray("abort")
                           << QString("the importer crashed on this file (SIGABRT");
    QTest::newRow("hang") << QByteArray("hang") << QString("reading took longer than 1 s");
    QTest::newRow("silent") << QByteArray("silent")
                            << QString("the importer stopped without a result (exit code 3)");
    // An importer that allocates without end meets the child's memory limit (RLIMIT_DATA: the
    // default budget, 2 GB for a small file where the machine has 2.7 GB or more), fails at once
    // and says so.
    QTest::newRow("oom") << QByteArray("oom")
                         << QString("the importer ran out of memory: it needed more than the "
                                    "reader's ");
}

void TestReader::faultingReaderIsContained() {
    // The reader process faults (STRINGSCULPT_TEST_READER_FAULT): this process goes on with an
    // error that says what happened, and the next read works.
    QFETCH(QByteArray, fault);
    QFETCH(QString, message);
    const QString path =
        writeStepFuzzInput(tmp_.path(), sourceDir() + "/tests/fuzz/corpus/fuzz_step/box_step.seed",
                           QStringLiteral("faulting"));
    QVERIFY(!path.isEmpty());
    interchange::ReadMeshOptions options;
    options.timeLimitSeconds = 1.0;
    QString error;
    QElapsedTimer clock;
    clock.start();
    qputenv("STRINGSCULPT_TEST_READER_FAULT", fault);
    const auto faulted = interchange::readMesh(path, options, &error);
    // OBJ is read by the project's own parser, in this process: no child to fault. (STEP is read
    // by OpenCASCADE, in the child.)
    const QString obj = tmp_.filePath(QStringLiteral("in_process.obj"));
    QVERIFY(writeFile(obj, tetra()));
    QString objError;
    const auto objRead = interchange::readMesh(obj, options, &objError);
    qunsetenv("STRINGSCULPT_TEST_READER_FAULT");
    QVERIFY(!faulted);
    QVERIFY2(error.startsWith(path + QStringLiteral(": ")) && error.contains(message),
             qPrintable(error));
    QVERIFY(isOneLine(error));
    QVERIFY(clock.elapsed() < 10'000);
    QVERIFY2(objRead, qPrintable(objError));
    QVERIFY2(interchange::readMesh(path, options, &error), qPrintable(error));
}

void TestReader::childMemoryLimitIsTheOption() {
    const QString path =
        writeStepFuzzInput(tmp_.path(), sourceDir() + "/tests/fuzz/corpus/fuzz_step/box_step.seed",
                           QStringLiteral("budget"));
    QVERIFY(!path.isEmpty());
    interchange::ReadMeshOptions options;
    options.memoryLimitBytes = 512ull << 20;
    QString error;
    qputenv("STRINGSCULPT_TEST_READER_FAULT", "oom");
    QElapsedTimer clock;
    clock.start();
    const auto faulted = interchange::readMesh(path, options, &error);
    qunsetenv("STRINGSCULPT_TEST_READER_FAULT");
    QVERIFY(!faulted);
    QVERIFY2(error.contains(QStringLiteral("ran out of memory: it needed more than the reader's "
                                           "0.5 GB for this file")),
             qPrintable(error));
    QVERIFY(clock.elapsed() < 10'000);
    // Within the limit a read works as before.
    QVERIFY2(interchange::readMesh(path, options, &error), qPrintable(error));
    // fuzz_mesh's 3.7 KB COLLADA file made Assimp allocate until the machine had no memory left
    // (106 s and an OOM kill before the limit). The project's own COLLADA reader reads it in this
    // process, at once: a mesh or a one-line reason.
    const QString dae =
        writeFuzzInput(tmp_.path(), sourceDir() + "/tests/fuzz/findings/fuzz_mesh/dae_slow.bin",
                       QStringLiteral("dae_budget"));
    QVERIFY(!dae.isEmpty());
    clock.restart();
    error.clear();
    const auto daeRead = interchange::readMesh(dae, options, &error);
    QVERIFY2(daeRead || (error.startsWith(dae + QStringLiteral(": ")) && isOneLine(error)),
             qPrintable(error));
    QVERIFY2(clock.elapsed() < 2'000, qPrintable(QString::number(clock.elapsed())));
}

namespace {
/// A fuzz_gltf seed (byte 0: open allowed) without its first byte.
QByteArray gltfSeed(const QString& name) {
    QFile f(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
            QStringLiteral("/tests/fuzz/corpus/fuzz_gltf/") + name);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll().mid(1);
}

double signedVolume(const sweep::TriangleMesh& m) {
    double v = 0.0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        auto p = [&](std::size_t k) {
            const std::size_t i = 3 * std::size_t(m.indices[t + k]);
            return Eigen::Vector3d(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
        };
        v += p(0).dot(p(1).cross(p(2))) / 6.0;
    }
    return v;
}

std::optional<interchange::MeshReadResult> readGltfBytes(const QByteArray& bytes, QString* error,
                                                         bool allowOpen = false) {
    interchange::ReadMeshOptions options;
    options.allowOpen = allowOpen;
    return interchange::readMeshFromMemory(bytes.constData(), std::size_t(bytes.size()), "gltf",
                                           options, error);
}
} // namespace

void TestReader::gltfNodesStripsAndFans() {
    // glTF is read by the project's reader over tinygltf, in this process (not Assimp's).
    QString error;
    const auto cube = readGltfBytes(gltfSeed(QStringLiteral("cube_json.seed")), &error);
    QVERIFY2(cube, qPrintable(error));
    QCOMPARE(cube->format, QStringLiteral("glTF 2.0"));
    QCOMPARE(cube->triangleCount, std::size_t(12));
    QVERIFY(cube->closed);
    QVERIFY(std::abs(signedVolume(cube->mesh) - 1e9) < 1e3); // a 1 m cube, in mm
    const auto glb = readGltfBytes(gltfSeed(QStringLiteral("cube_glb.seed")), &error);
    QVERIFY2(glb, qPrintable(error));
    QCOMPARE(glb->format, QStringLiteral("glTF 2.0 binary"));
    QVERIFY(glb->closed);

    // Node transforms: translate (2, 0, 0) · scale (-1, 1, 1) above a child turned a quarter about
    // the file's z axis; the mirror turns the winding back, so the cube keeps its outward faces.
    const auto mirrored =
        readGltfBytes(gltfSeed(QStringLiteral("cube_mirrored_nodes.seed")), &error);
    QVERIFY2(mirrored, qPrintable(error));
    QVERIFY(mirrored->closed);
    QVERIFY2(signedVolume(mirrored->mesh) > 0.99e9,
             qPrintable(QString::number(signedVolume(mirrored->mesh))));
    float minX = 1e30f, maxX = -1e30f;
    for (std::size_t i = 0; i < mirrored->mesh.positions.size(); i += 3) {
        minX = std::min(minX, mirrored->mesh.positions[i]);
        maxX = std::max(maxX, mirrored->mesh.positions[i]);
    }
    QVERIFY2(std::abs(minX - 2000.f) < 0.01f && std::abs(maxX - 3000.f) < 0.01f,
             qPrintable(QStringLiteral("%1 %2").arg(minX).arg(maxX)));

    // A strip of five corners is three triangles, a fan of four is two.
    const auto strip = readGltfBytes(gltfSeed(QStringLiteral("strip.seed")), &error, true);
    QVERIFY2(strip, qPrintable(error));
    QCOMPARE(strip->triangleCount, std::size_t(3));
    const auto fan = readGltfBytes(gltfSeed(QStringLiteral("fan.seed")), &error, true);
    QVERIFY2(fan, qPrintable(error));
    QCOMPARE(fan->triangleCount, std::size_t(2));
    // Every strip triangle faces the same way (+z in the file, -y after the turn to z-up), also
    // under a mirroring node (an open surface keeps its side only if the winding is turned back).
    QJsonObject doc = QJsonDocument::fromJson(gltfSeed(QStringLiteral("strip.seed"))).object();
    doc[QLatin1String("nodes")] =
        QJsonArray{QJsonObject{{"mesh", 0}, {"scale", QJsonArray{-1, 1, 1}}}};
    const auto mirroredStrip =
        readGltfBytes(QJsonDocument(doc).toJson(QJsonDocument::Compact), &error, true);
    QVERIFY2(mirroredStrip, qPrintable(error));
    for (const auto* read : {&*strip, &*mirroredStrip}) {
        const sweep::TriangleMesh& m = read->mesh;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            auto p = [&](std::size_t k) {
                const std::size_t i = 3 * std::size_t(m.indices[t + k]);
                return Eigen::Vector3d(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
            };
            QVERIFY((p(1) - p(0)).cross(p(2) - p(0)).y() < 0.0);
        }
    }
    // A scene of 30,000 instances of the strip (one node each, 90,000 triangles): read in linear
    // time. An exact-size reserve per instance made it quadratic (the X3D reader's review).
    QJsonArray nodes, roots;
    for (int n = 0; n < 30'000; ++n) {
        nodes.append(QJsonObject{{"mesh", 0}, {"translation", QJsonArray{n, 0, 0}}});
        roots.append(n);
    }
    doc[QLatin1String("nodes")] = nodes;
    doc[QLatin1String("scenes")] = QJsonArray{QJsonObject{{"nodes", roots}}};
    doc[QLatin1String("scene")] = 0;
    QElapsedTimer clock;
    clock.start();
    const auto many =
        readGltfBytes(QJsonDocument(doc).toJson(QJsonDocument::Compact), &error, true);
    QVERIFY2(many, qPrintable(error));
    QCOMPARE(many->triangleCount, std::size_t(90'000));
    QVERIFY2(clock.elapsed() < 5'000, qPrintable(QString::number(clock.elapsed())));
}

void TestReader::gltfErrorsSayWhat_data() {
    QTest::addColumn<QString>("change");
    QTest::addColumn<QString>("message");
    QTest::newRow("accessor past its view")
        << "count"
        << "accessor 0's 9 elements need 108 bytes, buffer view 0 has 96";
    QTest::newRow("view past its buffer")
        << "viewLength"
        << "buffer view 1 reaches byte 4096 of buffer 0, which has 240";
    QTest::newRow("missing buffer view") << "viewIndex"
                                         << "accessor 0 names buffer view 7, the file has 2";
    QTest::newRow("index out of range") << "index"
                                        << "mesh 0 primitive 0 corner 1 names vertex 8, it has 8";
    QTest::newRow("cycle") << "cycle"
                           << "node 0 is its own ancestor";
    QTest::newRow("draco") << "draco"
                           << "compressed (KHR_draco_mesh_compression)";
    QTest::newRow("version 1") << "version"
                               << "the file is glTF 1.0; glTF 2.0 is read";
    QTest::newRow("external buffer")
        << "external"
        << "the glTF's buffer 'cube.bin' is an external file, which is not read from memory";
    QTest::newRow("not JSON") << "garbage"
                              << "not a readable glTF:";
    QTest::newRow("no triangles") << "lines"
                                  << "the file's scene holds no triangles";
    QTest::newRow("sparse") << "sparse"
                            << "accessor 0 is sparse";
    QTest::newRow("quantized") << "quantized"
                               << "POSITION is not three floats";
}

void TestReader::gltfErrorsSayWhat() {
    QFETCH(QString, change);
    QFETCH(QString, message);
    QByteArray bytes = gltfSeed(QStringLiteral("cube_json.seed"));
    QJsonObject doc = QJsonDocument::fromJson(bytes).object();
    QVERIFY(!doc.isEmpty());
    auto edit = [&](const char* array, int index, const char* key, const QJsonValue& value) {
        QJsonArray items = doc[QLatin1String(array)].toArray();
        QJsonObject item = items[index].toObject();
        item[QLatin1String(key)] = value;
        items[index] = item;
        doc[QLatin1String(array)] = items;
    };
    if (change == QLatin1String("count"))
        edit("accessors", 0, "count", 9);
    else if (change == QLatin1String("viewLength"))
        edit("bufferViews", 1, "byteLength", 4000);
    else if (change == QLatin1String("viewIndex"))
        edit("accessors", 0, "bufferView", 7);
    else if (change == QLatin1String("cycle"))
        doc[QLatin1String("nodes")] =
            QJsonArray{QJsonObject{{"mesh", 0}, {"children", QJsonArray{0}}}};
    else if (change == QLatin1String("draco"))
        doc[QLatin1String("extensionsRequired")] = QJsonArray{"KHR_draco_mesh_compression"};
    else if (change == QLatin1String("version"))
        doc[QLatin1String("asset")] = QJsonObject{{"version", "1.0"}};
    else if (change == QLatin1String("external"))
        edit("buffers", 0, "uri", "cube.bin");
    else if (change == QLatin1String("sparse"))
        edit("accessors", 0, "sparse",
             QJsonObject{{"count", 1},
                         {"indices", QJsonObject{{"bufferView", 1}, {"componentType", 5125}}},
                         {"values", QJsonObject{{"bufferView", 0}}}});
    else if (change == QLatin1String("quantized"))
        edit("accessors", 0, "componentType", 5123);
    else if (change == QLatin1String("lines")) {
        QJsonArray meshes = doc[QLatin1String("meshes")].toArray();
        QJsonObject mesh = meshes[0].toObject();
        QJsonArray primitives = mesh[QLatin1String("primitives")].toArray();
        QJsonObject primitive = primitives[0].toObject();
        primitive[QLatin1String("mode")] = 1;
        primitives[0] = primitive;
        mesh[QLatin1String("primitives")] = primitives;
        meshes[0] = mesh;
        doc[QLatin1String("meshes")] = meshes;
    }
    bytes = QJsonDocument(doc).toJson(QJsonDocument::Compact);
    if (change == QLatin1String("index")) // the second corner of the first triangle: vertex 8
        bytes = gltfSeed(QStringLiteral("cube_json.seed"));
    if (change == QLatin1String("garbage"))
        bytes = "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {";
    if (change == QLatin1String("index")) {
        // Rewrite index 1 (the first triangle's second corner) in the base64 buffer to 8.
        QJsonObject d = QJsonDocument::fromJson(bytes).object();
        QJsonArray buffers = d[QLatin1String("buffers")].toArray();
        QJsonObject buffer = buffers[0].toObject();
        const QString uri = buffer[QLatin1String("uri")].toString();
        const int comma = uri.indexOf(QLatin1Char(','));
        QByteArray bin = QByteArray::fromBase64(uri.mid(comma + 1).toLatin1());
        const quint32 eight = 8;
        std::memcpy(bin.data() + 96 + 4, &eight, 4); // after the 8 positions (96 bytes)
        buffer[QLatin1String("uri")] = uri.left(comma + 1) + QString::fromLatin1(bin.toBase64());
        buffers[0] = buffer;
        d[QLatin1String("buffers")] = buffers;
        bytes = QJsonDocument(d).toJson(QJsonDocument::Compact);
    }
    QString error;
    QVERIFY(!readGltfBytes(bytes, &error, true));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(isOneLine(error));
}

void TestReader::gltfSeedsReadOrFailWithAReason() {
    // Every seed of fuzz_gltf, its findings and Assimp's glb crashes among them (byte 0 bit 0:
    // open allowed, as in fuzz_gltf.cpp), in this process: each reads whole and in range, or fails
    // with a one-line reason.
    const QDir dir(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                   QStringLiteral("/tests/fuzz/corpus/fuzz_gltf"));
    const QStringList seeds = dir.entryList(QDir::Files);
    QVERIFY2(seeds.contains(QStringLiteral("finding_weld_zero_tolerance.seed")) &&
                 seeds.contains(QStringLiteral("finding_vertex_beyond_float.seed")) &&
                 seeds.contains(QStringLiteral("assimp_glb_crash-4ebd.seed")),
             qPrintable(dir.path()));
    int read = 0;
    for (const QString& name : seeds) {
        QFile f(dir.filePath(name));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        interchange::ReadMeshOptions options;
        options.allowOpen = (bytes[0] & 1) != 0;
        QString error;
        const auto result = interchange::readMeshFromMemory(
            bytes.constData() + 1, std::size_t(bytes.size() - 1), "glb", options, &error);
        if (!result) {
            QVERIFY2(!error.isEmpty() && isOneLine(error), qPrintable(name));
            QVERIFY2(!name.startsWith(QLatin1String("cube")), qPrintable(name + ": " + error));
            continue;
        }
        ++read;
        for (float v : result->mesh.positions)
            QVERIFY2(std::isfinite(v), qPrintable(name));
        for (std::uint32_t i : result->mesh.indices)
            QVERIFY2(i < result->mesh.vertexCount(), qPrintable(name));
    }
    QVERIFY2(read >= 5, qPrintable(QString::number(read))); // the closed cubes
}

void TestReader::importerFindingsAreContained() {
    // Inputs on which Assimp 5.2 crashed or ran for minutes (fuzz_mesh findings, kept in
    // tests/fuzz/findings/fuzz_mesh). Every one of their formats is read by the project's own
    // parsers now, in this process: each gives a mesh or a one-line reason, at once.
    const QDir dir(sourceDir() + QStringLiteral("/tests/fuzz/findings/fuzz_mesh"));
    const QStringList findings = dir.entryList(QDir::Files);
    QVERIFY2(findings.contains(QStringLiteral("x3d_double_free.bin")), qPrintable(dir.path()));
    QVERIFY(findings.contains(QStringLiteral("dae_slow.bin")));
    for (const QString& name : findings) {
        const QString path =
            writeFuzzInput(tmp_.path(), dir.filePath(name), QFileInfo(name).completeBaseName());
        QVERIFY2(!path.isEmpty(), qPrintable(name));
        interchange::ReadMeshOptions options;
        options.allowOpen = true;
        QString error;
        QElapsedTimer clock;
        clock.start();
        const auto result = interchange::readMesh(path, options, &error);
        QVERIFY2(result || (isOneLine(error) && error.startsWith(path)), qPrintable(error));
        QVERIFY2(clock.elapsed() < 2'000, qPrintable(name));
        QVERIFY2(!error.contains(QStringLiteral("crashed")) &&
                     !error.contains(QStringLiteral("stopped without a result")),
                 qPrintable(error));
        if (name.startsWith(QLatin1String("glb_huge_chunk"))) {
            // Refused before Assimp sees it, in this process too (no child needed).
            QVERIFY2(error.contains(QStringLiteral("glb chunk 1 declares")) ||
                         error.contains(QStringLiteral("glb header declares")),
                     qPrintable(error));
            QFile in(dir.filePath(name));
            QVERIFY(in.open(QIODevice::ReadOnly));
            const QByteArray bytes = in.readAll();
            QString here;
            QVERIFY(!interchange::readMeshFromMemory(
                bytes.constData() + 1, std::size_t(bytes.size() - 1), "glb", {}, &here));
            QVERIFY2(here.contains(QStringLiteral("declares")) &&
                         here.contains(QStringLiteral("bytes")),
                     qPrintable(here));
        }
    }
}

void TestReader::formatDefaultUnits() {
    // Issue #18: a glb imported without --units came in 1000x too small, silently.
    QCOMPARE(interchange::defaultUnitFor(QStringLiteral("glb")), interchange::LengthUnit::Metre);
    QCOMPARE(interchange::defaultUnitFor(QStringLiteral("GLTF")), interchange::LengthUnit::Metre);
    QCOMPARE(interchange::defaultUnitFor(QStringLiteral("x3d")), interchange::LengthUnit::Metre);
    QCOMPARE(interchange::defaultUnitFor(QStringLiteral("obj")),
             interchange::LengthUnit::Millimetre);
    QCOMPARE(interchange::defaultUnitFor(QStringLiteral("stl")),
             interchange::LengthUnit::Millimetre);
    const QString path = tmp_.filePath(QStringLiteral("defaults.glb"));
    interchange::ExportOptions exportOptions;
    exportOptions.strings = interchange::StringsAs::None;
    QString error;
    QVERIFY2(interchange::exportDocument(torus_, exportOptions, path, &error), qPrintable(error));
    const auto metres = interchange::readMesh(path, {}, &error);
    QVERIFY2(metres, qPrintable(error));
    QVERIFY(std::abs(metres->volumeMm3 - torusVolume_) < 0.01 * torusVolume_);
    QVERIFY(!hasUnitsWarning(metres->warnings));
    // Told millimetres, it is 0.2 mm across: said so, naming --units.
    interchange::ReadMeshOptions mm;
    mm.units = interchange::LengthUnit::Millimetre;
    const auto tiny = interchange::readMesh(path, mm, &error);
    QVERIFY2(tiny, qPrintable(error));
    QVERIFY(std::abs(tiny->volumeMm3 - torusVolume_ * 1e-9) < 0.01 * torusVolume_ * 1e-9);
    QVERIFY2(hasUnitsWarning(tiny->warnings), qPrintable(tiny->warnings.join(';')));
    // The same from memory, the extension as the hint.
    const QByteArray bytes = readFile(path);
    const auto fromMemory =
        interchange::readMeshFromMemory(bytes.constData(), bytes.size(), "glb", {}, &error);
    QVERIFY2(fromMemory, qPrintable(error));
    QVERIFY(std::abs(fromMemory->volumeMm3 - torusVolume_) < 0.01 * torusVolume_);
    // An X3D written in millimetres says so with a UNIT statement, and is read so.
    const QString x3d = tmp_.filePath(QStringLiteral("defaults_mm.x3d"));
    exportOptions.scale = 1.0;
    QVERIFY2(interchange::exportDocument(torus_, exportOptions, x3d, &error), qPrintable(error));
    const auto x3dMm = interchange::readMesh(x3d, {}, &error);
    QVERIFY2(x3dMm, qPrintable(error));
    QVERIFY2(std::abs(x3dMm->volumeMm3 - torusVolume_) < 0.01 * torusVolume_,
             qPrintable(QString::number(x3dMm->volumeMm3)));
    QVERIFY(!hasUnitsWarning(x3dMm->warnings));
    const QByteArray x3dBytes = readFile(x3d);
    const auto x3dFromMemory =
        interchange::readMeshFromMemory(x3dBytes.constData(), x3dBytes.size(), "x3d", {}, &error);
    QVERIFY2(x3dFromMemory, qPrintable(error));
    QVERIFY(std::abs(x3dFromMemory->volumeMm3 - torusVolume_) < 0.01 * torusVolume_);
    // The caller's unit wins over the file's.
    interchange::ReadMeshOptions inMetres;
    inMetres.units = interchange::LengthUnit::Metre;
    const auto told = interchange::readMesh(x3d, inMetres, &error);
    QVERIFY2(told, qPrintable(error));
    QVERIFY(std::abs(told->volumeMm3 - torusVolume_ * 1e9) < 0.01 * torusVolume_ * 1e9);
    QVERIFY(hasUnitsWarning(told->warnings));
}

void TestReader::upAxis() {
    // Issue #18: OBJ from Blender is y-up, STL and PLY z-up; --up says otherwise.
    QCOMPARE(interchange::defaultUpFor(QStringLiteral("obj")), interchange::UpAxis::Y);
    QCOMPARE(interchange::defaultUpFor(QStringLiteral("glb")), interchange::UpAxis::Y);
    QCOMPARE(interchange::defaultUpFor(QStringLiteral("stl")), interchange::UpAxis::Z);
    QCOMPARE(interchange::defaultUpFor(QStringLiteral("ply")), interchange::UpAxis::Z);
    const QString obj = tmp_.filePath(QStringLiteral("box.obj"));
    const QString ply = tmp_.filePath(QStringLiteral("box.ply"));
    QVERIFY(writeFile(obj, boxFile(10, 20, 30)));
    QVERIFY(writeFile(ply, boxFile(10, 20, 30, true)));
    QString error;
    interchange::ReadMeshOptions options;
    // y-up (x, y, z) -> z-up (x, -z, y): 10 x 30 x 20, y from -30 to 0.
    auto r = interchange::readMesh(obj, options, &error);
    QVERIFY2(r, qPrintable(error));
    Eigen::AlignedBox3d box = boundsOf(r->mesh);
    QVERIFY2(
        (box.min() - Eigen::Vector3d(0, -30, 0)).norm() < 1e-4 &&
            (box.max() - Eigen::Vector3d(10, 0, 20)).norm() < 1e-4,
        qPrintable(
            QStringLiteral("%1 %2 %3").arg(box.max().x()).arg(box.max().y()).arg(box.max().z())));
    QVERIFY(r->closed && r->consistentlyOriented && !r->flipped);
    QVERIFY(std::abs(r->volumeMm3 - 6000.0) < 1e-3);
    options.up = interchange::UpAxis::Z;
    r = interchange::readMesh(obj, options, &error);
    QVERIFY2(r, qPrintable(error));
    box = boundsOf(r->mesh);
    QVERIFY((box.min() - Eigen::Vector3d(0, 0, 0)).norm() < 1e-4 &&
            (box.max() - Eigen::Vector3d(10, 20, 30)).norm() < 1e-4);
    // PLY: as it is by default, turned when told it is y-up.
    options.up.reset();
    r = interchange::readMesh(ply, options, &error);
    QVERIFY2(r, qPrintable(error));
    box = boundsOf(r->mesh);
    QVERIFY((box.max() - Eigen::Vector3d(10, 20, 30)).norm() < 1e-4);
    QVERIFY(r->closed && !r->flipped);
    options.up = interchange::UpAxis::Y;
    r = interchange::readMesh(ply, options, &error);
    QVERIFY2(r, qPrintable(error));
    box = boundsOf(r->mesh);
    QVERIFY((box.max() - Eigen::Vector3d(10, 0, 20)).norm() < 1e-4);
    QVERIFY(std::abs(r->volumeMm3 - 6000.0) < 1e-3);
    // Export OBJ (y-up) and read it back (y-up): the torus is where it was.
    const QString torusObj = tmp_.filePath(QStringLiteral("torus_up.obj"));
    interchange::ExportOptions exportOptions;
    exportOptions.strings = interchange::StringsAs::None;
    QVERIFY2(interchange::exportDocument(torus_, exportOptions, torusObj, &error),
             qPrintable(error));
    r = interchange::readMesh(torusObj, {}, &error);
    QVERIFY2(r, qPrintable(error));
    QVERIFY((boundsOf(r->mesh).center() - torus_.bounds().center()).norm() < 1.0);
}

void TestReader::sizeWarnsAndNamesUnits() {
    QVERIFY(interchange::sizeWarning(sweep::TriangleMesh()).isEmpty());
    const QString small = tmp_.filePath(QStringLiteral("small.obj"));
    const QString large = tmp_.filePath(QStringLiteral("large.obj"));
    const QString fine = tmp_.filePath(QStringLiteral("fine.obj"));
    QVERIFY(writeFile(small, boxFile(0.5, 0.2, 0.3)));
    QVERIFY(writeFile(large, boxFile(150000, 2000, 3000)));
    QVERIFY(writeFile(fine, boxFile(50, 20, 30)));
    QString error;
    const auto s = interchange::readMesh(small, {}, &error);
    QVERIFY2(s, qPrintable(error));
    QVERIFY2(hasUnitsWarning(s->warnings), qPrintable(s->warnings.join(';')));
    QVERIFY(s->warnings.join(';').contains(QStringLiteral("smaller than 1 mm")));
    const auto l = interchange::readMesh(large, {}, &error);
    QVERIFY2(l, qPrintable(error));
    QVERIFY(hasUnitsWarning(l->warnings));
    QVERIFY(l->warnings.join(';').contains(QStringLiteral("larger than 100 m")));
    const auto f = interchange::readMesh(fine, {}, &error);
    QVERIFY2(f, qPrintable(error));
    QVERIFY(f->warnings.isEmpty());
    // The import dialog's preview, read in mm and scaled to metres: the warning follows.
    interchange::MeshReadResult preview = *s;
    interchange::scaleMeshRead(preview, 1000.0);
    QVERIFY2(!hasUnitsWarning(preview.warnings), qPrintable(preview.warnings.join(';')));
    interchange::scaleMeshRead(preview, 1e6);
    QVERIFY(hasUnitsWarning(preview.warnings));
    QCOMPARE(preview.warnings.size(), 1);
}

QTEST_GUILESS_MAIN(TestReader)
#include "tst_reader.moc"
