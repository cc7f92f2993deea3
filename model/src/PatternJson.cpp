// PatternJson: see PatternJson.h.
#include "PatternJson.h"

#include "model/PatternFormula.h"
#include "model/Patterns.h"
#include "model/Validation.h"

#include <cmath>

namespace model {
namespace {

bool holeNumber(const QJsonValue& v, int* out) {
    const double d = v.toDouble(-1.0);
    if (!v.isDouble() || d != std::floor(d) || d < 0 || d >= limits::maxAnchorsPerSector)
        return false;
    *out = int(d);
    return true;
}

std::vector<AnchorPair> readPairs(JsonErrors& errors, const QJsonValue& value,
                                  const QString& path) {
    std::vector<AnchorPair> pairs;
    if (!value.isArray()) {
        errors.add(path, QStringLiteral("expected an array of [from, to] pairs, got %1")
                             .arg(jsonTypeName(value)));
        return pairs;
    }
    const QJsonArray array = value.toArray();
    if (array.size() > kMaxStringsPerStringing) {
        errors.add(path, QStringLiteral("too many pairs (%1, at most %2)")
                             .arg(array.size())
                             .arg(kMaxStringsPerStringing));
        return pairs;
    }
    pairs.reserve(size_t(array.size()));
    for (qsizetype k = 0; k < array.size(); ++k) {
        const QString at = QStringLiteral("%1[%2]").arg(path).arg(k);
        const QJsonValue item = array[k];
        if (!item.isArray() || item.toArray().size() != 2) {
            errors.add(at, QStringLiteral("expected [from, to], two hole numbers, got %1")
                               .arg(item.isArray()
                                        ? QStringLiteral("%1 values").arg(item.toArray().size())
                                        : jsonTypeName(item)));
            continue;
        }
        const QJsonArray pair = item.toArray();
        AnchorPair p;
        bool ok = true;
        for (int side = 0; side < 2; ++side) {
            int hole = 0;
            if (!holeNumber(pair[side], &hole)) {
                errors.add(QStringLiteral("%1[%2]").arg(at).arg(side),
                           QStringLiteral("expected a hole number in [0, %1], got %2")
                               .arg(limits::maxAnchorsPerSector - 1)
                               .arg(pair[side].isDouble()
                                        ? QString::number(pair[side].toDouble(), 'g', 17)
                                        : jsonTypeName(pair[side])));
                ok = false;
            }
            (side == 0 ? p.from : p.to) = hole;
        }
        if (ok)
            pairs.push_back(p);
    }
    return pairs;
}

} // namespace

void readPatternRule(JsonErrors& errors, JsonObjectReader& object, PatternSpec& spec) {
    spec.parameters.clear();
    if (const QJsonValue parameters = object.value("parameters", false);
        !parameters.isUndefined()) {
        JsonObjectReader q(errors, parameters, object.pathOf("parameters"));
        const QJsonObject o = parameters.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            spec.parameters.insert(it.key(), q.integer(it.key(), 0, true));
    }
    const QJsonValue formula = object.value("formula", false);
    const QJsonValue pairs = object.value("pairs", false);
    spec.kind = PatternKind::BuiltIn;
    spec.formula.clear();
    spec.pairs.clear();
    if (!formula.isUndefined() && !pairs.isUndefined()) {
        errors.add(object.pathOf("pairs"),
                   QStringLiteral("a pattern has a \"formula\" or \"pairs\", not both"));
        return;
    }
    if (!formula.isUndefined()) {
        spec.kind = PatternKind::Formula;
        if (!formula.isString()) {
            errors.add(object.pathOf("formula"),
                       QStringLiteral("expected a string, got %1").arg(jsonTypeName(formula)));
            return;
        }
        spec.formula = formula.toString();
        FormulaError error;
        PatternFormula::parse(spec.formula, &error);
        if (error.isError())
            errors.add(object.pathOf("formula"), error.toString());
    } else if (!pairs.isUndefined()) {
        spec.kind = PatternKind::Drawn;
        spec.pairs = readPairs(errors, pairs, object.pathOf("pairs"));
    }
}

void writePatternRule(const PatternSpec& spec, QJsonObject& object) {
    QJsonObject parameters;
    for (auto it = spec.parameters.begin(); it != spec.parameters.end(); ++it)
        parameters.insert(it.key(), it.value());
    object.insert("parameters", parameters);
    if (spec.kind == PatternKind::Formula) {
        object.insert("formula", spec.formula);
    } else if (spec.kind == PatternKind::Drawn) {
        QJsonArray pairs;
        for (const AnchorPair& p : spec.pairs)
            pairs.append(QJsonArray{p.from, p.to});
        object.insert("pairs", pairs);
    }
}

} // namespace model
