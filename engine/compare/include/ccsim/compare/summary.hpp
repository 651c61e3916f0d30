#pragma once
// summary.json: the run's metrics as dotted keys (nested objects flattened: "contact.peak_force_N"), compared key by
// key. Numbers within their tolerance, strings and booleans exactly; null (how summary.json writes NaN and "never")
// equals only null. The wall-clock keys (kWallClockSummaryKeys) and the tolerance file's summary.ignore are skipped.
#include <string>
#include <utility>
#include <vector>

#include "ccsim/compare/report_json.hpp"
#include "ccsim/compare/result.hpp"
#include "ccsim/compare/tolerances.hpp"

namespace ccsim::compare {

using FlatJson = std::vector<std::pair<std::string, Json>>;  // dotted key → scalar, in document order

// Objects become "a.b" keys, arrays "a.1", "a.2" (1-based); an empty object or array is kept as itself.
FlatJson flattenJson(const Json& j);
// Reads and parses summary.json; throws UnreadableError ("path:line:col: what") when it cannot.
Json readSummary(const std::string& path);

FileResult compareSummary(const Json& ref, const Json& actual, const NumericTolerances& tolerances,
                          const std::string& file = "summary.json");

}  // namespace ccsim::compare
