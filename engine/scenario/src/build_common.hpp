#pragma once
// The typed reads buildScenario's section builders make from a validated tree (a failure here is a bug in the schema,
// not user error), and the checks more than one section makes.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/schema.hpp"
#include "scalars.hpp"

namespace ccsim::scenario::build {

using Errors = std::vector<std::string>;

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

// Typed reads from a validated tree: a failure here is a bug in the schema, not user error.
inline const Node& at(const Node& n, const std::string& key) {
  const Node* v = n.find(key);
  if (v == nullptr) throw std::logic_error("scenario: key '" + key + "' missing after validation");
  return *v;
}
inline double number(const Node& n, const std::string& key) { return parseNumber(at(n, key).scalar).value; }
inline int integer(const Node& n, const std::string& key) { return static_cast<int>(number(n, key)); }
inline bool flag(const Node& n, const std::string& key) { return parseBool(at(n, key).scalar).value_or(false); }
inline const std::string& text(const Node& n, const std::string& key) { return at(n, key).scalar; }
inline std::vector<double> numbers(const Node& n, const std::string& key, double scale = 1.0) {
  std::vector<double> out;
  for (const auto& i : at(n, key).items) out.push_back(parseNumber(i.scalar).value * scale);
  return out;
}
inline Vec2 vec2(const Node& n, const std::string& key) {
  auto v = numbers(n, key);
  return {v.at(0), v.at(1)};
}
inline Vec3 vec3(const Node& n, const std::string& key) {
  auto v = numbers(n, key);
  return {v.at(0), v.at(1), v.at(2)};
}

// A list under parent.key (at path) that must hold one entry per link of s.system.arm.
void onePerLink(const Scenario& s, const Node& parent, const std::string& key, const std::string& path, std::size_t got,
                Errors& errors);

// The section builders, in buildScenario's order (each records its problems, in its keys' order).
void buildSimulation(const Node& root, Scenario& s, Errors& errors);
void buildSystem(const Node& root, Scenario& s, Errors& errors);
void buildController(const Node& root, Scenario& s);
void buildSensorsAndConditions(const Node& root, Scenario& s);
void buildTrajectory(const Node& root, Scenario& s);
void buildRender(const Node& root, Scenario& s, Errors& errors);
void buildMetrics(const Node& root, Scenario& s);
void buildOutputs(const Node& root, Scenario& s, Errors& errors);
// What a key must agree with in another section (build_checks.cpp), once every section is built.
void checkAcrossSections(const Node& root, const Scenario& s, Errors& errors);

}  // namespace ccsim::scenario::build
