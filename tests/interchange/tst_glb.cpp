// Issue #19: glb is written through tinygltf with one buffer (GlbWriter.cpp) instead of Assimp's
// glTF writer. The file is read back by two readers other than its writer's code path — Assimp's
// importer and tinygltf's loader — and must hold what the Assimp-written file held: one mesh per
// export part (hoops, stringings, hook strings) with the parts' vertex, triangle and line counts,
// the parts' bounds (metres, y-up), one buffer, materials named after the parts; on the examples
// and on large.sculpt, with tubes, lines or hoops only; and a path with non-ASCII characters.
#include "InterchangeTestSupport.h"

#include <interchange/Export.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <tiny_gltf.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cstring>

using namespace testsupport;

namespace {

struct Expected {
    std::size_t meshes = 0;
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    std::size_t lines = 0;
    Eigen::AlignedBox3d bounds;
    std::vector<std::string> names;
};

/// What the file must hold: the export parts as exportDocument builds them for glb (metres, y-up).
Expected expectedFor(const model::Document& doc, interchange::StringsAs strings) {
    interchange::PartOptions options;
    options.strings = strings;
    options.scale = 0.001;
    options.axes << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    Expected e;
    for (const interchange::ExportPart& part : interchange::buildExportParts(doc, options)) {
        ++e.meshes;
        e.vertices += part.mesh.vertexCount();
        e.triangles += part.mesh.triangleCount();
        e.lines += part.lineCount();
        e.names.push_back(part.name.toStdString());
        for (std::size_t v = 0; v < part.mesh.vertexCount(); ++v)
            e.bounds.extend(Eigen::Vector3d(part.mesh.positions[3 * v],
                                            part.mesh.positions[3 * v + 1],
                                            part.mesh.positions[3 * v + 2]));
    }
    return e;
}

bool near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, double tolerance) {
    return !a.isEmpty() && (a.min() - b.min()).norm() < tolerance &&
           (a.max() - b.max()).norm() < tolerance;
}

QString boxText(const Eigen::AlignedBox3d& box) {
    return QStringLiteral("(%1 %2 %3)-(%4 %5 %6)")
        .arg(box.min().x())
        .arg(box.min().y())
        .arg(box.min().z())
        .arg(box.max().x())
        .arg(box.max().y())
        .arg(box.max().z());
}

} // namespace

class TestGlb : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(tmp_.isValid()); }
    void readsBackThroughAssimpAndTinygltf_data();
    void readsBackThroughAssimpAndTinygltf();
    void nonAsciiPath();

private:
    static QString example(const QString& name) {
        return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
               QStringLiteral("/resources/examples/") + name;
    }
    QTemporaryDir tmp_;
};

void TestGlb::readsBackThroughAssimpAndTinygltf_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<int>("strings");
    using S = interchange::StringsAs;
    QTest::newRow("hyperboloid tubes") << "hyperboloid.sculpt" << int(S::Tubes);
    QTest::newRow("hyperboloid lines") << "hyperboloid.sculpt" << int(S::Lines);
    QTest::newRow("hyperboloid hoops only") << "hyperboloid.sculpt" << int(S::None);
    QTest::newRow("gabo_s tubes") << "gabo_s.sculpt" << int(S::Tubes);
    QTest::newRow("large tubes") << "large.sculpt" << int(S::Tubes);
    QTest::newRow("large lines") << "large.sculpt" << int(S::Lines);
}

void TestGlb::readsBackThroughAssimpAndTinygltf() {
    QFETCH(QString, example);
    QFETCH(int, strings);
    model::Document doc;
    QString error;
    QVERIFY2(doc.load(TestGlb::example(example), &error), qPrintable(error));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs(strings);
    const QString path = tmp_.filePath(QStringLiteral("out.glb"));
    QVERIFY2(interchange::exportDocument(doc, options, path, &error), qPrintable(error));
    const Expected e = expectedFor(doc, options.strings);
    QVERIFY(e.meshes > 0 && e.vertices > 0);
    // And the parts are the document: its box, in metres and y-up (as the Assimp-written file).
    const Eigen::AlignedBox3d world =
        options.strings == interchange::StringsAs::None ? Eigen::AlignedBox3d() : doc.bounds();
    if (!world.isEmpty()) {
        const Eigen::AlignedBox3d turned(
            Eigen::Vector3d(world.min().x(), world.min().z(), -world.max().y()) * 0.001,
            Eigen::Vector3d(world.max().x(), world.max().z(), -world.min().y()) * 0.001);
        QVERIFY2(near(e.bounds, turned, 5e-4), qPrintable(boxText(e.bounds)));
    }

    // tinygltf: the container and every index checked by its loader; one buffer.
    {
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string err, warn;
        const bool loaded = loader.LoadBinaryFromFile(
            &model, &err, &warn, QFile::encodeName(path).toStdString(), tinygltf::REQUIRE_ALL);
        QVERIFY2(loaded, err.c_str());
        QVERIFY2(err.empty(), err.c_str());
        QVERIFY2(warn.empty(), warn.c_str());
        QCOMPARE(model.asset.version, std::string("2.0"));
        QCOMPARE(model.buffers.size(), std::size_t(1));
        QVERIFY(model.extensionsUsed.empty());
        QCOMPARE(model.meshes.size(), e.meshes);
        QCOMPARE(model.materials.size(), e.meshes);
        QCOMPARE(model.nodes.size(), e.meshes + 1); // the root and one node per part
        QCOMPARE(model.scenes.size(), std::size_t(1));
        QCOMPARE(model.nodes[std::size_t(model.scenes[0].nodes.at(0))].children.size(), e.meshes);
        std::size_t vertices = 0, triangles = 0, lines = 0;
        Eigen::AlignedBox3d bounds;
        for (std::size_t m = 0; m < model.meshes.size(); ++m) {
            const tinygltf::Mesh& mesh = model.meshes[m];
            QCOMPARE(mesh.name, e.names[m]);
            QCOMPARE(mesh.primitives.size(), std::size_t(1));
            const tinygltf::Primitive& p = mesh.primitives[0];
            QCOMPARE(model.materials[std::size_t(p.material)].name, e.names[m] + "_material");
            const tinygltf::Accessor& position =
                model.accessors[std::size_t(p.attributes.at("POSITION"))];
            QCOMPARE(position.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
            QCOMPARE(position.minValues.size(), std::size_t(3));
            vertices += position.count;
            // The accessor's min/max are the data's: read the floats back from the buffer.
            const tinygltf::BufferView& view = model.bufferViews[std::size_t(position.bufferView)];
            QCOMPARE(view.buffer, 0);
            QVERIFY(view.byteOffset % 4 == 0);
            QVERIFY(view.byteOffset + view.byteLength <= model.buffers[0].data.size());
            Eigen::AlignedBox3d box;
            for (std::size_t v = 0; v < position.count; ++v) {
                float xyz[3];
                std::memcpy(xyz, model.buffers[0].data.data() + view.byteOffset + 12 * v, 12);
                box.extend(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
            }
            for (int k = 0; k < 3; ++k) {
                QCOMPARE(float(position.minValues[std::size_t(k)]), float(box.min()[k]));
                QCOMPARE(float(position.maxValues[std::size_t(k)]), float(box.max()[k]));
            }
            bounds.extend(box);
            const tinygltf::Accessor& indices = model.accessors[std::size_t(p.indices)];
            QCOMPARE(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            if (p.mode == TINYGLTF_MODE_TRIANGLES) {
                QVERIFY(p.attributes.count("NORMAL") == 1);
                triangles += indices.count / 3;
            } else {
                QCOMPARE(p.mode, TINYGLTF_MODE_LINE);
                lines += indices.count / 2;
            }
        }
        QCOMPARE(vertices, e.vertices);
        QCOMPARE(triangles, e.triangles);
        QCOMPARE(lines, e.lines);
        QVERIFY2(near(bounds, e.bounds, 1e-6), qPrintable(boxText(bounds)));
    }

    // Assimp's importer (what `stringsculpt-cli import` and meshinfo use), no post-processing.
    {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(QFile::encodeName(path).toStdString(), 0);
        QVERIFY2(scene, importer.GetErrorString());
        QCOMPARE(std::size_t(scene->mNumMeshes), e.meshes);
        std::size_t vertices = 0, triangles = 0, lines = 0;
        Eigen::AlignedBox3d bounds;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
            const aiMesh* mesh = scene->mMeshes[m];
            vertices += mesh->mNumVertices;
            for (unsigned v = 0; v < mesh->mNumVertices; ++v)
                bounds.extend(Eigen::Vector3d(mesh->mVertices[v].x, mesh->mVertices[v].y,
                                              mesh->mVertices[v].z));
            for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
                triangles += mesh->mFaces[f].mNumIndices == 3 ? 1 : 0;
                lines += mesh->mFaces[f].mNumIndices == 2 ? 1 : 0;
            }
        }
        QCOMPARE(vertices, e.vertices);
        QCOMPARE(triangles, e.triangles);
        QCOMPARE(lines, e.lines);
        QVERIFY2(near(bounds, e.bounds, 1e-6), qPrintable(boxText(bounds)));
    }
}

void TestGlb::nonAsciiPath() {
    // The file name goes to the writer in the local 8-bit encoding (UTF-8 here).
    model::Document doc;
    QString error;
    QVERIFY2(doc.load(example(QStringLiteral("hyperboloid.sculpt")), &error), qPrintable(error));
    const QString path = tmp_.filePath(QStringLiteral("Skulptür ünd Fäden.glb"));
    QVERIFY2(interchange::exportDocument(doc, {}, path, &error), qPrintable(error));
    QVERIFY(readFile(path).startsWith("glTF"));
    QCOMPARE(QDir(tmp_.path()).entryList(QDir::Files).filter(QStringLiteral("Fäden")).size(), 1);
}

QTEST_GUILESS_MAIN(TestGlb)
#include "tst_glb.moc"
