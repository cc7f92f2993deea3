// The physics example files of resources/examples/ (cannot_hang_as_drawn, stable_hanging_pair):
// they load, and they hold what DocumentScenes.h builds. With STRINGSCULPT_WRITE_EXAMPLES=1 the
// test (re)writes them from DocumentScenes.h first.
#include "DocumentScenes.h"

#include <QFile>
#include <QTest>

class TestPhysicsExamples : public QObject {
    Q_OBJECT
private slots:
    void examples_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("which");
        QTest::newRow("cannot_hang_as_drawn") << QString("cannot_hang_as_drawn.sculpt") << 0;
        QTest::newRow("stable_hanging_pair") << QString("stable_hanging_pair.sculpt") << 1;
    }

    void examples() {
        QFETCH(QString, file);
        QFETCH(int, which);
        const model::DocumentData data =
            which == 0 ? docscenes::cannotHangAsDrawn() : docscenes::stableHangingPair();
        const QString path = docscenes::sourceDir() + "/resources/examples/" + file;
        if (qEnvironmentVariableIntValue("STRINGSCULPT_WRITE_EXAMPLES") == 1) {
            QString error;
            QVERIFY2(model::SculptFile::writeFile(path, data, &error), qPrintable(error));
        }
        model::Document document;
        QString error;
        QVERIFY2(document.load(path, &error), qPrintable(error));
        QCOMPARE(model::SculptFile::write(document.data()), model::SculptFile::write(data));
        // What tests/model/tst_examples asks of every example file.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(model::SculptFile::write(model::SculptFile::read(f.readAll()).data),
                 model::SculptFile::write(data));
        QVERIFY(!document.hooks().empty());
        QVERIFY(document.stringCount() > 0);
        for (const model::Hoop& h : document.hoops()) {
            QVERIFY2(document.solidError(h.id).isEmpty(), qPrintable(h.name));
            QVERIFY(h.shape.curve.width >= 100 && h.shape.curve.width <= 700);
            QVERIFY(h.shape.profile.width >= 4 && h.shape.profile.width <= 12);
        }
        for (const model::Stringing& s : document.stringings())
            for (const model::StringSegment& string : document.strings(s.id))
                QVERIFY(string.length > 1.0);
        QFile again(path);
        QVERIFY(again.open(QIODevice::ReadOnly));
        QCOMPARE(again.readAll(), model::SculptFile::write(data)); // byte-identical round trip
    }
};

QTEST_GUILESS_MAIN(TestPhysicsExamples)
#include "tst_physics_examples.moc"
