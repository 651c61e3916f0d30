#pragma once
// Builds the model's Description from a scenario's system (the paper's Table I conventions:
// joint 1 at r0 = mount_m in the base frame, q = 0 along the base +y axis, link i spanning
// joint_to_com_m + com_to_next_m, the EE at the end of the last link with its x axis along the link).
#include "ccsim/model/model.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::model {

Description describe(const scenario::System& system);

}  // namespace ccsim::model
