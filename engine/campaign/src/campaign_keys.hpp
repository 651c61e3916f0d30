#pragma once
// The scenario keys a campaign names, against the schema and the base scenario's tree (campaign.cpp's reader,
// runInputs), and the numbers written under them.
#include <string>

#include "ccsim/scenario/schema.hpp"
#include "ccsim/scenario/tree.hpp"

namespace ccsim::campaign::detail {

// What the schema says of a key path: the field, and whether the path names one element of a Vector/NumberList.
struct KeyInfo {
  const scenario::Field* field = nullptr;
  bool element = false;
  std::string error;
  bool integer() const { return field->type == scenario::Type::Integer || (element && field->integer_items); }
  bool number() const {
    return field->type == scenario::Type::Number || (element && !field->integer_items) || field->type == scenario::Type::Integer;
  }
};

// What the schema says of a key path (whole_vector: a polar dispersion's, which names a whole 2-vector); the problem
// in `error` when it names no numeric key a dispersion can draw.
KeyInfo schemaAt(const std::string& path, bool whole_vector = false);
// The node at a key path of a tree (nullptr when absent).
scenario::Node* nodeAt(scenario::Node& root, const std::string& path);
// A finite number / an integer in [lo, hi] written as a plain scalar.
bool scalarNumber(const scenario::Node& n, double& out);
bool scalarInteger(const scenario::Node& n, long long lo, long long hi, long long& out);
// A value against a key's range, and the range in words.
bool inRange(const scenario::Range& r, double v);
std::string rangeText(const scenario::Range& r);

}  // namespace ccsim::campaign::detail
