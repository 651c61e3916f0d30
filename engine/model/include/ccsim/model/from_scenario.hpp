#pragma once
// Builds the model's Description from a scenario's system (the paper's Table I conventions:
// joint 1 at r0 = mount_m in the base frame, q = 0 along the base +y axis, link i spanning
// joint_to_com_m + com_to_next_m, the EE at the end of the last link with its x axis along the link).
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::model {

Description describe(const scenario::System& system);

// The system as the controller (and its estimator) believes it: the scenario's rigid system with
// conditions.uncertainty applied (base mass and inertia factors, CoM offset, contact k_e and b_e factors).
// The panel and the slosh are unmodelled: the model has only the rigid bodies.
scenario::System believedSystem(const scenario::Scenario& s);

}  // namespace ccsim::model
