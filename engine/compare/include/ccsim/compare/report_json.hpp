#pragma once
// The JSON of what compare reads (summary.json) and writes (the JSON report): ccsim/json/json.hpp's value, whose
// objects keep their members in insertion order; the report's numbers have 17 significant digits, non-finite ones
// are null.
#include <string>

#include "ccsim/json/json.hpp"

namespace ccsim::compare {

using json::Json;
using JsonError = json::ParseError;

// The JSON report's format.
inline constexpr json::WriteOptions kReportJson{.numbers = json::NumberStyle::Digits17,
                                                .exact_integers = false,
                                                .escapes = json::Escapes::NewlineTab};

// Parses one JSON text; throws JsonError "line:col: what" (1-based) on anything malformed.
inline Json parseJson(const std::string& text) { return json::parse(text); }
// A JSON string literal for `s` (quotes included), as the report writes it.
inline std::string jsonQuote(const std::string& s) { return json::quote(s, kReportJson.escapes); }

}  // namespace ccsim::compare
