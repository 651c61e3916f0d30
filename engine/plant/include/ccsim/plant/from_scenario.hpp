#pragma once
// The plant's Description of a scenario: its true system (system.*, no uncertainty: the plant is the truth) and
// simulation.step_s. The scenario's checks have run (build.cpp); this only maps keys to the plant's terms.
#include "ccsim/plant/description.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::plant {

Description describe(const scenario::Scenario& scenario);

}  // namespace ccsim::plant
