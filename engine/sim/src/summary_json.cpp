#include "ccsim/sim/summary_json.hpp"

namespace ccsim::sim {

void JsonObject::set(const std::string& k, double v) { values_[k] = v; }
void JsonObject::set(const std::string& k, long v) { values_[k] = v; }
void JsonObject::set(const std::string& k, const std::string& v) { values_[k] = v; }
void JsonObject::set(const std::string& k, bool v) { values_[k] = v; }

std::string JsonObject::dump() const {
  if (values_.empty()) return "{\n}\n";  // summary.json's layout, braces on their own lines: never "{}"
  // In the order of the whole dotted keys, each object where its first key is ("a.b" before "a_c", but "a-c"
  // before both); the members of one object are adjacent, so a key goes into the last member when that is its
  // object (a leaf "a" and keys "a.*" give two members "a").
  json::Json root = json::Json::object();
  for (const auto& [key, value] : values_) {
    json::Json* node = &root;
    std::size_t from = 0;
    for (std::size_t dot; (dot = key.find('.', from)) != std::string::npos; from = dot + 1) {
      const std::string part = key.substr(from, dot - from);
      json::Members& members = node->members();
      if (members.empty() || members.back().first != part || !members.back().second.isObject())
        members.emplace_back(part, json::Json::object());
      node = &members.back().second;
    }
    node->members().emplace_back(key.substr(from), value);
  }
  return root.dump({.numbers = json::NumberStyle::Digits17, .escapes = json::Escapes::Hex});
}

}  // namespace ccsim::sim
