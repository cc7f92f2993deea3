// Patterns: the built-in stringing patterns (basic, shifted, reversed, shifted_mirror,
// self_reversible, step, zigzag, s, h), each also written as a formula (builtInFormula), the
// proportional mapping for sectors of unequal counts, and the pairs of every kind of pattern
// (built-in, formula, drawn). docs/PATTERNS.md gives each rule with a diagram;
// tests/model/tst_patterns.cpp and tst_pattern_formula.cpp check them.
#include "model/Patterns.h"

#include "model/Validation.h"

#include <QCache>
#include <QMutex>
#include <QSet>
#include <algorithm>

namespace model {
namespace {

int wrap(long long value, int count) {
    const long long m = value % count;
    return int(m < 0 ? m + count : m);
}

PatternParameter shiftParameter() {
    return {QStringLiteral("k"), QStringLiteral("Shift"), 1, -10000, 10000};
}

std::vector<PatternDefinition> builtInPatterns() {
    using Params = QMap<QString, int>;
    std::vector<PatternDefinition> list;
    list.push_back({QStringLiteral("basic"),
                    QStringLiteral("Basic"),
                    QStringLiteral("Hole i to hole i."),
                    {},
                    [](int n, const Params&) {
                        std::vector<AnchorPair> pairs;
                        for (int i = 0; i < n; ++i)
                            pairs.push_back({i, i});
                        return pairs;
                    }});
    list.push_back({QStringLiteral("shifted"),
                    QStringLiteral("Shifted"),
                    QStringLiteral("Hole i to hole i + k (mod n)."),
                    {shiftParameter()},
                    [](int n, const Params& p) {
                        std::vector<AnchorPair> pairs;
                        for (int i = 0; i < n; ++i)
                            pairs.push_back({i, wrap(i + p.value("k"), n)});
                        return pairs;
                    }});
    list.push_back({QStringLiteral("reversed"),
                    QStringLiteral("Reversed"),
                    QStringLiteral("Hole i to hole n - 1 - i."),
                    {},
                    [](int n, const Params&) {
                        std::vector<AnchorPair> pairs;
                        for (int i = 0; i < n; ++i)
                            pairs.push_back({i, n - 1 - i});
                        return pairs;
                    }});
    list.push_back(
        {QStringLiteral("shifted_mirror"),
         QStringLiteral("Shifted (mirror)"),
         QStringLiteral("Hole i to hole i - k (mod n): the reversible partner of shifted k."),
         {shiftParameter()},
         [](int n, const Params& p) {
             std::vector<AnchorPair> pairs;
             for (int i = 0; i < n; ++i)
                 pairs.push_back({i, wrap(i - p.value("k"), n)});
             return pairs;
         }});
    list.push_back(
        {QStringLiteral("self_reversible"),
         QStringLiteral("Self-reversible"),
         QStringLiteral("Hole i to holes i + k and i - k: shifted k and its mirror at once."),
         {shiftParameter()},
         [](int n, const Params& p) {
             std::vector<AnchorPair> pairs;
             for (int i = 0; i < n; ++i) {
                 pairs.push_back({i, wrap(i + p.value("k"), n)});
                 pairs.push_back({i, wrap(i - p.value("k"), n)});
             }
             return pairs;
         }});
    list.push_back({QStringLiteral("step"),
                    QStringLiteral("Skip / step"),
                    QStringLiteral("Hole i to hole i * s (mod n)."),
                    {{QStringLiteral("s"), QStringLiteral("Step"), 2, 1, 10000}},
                    [](int n, const Params& p) {
                        std::vector<AnchorPair> pairs;
                        for (int i = 0; i < n; ++i)
                            pairs.push_back({i, wrap((long long)i * p.value("s"), n)});
                        return pairs;
                    }});
    list.push_back(
        {QStringLiteral("zigzag"),
         QStringLiteral("Zigzag"),
         QStringLiteral("One lacing crossing back and forth: i to i + k, then i + 1 to i + k."),
         {{QStringLiteral("k"), QStringLiteral("Shift"), 0, -10000, 10000}},
         [](int n, const Params& p) {
             std::vector<AnchorPair> pairs;
             for (int i = 0; i < n; ++i) {
                 const int j = wrap(i + p.value("k"), n);
                 pairs.push_back({i, j});
                 if (i + 1 < n)
                     pairs.push_back({i + 1, j});
             }
             return pairs;
         }});
    list.push_back({QStringLiteral("s"),
                    QStringLiteral("S (Gabo)"),
                    QStringLiteral("Naum Gabo's top-to-bottom / bottom-to-top lacing: i to n-1-i, "
                                   "then back from n-1-i to i + 1."),
                    {},
                    [](int n, const Params&) {
                        std::vector<AnchorPair> pairs;
                        for (int i = 0; i < n; ++i) {
                            pairs.push_back({i, n - 1 - i});
                            if (i + 1 < n)
                                pairs.push_back({i + 1, n - 1 - i});
                        }
                        return pairs;
                    }});
    list.push_back({QStringLiteral("h"),
                    QStringLiteral("H (hyperbolic paraboloid)"),
                    QStringLiteral("Each sector in two halves, each half joined reversed to the "
                                   "matching half: the two rulings of a hyperbolic paraboloid."),
                    {},
                    [](int n, const Params&) {
                        std::vector<AnchorPair> pairs;
                        const int half = (n + 1) / 2;
                        for (int i = 0; i < half; ++i)
                            pairs.push_back({i, half - 1 - i});
                        for (int i = half; i < n; ++i)
                            pairs.push_back({i, n - 1 - i + half});
                        return pairs;
                    }});
    return list;
}

} // namespace

PatternRegistry::PatternRegistry() : definitions_(builtInPatterns()) {}

PatternRegistry& PatternRegistry::instance() {
    static PatternRegistry registry;
    return registry;
}

void PatternRegistry::add(PatternDefinition definition) {
    for (auto& existing : definitions_) {
        if (existing.name == definition.name) {
            existing = std::move(definition);
            return;
        }
    }
    definitions_.push_back(std::move(definition));
}

const PatternDefinition* PatternRegistry::find(const QString& name) const {
    for (const auto& definition : definitions_)
        if (definition.name == name)
            return &definition;
    return nullptr;
}

QStringList PatternRegistry::names() const {
    QStringList list;
    for (const auto& definition : definitions_)
        list << definition.name;
    return list;
}

namespace {

/// Parsed formulas by text: views and physics ask for the pairs of the same few formulas again
/// and again. Thread-safe (the physics runs on worker threads); a PatternFormula is immutable and
/// shares its parse, so a copy handed out stays valid after eviction.
PatternFormula cachedFormula(const QString& text) {
    static QMutex mutex;
    static QCache<QString, PatternFormula> cache(256);
    QMutexLocker lock(&mutex);
    if (const PatternFormula* hit = cache.object(text))
        return *hit;
    PatternFormula parsed = PatternFormula::parse(text);
    cache.insert(text, new PatternFormula(parsed));
    return parsed;
}

FormulaError messageOnly(const QString& message) {
    FormulaError e;
    e.message = message;
    return e;
}

QString checkFormula(const PatternSpec& spec) {
    const PatternFormula formula = cachedFormula(spec.formula);
    if (!formula.isValid())
        return formula.parseError().toString();
    for (auto it = spec.parameters.begin(); it != spec.parameters.end(); ++it) {
        const auto declared =
            std::find_if(formula.parameters().begin(), formula.parameters().end(),
                         [&](const FormulaParameter& p) { return p.key == it.key(); });
        if (declared == formula.parameters().end())
            return QStringLiteral("the formula declares no parameter \"%1\"").arg(it.key());
        // A range that does not depend on the hole counts is checked now.
        int low = 0, high = 0;
        if (declared->rangeIsConstant && formula.parameterRange(it.key(), 1, 1, &low, &high) &&
            (it.value() < low || it.value() > high))
            return QStringLiteral("parameter \"%1\" must be in [%2, %3] (got %4)")
                .arg(it.key())
                .arg(low)
                .arg(high)
                .arg(it.value());
    }
    return {};
}

QString checkDrawn(const PatternSpec& spec) {
    if (spec.pairs.size() > size_t(kMaxStringsPerStringing))
        return QStringLiteral("too many pairs (%1, at most %2)")
            .arg(spec.pairs.size())
            .arg(kMaxStringsPerStringing);
    for (size_t k = 0; k < spec.pairs.size(); ++k) {
        const AnchorPair& p = spec.pairs[k];
        if (p.from < 0 || p.to < 0 || p.from >= limits::maxAnchorsPerSector ||
            p.to >= limits::maxAnchorsPerSector)
            return QStringLiteral("pair %1 (%2, %3): holes are numbered 0 to %4")
                .arg(k)
                .arg(p.from)
                .arg(p.to)
                .arg(limits::maxAnchorsPerSector - 1);
    }
    return {};
}

} // namespace

QString PatternRegistry::check(const PatternSpec& spec) const {
    if (spec.kind == PatternKind::Formula)
        return checkFormula(spec);
    if (spec.kind == PatternKind::Drawn)
        return checkDrawn(spec);
    const PatternDefinition* definition = find(spec.name);
    if (!definition)
        return QStringLiteral("unknown pattern \"%1\" (known: %2)")
            .arg(spec.name, names().join(", "));
    for (auto it = spec.parameters.begin(); it != spec.parameters.end(); ++it) {
        const auto parameter =
            std::find_if(definition->parameters.begin(), definition->parameters.end(),
                         [&](const PatternParameter& p) { return p.key == it.key(); });
        if (parameter == definition->parameters.end())
            return QStringLiteral("pattern \"%1\" has no parameter \"%2\"")
                .arg(spec.name, it.key());
        if (it.value() < parameter->minimum || it.value() > parameter->maximum)
            return QStringLiteral("parameter \"%1\" must be in [%2, %3] (got %4)")
                .arg(it.key())
                .arg(parameter->minimum)
                .arg(parameter->maximum)
                .arg(it.value());
    }
    return {};
}

PatternSpec PatternRegistry::withDefaults(const PatternSpec& spec) const {
    PatternSpec complete = spec;
    if (spec.kind == PatternKind::Formula) {
        const PatternFormula formula = cachedFormula(spec.formula);
        for (const FormulaParameter& parameter : formula.parameters())
            if (parameter.defaultIsConstant && !complete.parameters.contains(parameter.key))
                complete.parameters.insert(parameter.key, parameter.defaultValue);
        return complete;
    }
    if (spec.kind == PatternKind::Drawn)
        return complete;
    if (const PatternDefinition* definition = find(spec.name))
        for (const auto& parameter : definition->parameters)
            if (!complete.parameters.contains(parameter.key))
                complete.parameters.insert(parameter.key, parameter.defaultValue);
    return complete;
}

int proportionalIndex(int index, int holes, int count) {
    return int(((2LL * index + 1) * holes) / (2LL * count));
}

PatternEvaluation evaluatePattern(const PatternSpec& spec, int fromCount, int toCount) {
    PatternEvaluation result;
    if (fromCount < 1 || toCount < 1) {
        result.error = messageOnly(QStringLiteral("both sectors need at least one hole (got %1 "
                                                  "and %2)")
                                       .arg(fromCount)
                                       .arg(toCount));
        return result;
    }
    QSet<qint64> seen;
    auto keep = [&](const AnchorPair& pair) {
        const qint64 key = (qint64(pair.from) << 32) | qint64(pair.to);
        if (seen.contains(key))
            return;
        seen.insert(key);
        result.pairs.push_back(pair);
    };
    if (spec.kind == PatternKind::Formula) {
        const PatternFormula formula = cachedFormula(spec.formula);
        if (!formula.evaluate(fromCount, toCount, spec.parameters, &result.pairs, &result.error))
            result.pairs.clear();
        return result;
    }
    if (spec.kind == PatternKind::Drawn) {
        if (const QString problem = checkDrawn(spec); !problem.isEmpty()) {
            result.error = messageOnly(problem);
            return result;
        }
        result.pairs.reserve(spec.pairs.size());
        for (const AnchorPair& pair : spec.pairs) {
            if (pair.from >= fromCount || pair.to >= toCount) {
                ++result.skippedPairs;
                continue;
            }
            keep(pair);
        }
        return result;
    }
    const PatternRegistry& registry = PatternRegistry::instance();
    const PatternDefinition* definition = registry.find(spec.name);
    if (const QString problem = registry.check(spec); !definition || !problem.isEmpty()) {
        result.error = messageOnly(problem);
        return result;
    }
    const int count = std::max(fromCount, toCount);
    const std::vector<AnchorPair> square =
        definition->rule(count, registry.withDefaults(spec).parameters);
    // Proportional mapping: hole a of the count-hole rule lands in hole floor((2a+1) n / 2N).
    result.pairs.reserve(square.size());
    for (const AnchorPair& pair : square) {
        if (pair.from < 0 || pair.from >= count || pair.to < 0 || pair.to >= count)
            continue;
        keep({proportionalIndex(pair.from, fromCount, count),
              proportionalIndex(pair.to, toCount, count)});
    }
    return result;
}

std::vector<AnchorPair> anchorPairs(const PatternSpec& spec, int fromCount, int toCount) {
    return evaluatePattern(spec, fromCount, toCount).pairs;
}

QString builtInFormula(const QString& builtInName) {
    // Each written for equal counts and run proportionally, as the built-in rules are; the
    // parameter ranges are the built-ins' (tests/model/tst_pattern_formula.cpp compares them
    // with the rules for every n, m in 1..64).
    static const QMap<QString, QString> formulas = {
        {QStringLiteral("basic"), QStringLiteral("proportional\nj = i\n")},
        {QStringLiteral("shifted"),
         QStringLiteral("proportional\nk = 1 in [-10000, 10000]\nj = (i + k) mod N\n")},
        {QStringLiteral("reversed"), QStringLiteral("proportional\nj = N - 1 - i\n")},
        {QStringLiteral("shifted_mirror"),
         QStringLiteral("proportional\nk = 1 in [-10000, 10000]\nj = (i - k) mod N\n")},
        {QStringLiteral("self_reversible"),
         QStringLiteral("proportional\nk = 1 in [-10000, 10000]\nj = (i + k) mod N\n"
                        "j = (i - k) mod N\n")},
        {QStringLiteral("step"),
         QStringLiteral("proportional\ns = 2 in [1, 10000]\nj = (i * s) mod N\n")},
        {QStringLiteral("zigzag"),
         QStringLiteral("proportional\nk = 0 in [-10000, 10000]\nj = (i + k) mod N\n"
                        "(i + 1, (i + k) mod N) if i + 1 < N\n")},
        {QStringLiteral("s"), QStringLiteral("proportional\nj = N - 1 - i\n"
                                             "(i + 1, N - 1 - i) if i + 1 < N\n")},
        {QStringLiteral("h"),
         QStringLiteral("proportional\n# two halves of ceil(N / 2) holes, each joined reversed\n"
                        "j = if i < ceil(N / 2) then ceil(N / 2) - 1 - i else N - 1 - i + "
                        "ceil(N / 2)\n")},
    };
    return formulas.value(builtInName);
}

QString patternLabel(const PatternSpec& spec) {
    const QString name = spec.name.isEmpty() ? QStringLiteral("custom") : spec.name;
    switch (spec.kind) {
    case PatternKind::Formula:
        return QStringLiteral("formula: %1").arg(name);
    case PatternKind::Drawn:
        return QStringLiteral("drawn: %1, %2 pairs").arg(name).arg(spec.pairs.size());
    case PatternKind::BuiltIn:
        break;
    }
    return spec.name;
}

} // namespace model
