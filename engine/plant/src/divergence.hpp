#pragma once
// The divergence check both plants make every step, on Bullet's own coordinates: a value that is not finite or absurd
// (far outside any emulator table, or spinning faster than any real hardware) stops the run with a DivergenceError
// naming the time, the body and the coordinate. Internal to engine/plant.
#include <cmath>
#include <sstream>

#include "ccsim/plant/plant.hpp"

namespace ccsim::plant::detail {

inline constexpr double kMaxPos_m = 1e3, kMaxVel_mps = 1e3, kMaxRate_radps = 1e5;
// A joint's relative angle: ~16 000 turns. Far past any hardware (cable wraps allow a few turns) and any rate limit
// above integrated over a run; it only catches an angle that has run away.
inline constexpr double kMaxJointAngle_rad = 1e5;

// Throws "simulation diverged at t = T s: BODY [INDEX] COORD = V" when |v| is not within `limit`; index < 0: none.
inline void checkBound(double t_s, const char* body, int index, const char* coord, double v, double limit) {
  if (std::isfinite(v) && std::fabs(v) <= limit) return;
  std::ostringstream msg;
  msg << "simulation diverged at t = " << t_s << " s: " << body;
  if (index >= 0) msg << " " << index;
  msg << " " << coord << " = " << v;
  throw DivergenceError(msg.str());
}

}  // namespace ccsim::plant::detail
