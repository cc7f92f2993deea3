// tst_pattern_cli: `stringsculpt-cli pattern` (issue #21), run as a user would (the built
// executable, real files): a formula, drawn pairs, a built-in and a library pattern set on a
// stringing and written; --list; --save-as; a bad formula shown with a caret and nothing written.
#include "CliProcess.h"

#include <model/SculptFile.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using model::PatternKind;

class TestPatternCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    static QString example() {
        // Stringing 5 joins two sectors of 48 holes with shifted k = 12.
        return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
               "/resources/examples/hyperboloid.sculpt";
    }
    static model::DocumentData read(const QString& file) {
        const model::SculptFile::ReadResult r = model::SculptFile::readFile(file);
        if (!r.ok)
            qWarning("%s", qPrintable(r.errors.join('\n')));
        return r.data;
    }
    static QString firstStringing(const QString& file) {
        const model::DocumentData data = read(file);
        return data.stringings.empty() ? QString()
                                       : QString::number(data.stringings.front().id.value);
    }
    clitest::Result run(QStringList args) const {
        args << "--library-dir" << path("library");
        return clitest::runCli(QStringList{"pattern"} + args);
    }

private slots:
    void formulaIsSetAndWritten() {
        const QString id = firstStringing(example());
        QVERIFY(!id.isEmpty());
        const QString out = path("formula.sculpt");
        const clitest::Result r =
            run({example(), "--stringing", id, "--formula", "j = (2*i + k) mod m, k in [0, m)",
                 "--param", "k=3", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains("formula: custom, 48 strings"), qPrintable(r.out));
        const model::DocumentData data = read(out);
        QCOMPARE(data.stringings.front().pattern.kind, PatternKind::Formula);
        QCOMPARE(data.stringings.front().pattern.formula,
                 QString("j = (2*i + k) mod m, k in [0, m)"));
        QCOMPARE(data.stringings.front().pattern.parameters.value("k"), 3);
    }

    void pairsAndBuiltInsAreSet() {
        const QString id = firstStringing(example());
        const QString out = path("pairs.sculpt");
        clitest::Result r =
            run({example(), "--stringing", id, "--pairs", "0:1,2:3,5:5,2:3,60:1", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.err.contains("1 pair(s) lie outside"), qPrintable(r.err)); // 60:1, kept
        QVERIFY2(r.out.contains("drawn: custom, 5 pairs, 3 strings"), qPrintable(r.out));
        QCOMPARE(read(out).stringings.front().pattern.pairs.size(), size_t(5));

        const QString builtIn = path("step.sculpt");
        r = run({out, "--stringing", id, "--name", "step", "--param", "s=5", "--out", builtIn});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        const model::PatternSpec spec = read(builtIn).stringings.front().pattern;
        QCOMPARE(spec.kind, PatternKind::BuiltIn);
        QCOMPARE(spec.name, QString("step"));
        QCOMPARE(spec.parameters.value("s"), 5);
    }

    void libraryPatternsAreSavedListedAndUsed() {
        clitest::Result r = run({"--formula", "proportional\nj = (i * s) mod N, s = 3 in [1, N)",
                                 "--save-as", "step three"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        QVERIFY(QFile::exists(path("library/step_three.json")));
        r = run({"--list"});
        QCOMPARE(r.exitCode, 0);
        // Built-ins with their parameters and formulas, then the library.
        QVERIFY2(r.out.startsWith("Built-in patterns:\n"), qPrintable(r.out));
        QVERIFY(r.out.contains("  shifted — Shifted: "));
        QVERIFY(r.out.contains("      parameter k (Shift), default 1, in [-10000, 10000]"));
        QVERIFY(r.out.contains("        j = (i + k) mod N"));
        const qsizetype library = r.out.indexOf("Library patterns (");
        QVERIFY(library > r.out.indexOf("  h — "));
        QVERIFY2(r.out.indexOf("  step three — formula", library) > 0, qPrintable(r.out));
        QVERIFY(r.out.contains("      parameter s in [1, N), default 3"));

        const QString id = firstStringing(example());
        const QString out = path("library.sculpt");
        r = run({example(), "--stringing", id, "--name", "step three", "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.out + r.err));
        const model::PatternSpec spec = read(out).stringings.front().pattern;
        QCOMPARE(spec.kind, PatternKind::Formula);
        QCOMPARE(spec.name, QString("step three"));

        // A broken file in the library folder is a warning, not a failure.
        QFile broken(path("library/broken.json"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{");
        broken.close();
        r = run({"--list"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("warning: skipped") && r.err.contains("broken.json"),
                 qPrintable(r.err));
    }

    void badFormulaIsShownWithACaretAndNothingIsWritten() {
        const QString id = firstStringing(example());
        const QString out = path("never.sculpt");
        clitest::Result r = run(
            {example(), "--stringing", id, "--formula", "j = (i + 1, (i + k) mod N", "--out", out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("bad formula: line 1, column 11: expected ')'"), qPrintable(r.err));
        QVERIFY2(r.err.contains("    j = (i + 1, (i + k) mod N\n              ^\n"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(out));

        // Fails only for these sectors: an index outside, at its place; nothing written.
        r = run({example(), "--stringing", id, "--formula", "j = i + 1", "--out", out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the formula fails for 48 and 48 holes: line 1, column 5: hole 48 "
                                "of the second sector does not exist"),
                 qPrintable(r.err));
        QVERIFY(r.err.contains("    j = i + 1\n        ^\n"));
        QVERIFY(!QFile::exists(out));

        // Usage errors.
        QCOMPARE(run({example(), "--stringing", id, "--pairs", "0-1", "--out", out}).exitCode, 2);
        QCOMPARE(run({example(), "--stringing", "999", "--name", "basic", "--out", out}).exitCode,
                 2);
        QCOMPARE(run({example(), "--stringing", id, "--name", "nope", "--out", out}).exitCode, 2);
        QCOMPARE(run({example(), "--stringing", id, "--out", out}).exitCode, 2);
        QCOMPARE(run({example(), "--formula", "j = i", "--pairs", "0:0", "--stringing", id, "--out",
                      out})
                     .exitCode,
                 2);
        QCOMPARE(run({example(), "--list"}).exitCode, 2);
        QCOMPARE(
            run({example(), "--stringing", id, "--name", "step", "--param", "s=0", "--out", out})
                .exitCode,
            2);
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestPatternCli)
#include "tst_pattern_cli.moc"
