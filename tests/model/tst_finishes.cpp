// tst_finishes: the finish library (issue #22, materials): its entries and lookups; "finish" of
// hoops and stringings in the .sculpt file (round trip byte for byte, version 5 only when used,
// files without finishes unchanged, unknown or unsuited ids refused at their JSON path); the
// commands that set a finish (undo, redo, refusals, the signals the views listen to).
#include "TestDocuments.h"

#include <model/Finishes.h>
#include <model/commands/FinishCommands.h>
#include <model/commands/HoopCommands.h>

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace model;

namespace {

/// Two rings strung together: hoops()[0..1], stringings()[0].
void twoRings(Document& d) {
    const HoopId a = testbuild::addRing(d, 300, {0, 0, 500});
    const HoopId b = testbuild::addRing(d, 200, {0, 0, 300});
    testbuild::addStringing(d, testbuild::addSector(d, a, 12), testbuild::addSector(d, b, 12));
}

QString firstError(const QByteArray& bytes) {
    const SculptFile::ReadResult r = SculptFile::read(bytes);
    return r.errors.isEmpty() ? QString() : r.errors.front();
}

} // namespace

class TestFinishes : public QObject {
    Q_OBJECT
private slots:
    void libraryHasTheIssuesMaterials() {
        const QStringList expected{"brass", "steel", "painted_wood", "acrylic", "nylon", "cotton"};
        QStringList ids;
        for (const Finish& f : finishes()) {
            ids << f.id;
            QVERIFY2(f.baseColour.isValid(), qPrintable(f.id));
            QVERIFY2(f.metallic >= 0 && f.metallic <= 1, qPrintable(f.id));
            QVERIFY2(f.roughness >= 0 && f.roughness <= 1, qPrintable(f.id));
            QVERIFY2(f.opacity > 0 && f.opacity <= 1, qPrintable(f.id));
            QVERIFY2(f.forHoops || f.forStrings, qPrintable(f.id));
            QVERIFY(!f.displayName.isEmpty() && !f.description.isEmpty());
            QCOMPARE(findFinish(f.id), &f);
        }
        QCOMPARE(ids, expected);
        QVERIFY(!findFinish({}));
        QVERIFY(!findFinish("gold"));
        // Metals are metallic, the rest not; acrylic alone is see-through.
        QCOMPARE(findFinish("brass")->metallic, 1.0);
        QCOMPARE(findFinish("steel")->metallic, 1.0);
        QCOMPARE(findFinish("cotton")->metallic, 0.0);
        QVERIFY(findFinish("acrylic")->opacity < 1.0);
        QVERIFY(findFinish("cotton")->roughness > findFinish("nylon")->roughness);
        // Which suit what.
        QCOMPARE(finishIds(FinishTarget::Hoop),
                 (QStringList{"brass", "steel", "painted_wood", "acrylic"}));
        QCOMPARE(finishIds(FinishTarget::Stringing),
                 (QStringList{"brass", "steel", "nylon", "cotton"}));
        // Tinted finishes take the object's colour, metals their own.
        const QColor red(200, 20, 20);
        QCOMPARE(findFinish("painted_wood")->colourFor(red), red);
        QCOMPARE(findFinish("brass")->colourFor(red), findFinish("brass")->baseColour);
        // Brass is yellow, steel grey.
        QVERIFY(findFinish("brass")->baseColour.hsvSaturationF() > 0.4);
        QVERIFY(findFinish("steel")->baseColour.hsvSaturationF() < 0.1);
    }

    void problemsNameTheChoice() {
        QVERIFY(finishProblem({}, FinishTarget::Hoop).isEmpty());
        QVERIFY(finishProblem("brass", FinishTarget::Stringing).isEmpty());
        const QString unknown = finishProblem("gold", FinishTarget::Hoop);
        QVERIFY2(unknown.contains("unknown finish \"gold\"") && unknown.contains("brass") &&
                     unknown.contains("acrylic"),
                 qPrintable(unknown));
        const QString unsuited = finishProblem("cotton", FinishTarget::Hoop);
        QVERIFY2(unsuited.contains("not a finish for hoops"), qPrintable(unsuited));
        QVERIFY(!finishProblem("acrylic", FinishTarget::Stringing).isEmpty());
    }

    void filesWithoutFinishesAreUnchanged() {
        Document d;
        twoRings(d);
        const QByteArray bytes = testdocs::bytes(d);
        QVERIFY(!bytes.contains("\"finish\""));
        QCOMPARE(SculptFile::requiredVersion(d.data()), 1);
        QVERIFY(bytes.contains("\"version\": 1"));
        // Setting a finish and taking it away again gives the same bytes.
        testbuild::pushValid<SetHoopFinishCommand>(d, d.hoops()[0].id, QString("brass"));
        QVERIFY(testdocs::bytes(d) != bytes);
        testbuild::pushValid<SetHoopFinishCommand>(d, d.hoops()[0].id, QString());
        QCOMPARE(testdocs::bytes(d), bytes);
    }

    void roundTripByteForByte() {
        Document d;
        twoRings(d);
        testbuild::pushValid<SetHoopFinishCommand>(d, d.hoops()[0].id, QString("brass"));
        testbuild::pushValid<SetHoopFinishCommand>(d, d.hoops()[1].id, QString("acrylic"));
        testbuild::pushValid<SetStringingFinishCommand>(d, d.stringings()[0].id, QString("cotton"));
        const QByteArray bytes = testdocs::bytes(d);
        QCOMPARE(SculptFile::requiredVersion(d.data()), 5);
        QVERIFY(bytes.contains("\"version\": 5"));
        QVERIFY(bytes.contains("\"finish\": \"brass\""));
        QVERIFY(bytes.contains("\"finish\": \"cotton\""));
        const SculptFile::ReadResult r = SculptFile::read(bytes);
        QVERIFY2(r.ok, qPrintable(r.errors.join('\n')));
        QCOMPARE(r.data.hoops[0].finish, QString("brass"));
        QCOMPARE(r.data.hoops[1].finish, QString("acrylic"));
        QCOMPARE(r.data.stringings[0].finish, QString("cotton"));
        QCOMPARE(SculptFile::write(r.data), bytes);
        // Only a stringing's finish: version 5 as well.
        Document e;
        twoRings(e);
        testbuild::pushValid<SetStringingFinishCommand>(e, e.stringings()[0].id, QString("nylon"));
        QCOMPARE(SculptFile::requiredVersion(e.data()), 5);
        // Through a file on disk, with Document::load.
        QTemporaryDir dir;
        const QString path = dir.filePath("finishes.sculpt");
        QVERIFY(d.save(path));
        Document loaded;
        QVERIFY(loaded.load(path));
        QCOMPARE(testdocs::bytes(loaded), bytes);
    }

    void badFinishesAreErrorsAtTheirPath_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("unknown hoop finish") << "hoops[1].finish" << QJsonValue("gold")
                                             << "hoops[1].finish: unknown finish \"gold\"";
        QTest::newRow("thread on a hoop")
            << "hoops[0].finish" << QJsonValue("cotton")
            << "hoops[0].finish: \"cotton\" is not a finish for hoops";
        QTest::newRow("acrylic strings")
            << "stringings[0].finish" << QJsonValue("acrylic")
            << "stringings[0].finish: \"acrylic\" is not a finish for strings";
        QTest::newRow("not a string")
            << "hoops[0].finish" << QJsonValue(3) << "hoops[0].finish: expected a finish id";
        QTest::newRow("empty") << "stringings[0].finish" << QJsonValue("")
                               << "stringings[0].finish: expected a finish id";
    }
    void badFinishesAreErrorsAtTheirPath() {
        QFETCH(QString, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        Document d;
        twoRings(d);
        const QByteArray bad =
            testdocs::withValue(testdocs::withValue(testdocs::bytes(d), "version", 5), path, value);
        const QString error = firstError(bad);
        QVERIFY2(error.startsWith(expected), qPrintable(error));
        // A document that fails to load is left as it was.
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.sculpt");
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bad);
        out.close();
        const QByteArray before = testdocs::bytes(d);
        QString message;
        QVERIFY(!d.load(file, &message));
        QVERIFY2(message.contains(path), qPrintable(message));
        QCOMPARE(testdocs::bytes(d), before);
    }

    void olderReadersAreToldToUpdate() {
        // A version-5 file is refused by name by a reader of version 4 (the field is new there).
        QCOMPARE(SculptFile::formatVersion, 5);
        Document d;
        twoRings(d);
        const QString error = firstError(testdocs::withValue(testdocs::bytes(d), "version", 6));
        QVERIFY2(error.contains("newer StringSculpt"), qPrintable(error));
    }

    void hoopFinishCommand() {
        Document d;
        twoRings(d);
        const HoopId id = d.hoops()[0].id;
        QSignalSpy appearance(&d, &Document::hoopAppearanceChanged);
        QSignalSpy geometry(&d, &Document::hoopGeometryChanged);
        auto* command = testbuild::pushValid<SetHoopFinishCommand>(d, id, QString("steel"));
        QCOMPARE(command->text(), QString("Set hoop finish"));
        QCOMPARE(d.hoop(id)->finish, QString("steel"));
        QCOMPARE(appearance.count(), 1);
        QCOMPARE(appearance.front().front().value<HoopId>(), id);
        QCOMPARE(geometry.count(), 0); // no new solid for a new look
        testbuild::pushValid<SetHoopFinishCommand>(d, id, QString("brass"));
        QCOMPARE(d.hoop(id)->finish, QString("brass"));
        d.undoStack().undo();
        QCOMPARE(d.hoop(id)->finish, QString("steel"));
        d.undoStack().undo();
        QCOMPARE(d.hoop(id)->finish, QString());
        d.undoStack().redo();
        QCOMPARE(d.hoop(id)->finish, QString("steel"));
        QCOMPARE(appearance.count(), 5);
        // The other hoop is untouched.
        QCOMPARE(d.hoops()[1].finish, QString());
    }

    void stringingFinishCommand() {
        Document d;
        twoRings(d);
        const StringingId id = d.stringings()[0].id;
        QSignalSpy changed(&d, &Document::stringingChanged);
        auto* command = testbuild::pushValid<SetStringingFinishCommand>(d, id, QString("nylon"));
        QCOMPARE(command->text(), QString("Set string finish"));
        QCOMPARE(d.stringing(id)->finish, QString("nylon"));
        QVERIFY(changed.count() >= 1);
        const Stringing before = *d.stringing(id);
        d.undoStack().undo();
        QCOMPARE(d.stringing(id)->finish, QString());
        // Only the finish changed: colour, pattern and material are as they were.
        QCOMPARE(d.stringing(id)->colour, before.colour);
        QCOMPARE(d.stringing(id)->pattern, before.pattern);
        QCOMPARE(d.stringing(id)->material, before.material);
        d.undoStack().redo();
        QCOMPARE(d.stringing(id)->finish, QString("nylon"));
    }

    void refusedFinishesChangeNothing() {
        Document d;
        twoRings(d);
        const QByteArray before = testdocs::bytes(d);
        const int steps = d.undoStack().count();
        // Each refusal says why before it is pushed; the stack then drops it (and deletes it).
        auto refused = [&d](QUndoCommand* command, const QStringList& problems,
                            const QString& expected) {
            const QString text = problems.join(' ');
            QVERIFY2(!problems.isEmpty() && text.contains(expected), qPrintable(text));
            QVERIFY(command->isObsolete());
            d.undoStack().push(command);
        };
        auto* unknown = new SetHoopFinishCommand(d, d.hoops()[0].id, "gold");
        refused(unknown, unknown->problems(), "unknown finish \"gold\"");
        auto* unsuited = new SetHoopFinishCommand(d, d.hoops()[0].id, "nylon");
        refused(unsuited, unsuited->problems(), "not a finish for hoops");
        auto* strings = new SetStringingFinishCommand(d, d.stringings()[0].id, "painted_wood");
        refused(strings, strings->problems(), "not a finish for strings");
        auto* missing = new SetHoopFinishCommand(d, HoopId(9999), "brass");
        refused(missing, missing->problems(), "no hoop with id 9999");
        auto* missingStrings = new SetStringingFinishCommand(d, StringingId(9999), "brass");
        refused(missingStrings, missingStrings->problems(), "no stringing with id 9999");
        QCOMPARE(d.undoStack().count(), steps);
        QCOMPARE(testdocs::bytes(d), before);
    }
};

QTEST_GUILESS_MAIN(TestFinishes)
#include "tst_finishes.moc"
