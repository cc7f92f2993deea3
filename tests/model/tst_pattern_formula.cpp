// tst_pattern_formula: patterns an artist designs (issue #21). Every built-in written as a formula
// (builtInFormula) gives exactly the built-in's pairs for n, m in 1..64; the language's operators
// and errors (each at its line and column); parameter declarations and ranges; drawn pairs; both
// kinds in the .sculpt file (byte for byte, JSON-path errors) and the pattern library's files.
#include "TestDocuments.h"

#include <model/BuildSheet.h>
#include <model/DocumentItemModel.h>
#include <model/PatternFormula.h>
#include <model/PatternLibrary.h>
#include <model/Patterns.h>
#include <model/Validation.h>
#include <model/commands/SectorCommands.h>
#include <model/commands/StringingCommands.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace model;

namespace {

using Pairs = std::vector<std::pair<int, int>>;

Pairs plain(const std::vector<AnchorPair>& pairs) {
    Pairs out;
    for (const AnchorPair& p : pairs)
        out.emplace_back(p.from, p.to);
    return out;
}

PatternSpec builtIn(const QString& name, QMap<QString, int> parameters = {}) {
    PatternSpec spec;
    spec.name = name;
    spec.parameters = std::move(parameters);
    return spec;
}

PatternSpec formulaSpec(const QString& text, QMap<QString, int> parameters = {},
                        const QString& name = QStringLiteral("custom")) {
    PatternSpec spec;
    spec.kind = PatternKind::Formula;
    spec.name = name;
    spec.formula = text;
    spec.parameters = std::move(parameters);
    return spec;
}

PatternSpec drawnSpec(std::vector<AnchorPair> pairs, const QString& name = "lacing") {
    PatternSpec spec;
    spec.kind = PatternKind::Drawn;
    spec.name = name;
    spec.pairs = std::move(pairs);
    return spec;
}

/// The pairs of `text` for n, m; fails the test when it does not evaluate.
Pairs evaluated(const QString& text, int n, int m, const QMap<QString, int>& parameters = {}) {
    FormulaError error;
    const PatternFormula f = PatternFormula::parse(text, &error);
    if (!f.isValid())
        qWarning("%s", qPrintable(error.toString()));
    std::vector<AnchorPair> out;
    if (!f.evaluate(n, m, parameters, &out, &error))
        qWarning("%s", qPrintable(error.toString()));
    return plain(out);
}

/// The error of `text` (parse, or evaluation for n, m).
FormulaError errorOf(const QString& text, int n = 6, int m = 6,
                     const QMap<QString, int>& parameters = {}) {
    FormulaError error;
    const PatternFormula f = PatternFormula::parse(text, &error);
    if (!f.isValid())
        return error;
    std::vector<AnchorPair> out{{99, 99}};
    if (f.evaluate(n, m, parameters, &out, &error))
        return {};
    if (out.size() != 1 || out[0].from != 99) // "out untouched" on failure
        error.message += QStringLiteral(" [out was changed]");
    return error;
}

/// Two rings, sectors of `n` and `m` holes, one stringing with `pattern`.
StringingId twoSectors(Document& d, int n, int m, const PatternSpec& pattern) {
    const HoopId a = testbuild::addRing(d, 300, {0, 0, 600});
    const HoopId b = testbuild::addRing(d, 300, {0, 0, 300});
    const SectorId sa = testbuild::addSector(d, a, n);
    const SectorId sb = testbuild::addSector(d, b, m);
    return testbuild::addStringing(d, testbuild::stringing(sa, sb, pattern));
}

QString libraryFile(const QString& name, const QString& body) {
    return QStringLiteral(
               "{\"format\": \"stringsculpt-pattern\", \"version\": 1, \"name\": \"%1\", "
               "%2}")
        .arg(name, body);
}

} // namespace

class TestPatternFormula : public QObject {
    Q_OBJECT
private slots:
    // ---- the built-ins, rewritten -------------------------------------------------------------

    void everyBuiltInHasAFormula() {
        for (const QString& name : PatternRegistry::instance().names()) {
            const QString text = builtInFormula(name);
            QVERIFY2(!text.isEmpty(), qPrintable(name));
            FormulaError error;
            QVERIFY2(PatternFormula::parse(text, &error).isValid(), qPrintable(error.toString()));
        }
        QVERIFY(builtInFormula("no_such_pattern").isEmpty());
    }

    void builtInsAsFormulasGiveTheSamePairs() {
        const PatternRegistry& registry = PatternRegistry::instance();
        int compared = 0;
        for (const QString& name : registry.names()) {
            const PatternDefinition* def = registry.find(name);
            const PatternFormula formula = PatternFormula::parse(builtInFormula(name));
            QVERIFY(formula.isValid());
            // The declared parameters are the built-in's, with its defaults and ranges.
            QCOMPARE(formula.parameters().size(), def->parameters.size());
            std::vector<QMap<QString, int>> settings{{}};
            for (const PatternParameter& p : def->parameters) {
                QCOMPARE(formula.parameters()[0].key, p.key);
                QCOMPARE(formula.parameters()[0].defaultValue, p.defaultValue);
                int low = 0, high = 0;
                QVERIFY(formula.parameterRange(p.key, 5, 9, &low, &high));
                QCOMPARE(low, p.minimum);
                QCOMPARE(high, p.maximum);
                const QList<int> values = p.key == QLatin1String("s")
                                              ? QList<int>{1, 3, 4, 7, 10000}
                                              : QList<int>{-10000, -7, -1, 0, 2, 5, 13, 64};
                for (int v : values)
                    settings.push_back({{p.key, v}});
            }
            for (const QMap<QString, int>& parameters : settings) {
                const PatternSpec a = builtIn(name, parameters);
                const PatternSpec b = formulaSpec(builtInFormula(name), parameters, name);
                for (int n = 1; n <= 64; ++n) {
                    for (int m = 1; m <= 64; ++m) {
                        const Pairs expected = plain(anchorPairs(a, n, m));
                        const PatternEvaluation got = evaluatePattern(b, n, m);
                        if (plain(got.pairs) != expected || expected.empty())
                            QFAIL(qPrintable(QStringLiteral("%1 %2 n=%3 m=%4: %5")
                                                 .arg(name)
                                                 .arg(parameters.isEmpty()
                                                          ? QString("defaults")
                                                          : parameters.firstKey() + "=" +
                                                                QString::number(parameters.first()))
                                                 .arg(n)
                                                 .arg(m)
                                                 .arg(got.error.toString())));
                        ++compared;
                    }
                }
            }
        }
        QVERIFY(compared > 9 * 4096);
    }

    // ---- the language -------------------------------------------------------------------------

    void issueExamples() {
        // j = (3*i + 5) mod m, as written: one string per hole of the first sector.
        QCOMPARE(evaluated("j = (3*i + 5) mod m", 4, 7), (Pairs{{0, 5}, {1, 1}, {2, 4}, {3, 0}}));
        // j = floor(i * m / n): exact floor of the quotient.
        QCOMPARE(evaluated("j = floor(i * m / n)", 5, 3),
                 (Pairs{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
        // shifted in one line, a declaration after a comma; default = the low bound.
        QCOMPARE(evaluated("j = (i + k) mod n, k in [0, n)", 4, 4),
                 (Pairs{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
        QCOMPARE(evaluated("j = (i + k) mod n, k in [0, n)", 4, 4, {{"k", 3}}),
                 (Pairs{{0, 3}, {1, 0}, {2, 1}, {3, 2}}));
        // Zigzag's second string, a tuple with a condition; comments, blank lines, ';'.
        QCOMPARE(evaluated("# zigzag\n\nk = 1 in [0, N)\nj = (i + k) mod N; "
                           "(i + 1, (i + k) mod N) if i + 1 < N  # back\n",
                           3, 3),
                 (Pairs{{0, 1}, {1, 1}, {1, 2}, {2, 2}, {2, 0}}));
    }

    void operators_data() {
        QTest::addColumn<QString>("expression");
        QTest::addColumn<int>("value");
        QTest::newRow("floor division") << "-7 / 2" << -4;
        QTest::newRow("floor division negative divisor") << "7 / -2" << -4;
        QTest::newRow("mod like Python") << "-7 mod 3" << 2;
        QTest::newRow("mod negative divisor") << "7 mod -3" << -2;
        QTest::newRow("precedence") << "1 + 2 * 3 - 4" << 3;
        QTest::newRow("unary minus") << "-(2 - 5)" << 3;
        QTest::newRow("floor()") << "floor(-7 / 2)" << -4;
        QTest::newRow("ceil()") << "ceil(7 / 2)" << 4;
        QTest::newRow("ceil() negative") << "ceil(-7 / 2)" << -3;
        QTest::newRow("ceil() exact") << "ceil(8 / 2)" << 4;
        QTest::newRow("floor() of an integer") << "floor(5)" << 5;
        QTest::newRow("min max") << "min(4, 2, 9) + max(1, 3)" << 5;
        QTest::newRow("abs") << "abs(-6)" << 6;
        QTest::newRow("gcd") << "gcd(-12, 18)" << 6;
        QTest::newRow("gcd zero") << "gcd(0, 0)" << 0;
        QTest::newRow("comparisons") << "(2 < 3) + (3 <= 3) + (4 > 5) + (5 >= 6) + (1 == 1)" << 3;
        QTest::newRow("not equal") << "3 != 4" << 1;
        QTest::newRow("and or not") << "(1 and 0) + (0 or 2) + (not 0) + (not 5)" << 2;
        QTest::newRow("if then else") << "if 2 > 1 then 7 else 8" << 7;
        QTest::newRow("nested if") << "if 0 then 1 else if 1 then 2 else 3" << 2;
        QTest::newRow("short circuit") << "0 and 1 / 0" << 0;
        QTest::newRow("line goes on in parentheses") << "(1 +\n 2)" << 3;
    }
    void operators() {
        QFETCH(QString, expression);
        QFETCH(int, value);
        // (0, value mod 100 + 0) … written so the result shows as a hole of a large sector.
        const Pairs pairs = evaluated(QStringLiteral("(0, (%1) + 50)").arg(expression), 1, 100);
        QCOMPARE(pairs, (Pairs{{0, value + 50}}));
    }

    void malformedFormulasAreRefusedWithThePosition_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        QTest::addColumn<QString>("message");
        QTest::newRow("missing ')'")
            << "(i + 1, (i + k) mod N, k in [0, N)" << 1 << 22 << "expected ')'";
        QTest::newRow("missing ')' at the end") << "j = (i + 1" << 1 << 11 << "expected ')'";
        QTest::newRow("unknown variable") << "j = i + q" << 1 << 9 << "unknown variable 'q'";
        QTest::newRow("j is no variable") << "j = j + 1" << 1 << 5 << "j is not a variable";
        QTest::newRow("unknown function") << "j = sqrt(i)" << 1 << 5 << "unknown function";
        QTest::newRow("second line") << "j = i\n(i, )" << 2 << 5 << "expected a number";
        QTest::newRow("percent") << "j = i % m" << 1 << 7 << "write mod";
        QTest::newRow("chained comparison") << "j = i if 0 < i < 3" << 1 << 16 << "chained";
        QTest::newRow("decimal") << "j = 1.5" << 1 << 6 << "whole numbers";
        QTest::newRow("implicit product") << "j = 2i" << 1 << 6 << "2*i";
        QTest::newRow("number too large")
            << "j = 99999999999999999999" << 1 << 5 << "number too large";
        QTest::newRow("no strings") << "k in [0, 3]" << 1 << 12 << "no strings";
        QTest::newRow("empty") << "" << 1 << 1 << "no strings";
        QTest::newRow("two statements on a line") << "j = i j = i" << 1 << 7 << "one statement";
        QTest::newRow("declared twice")
            << "j = i\nk in [0, 3]\nk in [0, 4]" << 3 << 1 << "declared twice";
        QTest::newRow("reserved name") << "j = i, mod in [0, 2]" << 1 << 8 << "reserved word";
        QTest::newRow("i in a bound") << "j = i, k in [0, i)" << 1 << 17 << "only n, m and N";
        QTest::newRow("empty range") << "j = i, k in [3, 3)" << 1 << 8 << "is empty";
        QTest::newRow("default outside its range")
            << "j = i, k = 9 in [0, 3]" << 1 << 12 << "outside its range";
        QTest::newRow("division by zero in a bound")
            << "j = i, k in [0, 1 / 0]" << 1 << 19 << "division by zero";
        QTest::newRow("proportional twice")
            << "proportional\nproportional\nj = i" << 2 << 1 << "given twice";
        QTest::newRow("min of one") << "j = min(i)" << 1 << 5 << "at least 2";
        QTest::newRow("bad character") << "j = i @ 2" << 1 << 7 << "unexpected character '@'";
        QTest::newRow("'=' for '=='")
            << "j = i if i = 2" << 1 << 12 << "unexpected '=' (compare with ==)";
        // Evaluation errors: at the operator or the expression, with the hole index.
        QTest::newRow("division by zero")
            << "j = i / (n - n)" << 1 << 7 << "division by zero (at i = 0)";
        QTest::newRow("mod by zero") << "j = i mod 0" << 1 << 7 << "mod by zero (at i = 0)";
        QTest::newRow("index past the second sector")
            << "j = i + 1" << 1 << 5
            << "hole 6 of the second sector does not exist: it has 6 holes, 0 to 5 (at i = 5)";
        QTest::newRow("negative index")
            << "\n(i - 1, i)" << 2 << 2 << "hole -1 of the first sector does not exist";
        QTest::newRow("overflow") << "j = (9223372036854775807 + i) mod m" << 1 << 26
                                  << "integer overflow (at i = 1)";
        QTest::newRow("overflow in a product")
            << "j = (4611686018427387904 * 2) mod m" << 1 << 26 << "integer overflow";
        QTest::newRow("negating the smallest integer")
            << "j = abs(-9223372036854775807 - 1) mod m" << 1 << 5 << "integer overflow";
    }
    void malformedFormulasAreRefusedWithThePosition() {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(int, column);
        QFETCH(QString, message);
        const FormulaError error = errorOf(text);
        QVERIFY2(error.isError(), qPrintable(text));
        QVERIFY2(error.message.contains(message), qPrintable(error.toString()));
        QCOMPARE(error.line, line);
        QCOMPARE(error.column, column);
        QVERIFY(error.position >= 0);
        QVERIFY(error.toString().startsWith(
            QStringLiteral("line %1, column %2: ").arg(line).arg(column)));
    }

    void limits() {
        // More than kMaxStringsPerStringing strings: refused at the statement that goes over.
        QString many = QStringLiteral("j = i\n");
        for (int k = 1; k < 11; ++k)
            many += QStringLiteral("j = (i + %1) mod m\n").arg(k);
        FormulaError error = errorOf(many, 10000, 10000);
        QVERIFY2(error.message.contains("more than 100000 strings"), qPrintable(error.message));
        QCOMPARE(error.line, 11);
        QCOMPARE(error.column, 1);
        QVERIFY(!errorOf(many, 9000, 9000).isError()); // 99,000 strings are fine

        // Nesting deeper than kMaxFormulaNesting.
        const QString deep = "j = " + QString(70, '(') + "i" + QString(70, ')');
        error = errorOf(deep);
        QVERIFY2(error.message.contains("nested too deeply"), qPrintable(error.message));
        QCOMPARE(error.column, 5 + kMaxFormulaNesting);
        const QString fine = "j = " + QString(60, '(') + "i" + QString(60, ')');
        QVERIFY(!errorOf(fine).isError());
        error = errorOf("j = " + QString(70, '-') + "i");
        QVERIFY2(error.message.contains("nested too deeply"), qPrintable(error.message));

        // Longer than kMaxFormulaLength characters: refused where the limit is crossed.
        const QString longText = "j = i\n" + QString(kMaxFormulaLength, '#');
        error = errorOf(longText);
        QVERIFY2(error.message.contains("longer than 10000"), qPrintable(error.message));
        QCOMPARE(error.position, kMaxFormulaLength);
        QCOMPARE(error.line, 2);

        // A long flat chain is refused by depth, not by the stack.
        QString chain = "j = (0";
        for (int k = 0; k < 2000; ++k)
            chain += "+1";
        chain += ") mod m";
        error = errorOf(chain);
        QVERIFY2(error.message.contains("too long"), qPrintable(error.message));

        // Counts below 1.
        const PatternFormula f = PatternFormula::parse("j = i");
        std::vector<AnchorPair> out;
        QVERIFY(!f.evaluate(0, 5, {}, &out, &error));
        QCOMPARE(error.position, -1);
        QVERIFY(error.toString().contains("at least one hole"));
    }

    void parameters() {
        const PatternFormula f = PatternFormula::parse(
            "proportional\nj = (i * s + k + t) mod N\ns = 2 in [1, N)\nk in (-3, 3]\n"
            "t in [n - 1, n]");
        QVERIFY2(f.isValid(), qPrintable(f.parseError().toString()));
        QVERIFY(f.isProportional());
        QCOMPARE(f.parameters().size(), 3);
        QCOMPARE(f.parameters()[0].key, QString("s"));
        QCOMPARE(f.parameters()[0].defaultValue, 2);
        QCOMPARE(f.parameters()[0].rangeText, QString("[1, N)"));
        QVERIFY(f.parameters()[0].defaultIsConstant);
        QVERIFY(!f.parameters()[0].rangeIsConstant);
        QCOMPARE(f.parameters()[1].defaultValue, -2); // no default: the low bound, (-3 open
        QVERIFY(f.parameters()[1].rangeIsConstant);
        QVERIFY(!f.parameters()[2].defaultIsConstant); // n - 1 depends on the counts
        int low = 0, high = 0, value = 0;
        QVERIFY(f.parameterRange("s", 4, 9, &low, &high));
        QCOMPARE(low, 1);
        QCOMPARE(high, 8); // proportional: n = m = N = 9
        QVERIFY(f.parameterRange("k", 4, 9, &low, &high));
        QCOMPARE(low, -2);
        QCOMPARE(high, 3);
        QVERIFY(f.parameterDefault("t", 4, 9, &value));
        QCOMPARE(value, 8);
        FormulaError error;
        QVERIFY(!f.parameterRange("x", 4, 9, &low, &high, &error));
        QVERIFY(error.message.contains("no parameter 'x'"));

        std::vector<AnchorPair> out;
        QVERIFY(f.evaluate(3, 3, {{"s", 1}, {"k", 0}, {"t", 2}}, &out));
        QCOMPARE(plain(out), (Pairs{{0, 2}, {1, 0}, {2, 1}}));
        // Out of range: refused at the declaration, naming the value and the range.
        QVERIFY(!f.evaluate(3, 3, {{"s", 3}}, &out, &error));
        QCOMPARE(error.line, 3);
        QCOMPARE(error.column, 1);
        QVERIFY2(error.message.contains("s = 3 is outside its range [1, N) (1 to 2 for N = 3)"),
                 qPrintable(error.message));
        QVERIFY(!f.evaluate(3, 3, {{"zz", 1}}, &out, &error));
        QVERIFY(error.message.contains("no parameter 'zz'"));
        // An empty range for these counts.
        const PatternFormula g = PatternFormula::parse("j = i mod m, k in [1, n)");
        QVERIFY(!g.evaluate(1, 1, {}, &out, &error));
        QVERIFY2(error.message.contains("is empty for n = 1, m = 1"), qPrintable(error.message));
    }

    void proportionalAndDirectIndices() {
        // Without `proportional` the rule sees the real counts, and an index outside its sector
        // is an error (not dropped); with it, the rule runs on N and is scaled like the
        // built-ins.
        QCOMPARE(evaluated("j = i", 3, 6), (Pairs{{0, 0}, {1, 1}, {2, 2}}));
        QVERIFY(errorOf("j = i", 6, 3).message.contains("hole 3 of the second sector"));
        QCOMPARE(evaluated("proportional\nj = N - 1 - i", 3, 6),
                 (Pairs{{0, 5}, {0, 4}, {1, 3}, {1, 2}, {2, 1}, {2, 0}}));
        // Duplicates are removed, the first kept.
        QCOMPARE(evaluated("j = 0\nj = i mod 2", 3, 3), (Pairs{{0, 0}, {1, 0}, {1, 1}, {2, 0}}));
    }

    void registryAndCachedEvaluation() {
        PatternRegistry& registry = PatternRegistry::instance();
        QVERIFY(registry.check(formulaSpec("j = (i + k) mod m, k = 1 in [0, 5]")).isEmpty());
        QCOMPARE(registry.check(formulaSpec("j = (i + ")),
                 QString("line 1, column 10: unexpected end of the formula: expected a "
                         "number, a variable or '('"));
        QVERIFY(registry.check(formulaSpec("j = i", {{"k", 1}})).contains("no parameter \"k\""));
        QVERIFY(registry.check(formulaSpec("j = i, k in [0, 5]", {{"k", 9}}))
                    .contains("must be in [0, 5] (got 9)"));
        // A range depending on the counts is checked on evaluation only.
        QVERIFY(registry.check(formulaSpec("j = i, k in [0, n)", {{"k", 9}})).isEmpty());
        QCOMPARE(
            registry.withDefaults(formulaSpec("j = i, k = 3 in [0, 5], t in [n, n]")).parameters,
            (QMap<QString, int>{{"k", 3}}));
        QVERIFY(registry.check(drawnSpec({{0, 1}, {-1, 2}})).contains("pair 1 (-1, 2)"));
        QVERIFY(registry.check(drawnSpec({})).isEmpty());

        // anchorPairs and evaluatePattern for every kind.
        const PatternEvaluation bad = evaluatePattern(formulaSpec("j = i + 1"), 4, 4);
        QVERIFY(bad.pairs.empty());
        QCOMPARE(bad.error.column, 5);
        QVERIFY(anchorPairs(formulaSpec("j = i + 1"), 4, 4).empty());
        QCOMPARE(plain(anchorPairs(formulaSpec("j = i + 1"), 4, 5)).size(), size_t(4));
        QVERIFY(evaluatePattern(builtIn("nope"), 3, 3).error.message.contains("unknown pattern"));

        // The parse is cached: many evaluations of one text stay cheap.
        const PatternSpec spec = formulaSpec(builtInFormula("zigzag"), {{"k", 3}}, "zigzag");
        QElapsedTimer timer;
        timer.start();
        for (int k = 0; k < 20000; ++k)
            QCOMPARE(anchorPairs(spec, 12, 12).size(), size_t(23));
        qInfo("20000 anchorPairs of a cached formula (12 holes): %lld ms", timer.elapsed());
        QVERIFY(timer.elapsed() < 20000);
    }

    void drawnPairs() {
        const PatternSpec spec = drawnSpec({{0, 1}, {2, 3}, {5, 5}, {0, 1}, {9, 0}});
        // In order, duplicates removed; pairs beyond the hole counts skipped but kept.
        const PatternEvaluation e = evaluatePattern(spec, 6, 6);
        QCOMPARE(plain(e.pairs), (Pairs{{0, 1}, {2, 3}, {5, 5}}));
        QCOMPARE(e.skippedPairs, 1);
        QVERIFY(!e.error.isError());
        QCOMPARE(plain(anchorPairs(spec, 4, 4)), (Pairs{{0, 1}, {2, 3}}));
        QCOMPARE(plain(anchorPairs(spec, 10, 6)), (Pairs{{0, 1}, {2, 3}, {5, 5}, {9, 0}}));
        QVERIFY(anchorPairs(drawnSpec({}), 4, 4).empty());
    }

    void labels() {
        QCOMPARE(patternLabel(builtIn("shifted")), QString("shifted"));
        QCOMPARE(patternLabel(formulaSpec("j = i", {}, "spiral")), QString("formula: spiral"));
        QCOMPARE(patternLabel(drawnSpec(std::vector<AnchorPair>(12, AnchorPair{1, 2}))),
                 QString("drawn: lacing, 12 pairs"));
    }

    void labelsInTheOutlinerAndTheBuildSheet() {
        Document d;
        twoSectors(d, 6, 4, formulaSpec("j = i mod m", {}, "fan"));
        twoSectors(d, 6, 4, drawnSpec({{0, 1}, {1, 2}, {7, 7}}));
        DocumentItemModel outline(&d);
        const QModelIndex group = outline.index(DocumentItemModel::StringingsGroup, 0);
        QCOMPARE(outline.rowCount(group), 2);
        QVERIFY2(outline.index(0, 0, group).data().toString().startsWith("formula: fan stringing"),
                 qPrintable(outline.index(0, 0, group).data().toString()));
        QVERIFY2(outline.index(1, 0, group)
                     .data()
                     .toString()
                     .startsWith("drawn: lacing, 3 pairs stringing"),
                 qPrintable(outline.index(1, 0, group).data().toString()));
        const BuildSheet sheet = makeBuildSheet(d);
        QCOMPARE(sheet.stringings[0].pattern, QString("formula: fan"));
        QCOMPARE(sheet.stringings[1].pattern, QString("drawn: lacing, 3 pairs"));
        QCOMPARE(sheet.stringings[1].strings.size(), size_t(2)); // (7, 7) is beyond the holes
    }

    // ---- the .sculpt file -----------------------------------------------------------------------

    void formulaAndDrawnSurviveSaveLoadByteForByte() {
        Document d;
        const HoopId a = testbuild::addRing(d, 300, {0, 0, 600});
        const HoopId b = testbuild::addRing(d, 300, {0, 0, 300});
        const SectorId sa = testbuild::addSector(d, a, 12);
        const SectorId sb = testbuild::addSector(d, b, 8);
        testbuild::addStringing(
            d, testbuild::stringing(
                   sa, sb, formulaSpec("# lacing\nj = (3*i + k) mod m, k in [0, m)\n", {}, "fan")));
        testbuild::addStringing(
            d, testbuild::stringing(sa, sb, formulaSpec(builtInFormula("h"), {}, "h")));
        testbuild::addStringing(
            d, testbuild::stringing(sa, sb, drawnSpec({{0, 1}, {2, 3}, {11, 7}, {20, 20}})));
        testbuild::addStringing(d, testbuild::stringing(sa, sb, drawnSpec({}, "empty")));
        const QByteArray first = testdocs::bytes(d);
        const QJsonObject root = QJsonDocument::fromJson(first).object();
        QCOMPARE(root["version"].toInt(), 4);
        const QJsonObject drawn = root["stringings"][2]["pattern"].toObject();
        QCOMPARE(drawn["pairs"].toArray().size(), 4);
        QCOMPARE(drawn["pairs"][2].toArray(), (QJsonArray{11, 7}));
        QCOMPARE(drawn["name"].toString(), QString("lacing"));
        QCOMPARE(root["stringings"][3]["pattern"]["pairs"].toArray().size(), 0);
        QCOMPARE(root["stringings"][0]["pattern"]["formula"].toString(),
                 QString("# lacing\nj = (3*i + k) mod m, k in [0, m)\n"));

        const SculptFile::ReadResult r = SculptFile::read(first);
        QVERIFY2(r.ok, qPrintable(r.errors.join('\n')));
        QCOMPARE(r.data.stringings[0].pattern.kind, PatternKind::Formula);
        QCOMPARE(r.data.stringings[2].pattern.kind, PatternKind::Drawn);
        QCOMPARE(r.data.stringings[2].pattern.pairs.size(), size_t(4)); // (20, 20) kept
        QCOMPARE(r.data.stringings[3].pattern.kind, PatternKind::Drawn);
        QCOMPARE(SculptFile::write(r.data), first);
        Document loaded;
        loaded.reset(r.data);
        QCOMPARE(testdocs::bytes(loaded), first);
        QCOMPARE(loaded.strings(loaded.stringings()[0].id).size(), size_t(12));
        QCOMPARE(loaded.strings(loaded.stringings()[2].id).size(), size_t(3)); // (20,20) skipped

        // Built-in patterns only: the version stays what it was.
        Document plainDoc;
        testbuild::stackedRings(plainDoc);
        QVERIFY(QJsonDocument::fromJson(testdocs::bytes(plainDoc)).object()["version"].toInt() < 4);
    }

    void fileErrorsCarryJsonPaths_data() {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("error");
        QTest::newRow("syntax") << "stringings[0].pattern.formula" << QJsonValue("(i, i k)")
                                << "stringings[0].pattern.formula: line 1, column 7: expected ')'";
        QTest::newRow("not a string") << "stringings[0].pattern.formula" << QJsonValue(3)
                                      << "stringings[0].pattern.formula: expected a string, got "
                                         "a number";
        QTest::newRow("fails for the counts")
            << "stringings[0].pattern.formula" << QJsonValue("j = i + 1")
            << "stringings[0].pattern.formula: for 12 and 12 holes: line 1, column 5: hole 12 of "
               "the second sector does not exist";
        QTest::newRow("pair not a pair")
            << "stringings[0].pattern.pairs"
            << QJsonValue(QJsonArray{QJsonArray{0, 1}, QJsonArray{2}, QJsonArray{1, 1}, 4})
            << "stringings[0].pattern.pairs[1]: expected [from, to], "
               "two hole numbers, got 1 values";
        QTest::newRow("pair fourth")
            << "stringings[0].pattern.pairs"
            << QJsonValue(QJsonArray{QJsonArray{0, 1}, QJsonArray{0, 2}, QJsonArray{1, 1},
                                     QJsonArray{2, -1}})
            << "stringings[0].pattern.pairs[3][1]: expected a hole number in [0, 9999], got -1";
        QTest::newRow("pairs not an array") << "stringings[0].pattern.pairs" << QJsonValue("0:1")
                                            << "stringings[0].pattern.pairs: expected an array";
    }
    void fileErrorsCarryJsonPaths() {
        QFETCH(QString, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, error);
        Document d;
        testbuild::stackedRings(d);
        const QByteArray json = testdocs::withValue(
            testdocs::bytes(d), "stringings[0].pattern.parameters", QJsonObject{});
        const SculptFile::ReadResult r = SculptFile::read(testdocs::withValue(json, path, value));
        QVERIFY(!r.ok);
        QVERIFY2(r.errors.join('\n').contains(error), qPrintable(r.errors.join('\n')));
    }

    void formulaAndPairsTogetherAreRefused() {
        Document d;
        testbuild::stackedRings(d);
        QByteArray json =
            testdocs::withValue(testdocs::bytes(d), "stringings[0].pattern.formula", "j = i");
        json = testdocs::withValue(json, "stringings[0].pattern.pairs", QJsonArray{});
        const SculptFile::ReadResult r = SculptFile::read(json);
        QVERIFY(!r.ok);
        QVERIFY2(r.errors.join('\n').contains("stringings[0].pattern.pairs: a pattern has a "
                                              "\"formula\" or \"pairs\", not both"),
                 qPrintable(r.errors.join('\n')));
    }

    void refusedFormulaLeavesTheDocumentUnchanged() {
        Document d;
        const StringingId id = twoSectors(d, 6, 6, builtIn("basic"));
        const QByteArray before = testdocs::bytes(d);
        auto* command = new SetStringingPatternCommand(d, id, formulaSpec("j = (i +"));
        QVERIFY(!command->problems().isEmpty());
        QVERIFY2(command->problems().join('\n').contains(
                     "stringing.pattern.formula: line 1, column 9: unexpected end"),
                 qPrintable(command->problems().join('\n')));
        d.undoStack().push(command);
        QCOMPARE(testdocs::bytes(d), before);
        QCOMPARE(d.strings(id).size(), size_t(6));
    }

    void formulaThatFailsForTheSectorsIsRefused() {
        // The edits that would leave a formula failing for its sectors are refused (a file with
        // such a stringing would not load again).
        Document d;
        const StringingId id = twoSectors(d, 6, 6, builtIn("basic"));
        const QByteArray before = testdocs::bytes(d);
        auto* set = new SetStringingPatternCommand(d, id, formulaSpec("j = i + 1"));
        QVERIFY2(set->problems().join('\n').contains(
                     "stringing.pattern.formula: for 6 and 6 holes: line 1, column 5: hole 6 of "
                     "the second sector does not exist"),
                 qPrintable(set->problems().join('\n')));
        d.undoStack().push(set);
        QCOMPARE(testdocs::bytes(d), before);

        testbuild::pushValid<SetStringingPatternCommand>(d, id, formulaSpec("j = i"));
        Sector fewer = *d.sector(d.stringing(id)->to);
        fewer.anchorCount = 4; // j = i needs at least as many holes as the first sector
        auto* edit = new EditSectorCommand(d, fewer, 0);
        QVERIFY2(edit->problems().join('\n').contains("sector.anchors: the formula of stringing"),
                 qPrintable(edit->problems().join('\n')));
        delete edit;
        fewer.anchorCount = 9; // more holes: fine
        testbuild::pushValid<EditSectorCommand>(d, fewer, quint64(0));
        QCOMPARE(d.strings(id).size(), size_t(6));
    }

    // ---- the pattern library --------------------------------------------------------------------

    void librarySaveListRemove() {
        QTemporaryDir dir;
        PatternLibrary library(dir.path() + "/patterns"); // created on the first save
        QVERIFY(library.entries().isEmpty());
        QString error;
        QVERIFY2(library.save({"Gabo lacing", "S-shaped", formulaSpec("j = n - 1 - i")}, &error),
                 qPrintable(error));
        QVERIFY2(library.save({"hand", "", drawnSpec({{0, 1}, {1, 2}})}, &error),
                 qPrintable(error));
        QVERIFY2(library.save({"a shift", "", builtIn("shifted", {{"k", 3}})}, &error),
                 qPrintable(error));
        // A broken file in the folder is reported and skipped.
        {
            QFile broken(dir.path() + "/patterns/broken.json");
            QVERIFY(broken.open(QIODevice::WriteOnly));
            broken.write("{\"format\": \"stringsculpt-pattern\", \"version\": 1, \"name\": \"x\", "
                         "\"formula\": \"j = (\"}");
        }
        QStringList problems;
        QList<LibraryPattern> entries = library.entries(&problems);
        QCOMPARE(entries.size(), 3);
        QCOMPARE(entries[0].name, QString("a shift")); // sorted by name
        QCOMPARE(entries[1].name, QString("Gabo lacing"));
        QCOMPARE(entries[2].name, QString("hand"));
        QCOMPARE(entries[0].spec.kind, PatternKind::BuiltIn);
        QCOMPARE(entries[0].spec.name, QString("shifted"));
        QCOMPARE(entries[0].spec.parameters.value("k"), 3);
        QCOMPARE(entries[1].spec.kind, PatternKind::Formula);
        QCOMPARE(entries[1].spec.name, QString("Gabo lacing"));
        QCOMPARE(entries[1].description, QString("S-shaped"));
        QCOMPARE(entries[2].spec.pairs.size(), size_t(2));
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems[0].contains("broken.json: formula: line 1, column 6"),
                 qPrintable(problems[0]));
        QVERIFY(QFile::exists(dir.path() + "/patterns/Gabo_lacing.json")); // sanitised name

        // Saving the same name replaces it.
        QVERIFY(library.save({"Gabo lacing", "v2", formulaSpec("j = i")}, &error));
        entries = library.entries();
        QCOMPARE(entries.size(), 3);
        QCOMPARE(entries[1].description, QString("v2"));
        // An invalid pattern is not saved.
        QVERIFY(!library.save({"bad", "", formulaSpec("j = ")}, &error));
        QVERIFY2(error.contains("formula: line 1"), qPrintable(error));
        QVERIFY(!library.save({"  ", "", formulaSpec("j = i")}, &error));
        QCOMPARE(library.entries().size(), 3);

        QVERIFY(library.remove("hand", &error));
        QCOMPARE(library.entries().size(), 2);
        QVERIFY(!library.remove("hand", &error));
        QVERIFY(error.contains("no pattern \"hand\""));
    }

    void exportAndImport() {
        QTemporaryDir dir;
        const LibraryPattern pattern{"zig", "a zigzag",
                                     formulaSpec(builtInFormula("zigzag"), {{"k", 2}}, "zig")};
        const QString path = dir.filePath("zig.json");
        QString error;
        QVERIFY2(PatternLibrary::writeFile(path, pattern, &error), qPrintable(error));
        const std::optional<LibraryPattern> back = PatternLibrary::readFile(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->name, pattern.name);
        QCOMPARE(back->description, pattern.description);
        QCOMPARE(back->spec, pattern.spec);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json["format"].toString(), QString("stringsculpt-pattern"));
        QCOMPARE(json["version"].toInt(), 1);
        QCOMPARE(json["parameters"].toObject()["k"].toInt(), 2);
        // Imported into a library: the same pattern.
        PatternLibrary library(dir.filePath("lib"));
        QVERIFY(library.save(*back, &error));
        QCOMPARE(library.entries().value(0).spec, pattern.spec);
    }

    void patternFileErrors_data() {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("error");
        QTest::newRow("not a pattern file") << "{\"format\": \"stringsculpt\", \"version\": 1}"
                                            << "format: expected \"stringsculpt-pattern\"";
        QTest::newRow("newer") << "{\"format\": \"stringsculpt-pattern\", \"version\": 2}"
                               << "version: this pattern file is version 2";
        QTest::newRow("no rule") << libraryFile("a", "\"description\": \"\"")
                                 << "needs a \"formula\", \"pairs\" or \"builtin\"";
        QTest::newRow("bad pair") << libraryFile("a", "\"pairs\": [[0, 1], [1, 2, 3]]")
                                  << "pairs[1]: expected [from, to]";
        QTest::newRow("bad formula") << libraryFile("a", "\"formula\": \"j = i +\"")
                                     << "formula: line 1, column 8: unexpected end";
        QTest::newRow("unknown builtin")
            << libraryFile("a", "\"builtin\": \"spiral\"") << "builtin: unknown pattern \"spiral\"";
        QTest::newRow("two rules") << libraryFile("a", "\"builtin\": \"basic\", \"pairs\": []")
                                   << "builtin: a pattern has a \"builtin\"";
        QTest::newRow("bad parameter") << libraryFile("a", "\"builtin\": \"step\", "
                                                           "\"parameters\": {\"s\": \"two\"}")
                                       << "parameters.s: expected an integer";
        QTest::newRow("unknown field")
            << libraryFile("a", "\"formula\": \"j = i\", \"colour\": 1") << "colour";
        QTest::newRow("empty name")
            << libraryFile("", "\"formula\": \"j = i\"") << "name: must not be empty";
        QTest::newRow("malformed") << "{\"format\": "
                                   << "malformed JSON";
        QTest::newRow("an array") << "[]"
                                  << "expected an object";
    }
    void patternFileErrors() {
        QFETCH(QString, json);
        QFETCH(QString, error);
        QTemporaryDir dir;
        const QString path = dir.filePath("p.json");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(json.toUtf8());
        file.close();
        QString why;
        QVERIFY(!PatternLibrary::readFile(path, &why));
        QVERIFY2(why.contains(error), qPrintable(why));
    }

    void patternFileSizeLimit() {
        QTemporaryDir dir;
        const QString path = dir.filePath("big.json");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray(PatternLibrary::maxFileBytes + 10, ' '));
        file.close();
        QString why;
        QVERIFY(!PatternLibrary::readFile(path, &why));
        QVERIFY2(why.contains("larger than"), qPrintable(why));
        QVERIFY(!PatternLibrary::readFile(dir.filePath("missing.json"), &why));
        QVERIFY(why.contains("cannot open"));
    }

    void defaultDirectory() {
        qputenv("STRINGSCULPT_PATTERN_DIR", "/tmp/somewhere/patterns");
        QCOMPARE(PatternLibrary::defaultDirectory(), QString("/tmp/somewhere/patterns"));
        qunsetenv("STRINGSCULPT_PATTERN_DIR");
        QVERIFY(PatternLibrary::defaultDirectory().endsWith("/StringSculpt/patterns"));
    }
};

QTEST_GUILESS_MAIN(TestPatternFormula)
#include "tst_pattern_formula.moc"
