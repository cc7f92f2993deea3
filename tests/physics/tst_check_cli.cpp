// Tests of `stringsculpt-cli check` (app/cli/CheckCli.cpp, compiled in): exit codes (0 stable,
// 1 unstable, 2 error with one line on stderr), the text and JSON reports, and the verdict of every
// file in resources/examples/ (printed, so the test log records them).
#include "CheckCli.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run {
    int code = -1;
    QString out;
    QString err;
};

Run check(const QStringList& args) {
    Run r;
    QTextStream out(&r.out), err(&r.err);
    r.code = runCheckCommand(args, out, err);
    out.flush();
    err.flush();
    return r;
}

QString examples() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", ".") + "/resources/examples/";
}

} // namespace

class TestCheckCli : public QObject {
    Q_OBJECT
private slots:
    void everyExample_data() {
        QTest::addColumn<QString>("file");
        const QStringList files = QDir(examples()).entryList({"*.sculpt"}, QDir::Files, QDir::Name);
        QVERIFY(files.contains("cannot_hang_as_drawn.sculpt"));
        for (const QString& f : files)
            QTest::newRow(qPrintable(f)) << f;
    }

    void everyExample() {
        QFETCH(QString, file);
        const QString path = examples() + file;
        const Run text = check({path});
        QVERIFY2(text.code == 0 || text.code == 1, qPrintable(text.err));
        QVERIFY(text.err.isEmpty());
        const QString first = text.out.section('\n', 0, 0);
        QVERIFY(first.startsWith("STABLE: ") || first.startsWith("UNSTABLE: "));
        QCOMPARE(first.startsWith("STABLE: "), text.code == 0);
        QVERIFY(text.out.contains("Parts by distance from holding ("));
        for (const char* part : {"Hoops (", "Stringings (",
                                 "Slack strings:", "Unsupported hoops:", "Contacts:", "Static:"})
            QVERIFY2(text.out.contains(part), part);
        qInfo().noquote() << file << "static:" << first;

        const Run json = check({path, "--json"});
        QCOMPARE(json.code, text.code);
        QJsonParseError pe;
        const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8(), &pe).object();
        QCOMPARE(pe.error, QJsonParseError::NoError);
        QCOMPARE(o["stable"].toBool(), text.code == 0);
        for (const char* key : {"reasons", "hoops", "strings", "contacts", "static", "hooks",
                                "unsupported_hoops", "headline", "problems", "parts_by_distance"})
            QVERIFY2(o.contains(key), key);
        QVERIFY(!o.contains("simulation"));
        QVERIFY(o["hoops"].toArray().size() > 0);
        const QJsonObject hoop = o["hoops"].toArray().first().toObject();
        for (const char* key : {"name", "displacement_mm", "rotation_deg", "residual_n"})
            QVERIFY2(hoop.contains(key), key);
        QVERIFY(o["strings"].toObject().contains("peak_tension_n"));
        QVERIFY(o["strings"].toObject().contains("slack"));

        // Every example not named for failing hangs (statics here, --simulate below).
        const bool meantToFail =
            file == "cannot_hang_as_drawn.sculpt" || file.startsWith("unstable_");
        QVERIFY2(meantToFail || text.code == 0, qPrintable(first));
        if (meantToFail)
            QCOMPARE(text.code, 1);
        // The towers (50 hoops / 5,000 strings): static only, to keep the test short.
        if (file == "large.sculpt" || file == "unstable_twisting_tower.sculpt")
            return;
        QElapsedTimer timer;
        timer.start();
        const Run sim = check({path, "--json", "--simulate", "2"});
        QVERIFY2(sim.code == 0 || sim.code == 1, qPrintable(sim.err));
        const QJsonObject s = QJsonDocument::fromJson(sim.out.toUtf8()).object();
        QVERIFY(s.contains("simulation"));
        QVERIFY(s.contains("static"));
        if (text.code == 1)
            QCOMPARE(sim.code, 1); // both must pass
        QVERIFY2(meantToFail || sim.code == 0, qPrintable(sim.out));
        qInfo().noquote() << file << "with --simulate 2:" << (sim.code == 0 ? "STABLE" : "UNSTABLE")
                          << QJsonDocument(s["reasons"].toArray()).toJson(QJsonDocument::Compact)
                          << "settled" << s["simulation"].toObject()["settled"].toBool() << "after"
                          << s["simulation"].toObject()["time_to_settle_s"].toDouble() << "s, max"
                          << s["simulation"].toObject()["max_displacement_mm"].toDouble() << "mm;"
                          << timer.elapsed() << "ms";
    }

    void cannotHangAsDrawnIsUnstable() {
        const Run r = check({examples() + "cannot_hang_as_drawn.sculpt"});
        QCOMPARE(r.code, 1);
        const QString first = r.out.section('\n', 0, 0);
        QVERIFY(first.startsWith("UNSTABLE: "));
        QVERIFY2(first.contains("Side ring"), qPrintable(first));
        QVERIFY(r.out.contains(QRegularExpression(
            "Unsupported hoops: Side ring \\(residual [0-9.]+ N, 100.0 % of its weight")));
        const Run j = check({examples() + "cannot_hang_as_drawn.sculpt", "--json"});
        const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
        QCOMPARE(o["unsupported_hoops"].toArray(), QJsonArray{"Side ring"});
        QCOMPARE(o["static"].toObject()["can_hang_as_drawn"].toBool(), false);
        const QJsonObject side = o["hoops"].toArray()[1].toObject();
        QCOMPARE(side["name"].toString(), QString("Side ring"));
        QVERIFY(side["residual_n"].toDouble() > 0.5); // about 1.0 N: a 100 g ring

        const Run sim = check({examples() + "cannot_hang_as_drawn.sculpt", "--simulate", "2"});
        QCOMPARE(sim.code, 1);
        QVERIFY(sim.out.contains("Simulation: unstable"));
    }

    void stableExampleIsStable() {
        const Run r = check({examples() + "stable_hanging_pair.sculpt", "--simulate", "5"});
        QVERIFY2(r.code == 0, qPrintable(r.out));
        QVERIFY(r.out.startsWith("STABLE: it hangs as drawn"));
        QVERIFY(r.out.contains("settled after"));
    }

    void twistingTowerNamesTheTwist() {
        const Run r = check({examples() + "unstable_twisting_tower.sculpt", "--json"});
        QCOMPARE(r.code, 1);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY2(o["headline"].toString().startsWith("Unstable: the tower untwists — 50 rings"),
                 qPrintable(o["headline"].toString()));
        const QJsonObject first = o["problems"].toArray().first().toObject();
        QCOMPARE(first["cause"].toString(), QString("twist"));
        QCOMPARE(first["parts"].toArray().size(), 50);
        QVERIFY(first["suggestion"].toString().contains("self_reversible"));
    }

    void errors() {
        Run r = check({examples() + "no_such_file.sculpt"});
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(r.out.isEmpty());
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.sculpt");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ \"format\": \"stringsculpt\", \"version\": 1, \"hoops\": [ {\"id\": 0} ], "
                "\"sectors\": 3 }");
        f.close();
        r = check({bad});
        QCOMPARE(r.code, 2);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(r.err.startsWith(bad + ": "));
        QCOMPARE(check({}).code, 2);
        QCOMPARE(check({examples() + "hyperboloid.sculpt", "--bogus"}).code, 2);
        QCOMPARE(check({examples() + "hyperboloid.sculpt", "--simulate"}).code, 2);
        QCOMPARE(check({examples() + "hyperboloid.sculpt", "--simulate", "-1"}).code, 2);
        QCOMPARE(check({examples() + "hyperboloid.sculpt", "extra.sculpt"}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestCheckCli)
#include "tst_check_cli.moc"
