#pragma once
// `ccsim inspect`: the controller model's quantities at a given state, as JSON, so that ccsim can be
// checked against another toolbox (SPART, SpaceDyn, Pinocchio) to machine precision.
#include <string>

#include "ccsim/scenario/scenario.hpp"

namespace ccsim::inspect {

// Reads STATE.json (docs/inspect.md) for the scenario's system and returns the JSON report:
// M_q, c_q, J_e, ee_position, ee_angle, M_bar_star, c_bar_star, Jc_bar_star_T, Je_bar_star_T, with the
// orderings spelled out. Throws scenario::ScenarioError (file:line:col: key: problem) for a bad state file.
std::string inspectState(const scenario::Scenario& s, const std::string& state_path);

}  // namespace ccsim::inspect
