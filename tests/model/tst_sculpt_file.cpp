// tst_sculpt_file: the `.sculpt` format — save -> load -> save is byte-identical, saving is atomic
// and loading swaps only on success, and every kind of invalid file (malformed JSON, wrong types,
// missing and unknown fields, dangling and duplicate ids, out-of-range values, newer versions)
// is refused with an error naming the JSON path and the problem.
#include "TestDocuments.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace model;
using testdocs::withoutField;
using testdocs::withValue;

class TestSculptFile : public QObject {
    Q_OBJECT
private:
    QByteArray sampleJson() {
        Document d;
        testbuild::stackedRings(d);
        return testdocs::bytes(d);
    }
    QString firstError(const QByteArray& json) {
        const SculptFile::ReadResult result = SculptFile::read(json);
        return result.errors.isEmpty() ? QString() : result.errors.join('\n');
    }

private slots:
    void writesTheEnvelope() {
        const QJsonObject root = QJsonDocument::fromJson(sampleJson()).object();
        QCOMPARE(root["format"].toString(), QString("stringsculpt"));
        QCOMPARE(root["version"].toInt(), 1);
        QCOMPARE(root["hoops"].toArray().size(), 3);
        QCOMPARE(root["scene"].toObject()["units"].toString(), QString("mm"));
    }

    void prestressFieldsAreVersionThreeOnlyWhenUsed() {
        Document d;
        const auto sample = testbuild::stackedRings(d);
        QCOMPARE(SculptFile::requiredVersion(d.data()), 1);
        QVERIFY(!sampleJson().contains("pretension_n"));
        QVERIFY(!sampleJson().contains("fabrication_tolerance_mm"));
        DocumentData data = d.data();
        data.stringings[0].material.pretensionN = 12.5;
        data.hooks[0].pretensionN = 3.25;
        data.scene.fabricationToleranceMm = 0.1;
        data.scene.groundFriction = 0.8;
        const QByteArray json = SculptFile::write(data);
        const QJsonObject root = QJsonDocument::fromJson(json).object();
        QCOMPARE(root["version"].toInt(), 3);
        QCOMPARE(root["stringings"]
                     .toArray()[0]
                     .toObject()["material"]
                     .toObject()["pretension_n"]
                     .toDouble(),
                 12.5);
        QCOMPARE(root["hooks"].toArray()[0].toObject()["pretension_n"].toDouble(), 3.25);
        QCOMPARE(root["scene"].toObject()["fabrication_tolerance_mm"].toDouble(), 0.1);
        QCOMPARE(root["scene"].toObject()["ground_friction"].toDouble(), 0.8);
        const SculptFile::ReadResult read = SculptFile::read(json);
        QVERIFY2(read.ok, qPrintable(read.errors.join('\n')));
        QCOMPARE(read.data.stringings[0].material.pretensionN, 12.5);
        QCOMPARE(read.data.hooks[0].pretensionN, 3.25);
        QCOMPARE(read.data.scene.fabricationToleranceMm, 0.1);
        QCOMPARE(read.data.scene.groundFriction, 0.8);
        QCOMPARE(SculptFile::write(read.data), json);
        // Negative pretension and friction are refused with their paths.
        const QString negative =
            firstError(withValue(json, "stringings[0].material.pretension_n", -1));
        QVERIFY2(negative.contains("stringings[0].material.pretension_n"), qPrintable(negative));
        QVERIFY(firstError(withValue(json, "scene.ground_friction", -0.5))
                    .contains("scene.ground_friction"));
        QVERIFY(firstError(withValue(json, "hooks[0].pretension_n", -2))
                    .contains("hooks[0].pretension_n"));
        Q_UNUSED(sample);
    }

    void saveLoadSaveIsByteIdentical() {
        Document d;
        const auto sample = testbuild::stackedRings(d);
        // Awkward values: non-terminating binary fractions, tiny numbers, a rotated pose, points.
        Hoop freehand = testbuild::smallRing(1.0 / 3.0 * 600, {0.1, 0.2, 1e-7});
        freehand.shape.curve.kind = sweep::CurveSpec::Kind::Freehand;
        freehand.fromFreehand = true;
        freehand.name = QString::fromUtf8("Strich \xc3\xa9\xe2\x9c\x93");
        for (int i = 0; i < 7; ++i)
            freehand.shape.curve.points.push_back(
                {std::cos(i * 0.9) * 100, std::sin(i) * 77.7, i / 3.0});
        freehand.shape.sweep.caps = sweep::CapStyle::Flat;
        freehand.shape.sweep.up = Vec3(0, 0.6, 0.8);
        freehand.shape.curve.closed = false;
        freehand.pose.rotation =
            Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
        testbuild::push<AddHoopCommand>(d, freehand);
        const QByteArray first = testdocs::bytes(d);
        const SculptFile::ReadResult read = SculptFile::read(first);
        QVERIFY2(read.ok, qPrintable(read.errors.join('\n')));
        QCOMPARE(SculptFile::write(read.data), first);
        Q_UNUSED(sample);
    }

    void saveToDiskAndLoadBack() {
        QTemporaryDir dir;
        const QString path = dir.filePath("a.sculpt");
        Document d;
        testbuild::stackedRings(d);
        QVERIFY(!d.undoStack().isClean());
        QString error;
        QVERIFY2(d.save(path, &error), qPrintable(error));
        QVERIFY(d.undoStack().isClean());
        Document e;
        QSignalSpy reset(&e, &Document::documentReset);
        QVERIFY2(e.load(path, &error), qPrintable(error));
        QCOMPARE(reset.count(), 1);
        QCOMPARE(testdocs::bytes(e), testdocs::bytes(d));
        QVERIFY(!d.save(dir.filePath("no/such/dir/b.sculpt"), &error));
        QVERIFY(error.contains("cannot write"));
    }

    void newIdsDoNotCollideAfterLoad() {
        Document d;
        QVERIFY(!d.load("/nonexistent/x.sculpt", nullptr));
        d.reset(SculptFile::read(sampleJson()).data);
        const HoopId added =
            testbuild::push<AddHoopCommand>(d, testbuild::smallRing(100, {0, 0, 0}))->hoopId();
        for (const Sector& s : d.sectors())
            QVERIFY(s.id.value != added.value);
        for (const Hook& h : d.hooks())
            QVERIFY(h.id.value != added.value);
    }

    void invalidFiles_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray ok = sampleJson();
        QTest::newRow("malformed")
            << QByteArray("{\n  \"format\": \"stringsculpt\",\n  \"version\": }")
            << "malformed JSON at line 3";
        QTest::newRow("NaN literal")
            << QByteArray(ok).replace("\"anchors\": 12", "\"anchors\": NaN") << "malformed JSON";
        QTest::newRow("infinite number")
            << QByteArray(ok).replace("\"anchors\": 12", "\"anchors\": 1e999") << "malformed JSON";
        QTest::newRow("not an object")
            << QByteArray("[1, 2]") << "expected an object, got an array";
        QTest::newRow("wrong format")
            << withValue(ok, "format", "svg") << "format: expected \"stringsculpt\"";
        QTest::newRow("missing version") << withoutField(ok, "version") << "version: missing";
        QTest::newRow("newer version")
            << withValue(ok, "version", SculptFile::formatVersion + 1)
            << QStringLiteral("version: this file is format version %1, written by a newer "
                              "StringSculpt")
                   .arg(SculptFile::formatVersion + 1);
        QTest::newRow("wrong type") << withValue(ok, "hoops[2].profile.width", "wide")
                                    << "hoops[2].profile.width: expected a number, got a string";
        QTest::newRow("NaN as string") << withValue(ok, "sectors[1].start", "NaN")
                                       << "sectors[1].start: expected a number, got a string";
        QTest::newRow("array expected")
            << withValue(ok, "hoops", 3) << "hoops: expected an array, got a number";
        QTest::newRow("object expected") << withValue(ok, "hoops[0].curve", true)
                                         << "hoops[0].curve: expected an object, got a boolean";
        QTest::newRow("vector size")
            << withValue(ok, "hoops[0].pose.position", QJsonArray{1, 2})
            << "hoops[0].pose.position: expected an array of 3 numbers, got 2 items";
        QTest::newRow("missing field")
            << withoutField(ok, "sectors[0].anchors") << "sectors[0].anchors: missing";
        QTest::newRow("missing id") << withoutField(ok, "hooks[1].id") << "hooks[1].id: missing";
        QTest::newRow("missing curve kind")
            << withoutField(ok, "hoops[1].curve.kind") << "hoops[1].curve.kind: missing";
        QTest::newRow("unknown field") << withValue(ok, "hoops[0].profile.widht", 3)
                                       << "hoops[0].profile.widht: unknown field";
        QTest::newRow("unknown kind") << withValue(ok, "hoops[0].curve.kind", "blob")
                                      << "hoops[0].curve.kind: expected one of circle";
        QTest::newRow("dangling sector") << withValue(ok, "stringings[0].from", 999)
                                         << "stringings[0].from: no sector with id 999";
        QTest::newRow("dangling hoop")
            << withValue(ok, "sectors[2].hoop", 77) << "sectors[2].hoop: no hoop with id 77";
        QTest::newRow("dangling hook hoop")
            << withValue(ok, "hooks[0].hoop", 55) << "hooks[0].hoop: no hoop with id 55";
        QTest::newRow("duplicate id")
            << withValue(ok, "sectors[0].id", 1) << "sectors[0].id: duplicate id 1";
        QTest::newRow("zero id") << withValue(ok, "hoops[0].id", 0)
                                 << "hoops[0].id: expected a positive integer id, got 0";
        QTest::newRow("negative count")
            << withValue(ok, "sectors[0].anchors", -3)
            << "sectors[0].anchors: must be an integer in [1, 10000] (got -3)";
        QTest::newRow("a million anchors")
            << withValue(ok, "sectors[0].anchors", 1000000)
            << "sectors[0].anchors: must be an integer in [1, 10000] (got 1000000)";
        QTest::newRow("fractional count") << withValue(ok, "sectors[0].anchors", 2.5)
                                          << "sectors[0].anchors: expected an integer, got 2.5";
        QTest::newRow("negative width")
            << withValue(ok, "hoops[2].profile.width", -3)
            << "hoops[2].profile.width: must be a number in (0, 1000] (got -3)";
        QTest::newRow("start out of range")
            << withValue(ok, "sectors[1].start", 1.5)
            << "sectors[1].start: must be a number in [0, 1] (got 1.5)";
        QTest::newRow("too many sides") << withValue(ok, "hoops[1].curve.sides", 5000)
                                        << "hoops[1].curve.sides: must be an integer in [3, 1000]";
        QTest::newRow("density zero") << withValue(ok, "hoops[1].density_g_cm3", 0)
                                      << "hoops[1].density_g_cm3: must be a number in (0, 100]";
        QTest::newRow("rotation not unit") << withValue(ok, "hoops[0].pose.rotation.w", 3)
                                           << "hoops[0].pose.rotation: must be a unit quaternion";
        QTest::newRow("bad colour")
            << withValue(ok, "hoops[0].colour", "red")
            << "hoops[0].colour: expected a colour \"#rrggbb\", got \"red\"";
        QTest::newRow("unknown pattern") << withValue(ok, "stringings[1].pattern.name", "spiral")
                                         << "stringings[1].pattern: unknown pattern \"spiral\"";
        QTest::newRow("pattern parameter range")
            << withValue(ok, "stringings[0].pattern.parameters.k", 99999999)
            << "stringings[0].pattern: parameter \"k\" must be in";
        QTest::newRow("unknown pattern parameter")
            << withValue(ok, "stringings[0].pattern.parameters.q", 1)
            << "stringings[0].pattern: pattern \"shifted\" has no parameter \"q\"";
        QTest::newRow("self stringing") << withValue(ok, "stringings[0].to", 4)
                                        << "stringings[0].to: must differ from \"from\"";
        QTest::newRow("string diameter")
            << withValue(ok, "stringings[0].material.diameter_mm", -1)
            << "stringings[0].material.diameter_mm: must be a number in (0, 100]";
        QTest::newRow("hook length") << withValue(ok, "hooks[0].length_mm", 0)
                                     << "hooks[0].length_mm: must be a number in (0, 1000000]";
        QTest::newRow("too many points")
            << withValue(ok, "hoops[0].curve.points",
                         QJsonArray::fromVariantList(QVariantList(200000, QVariantList{0, 0, 0})))
            << "hoops[0].curve.points: too many points (200000, at most 100000)";
        QTest::newRow("caps") << withValue(ok, "hoops[1].sweep.caps", "pointy")
                              << "hoops[1].sweep.caps: expected one of round, flat, got \"pointy\"";
        QTest::newRow("units") << withValue(ok, "scene.units", "inch")
                               << "scene.units: expected \"mm\", got \"inch\"";
    }

    void invalidFiles() {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const SculptFile::ReadResult result = SculptFile::read(json);
        QVERIFY(!result.ok);
        const QString errors = result.errors.join('\n');
        QVERIFY2(errors.contains(expected),
                 qPrintable("expected \"" + expected + "\" in:\n" + errors));
    }

    void everyProblemIsReported() {
        QByteArray json = withValue(sampleJson(), "hoops[0].profile.width", "x");
        json = withValue(json, "sectors[1].name", 5);
        const SculptFile::ReadResult result = SculptFile::read(json);
        QCOMPARE(result.errors.size(), 2);
    }

    void documentedMinimalFileLoads() {
        QFile doc(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/docs/FILE_FORMAT.md");
        QVERIFY(doc.open(QIODevice::ReadOnly));
        const QByteArray text = doc.readAll();
        const int start = int(text.indexOf("```json\n")) + 8;
        const QByteArray json = text.mid(start, text.indexOf("```", start) - start);
        const SculptFile::ReadResult result = SculptFile::read(json);
        QVERIFY2(result.ok, qPrintable(result.errors.join('\n')));
        QCOMPARE(result.data.stringings.size(), size_t(1));
        QCOMPARE(result.data.stringings[0].pattern.parameters.value("k"), 12);
    }

    void failedLoadLeavesDocumentUntouched() {
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.sculpt");
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(withValue(sampleJson(), "sectors[0].anchors", -1));
        file.close();

        Document d;
        testbuild::stackedRings(d);
        const QByteArray before = testdocs::bytes(d);
        const int undoCount = d.undoStack().count();
        QSignalSpy reset(&d, &Document::documentReset);
        QString error;
        QVERIFY(!d.load(bad, &error));
        QVERIFY(error.contains("sectors[0].anchors"));
        QVERIFY(!d.load(dir.filePath("missing.sculpt"), &error));
        QVERIFY(error.startsWith("cannot open"));
        QCOMPARE(testdocs::bytes(d), before);
        QCOMPARE(d.undoStack().count(), undoCount);
        QCOMPARE(reset.count(), 0);
    }
};

QTEST_GUILESS_MAIN(TestSculptFile)
#include "tst_sculpt_file.moc"
