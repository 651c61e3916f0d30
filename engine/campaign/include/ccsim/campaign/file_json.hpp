#pragma once
// The JSON of the campaign's files: parses summary.json and run.json, writes campaign.json, run.json and state.json
// with ccsim/json/json.hpp. Objects are written with their keys sorted and numbers as the shortest text that reads
// back to the same double, so that the same values always give the same bytes.
#include <map>
#include <string>

#include "ccsim/json/json.hpp"

namespace ccsim::campaign {

using json::Json;
using json::flatten;  // the leaves of nested objects under dotted names; arrays are leaves too

// The campaign's files (campaign.json, run.json, state.json), and a value in one results.csv cell.
inline constexpr json::WriteOptions kFileJson{
    .key_order = json::KeyOrder::Sorted, .exact_integers = false, .inline_scalar_arrays = true};
inline constexpr json::WriteOptions kCellJson{.key_order = json::KeyOrder::Sorted,
                                              .exact_integers = false,
                                              .indent = 0,
                                              .inline_scalar_arrays = true,
                                              .trailing_newline = false};

// Throws json::ParseError ("line:col: what") on malformed input.
inline Json parseJson(const std::string& text) { return json::parse(text); }

// The shortest text that reads back to the same double (std::to_chars); integers without a fraction; "null" when
// not finite.
inline std::string formatNumber(double v) { return json::formatNumber(v, json::NumberStyle::Shortest); }

}  // namespace ccsim::campaign
