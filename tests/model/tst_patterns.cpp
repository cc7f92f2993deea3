// tst_patterns: every built-in stringing pattern's exact index pairs (the rules of
// docs/PATTERNS.md), the proportional mapping for unequal hole counts, the mirror relations of the
// reversible pair and the self-reversible pattern, and the registry (checks, defaults, extension).
#include <model/Patterns.h>

#include <QSet>
#include <QTest>

using namespace model;

namespace {
using Pairs = std::vector<std::pair<int, int>>;

PatternSpec builtIn(const QString& name, QMap<QString, int> parameters = {}) {
    PatternSpec spec;
    spec.name = name;
    spec.parameters = std::move(parameters);
    return spec;
}

Pairs pairsOf(const QString& name, int n, int m, QMap<QString, int> parameters = {}) {
    Pairs out;
    for (const AnchorPair& p : anchorPairs(builtIn(name, parameters), n, m))
        out.emplace_back(p.from, p.to);
    return out;
}

QSet<QPair<int, int>> asSet(const Pairs& pairs) {
    QSet<QPair<int, int>> set;
    for (const auto& [a, b] : pairs)
        set.insert({a, b});
    return set;
}

QSet<QPair<int, int>> mirrored(const Pairs& pairs, int n) {
    QSet<QPair<int, int>> set;
    for (const auto& [a, b] : pairs)
        set.insert({n - 1 - a, n - 1 - b});
    return set;
}
} // namespace

class TestPatterns : public QObject {
    Q_OBJECT
private slots:
    void basic() { QCOMPARE(pairsOf("basic", 4, 4), (Pairs{{0, 0}, {1, 1}, {2, 2}, {3, 3}})); }
    void shifted() {
        QCOMPARE(pairsOf("shifted", 6, 6, {{"k", 2}}),
                 (Pairs{{0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 0}, {5, 1}}));
        QCOMPARE(pairsOf("shifted", 4, 4, {{"k", -1}}), (Pairs{{0, 3}, {1, 0}, {2, 1}, {3, 2}}));
        QCOMPARE(pairsOf("shifted", 3, 3), (Pairs{{0, 1}, {1, 2}, {2, 0}})); // default k = 1
    }
    void reversed() {
        QCOMPARE(pairsOf("reversed", 4, 4), (Pairs{{0, 3}, {1, 2}, {2, 1}, {3, 0}}));
    }
    void shiftedMirror() {
        QCOMPARE(pairsOf("shifted_mirror", 6, 6, {{"k", 2}}),
                 (Pairs{{0, 4}, {1, 5}, {2, 0}, {3, 1}, {4, 2}, {5, 3}}));
    }
    void reversiblePairMirrorsEachOther() {
        for (int n : {5, 8, 13})
            for (int k : {0, 1, 3, -2}) {
                const Pairs forward = pairsOf("shifted", n, n, {{"k", k}});
                const Pairs backward = pairsOf("shifted_mirror", n, n, {{"k", k}});
                QCOMPARE(mirrored(forward, n), asSet(backward));
            }
    }
    void selfReversible() {
        QCOMPARE(pairsOf("self_reversible", 4, 4, {{"k", 1}}),
                 (Pairs{{0, 1}, {0, 3}, {1, 2}, {1, 0}, {2, 3}, {2, 1}, {3, 0}, {3, 2}}));
        // i + k == i - k (mod n): each string only once.
        QCOMPARE(pairsOf("self_reversible", 6, 6, {{"k", 3}}),
                 (Pairs{{0, 3}, {1, 4}, {2, 5}, {3, 0}, {4, 1}, {5, 2}}));
        for (int n : {6, 9})
            for (int k : {1, 2}) {
                const Pairs pairs = pairsOf("self_reversible", n, n, {{"k", k}});
                QCOMPARE(mirrored(pairs, n), asSet(pairs));
            }
    }
    void step() {
        QCOMPARE(pairsOf("step", 5, 5, {{"s", 2}}),
                 (Pairs{{0, 0}, {1, 2}, {2, 4}, {3, 1}, {4, 3}}));
        QCOMPARE(pairsOf("step", 6, 6, {{"s", 3}}),
                 (Pairs{{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}, {5, 3}}));
    }
    void zigzag() {
        QCOMPARE(pairsOf("zigzag", 3, 3), (Pairs{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}}));
        QCOMPARE(pairsOf("zigzag", 3, 3, {{"k", 1}}),
                 (Pairs{{0, 1}, {1, 1}, {1, 2}, {2, 2}, {2, 0}}));
    }
    void gaboS() {
        QCOMPARE(pairsOf("s", 3, 3), (Pairs{{0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 0}}));
        QCOMPARE(pairsOf("s", 4, 4).size(), size_t(7)); // 2n - 1 strings, one continuous lacing
    }
    void hyperbolicParaboloid() {
        QCOMPARE(pairsOf("h", 6, 6), (Pairs{{0, 2}, {1, 1}, {2, 0}, {3, 5}, {4, 4}, {5, 3}}));
        QCOMPARE(pairsOf("h", 5, 5), (Pairs{{0, 2}, {1, 1}, {2, 0}, {3, 4}, {4, 3}}));
    }
    void unequalCountsMapProportionally() {
        QCOMPARE(pairsOf("basic", 4, 2), (Pairs{{0, 0}, {1, 0}, {2, 1}, {3, 1}}));
        QCOMPARE(pairsOf("basic", 2, 4), (Pairs{{0, 0}, {0, 1}, {1, 2}, {1, 3}}));
        QCOMPARE(pairsOf("reversed", 3, 6),
                 (Pairs{{0, 5}, {0, 4}, {1, 3}, {1, 2}, {2, 1}, {2, 0}}));
        // Every hole of both sectors is used, no pair repeats.
        const Pairs pairs = pairsOf("shifted", 7, 12, {{"k", 3}});
        QSet<int> from, to;
        for (const auto& [a, b] : pairs) {
            from.insert(a);
            to.insert(b);
            QVERIFY(a >= 0 && a < 7 && b >= 0 && b < 12);
        }
        QCOMPARE(from.size(), 7);
        QCOMPARE(to.size(), 12);
        QCOMPARE(asSet(pairs).size(), int(pairs.size()));
    }
    void invalidSpecsGiveNoPairs() {
        QVERIFY(pairsOf("no_such_pattern", 4, 4).empty());
        QVERIFY(pairsOf("basic", 0, 4).empty());
        QVERIFY(pairsOf("shifted", 4, 4, {{"q", 1}}).empty());
        QVERIFY(pairsOf("step", 4, 4, {{"s", 0}}).empty());
    }
    void registryChecksAndDefaults() {
        PatternRegistry& registry = PatternRegistry::instance();
        for (const char* name : {"basic", "shifted", "reversed", "shifted_mirror",
                                 "self_reversible", "step", "zigzag", "s", "h"})
            QVERIFY2(registry.find(name), name);
        QVERIFY(registry.check(builtIn("shifted", {{"k", 2}})).isEmpty());
        QVERIFY(registry.check(builtIn("bogus")).contains("unknown pattern"));
        QVERIFY(registry.check(builtIn("shifted", {{"x", 2}})).contains("no parameter"));
        QVERIFY(registry.check(builtIn("step", {{"s", -1}})).contains("must be in"));
        QCOMPARE(registry.withDefaults(builtIn("step")).parameters.value("s"), 2);
    }
    void registryIsOpen() {
        PatternDefinition every;
        every.name = "test_all_to_zero";
        every.displayName = "All to zero";
        every.rule = [](int n, const QMap<QString, int>&) {
            std::vector<AnchorPair> pairs;
            for (int i = 0; i < n; ++i)
                pairs.push_back({i, 0});
            return pairs;
        };
        PatternRegistry::instance().add(every);
        QCOMPARE(pairsOf("test_all_to_zero", 3, 3), (Pairs{{0, 0}, {1, 0}, {2, 0}}));
    }
};

QTEST_GUILESS_MAIN(TestPatterns)
#include "tst_patterns.moc"
