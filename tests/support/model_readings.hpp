#pragma once
// The chaser's exact readings from the controller's own model (ideal sensors): base velocity and rate, wheel and
// joint encoders, the EE pose, at a state whose computeDynamics `data` holds. The base pose and the target are the
// caller's (each fixture keeps them in its own coordinates). Shared by the model-as-plant fixtures of tests/control
// and tests/estimation.
#include "ccsim/model/model.hpp"
#include "ccsim/ports/ports.hpp"

namespace ccsim::test {

inline void readChaser(const model::State& s, const model::Data& data, ports::SensorReadings& r) {
  r.base_velocity_mps = {s.v_WB.x(), s.v_WB.y()};
  r.base_rate_radps = s.omega_W.z();
  r.wheel_rate_radps.assign(s.qd_rw.data(), s.qd_rw.data() + s.qd_rw.size());
  r.joint_angle_rad.assign(s.q.data(), s.q.data() + s.q.size());
  r.joint_rate_radps.assign(s.qd.data(), s.qd.data() + s.qd.size());
  r.ee_position_m = {data.p_WE.x(), data.p_WE.y()};
  r.ee_angle_rad = data.ee_angle_rad;
}

}  // namespace ccsim::test
