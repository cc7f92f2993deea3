// Patterns: the built-in stringing patterns (basic, shifted, reversed, shifted_mirror,
// self_reversible, step, zigzag, s, h) and the proportional mapping for sectors of unequal
// counts. docs/PATTERNS.md gives each rule with a diagram; tests/model/tst_patterns.cpp checks
// them.
#include "model/Patterns.h"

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

QString PatternRegistry::check(const PatternSpec& spec) const {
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
    if (const PatternDefinition* definition = find(spec.name))
        for (const auto& parameter : definition->parameters)
            if (!complete.parameters.contains(parameter.key))
                complete.parameters.insert(parameter.key, parameter.defaultValue);
    return complete;
}

std::vector<AnchorPair> anchorPairs(const PatternSpec& spec, int fromCount, int toCount) {
    const PatternRegistry& registry = PatternRegistry::instance();
    const PatternDefinition* definition = registry.find(spec.name);
    if (!definition || fromCount < 1 || toCount < 1 || !registry.check(spec).isEmpty())
        return {};
    const int count = std::max(fromCount, toCount);
    const std::vector<AnchorPair> square =
        definition->rule(count, registry.withDefaults(spec).parameters);
    // Proportional mapping: hole a of the count-hole rule lands in hole floor((2a+1) n / 2N).
    auto scale = [count](int index, int holes) {
        return int(((2LL * index + 1) * holes) / (2LL * count));
    };
    std::vector<AnchorPair> pairs;
    pairs.reserve(square.size());
    QSet<qint64> seen;
    for (const AnchorPair& pair : square) {
        if (pair.from < 0 || pair.from >= count || pair.to < 0 || pair.to >= count)
            continue;
        const AnchorPair mapped{scale(pair.from, fromCount), scale(pair.to, toCount)};
        const qint64 key = (qint64(mapped.from) << 32) | qint64(mapped.to);
        if (seen.contains(key))
            continue;
        seen.insert(key);
        pairs.push_back(mapped);
    }
    return pairs;
}

} // namespace model
