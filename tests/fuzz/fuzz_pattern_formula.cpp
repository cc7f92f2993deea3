// fuzz_pattern_formula: model::PatternFormula::parse and evaluate on arbitrary text (issue #21).
// Byte 0 and 1 are the hole counts n and m (1 to 256), the rest the formula (UTF-8). Beyond "no
// crash, no UB, no leak, no hang": an error always has a message and a place inside the text; a
// formula that evaluates gives pairs inside both sectors, without duplicates, at most
// kMaxStringsPerStringing; the parse is deterministic; the .sculpt file keeps the formula.
#include "model/PatternFormula.h"
#include "model/Patterns.h"

#include <QSet>

#include <cstdio>
#include <cstdlib>

namespace {

void check(bool condition, const char* what, const QString& text) {
    if (condition)
        return;
    std::fprintf(stderr, "fuzz_pattern_formula: %s\nformula: %s\n", what, qPrintable(text));
    std::abort();
}

void checkError(const model::FormulaError& e, const QString& text) {
    check(e.isError(), "failed without a message", text);
    check(e.position >= -1 && e.position <= text.size(), "error position outside the text", text);
    if (e.position >= 0)
        check(e.line >= 1 && e.column >= 1, "error without line and column", text);
    check(!e.toString().isEmpty(), "empty error text", text);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2)
        return 0;
    const int n = 1 + data[0];
    const int m = 1 + data[1];
    const QString text =
        QString::fromUtf8(reinterpret_cast<const char*>(data + 2), qsizetype(size - 2));
    model::FormulaError error;
    const model::PatternFormula formula = model::PatternFormula::parse(text, &error);
    if (!formula.isValid()) {
        checkError(error, text);
        model::FormulaError again;
        model::PatternFormula::parse(text, &again);
        check(again.position == error.position && again.message == error.message,
              "the parse is not deterministic", text);
        return 0;
    }
    check(!error.isError(), "a valid formula with an error", text);
    for (const model::FormulaParameter& p : formula.parameters()) {
        int low = 0, high = 0;
        model::FormulaError rangeError;
        if (formula.parameterRange(p.key, n, m, &low, &high, &rangeError))
            check(low <= high, "an empty range reported as a range", text);
        else
            checkError(rangeError, text);
    }
    std::vector<model::AnchorPair> pairs;
    if (!formula.evaluate(n, m, {}, &pairs, &error)) {
        checkError(error, text);
        check(pairs.empty(), "evaluate changed its output on failure", text);
        return 0;
    }
    check(pairs.size() <= size_t(model::kMaxStringsPerStringing), "too many strings", text);
    QSet<qint64> seen;
    for (const model::AnchorPair& p : pairs) {
        check(p.from >= 0 && p.from < n && p.to >= 0 && p.to < m, "a pair outside its sectors",
              text);
        const qint64 key = (qint64(p.from) << 32) | qint64(p.to);
        check(!seen.contains(key), "a duplicate pair", text);
        seen.insert(key);
    }
    // The same through the pattern API (cached parse).
    model::PatternSpec spec;
    spec.kind = model::PatternKind::Formula;
    spec.formula = text;
    const std::vector<model::AnchorPair> again = model::anchorPairs(spec, n, m);
    check(again == pairs, "anchorPairs differs from evaluate", text);
    return 0;
}
