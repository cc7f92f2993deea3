// tst_tensegrity_cli: `stringsculpt-cli tensegrity`, `formfind` and the tensegrity figures of
// `check --json`, run as a user would (the built executable, real files).
#include "CliProcess.h"

#include <model/Document.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

class TestTensegrityCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    static QJsonObject json(const QString& text) {
        return QJsonDocument::fromJson(text.toUtf8()).object();
    }

private slots:
    void makesEveryPrismItChecks_data() {
        QTest::addColumn<QStringList>("options");
        QTest::newRow("3 struts standing") << QStringList{"--struts", "3"};
        QTest::newRow("5 struts") << QStringList{"--struts", "5",        "--radius",
                                                 "120",      "--height", "200"};
        QTest::newRow("3 hanging") << QStringList{"--struts", "3", "--hanging"};
        QTest::newRow("thin, strong")
            << QStringList{"--struts", "4", "--strut-diameter", "6", "--pretension", "25"};
    }
    void makesEveryPrismItChecks() {
        QFETCH(QStringList, options);
        const QString file = path("prism.sculpt");
        const clitest::Result made =
            clitest::runCli(QStringList{"tensegrity"} + options + QStringList{"--out", file});
        QVERIFY2(made.exitCode == 0, qPrintable(made.out + made.err));
        QVERIFY(made.out.startsWith("Found a prestressed form"));
        const clitest::Result checked = clitest::runCli({"check", file, "--json"});
        QVERIFY2(checked.exitCode == 0, qPrintable(checked.out));
        const QJsonObject st = json(checked.out)["static"].toObject();
        QCOMPARE(st["prestressed"].toBool(), true);
        const bool hanging = options.contains("--hanging");
        if (!hanging) { // hanging, the design is the pose it hangs in, off the self-stress by its
                        // sag
            QCOMPARE(st["self_stress_states"].toInt(), 1);
            QCOMPARE(st["tensegrity_prestress"].toBool(), true);
            QVERIFY(st["smallest_singular_value"].toDouble() < st["rank_tolerance"].toDouble());
        }
        QCOMPARE(st["standing"].toArray().isEmpty(), hanging);
        for (const QJsonValue& h : json(checked.out)["hoops"].toArray())
            QCOMPARE(h.toObject()["stands_on_ground"].toBool(), !hanging);
    }

    void formFindMovesAPrismBackToItsTwist() {
        const QString off = path("off.sculpt"), found = path("found.sculpt");
        QCOMPARE(clitest::runCli({"tensegrity", "--struts", "3", "--twist", "140", "--no-form-find",
                                  "--out", off})
                     .exitCode,
                 0);
        const clitest::Result before = clitest::runCli({"check", off, "--json"});
        QCOMPARE(json(before.out)["static"].toObject()["self_stress_states"].toInt(), 0);
        const clitest::Result r = clitest::runCli({"formfind", off, "--out", found, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        const QJsonObject o = json(r.out);
        QCOMPARE(o["found"].toBool(), true);
        QVERIFY(o["residual"].toDouble() <= 1e-9);
        QCOMPARE(o["parts"].toArray().size(), 3);
        QCOMPARE(o["stringings"].toArray().size(), 9);
        for (const QJsonValue& s : o["stringings"].toArray())
            QVERIFY(s.toObject()["pretension_n"].toDouble() > 0.0);
        double moved = 0.0;
        for (const QJsonValue& p : o["parts"].toArray())
            moved = std::max(moved, p.toObject()["rotation_deg"].toDouble());
        QVERIFY(moved > 1.0);
        const clitest::Result after = clitest::runCli({"check", found, "--json"});
        QCOMPARE(after.exitCode, 0);
        QCOMPARE(json(after.out)["static"].toObject()["self_stress_states"].toInt(), 1);
        // Text output names the parts.
        const clitest::Result text = clitest::runCli({"formfind", off, "--out", found});
        QVERIFY(text.out.contains("Strut 1: moved"));
    }

    void formFindRefusesWhatHasNoFormAndWritesNothing() {
        const QString examples =
            qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/";
        const QString out = path("none.sculpt");
        // Two rings joined by parallel strings: no self-stress with every string taut is near.
        const clitest::Result r =
            clitest::runCli({"formfind", examples + "stable_hanging_pair.sculpt", "--out", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.out.contains("Nothing was changed"), qPrintable(r.out));
        QVERIFY(!QFile::exists(out));
    }

    void badInputIsExplained() {
        clitest::Result r =
            clitest::runCli({"tensegrity", "--struts", "2", "--out", path("x.sculpt")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("3 to 12 struts"));
        r = clitest::runCli({"tensegrity", "--struts", "three", "--out", path("x.sculpt")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("needs a number"));
        r = clitest::runCli({"tensegrity", "--struts", "3"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.startsWith("usage: stringsculpt-cli tensegrity "));
        QVERIFY2(r.err.contains("(--out FILE is required)"), qPrintable(r.err));
        r = clitest::runCli({"tensegrity", "--standing", "--hanging", "--out", path("x.sculpt")});
        QCOMPARE(r.exitCode, 2);
        r = clitest::runCli({"formfind", path("missing.sculpt"), "--out", path("y.sculpt")});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err, path("missing.sculpt") + ": cannot open: no such file\n");
        r = clitest::runCli({"formfind", path("missing.sculpt")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.startsWith("usage:"));
        QVERIFY(!QFile::exists(path("x.sculpt")));
    }

    void helpListsTheCommands() {
        const clitest::Result r = clitest::runCli({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("formfind FILE --out OUT.sculpt [--json]"));
        QVERIFY(r.out.contains("tensegrity [--struts N]")); // 3 unless given
        QVERIFY(r.out.contains("[--standing | --hanging]"));
    }
};

QTEST_GUILESS_MAIN(TestTensegrityCli)
#include "tst_tensegrity_cli.moc"
