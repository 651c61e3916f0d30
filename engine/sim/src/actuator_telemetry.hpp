#pragma once
// The actuators' telemetry columns and summary keys (docs/outputs.md): with system.actuators.limits, one 0/1 column
// per drive saying whether it limited its output in the plant step before the row (sat_tau<j>, sat_rw<w>_torque,
// sat_rw<w>_speed) and summary.json's actuators.saturated_ticks.* (control ticks at which it did); with
// system.arm.brakes.enabled, the brakes_engaged column.
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sim/summary_json.hpp"

namespace ccsim::sim {

// Appends the columns to a telemetry row (runner.cpp's Row: add(name, value), add(prefix, index, suffix, value)).
template <class Row>
void addActuatorColumns(Row& row, const scenario::Scenario& s, const plant::PlantState& st) {
  if (s.system.actuators.limits) {
    for (std::size_t j = 0; j < st.joint_torque_saturated.size(); ++j)
      row.add("sat_tau", j + 1, "", st.joint_torque_saturated[j] ? 1.0 : 0.0);
    for (std::size_t w = 0; w < st.wheel_torque_saturated.size(); ++w) {
      row.add("sat_rw", w + 1, "_torque", st.wheel_torque_saturated[w] ? 1.0 : 0.0);
      row.add("sat_rw", w + 1, "_speed", st.wheel_speed_saturated[w] ? 1.0 : 0.0);
    }
  }
  if (s.system.arm.brakes.enabled) row.add("brakes_engaged", st.brake_state == 2 ? 1.0 : 0.0);
}

// Control ticks at which each drive was limiting (the state read at the tick: its last plant step); a planar or a
// spatial plant's state (both carry the drives' flags).
class SaturationCounts {
 public:
  template <class State>
  void observe(const State& st) {
    count(joint_torque_, st.joint_torque_saturated);
    count(wheel_torque_, st.wheel_torque_saturated);
    count(wheel_speed_, st.wheel_speed_saturated);
  }
  void write(JsonObject& summary, const scenario::Scenario& s) const {
    write(summary, s.system.actuators.limits, s.system.arm.links.size(), s.system.wheels.size());
  }
  void write(JsonObject& summary, bool limits, std::size_t n_joints, std::size_t n_wheels) const {
    if (!limits) return;
    for (std::size_t j = 0; j < n_joints; ++j)
      summary.set("actuators.saturated_ticks.tau" + std::to_string(j + 1), at(joint_torque_, j));
    for (std::size_t w = 0; w < n_wheels; ++w) {
      summary.set("actuators.saturated_ticks.rw" + std::to_string(w + 1) + "_torque", at(wheel_torque_, w));
      summary.set("actuators.saturated_ticks.rw" + std::to_string(w + 1) + "_speed", at(wheel_speed_, w));
    }
  }

 private:
  static void count(std::vector<long>& n, const std::vector<bool>& flags) {
    n.resize(flags.size(), 0);
    for (std::size_t i = 0; i < flags.size(); ++i) n[i] += flags[i] ? 1 : 0;
  }
  static long at(const std::vector<long>& n, std::size_t i) { return i < n.size() ? n[i] : 0L; }
  std::vector<long> joint_torque_, wheel_torque_, wheel_speed_;
};

}  // namespace ccsim::sim
