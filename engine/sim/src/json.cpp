#include "ccsim/sim/json.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace ccsim::sim {
namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

}  // namespace

void JsonObject::set(const std::string& k, double v) { values_[k] = v; }
void JsonObject::set(const std::string& k, long v) { values_[k] = v; }
void JsonObject::set(const std::string& k, const std::string& v) { values_[k] = v; }
void JsonObject::set(const std::string& k, bool v) { values_[k] = v; }

std::string JsonObject::dump() const {
  // Keys are sorted, so members of one object are adjacent: open and close objects as prefixes change.
  std::string out = "{";
  std::vector<std::string> open;
  bool first_in_level = true;
  for (const auto& [key, value] : values_) {
    const auto parts = split(key);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      open.pop_back();
      out += "\n" + std::string(2 * (open.size() + 1), ' ') + "}";
      first_in_level = false;
    }
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out += (first_in_level ? "\n" : ",\n") + std::string(2 * (open.size() + 1), ' ') + quote(parts[i]) + ": {";
      open.push_back(parts[i]);
      first_in_level = true;
    }
    out += (first_in_level ? "\n" : ",\n") + std::string(2 * (open.size() + 1), ' ') + quote(parts.back()) + ": ";
    first_in_level = false;
    if (const double* d = std::get_if<double>(&value)) {
      if (std::isfinite(*d)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", *d);
        out += buf;
      } else {
        out += "null";
      }
    } else if (const long* l = std::get_if<long>(&value)) {
      out += std::to_string(*l);
    } else if (const std::string* s = std::get_if<std::string>(&value)) {
      out += quote(*s);
    } else {
      out += std::get<bool>(value) ? "true" : "false";
    }
  }
  while (!open.empty()) {
    open.pop_back();
    out += "\n" + std::string(2 * (open.size() + 1), ' ') + "}";
  }
  return out + "\n}\n";
}

}  // namespace ccsim::sim
