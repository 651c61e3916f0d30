#pragma once
// A minimal valid scenario with known line numbers, and helpers to load variants of it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ccsim/scenario/load.hpp"
#include "test_support.hpp"

namespace ccsim::test {

// Line numbers matter: tests replace whole lines and expect errors at file:line:col.
inline std::vector<std::string> minimalLines() {
  return {
      "simulation:",                                   // 1
      "  duration_s: 1",                               // 2
      "system:",                                       // 3
      "  base:",                                       // 4
      "    mass_kg: 19.7",                             // 5
      "    inertia_kgm2: 0.616",                       // 6
      "  arm:",                                        // 7
      "    mount_m: [0, 0.16]",                        // 8
      "    links:",                                    // 9
      "      - {mass_kg: 0.23, inertia_kgm2: 0.028, joint_to_com_m: 0.185, com_to_next_m: 0.185}",  // 10
      "    initial_angles_deg: [0]",                   // 11
      "  target:",                                     // 12
      "    mass_kg: 16.7",                             // 13
      "    inertia_kgm2: 0.4",                         // 14
      "    position_m: [0, 1.2]",                      // 15
      "trajectory:",                                   // 16
      "  duration_s: 1",                               // 17
      "  joint_goal_deg: [10]",                        // 18
  };
}

inline std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// The minimal scenario with line `line` (1-based) replaced by `text`.
inline std::string withLine(int line, const std::string& text) {
  auto lines = minimalLines();
  lines.at(static_cast<std::size_t>(line - 1)) = text;
  return joinLines(lines);
}

inline std::string withExtra(const std::string& extra) { return joinLines(minimalLines()) + extra; }

// Loads `text` as `dir/name` and returns the error messages (empty if it loaded).
inline std::vector<std::string> loadErrors(const TempDir& dir, const std::string& text,
                                           const std::vector<scenario::Override>& overrides = {},
                                           const std::string& name = "s.yaml") {
  const auto path = dir.write(name, text);
  try {
    scenario::loadScenario(path.string(), overrides);
  } catch (const scenario::ScenarioError& e) {
    return e.messages();
  }
  return {};
}

// True if some message starts with `prefix` (file:line:col: key: ...) and contains `fragment`.
inline ::testing::AssertionResult hasError(const std::vector<std::string>& errors, const std::string& prefix,
                                           const std::string& fragment) {
  for (const auto& e : errors)
    if (e.rfind(prefix, 0) == 0 && e.find(fragment) != std::string::npos) return ::testing::AssertionSuccess();
  auto r = ::testing::AssertionFailure() << "no error starting with '" << prefix << "' containing '" << fragment
                                         << "'; got " << errors.size() << ":";
  for (const auto& e : errors) r << "\n  " << e;
  return r;
}

}  // namespace ccsim::test
