#include "campaign_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ccsim/campaign/file_json.hpp"
#include "ccsim/scenario/names.hpp"

namespace ccsim::campaign::detail {
using scenario::diagnostic;
using scenario::Field;
using scenario::Node;
using scenario::Origin;
using scenario::Type;

KeyInfo schemaAt(const std::string& path, bool whole_vector) {
  KeyInfo info;
  const Field* f = &scenario::scenarioSchema();
  bool in_item = false;  // f is a List and the walk is inside one of its items
  std::string walked;
  const auto segs = scenario::splitKeyPath(path);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string& seg = segs[i];
    walked += (walked.empty() ? "" : ".") + seg;
    if (seg.empty()) {
      info.error = "empty segment in the scenario key path";
      return info;
    }
    if (f->type == Type::List && !in_item) {
      if (!scenario::isIndexSegment(seg)) {
        info.error = "'" + walked.substr(0, walked.size() - seg.size() - 1) + "' is a list: use a numeric index";
        return info;
      }
      in_item = true;
      continue;
    }
    if (f->type == Type::Map || (f->type == Type::List && in_item)) {
      std::vector<std::string> names;
      const Field* next = nullptr;
      for (const Field& c : f->children) {
        names.push_back(c.key);
        if (c.key == seg) next = &c;
      }
      if (next == nullptr) {
        info.error = "unknown scenario key '" + walked + "'" + scenario::didYouMean(seg, names) + " (ccsim schema lists them)";
        return info;
      }
      f = next;
      in_item = false;
      continue;
    }
    if ((f->type == Type::Vector || f->type == Type::NumberList) && !info.element) {
      if (!scenario::isIndexSegment(seg)) {
        info.error = "'" + walked + "': " + "a vector's element is named by its index";
        return info;
      }
      info.element = true;
      continue;
    }
    info.error = "scenario key '" + walked + "' does not exist: '" + walked.substr(0, walked.size() - seg.size() - 1) +
                 "' has no keys";
    return info;
  }
  const bool pair = f->type == Type::Vector && f->length == 2 && !f->integer_items;  // what polar sets
  if (whole_vector) {
    if (info.element) {
      const std::string vec = path.substr(0, path.rfind('.'));
      info.error = "polar sets a whole 2-element vector: name the vector ('" + vec + "'), not one of its elements";
    } else if (f->type == Type::Vector || f->type == Type::NumberList) {
      if (!pair)
        info.error = "polar sets a 2-element vector of numbers: '" + path + "' is " +
                     (f->type == Type::NumberList ? std::string("a list of numbers of varying length")
                      : f->integer_items      ? std::string("a vector of integers")
                                              : "a " + std::to_string(f->length) + "-element vector");
    } else {
      info.error = "polar sets a whole 2-element vector: '" + path + "' is not a vector (it is a " +
                   std::string(f->type == Type::Map || f->type == Type::List ? "section"
                               : f->type == Type::Number || f->type == Type::Integer ? "number"
                                                                                      : "non-numeric key") +
                   ")";
    }
    if (!info.error.empty()) return info;
  } else if (f->type == Type::Vector || f->type == Type::NumberList) {
    if (!info.element) {
      info.error = "'" + path + "' is a vector: disperse one element ('" + path + ".0')" +
                   (pair ? std::string(", or both at once with {polar: {radius: {min, max}, angle_deg: {min, max}}}")
                         : std::string());
      return info;
    }
  } else if (f->type != Type::Number && f->type != Type::Integer) {
    info.error = "scenario key '" + path + "' is not numeric (it is a " +
                 std::string(f->type == Type::Map || f->type == Type::List ? "section" : "non-numeric key") + ")";
    return info;
  }
  info.field = f;
  return info;
}

// The node at a key path of a tree (nullptr when absent).
Node* nodeAt(Node& root, const std::string& path) {
  Node* cur = &root;
  for (const auto& seg : scenario::splitKeyPath(path)) {
    if (cur->isMap()) {
      cur = cur->find(seg);
    } else if (cur->isSeq() && scenario::isIndexSegment(seg) &&
               scenario::indexValue(seg, cur->items.size()) < cur->items.size()) {
      cur = &cur->items[scenario::indexValue(seg, cur->items.size())];
    } else {
      return nullptr;
    }
    if (cur == nullptr) return nullptr;
  }
  return cur;
}

bool scalarNumber(const Node& n, double& out) {
  if (!n.isScalar() || n.quoted) return false;
  const auto r = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), out);
  return r.ec == std::errc() && r.ptr == n.scalar.data() + n.scalar.size() && std::isfinite(out);
}

bool scalarInteger(const Node& n, long long lo, long long hi, long long& out) {
  if (!n.isScalar() || n.quoted) return false;
  const auto r = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), out);
  return r.ec == std::errc() && r.ptr == n.scalar.data() + n.scalar.size() && out >= lo && out <= hi;
}

bool inRange(const scenario::Range& r, double v) {
  if (r.min && (r.min_exclusive ? v <= *r.min : v < *r.min)) return false;
  if (r.max && (r.max_exclusive ? v >= *r.max : v > *r.max)) return false;
  return true;
}

std::string rangeText(const scenario::Range& r) {
  std::string s;
  if (r.min) s += (r.min_exclusive ? "> " : ">= ") + formatNumber(*r.min);
  if (r.max) s += (s.empty() ? "" : " and ") + std::string(r.max_exclusive ? "< " : "<= ") + formatNumber(*r.max);
  return s.empty() ? "any number" : s;
}

}  // namespace ccsim::campaign::detail
