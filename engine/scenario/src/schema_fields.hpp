#pragma once
// The field constructors of the scenario schema's table (schema_table.cpp, schema_system.cpp): one line a key.
#include <string>
#include <utility>
#include <vector>

#include "ccsim/scenario/schema.hpp"

namespace ccsim::scenario::schema_fields {

inline Range positive() { return Range{0.0, std::nullopt, true, false}; }
inline Range nonNegative() { return Range{0.0, std::nullopt, false, false}; }
inline Range between(double lo, double hi) { return Range{lo, hi, false, false}; }
// Bodies of a space manipulator and its targets: 1 mg to a million tonnes, and inertias to match. Outside these the
// double-precision dynamics lose their digits (1e30 kg against a 0.23 kg link) before anything is simulated.
inline Range massRange() { return Range{1e-6, 1e9, false, false}; }
inline Range inertiaRange() { return Range{1e-12, 1e12, false, false}; }

inline Field num(std::string key, std::string doc, std::string def, Range r = {}) {
  Field f;
  f.key = std::move(key);
  f.type = Type::Number;
  f.doc = std::move(doc);
  f.default_yaml = std::move(def);
  f.required = f.default_yaml.empty();
  f.range = r;
  return f;
}
inline Field integer(std::string key, std::string doc, std::string def, Range r = {}, bool even = false) {
  Field f = num(std::move(key), std::move(doc), std::move(def), r);
  f.type = Type::Integer;
  f.even = even;
  return f;
}
inline Field boolean(std::string key, std::string doc, std::string def) {
  Field f = num(std::move(key), std::move(doc), std::move(def));
  f.type = Type::Bool;
  return f;
}
inline Field choice(std::string key, std::string doc, std::string def, std::vector<std::string> choices) {
  Field f = num(std::move(key), std::move(doc), std::move(def));
  f.type = Type::Enum;
  f.choices = std::move(choices);
  return f;
}
inline Field vec(std::string key, std::string doc, int length, std::string def, Range r = {}) {
  Field f = num(std::move(key), std::move(doc), std::move(def), r);
  f.type = Type::Vector;
  f.length = length;
  return f;
}
inline Field numbers(std::string key, std::string doc, std::string def, int min_items, int max_items, Range r = {}) {
  Field f = num(std::move(key), std::move(doc), std::move(def), r);
  f.type = Type::NumberList;
  f.min_items = min_items;
  f.max_items = max_items;
  return f;
}
inline Field path(std::string key, std::string doc, std::string def) {
  Field f = num(std::move(key), std::move(doc), std::move(def));
  f.type = Type::Path;
  return f;
}
inline Field text(std::string key, std::string doc, std::string def) {
  Field f = num(std::move(key), std::move(doc), std::move(def));
  f.type = Type::String;
  return f;
}
inline Field strings(std::string key, std::string doc, std::string def, int min_items, int max_items) {
  Field f = num(std::move(key), std::move(doc), std::move(def));
  f.type = Type::StringList;
  f.min_items = min_items;
  f.max_items = max_items;
  return f;
}
inline Field section(std::string key, std::string doc, std::vector<Field> children, bool required = false) {
  Field f;
  f.key = std::move(key);
  f.type = Type::Map;
  f.doc = std::move(doc);
  f.required = required;
  f.children = std::move(children);
  return f;
}
inline Field list(std::string key, std::string doc, int min_items, int max_items, std::vector<Field> item_keys,
           bool required) {
  Field f = section(std::move(key), std::move(doc), std::move(item_keys), required);
  f.type = Type::List;
  f.min_items = min_items;
  f.max_items = max_items;
  return f;
}

// A section that a bool alone may stand for: `key: false` is `key: {<bool_key>: false}`.
inline Field shorthand(Field f, std::string bool_key) {
  f.bool_shorthand = std::move(bool_key);
  return f;
}

// A Vector or NumberList whose elements are integers (pixel counts, ...).
inline Field integers(Field f) {
  f.integer_items = true;
  return f;
}

// An optional key with no default: absent means "derived" (its doc says from what).
inline Field optional(Field f) {
  f.required = false;
  return f;
}

// Angles in degrees: up to ten turns either way.
inline Range angleDeg() { return between(-3600, 3600); }

// The system section (schema_system.cpp).
Field systemSchema();

}  // namespace ccsim::scenario::schema_fields
