// tst_cli: the `info` and `validate` subcommands (app/cli/ModelCli.cpp) called as functions with
// string-backed streams: output, --json keys, exit codes 0 / 2, one-line errors for missing files.
#include "ModelCli.h"
#include "TestDocuments.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

class TestCli : public QObject {
    Q_OBJECT
private:
    QString example(const char* name) {
        return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/" + name +
               ".sculpt";
    }
    int run(int (*command)(const QStringList&, QTextStream&, QTextStream&), const QStringList& args,
            QString* out, QString* err) {
        QTextStream o(out), e(err);
        const int rc = command(args, o, e);
        o.flush();
        e.flush();
        return rc;
    }

private slots:
    void infoText() {
        QString out, err;
        QCOMPARE(run(runInfoCommand, {example("hyperboloid")}, &out, &err), 0);
        QVERIFY(out.contains("hoops:        2"));
        QVERIFY(out.contains("strings:      96"));
        QVERIFY(out.contains("bounds:"));
        QVERIFY(err.isEmpty());
    }

    void infoJson() {
        QString out, err;
        QCOMPARE(run(runInfoCommand, {example("large"), "--json"}, &out, &err), 0);
        QCOMPARE(out.count('\n'), 1);
        const QJsonObject info = QJsonDocument::fromJson(out.toUtf8()).object();
        for (const char* key : {"hoops", "sectors", "stringings", "strings", "hooks",
                                "total_string_length_mm", "bounds_mm"})
            QVERIFY2(info.contains(key), key);
        QCOMPARE(info["hoops"].toInt(), 50);
        QVERIFY(info["strings"].toInt() >= 3000);
        QVERIFY(info["total_string_length_mm"].toDouble() > 0);
        const QJsonObject bounds = info["bounds_mm"].toObject();
        QCOMPARE(bounds["min"].toArray().size(), 3);
        QVERIFY(bounds["max"].toArray()[2].toDouble() > bounds["min"].toArray()[2].toDouble());
    }

    void validateGoodAndBad() {
        QString out, err;
        QCOMPARE(run(runValidateCommand, {example("gabo_s")}, &out, &err), 0);
        QVERIFY(out.contains("valid"));

        QTemporaryDir dir;
        model::Document d;
        testbuild::stackedRings(d);
        QByteArray json = testdocs::withValue(testdocs::bytes(d), "sectors[0].anchors", -1);
        json = testdocs::withValue(json, "hooks[0].hoop", 999);
        QFile bad(dir.filePath("bad.sculpt"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(json);
        bad.close();
        out.clear();
        err.clear();
        QCOMPARE(run(runValidateCommand, {bad.fileName()}, &out, &err), 2);
        QVERIFY(err.contains("sectors[0].anchors: must be an integer"));
        QVERIFY(err.contains("hooks[0].hoop: no hoop with id 999"));
        err.clear();
        QCOMPARE(run(runInfoCommand, {bad.fileName()}, &out, &err), 2);
        QVERIFY(err.contains("sectors[0].anchors"));
    }

    void missingFileIsOneLine() {
        QString out, err;
        QCOMPARE(run(runValidateCommand, {"/no/such/file.sculpt"}, &out, &err), 2);
        QCOMPARE(err.count('\n'), 1);
        QVERIFY(err.startsWith("/no/such/file.sculpt: cannot open"));
        err.clear();
        QCOMPARE(run(runInfoCommand, {"/no/such/file.sculpt", "--json"}, &out, &err), 2);
        QCOMPARE(err.count('\n'), 1);
    }

    void usageErrors() {
        QString out, err;
        QCOMPARE(run(runValidateCommand, {}, &out, &err), 2);
        QVERIFY(err.startsWith("usage:"));
        err.clear();
        QCOMPARE(run(runInfoCommand, {"a", "b"}, &out, &err), 2);
        err.clear();
        QCOMPARE(run(runInfoCommand, {"a", "--xml"}, &out, &err), 2);
        QVERIFY(err.startsWith("usage:"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
