// Patterns: the registry of stringing patterns. A pattern is an index rule that, given the hole
// counts of the two sectors, lists which hole of the first sector is joined to which hole of the
// second. Rules are written for two sectors of equal count N; sectors with unequal counts use the
// proportional mapping of docs/PATTERNS.md (the rule runs on N = max(n, m), then each side is
// scaled down with floor((2a + 1) * n / (2N))). The registry is open: register more at start-up.
#pragma once

#include "model/PatternFormula.h"
#include "model/Types.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

namespace model {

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

    /// Checks a spec: BuiltIn: known name, known parameter keys, values in range. Formula: the
    /// formula parses, every parameter is declared by it and in its range where the range does
    /// not depend on the hole counts. Drawn: at most kMaxStringsPerStringing pairs, no negative
    /// hole. Returns "" when fine, else a message naming the problem (without a JSON path).
    QString check(const PatternSpec& spec) const;
    /// The spec with every missing parameter set to its default (BuiltIn: spec must name a known
    /// pattern; Formula: the defaults the formula declares, those that depend on the hole counts
    /// left out; Drawn: unchanged).
    PatternSpec withDefaults(const PatternSpec& spec) const;

private:
    PatternRegistry();
    std::vector<PatternDefinition> definitions_;
};

/// The hole pairs of `spec` for sectors of fromCount and toCount holes, in string order, without
/// duplicates. BuiltIn: the registry's rule (proportional mapping for unequal counts). Formula:
/// the formula evaluated (PatternFormula.h; parsed once per text, cached). Drawn: the pairs in
/// order, those outside the current hole counts skipped (kept in the spec), duplicates removed.
/// Empty when the spec is invalid, the formula fails for these counts or a count is < 1.
std::vector<AnchorPair> anchorPairs(const PatternSpec& spec, int fromCount, int toCount);

/// anchorPairs with the reason when there are none: `error` says what is wrong (with the
/// formula's position for a formula; position -1 otherwise). skippedPairs: drawn pairs outside
/// the hole counts, not used.
struct PatternEvaluation {
    std::vector<AnchorPair> pairs;
    FormulaError error;
    int skippedPairs = 0;
};
PatternEvaluation evaluatePattern(const PatternSpec& spec, int fromCount, int toCount);

/// The formula text (docs/PATTERNS.md, "Formula patterns") that gives exactly the pairs of the
/// built-in pattern `builtInName` for every hole count and parameter value; "" for a name that is
/// not one of the built-ins.
QString builtInFormula(const QString& builtInName);

/// The proportional mapping of docs/PATTERNS.md ("Unequal counts"): hole `index` of a rule run on
/// `count` holes lands in hole floor((2 index + 1) holes / (2 count)) of a sector of `holes`.
int proportionalIndex(int index, int holes, int count);

/// A short label for lists and sheets: "shifted" (built-in), "formula: spiral",
/// "drawn: lacing, 12 pairs".
QString patternLabel(const PatternSpec& spec);

} // namespace model
