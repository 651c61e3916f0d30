#pragma once
// Success criteria over a run's summary.json: "KEY OP VALUE", OP one of == != < <= > >=, VALUE a number, true, false
// or null. A run passes a criterion when its summary has KEY with a value of VALUE's kind that compares true; a
// missing key, a null (unless the criterion asks for null) or a run that did not finish fails it.
#include <map>
#include <string>
#include <vector>

#include "ccsim/campaign/file_json.hpp"

namespace ccsim::campaign {

struct Criterion {
  enum class Op { Eq, Ne, Lt, Le, Gt, Ge };
  std::string text;  // normalised: "KEY OP VALUE" with single spaces
  std::string key;
  Op op = Op::Eq;
  Json value;        // Number, Bool or Null
};

// Parses one criterion. Throws std::invalid_argument with the reason (the caller adds file:line:col).
Criterion parseCriterion(const std::string& text);

// Evaluates against a flattened summary (flatten(parseJson(summary.json))).
bool evaluate(const Criterion& c, const std::map<std::string, Json>& summary);

// Which way is worse for the criterion's key: +1 larger values are worse (KEY < or <= VALUE), -1 smaller are worse
// (> or >=), 0 no direction (== and !=).
int worseDirection(const Criterion& c);

// The keys summary.json can hold (docs/outputs.md); criteria on other keys are refused with a did-you-mean.
const std::vector<std::string>& knownSummaryKeys();

}  // namespace ccsim::campaign
