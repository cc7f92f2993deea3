// tst_examples: every file in resources/examples/ loads, validates, sweeps without errors and
// saves back to the very same bytes; the required examples exist with sensible sizes, hooks to
// hang from, and large.sculpt has >= 50 hoops and >= 5,000 strings while staying well under 1 MB;
// unstable_twisting_tower.sculpt (the twist cause) is the same tower strung `shifted` one way.
#include <model/Document.h>
#include <model/SculptFile.h>

#include <QDir>
#include <QFile>
#include <QTest>

#include <numbers>

using namespace model;

class TestExamples : public QObject {
    Q_OBJECT
private:
    QDir examples() const {
        return QDir(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples");
    }

private slots:
    void requiredExamplesExist() {
        for (const char* name : {"hyperboloid", "gabo_s", "reversible_pair", "freehand",
                                 "tensegrity_demo", "large", "unstable_twisting_tower"})
            QVERIFY2(examples().exists(QString::fromLatin1(name) + ".sculpt"), name);
    }

    void everyExampleLoadsValidatesAndRoundTrips_data() {
        QTest::addColumn<QString>("path");
        const QStringList files = examples().entryList({"*.sculpt"}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 6);
        for (const QString& file : files)
            QTest::newRow(qPrintable(file)) << examples().filePath(file);
    }

    void everyExampleLoadsValidatesAndRoundTrips() {
        QFETCH(QString, path);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        const SculptFile::ReadResult result = SculptFile::read(bytes);
        QVERIFY2(result.ok, qPrintable(result.errors.join('\n')));
        QCOMPARE(SculptFile::write(result.data), bytes);

        Document d;
        QString error;
        QVERIFY2(d.load(path, &error), qPrintable(error));
        // Every example hangs from hooks or stands on the ground (within 0.1 mm of it).
        QVERIFY(!d.hooks().empty() || d.bounds().min().z() <= d.scene().groundHeightMm + 0.1);
        QVERIFY(d.stringCount() > 0);
        for (const Hoop& h : d.hoops()) {
            QVERIFY2(d.solidError(h.id).isEmpty(), qPrintable(h.name + ": " + d.solidError(h.id)));
            const double size =
                std::max(d.solid(h.id).length() / std::numbers::pi, h.shape.curve.width);
            QVERIFY2(size >= 100 && size <= 700, qPrintable(h.name));
            QVERIFY(h.shape.profile.width >= 4 && h.shape.profile.width <= 12);
        }
        for (const Stringing& s : d.stringings())
            for (const StringSegment& string : d.strings(s.id))
                QVERIFY(string.length > 1.0);
    }

    void hyperboloidIsTwoHoops() {
        Document d;
        QVERIFY(d.load(examples().filePath("hyperboloid.sculpt")));
        QCOMPARE(d.hoops().size(), size_t(2));
        QCOMPARE(d.stringings().size(), size_t(1));
    }

    void largeIsLargeButSmallOnDisk() {
        Document d;
        QVERIFY(d.load(examples().filePath("large.sculpt")));
        QVERIFY(d.hoops().size() >= 50);
        QVERIFY(d.stringCount() >= 5000);
        QVERIFY(QFileInfo(examples().filePath("large.sculpt")).size() < 512 * 1024);
        // Crossed: every stringing has both rulings, so that the tower does not untwist.
        for (const Stringing& s : d.stringings())
            QCOMPARE(s.pattern.name, QString("self_reversible"));
    }

    void twistingTowerLeansOneWay() {
        Document d;
        QVERIFY(d.load(examples().filePath("unstable_twisting_tower.sculpt")));
        QVERIFY(d.hoops().size() >= 50);
        QVERIFY(d.stringCount() >= 5000);
        for (const Stringing& s : d.stringings())
            QCOMPARE(s.pattern.name, QString("shifted"));
    }
};

QTEST_GUILESS_MAIN(TestExamples)
#include "tst_examples.moc"
