// tst_mesh_part: imported mesh parts in the document — import (centred or as given) with undo and
// redo, move/recolour/hook/erase like any hoop, holes refused on every path, bounds, the .sculpt
// mesh block (bit-exact round trip, version 2 only when needed) and malformed mesh blocks refused
// with one line each and the open document untouched.
#include "TestDocuments.h"

#include <model/Validation.h>
#include <model/commands/ImportMeshPartCommand.h>
#include <model/commands/RemoveHoopCommand.h>

#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtEndian>
#include <QtTest/QtTest>
#include <sweep/MeshSolid.h>

#include <cmath>
#include <cstring>

using namespace model;

namespace {

/// Box [0,a]x[0,b]x[0,c] shifted by o: 8 vertices, 12 outward triangles.
sweep::TriangleMesh boxMesh(double a, double b, double c, const Vec3& o = Vec3::Zero()) {
    sweep::TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        m.positions.push_back(float(o.x() + ((i & 1) ? a : 0.0)));
        m.positions.push_back(float(o.y() + ((i & 2) ? b : 0.0)));
        m.positions.push_back(float(o.z() + ((i & 4) ? c : 0.0)));
    }
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

template <class T> QString base64(const std::vector<T>& values) {
    QByteArray bytes(qsizetype(4 * values.size()), Qt::Uninitialized);
    for (std::size_t i = 0; i < values.size(); ++i) {
        quint32 w;
        std::memcpy(&w, &values[i], 4);
        qToLittleEndian<quint32>(w, reinterpret_cast<uchar*>(bytes.data()) + 4 * i);
    }
    return QString::fromLatin1(bytes.toBase64());
}

HoopId importBox(Document& d, const Vec3& at = Vec3(0, 0, 500)) {
    MeshPartOptions options;
    options.name = "Block";
    options.source = "block.stl";
    options.sourceUnits = "m";
    options.position = at;
    auto* command =
        testbuild::push<ImportMeshPartCommand>(d, boxMesh(40, 30, 20, Vec3(1000, 0, 0)), options);
    return command->hoopId();
}

} // namespace

class TestMeshPart : public QObject {
    Q_OBJECT

private slots:
    void importCentredWithUndoRedo() {
        Document d;
        const HoopId id = importBox(d);
        QVERIFY(d.hoop(id));
        const Hoop& h = *d.hoop(id);
        QVERIFY(h.shape.isMesh());
        QCOMPARE(h.name, QString("Block"));
        QCOMPARE(h.shape.meshSource, QString("block.stl"));
        QCOMPARE(d.undoStack().undoText(), QString("Import mesh part"));
        const sweep::HoopSolid& solid = d.solid(id);
        QVERIFY(solid.isMesh());
        QVERIFY(d.solidError(id).isEmpty());
        const sweep::MassProperties mp = solid.massProperties(1.0);
        QVERIFY(std::abs(mp.volume - 24000.0) < 1e-6);
        QVERIFY(mp.centerOfMass.norm() < 1e-4); // centred: the centre of mass is the local origin
        QCOMPARE(h.pose.position, Vec3(0, 0, 500));
        const Eigen::AlignedBox3d box = d.bounds();
        QVERIFY((box.min() - Vec3(-20, -15, 490)).norm() < 1e-4);
        QVERIFY((box.max() - Vec3(20, 15, 510)).norm() < 1e-4);

        const QByteArray after = testdocs::bytes(d);
        d.undoStack().undo();
        QVERIFY(d.hoops().empty());
        QVERIFY(d.bounds().isEmpty());
        d.undoStack().redo();
        QCOMPARE(testdocs::bytes(d), after);
        QVERIFY(d.solid(id).isMesh());

        // Not centred and no position: as given, identity pose.
        MeshPartOptions asIs;
        asIs.centre = false;
        const HoopId raw =
            testbuild::push<ImportMeshPartCommand>(d, boxMesh(10, 10, 10, Vec3(5, 5, 5)), asIs)
                ->hoopId();
        QCOMPARE(d.hoop(raw)->pose.position, Vec3::Zero());
        QVERIFY((d.solid(raw).massProperties(1.0).centerOfMass - Vec3(10, 10, 10)).norm() < 1e-9);
        // Centred with no position: stays where it was in the world.
        MeshPartOptions inPlace;
        const HoopId placed =
            testbuild::push<ImportMeshPartCommand>(d, boxMesh(10, 10, 10, Vec3(5, 5, 5)), inPlace)
                ->hoopId();
        QVERIFY((d.hoop(placed)->pose.position - Vec3(10, 10, 10)).norm() < 1e-6);
        QCOMPARE(d.hoop(placed)->name, QString("Mesh part"));
    }

    void badMeshIsRefusedAndDocumentUntouched() {
        Document d;
        testbuild::stackedRings(d);
        const QByteArray before = testdocs::bytes(d);
        const int steps = d.undoStack().count();
        sweep::TriangleMesh open = boxMesh(10, 10, 10);
        open.indices.resize(open.indices.size() - 3);
        auto* command = new ImportMeshPartCommand(d, open);
        QVERIFY(command->isObsolete());
        QCOMPARE(command->problems().size(), 1);
        QVERIFY2(command->problems()[0].startsWith("hoop.mesh: ") &&
                     command->problems()[0].contains("hole"),
                 qPrintable(command->problems()[0]));
        d.undoStack().push(command);
        QCOMPARE(testdocs::bytes(d), before);
        QCOMPARE(d.undoStack().count(), steps);
    }

    void behavesLikeAHoop() {
        Document d;
        const auto sample = testbuild::stackedRings(d);
        const QByteArray start = testdocs::bytes(d);
        const HoopId id = importBox(d);
        Pose pose;
        pose.position = Vec3(100, 0, 300);
        pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
        testbuild::push<MoveHoopCommand>(d, id, pose, 0);
        QCOMPARE(d.hoop(id)->pose, pose);
        testbuild::push<RecolourHoopCommand>(d, id, QColor("#ff00ff"));
        QCOMPARE(d.hoop(id)->colour, QColor("#ff00ff"));
        Hook hook;
        hook.hoop = id;
        hook.position = Vec3(100, 0, 600);
        hook.localPoint = Vec3(0, 0, 10);
        hook.lengthMm = 290;
        const HookId hookId = testbuild::push<AddHookCommand>(d, hook)->hookId();
        QVERIFY((d.hookAttachmentPoint(hookId) - Vec3(100, 0, 310)).norm() < 1e-9);
        const QByteArray hung = testdocs::bytes(d);
        testbuild::push<RemoveHoopCommand>(d, id);
        QVERIFY(!d.hoop(id) && !d.hook(hookId));
        d.undoStack().undo();
        QCOMPARE(testdocs::bytes(d), hung);
        for (int i = 0; i < 4; ++i)
            d.undoStack().undo(); // hook, recolour, move, import
        QCOMPARE(testdocs::bytes(d), start);
        Q_UNUSED(sample);
    }

    void holesAreRefused() {
        Document d;
        const auto sample = testbuild::stackedRings(d);
        const HoopId id = importBox(d);
        const QByteArray before = testdocs::bytes(d);
        Sector sector;
        sector.hoop = id;
        auto* add = new AddSectorCommand(d, sector);
        QVERIFY(add->isObsolete());
        QCOMPARE(add->problems().size(), 1);
        QVERIFY(add->problems()[0].contains("imported mesh parts carry no holes"));
        d.undoStack().push(add);
        // Moving an existing sector onto the mesh part.
        Sector moved = *d.sector(sample.sectors[0]);
        moved.hoop = id;
        auto* edit = new EditSectorCommand(d, moved);
        QVERIFY(edit->isObsolete());
        QVERIFY(edit->problems().join(' ').contains("carry no holes"));
        d.undoStack().push(edit);
        // Turning a hoop with sectors into a mesh part, and editing a mesh part's profile.
        HoopShape meshShape = d.hoop(id)->shape;
        auto* reshape = new EditHoopShapeCommand(d, sample.hoops[0], meshShape);
        QVERIFY(reshape->isObsolete());
        QVERIFY(reshape->problems().join(' ').contains("remove its sectors first"));
        d.undoStack().push(reshape);
        auto* profile = new EditHoopProfileCommand(d, id, sweep::ProfileSpec{});
        QVERIFY(profile->isObsolete());
        d.undoStack().push(profile);
        QCOMPARE(testdocs::bytes(d), before);
        // A stray sector (not through validation) gets no holes rather than a crash.
        QVERIFY(d.localAnchorPoints(SectorId(999999)).empty());
        // A hoop without sectors may become a mesh part, and back (undo).
        const HoopId plain =
            testbuild::push<AddHoopCommand>(d, testbuild::smallRing(100, {0, 0, 0}))->hoopId();
        testbuild::push<EditHoopShapeCommand>(d, plain, meshShape);
        QVERIFY(d.solid(plain).isMesh());
        d.undoStack().undo();
        QVERIFY(!d.solid(plain).isMesh());
    }

    void fileRoundTripIsBitExact() {
        Document d;
        testbuild::stackedRings(d);
        QCOMPARE(QJsonDocument::fromJson(testdocs::bytes(d)).object()["version"].toInt(), 1);
        // Awkward floats: thirds, a tiny value, negative zero.
        sweep::TriangleMesh m = boxMesh(1.0 / 3.0, 1e-3, 7.1, Vec3(-0.1, 1e-30, 12345.678));
        m.positions[0] = -0.0f;
        MeshPartOptions options;
        options.centre = false;
        options.source = QString::fromUtf8("Teil \xc3\xa9.obj");
        const HoopId id = testbuild::push<ImportMeshPartCommand>(d, m, options)->hoopId();
        const QByteArray first = testdocs::bytes(d);
        const QJsonObject root = QJsonDocument::fromJson(first).object();
        QCOMPARE(root["version"].toInt(), 2);
        const QJsonObject block = root["hoops"].toArray()[3].toObject()["mesh"].toObject();
        QCOMPARE(block["vertex_count"].toInt(), 8);
        QCOMPARE(block["triangle_count"].toInt(), 12);
        QVERIFY(!root["hoops"].toArray()[3].toObject().contains("curve"));

        QTemporaryDir dir;
        const QString path = dir.filePath("mesh.sculpt");
        QString error;
        QVERIFY2(d.save(path, &error), qPrintable(error));
        Document loaded;
        QVERIFY2(loaded.load(path, &error), qPrintable(error));
        const Hoop& h = *loaded.hoop(id);
        QVERIFY(h.shape.isMesh());
        QCOMPARE(h.shape.mesh->positions.size(), m.positions.size());
        QVERIFY(std::memcmp(h.shape.mesh->positions.data(), m.positions.data(),
                            4 * m.positions.size()) == 0);
        QCOMPARE(h.shape.mesh->indices, m.indices);
        QCOMPARE(h.shape.meshSource, options.source);
        QCOMPARE(testdocs::bytes(loaded), first);
        QVERIFY(loaded.solid(id).isMesh());
    }

    void malformedMeshBlocks_data() {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        const sweep::TriangleMesh m = boxMesh(10, 10, 10);
        std::vector<float> nan = m.positions;
        nan[4] = std::nanf("");
        std::vector<std::uint32_t> outOfRange = m.indices;
        outOfRange[7] = 8;
        std::vector<std::uint32_t> open(m.indices.begin(), m.indices.end() - 3);
        std::vector<std::uint32_t> flipped = m.indices;
        std::swap(flipped[0], flipped[1]);
        QTest::newRow("bad base64")
            << "mesh.positions" << QJsonValue(QString(base64(m.positions)).replace(4, 1, "*"))
            << "hoops[0].mesh.positions: is not valid base64";
        QTest::newRow("index out of range")
            << "mesh.indices" << QJsonValue(base64(outOfRange))
            << "hoops[0].mesh: Triangle 2 of the mesh refers to vertex 8";
        QTest::newRow("NaN")
            << "mesh.positions" << QJsonValue(base64(nan))
            << "hoops[0].mesh: Vertex 1 of the mesh has a coordinate that is not a finite number";
        QTest::newRow("count mismatch")
            << "mesh.vertex_count" << QJsonValue(9)
            << "hoops[0].mesh.positions: holds 128 base64 characters, but 27 values need 144";
        QTest::newRow("huge count claim") << "mesh.triangle_count" << QJsonValue(1e12)
                                          << "hoops[0].mesh.triangle_count: must be an integer in "
                                             "[4, 4000000] (got 1000000000000)";
        QTest::newRow("fractional count")
            << "mesh.vertex_count" << QJsonValue(8.5)
            << "hoops[0].mesh.vertex_count: must be an integer in [4, 2000000]";
        QTest::newRow("missing indices") << "mesh.indices" << QJsonValue(QJsonValue::Undefined)
                                         << "hoops[0].mesh.indices: missing";
        QTest::newRow("not a string")
            << "mesh.positions" << QJsonValue(QJsonArray{1, 2, 3})
            << "hoops[0].mesh.positions: expected a base64 string, got an array";
        QTest::newRow("open") << "mesh.indices" << QJsonValue(base64(open))
                              << "hoops[0].mesh.indices: holds";
        QTest::newRow("open, counts right")
            << "mesh"
            << QJsonValue(QJsonObject{{"vertex_count", 8},
                                      {"triangle_count", 11},
                                      {"positions", base64(m.positions)},
                                      {"indices", base64(open)}})
            << "hoops[0].mesh: The mesh is not closed";
        QTest::newRow("flipped triangle")
            << "mesh.indices" << QJsonValue(base64(flipped))
            << "hoops[0].mesh: The mesh is not a closed, consistently oriented surface";
        QTest::newRow("unknown field")
            << "mesh.normals" << QJsonValue("AAAA") << "hoops[0].mesh.normals: unknown field";
    }
    void malformedMeshBlocks() {
        QFETCH(QString, field);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        Document good;
        MeshPartOptions options;
        options.centre = false;
        testbuild::push<ImportMeshPartCommand>(good, boxMesh(10, 10, 10), options);
        const QByteArray valid = testdocs::bytes(good);
        QVERIFY(SculptFile::read(valid).ok);
        const QByteArray bad = testdocs::withValue(valid, "hoops[0]." + field, value);
        const SculptFile::ReadResult result = SculptFile::read(bad);
        QVERIFY(!result.ok);
        QVERIFY2(result.errors.size() == 1 && result.errors[0].startsWith(expected),
                 qPrintable(result.errors.join('\n')));
        QVERIFY(!result.errors[0].contains('\n'));

        // Loading it leaves an open document untouched.
        Document d;
        testbuild::stackedRings(d);
        const QByteArray before = testdocs::bytes(d);
        QTemporaryDir dir;
        QFile file(dir.filePath("bad.sculpt"));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(bad);
        file.close();
        QString error;
        QVERIFY(!d.load(file.fileName(), &error));
        QVERIFY(error.contains(expected));
        QCOMPARE(testdocs::bytes(d), before);
    }

    void corruptedMeshBlocksNeverCrash() {
        // 400 random one-character changes in the base64 strings: each file either reads (the
        // change kept the mesh closed and finite) or is refused with one-line errors.
        Document good;
        MeshPartOptions options;
        options.centre = false;
        testbuild::push<ImportMeshPartCommand>(good, boxMesh(10, 20, 30, Vec3(1, 2, 3)), options);
        const QJsonObject block = QJsonDocument::fromJson(testdocs::bytes(good))
                                      .object()["hoops"]
                                      .toArray()[0]
                                      .toObject()["mesh"]
                                      .toObject();
        const QString alphabet =
            QStringLiteral("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=*");
        QRandomGenerator random(42);
        int refused = 0;
        for (int i = 0; i < 400; ++i) {
            const QString field = i % 2 ? "positions" : "indices";
            QString text = block[field].toString();
            text[random.bounded(int(text.size()))] = alphabet[random.bounded(int(alphabet.size()))];
            const SculptFile::ReadResult result = SculptFile::read(
                testdocs::withValue(testdocs::bytes(good), "hoops[0].mesh." + field, text));
            if (!result.ok) {
                ++refused;
                QVERIFY(!result.errors.isEmpty());
                for (const QString& e : result.errors)
                    QVERIFY(e.startsWith("hoops[0].mesh") && !e.contains('\n'));
            } else {
                QVERIFY(sweep::meshProblem(*result.data.hoops[0].shape.mesh).empty());
            }
        }
        QVERIFY(refused > 100);
    }

    void sectorOnAMeshPartInAFileIsRefused() {
        Document d;
        MeshPartOptions options;
        testbuild::push<ImportMeshPartCommand>(d, boxMesh(10, 10, 10), options);
        QByteArray json = testdocs::bytes(d);
        QJsonObject root = QJsonDocument::fromJson(json).object();
        root["sectors"] = QJsonArray{
            QJsonObject{{"id", 50}, {"hoop", 1}, {"start", 0}, {"end", 0}, {"anchors", 8}}};
        const SculptFile::ReadResult result = SculptFile::read(QJsonDocument(root).toJson());
        QVERIFY(!result.ok);
        QCOMPARE(result.errors.size(), 1);
        QVERIFY2(result.errors[0].startsWith("sectors[0].hoop: imported mesh parts carry no holes"),
                 qPrintable(result.errors[0]));
    }

    void newerVersionIsRefused() {
        Document d;
        testbuild::push<ImportMeshPartCommand>(d, boxMesh(10, 10, 10), MeshPartOptions{});
        const SculptFile::ReadResult result = SculptFile::read(
            testdocs::withValue(testdocs::bytes(d), "version", SculptFile::formatVersion + 1));
        QVERIFY(!result.ok);
        QVERIFY(result.errors[0].contains(
            QStringLiteral("reads format version %1 and older").arg(SculptFile::formatVersion)));
    }
};

QTEST_GUILESS_MAIN(TestMeshPart)
#include "tst_mesh_part.moc"
