// PatternFormula: stringing patterns written by the artist as formulas of the hole index, in a
// small, safe expression language (docs/PATTERNS.md, "Formula patterns"): integers, + - * /
// mod floor ceil min max abs, comparisons, `and` `or` `not` and `if`; no loops, no I/O. A formula
// is parsed once into a PatternFormula and evaluated for given hole counts and parameter values
// with limits (at most kMaxStringsPerStringing strings, every index checked against the hole
// counts). Every error names the character where it is. The editor, the CLI and the file reader
// all use this code.
#pragma once

#include "model/Types.h"

#include <QList>
#include <QMap>
#include <QString>
#include <memory>
#include <vector>

namespace model {

/// At most this many strings in one stringing; a formula asking for more is refused.
inline constexpr int kMaxStringsPerStringing = 100000;

/// Where and what is wrong with a formula. position: 0-based character offset into the text
/// (-1 when it concerns the whole formula); line and column are 1-based.
struct FormulaError {
    int position = -1;
    int line = 0;
    int column = 0;
    QString message;
    bool isError() const { return !message.isEmpty(); }
    /// "line 2, column 7: expected ')'" (or the message alone when position is -1).
    QString toString() const;
};

/// A parameter declared by a formula (`k = 1 in [0, n)`); the range may depend on the counts.
struct FormulaParameter {
    QString key;
    int defaultValue = 0;
    QString rangeText; // as written, e.g. "[0, n)"
    /// False when the default (or, without one, the low bound) depends on n, m or N: then
    /// defaultValue is meaningless and parameterDefault() gives it for given counts.
    bool defaultIsConstant = true;
    /// False when a bound of the range depends on n, m or N.
    bool rangeIsConstant = true;
    int position = -1; // where the declaration starts in the text
};

/// At most this many characters in a formula, and this deep nesting of parentheses, calls,
/// `if` and unary operators.
inline constexpr int kMaxFormulaLength = 10000;
inline constexpr int kMaxFormulaNesting = 64;

class PatternFormula {
public:
    PatternFormula();
    ~PatternFormula();
    PatternFormula(const PatternFormula&);
    PatternFormula& operator=(const PatternFormula&);

    /// Parses `text`. On a syntax error the result is invalid and `error` (when given) says where.
    static PatternFormula parse(const QString& text, FormulaError* error = nullptr);

    bool isValid() const;
    /// Why parse() refused the text (no error when valid).
    const FormulaError& parseError() const;
    const QString& text() const;
    /// The declared parameters, in order of declaration.
    const QList<FormulaParameter>& parameters() const;

    /// The range [minimum, maximum] (inclusive) of parameter `key` for sectors of fromCount and
    /// toCount holes; false with `error` when a bound cannot be evaluated.
    bool parameterRange(const QString& key, int fromCount, int toCount, int* minimum, int* maximum,
                        FormulaError* error = nullptr) const;

    /// The default of parameter `key` for sectors of fromCount and toCount holes.
    bool parameterDefault(const QString& key, int fromCount, int toCount, int* value,
                          FormulaError* error = nullptr) const;
    /// The formula has the `proportional` line (docs/PATTERNS.md, "Unequal counts").
    bool isProportional() const;

    /// The hole pairs for sectors of fromCount and toCount holes (>= 1) with the given parameter
    /// values (missing ones take their default), in string order, duplicates removed (first
    /// occurrence kept). False with `error` and `out` untouched on: an unknown or out-of-range
    /// parameter, division by zero, an index outside its sector, more than
    /// kMaxStringsPerStringing strings.
    bool evaluate(int fromCount, int toCount, const QMap<QString, int>& parameterValues,
                  std::vector<AnchorPair>* out, FormulaError* error = nullptr) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

} // namespace model
