// Patterns: the registry of stringing patterns. A pattern is an index rule that, given the hole
// counts of the two sectors, lists which hole of the first sector is joined to which hole of the
// second. Rules are written for two sectors of equal count N; sectors with unequal counts use the
// proportional mapping of docs/PATTERNS.md (the rule runs on N = max(n, m), then each side is
// scaled down with floor((2a + 1) * n / (2N))). The registry is open: register more at start-up.
#pragma once

#include "model/Types.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

namespace model {

/// One string: hole `from` of the first sector joined to hole `to` of the second.
struct AnchorPair {
    int from = 0;
    int to = 0;
    friend bool operator==(const AnchorPair&, const AnchorPair&) = default;
};

struct PatternParameter {
    QString key;   // as saved in the file, e.g. "k"
    QString label; // for the UI, e.g. "Shift"
    int defaultValue = 0;
    int minimum = -100000;
    int maximum = 100000;
};

struct PatternDefinition {
    QString name;        // registry key, saved in the file, e.g. "shifted"
    QString displayName; // for the UI
    QString description; // one line, for tooltips
    QList<PatternParameter> parameters;
    /// The index rule on two sectors of equal count `count` (>= 1); parameters are complete and
    /// in range. Pairs must lie in [0, count).
    std::function<std::vector<AnchorPair>(int count, const QMap<QString, int>& parameters)> rule;
};

class PatternRegistry {
public:
    /// The process-wide registry, holding the built-in patterns.
    static PatternRegistry& instance();

    /// Adds or replaces a pattern by name.
    void add(PatternDefinition definition);
    const PatternDefinition* find(const QString& name) const;
    QStringList names() const; // in registration order

    /// Checks a spec: known name, known parameter keys, values in range. Returns "" when fine,
    /// else a message naming the problem (without a JSON path).
    QString check(const PatternSpec& spec) const;
    /// The spec with every missing parameter set to its default (spec must name a known pattern).
    PatternSpec withDefaults(const PatternSpec& spec) const;

private:
    PatternRegistry();
    std::vector<PatternDefinition> definitions_;
};

/// The hole pairs of `spec` for sectors of fromCount and toCount holes, in string order, without
/// duplicates. Empty when the spec is invalid or a count is < 1.
std::vector<AnchorPair> anchorPairs(const PatternSpec& spec, int fromCount, int toCount);

} // namespace model
