// PatternJson: the JSON of a pattern's rule, shared by the .sculpt file (a stringing's "pattern"
// object) and the pattern library's files (PatternLibrary.h): the "parameters" object, the
// "formula" string and the "pairs" array, read with JSON-path errors and written
// deterministically.
#pragma once

#include "JsonObjectReader.h"

#include <QJsonArray>
#include <QJsonObject>

namespace model {

/// Reads "parameters", "formula" and "pairs" of `object` into spec (kind Formula when "formula"
/// is there, Drawn when "pairs" is, else BuiltIn; both is an error). A formula that does not
/// parse is reported at "<path>.formula" with its line and column.
void readPatternRule(JsonErrors& errors, JsonObjectReader& object, PatternSpec& spec);
/// The parameters (always), and "formula" or "pairs" by kind, into `object`.
void writePatternRule(const PatternSpec& spec, QJsonObject& object);

} // namespace model
