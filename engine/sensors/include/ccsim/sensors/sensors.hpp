#pragma once
// Sensors: the only path from the plant's true state to the controller.
// This version models ideal sensors (exact, sampled at the controller's tick); noise, quantisation,
// first-difference rates and the gyro model of the paper (Table III, eqs. 77–78) extend this class.
#include "ccsim/plant/plant.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sensors {

class Sensors {
 public:
  explicit Sensors(const scenario::Scenario& scenario);
  // Samples the true state into `out` (its vectors are resized once, then reused).
  void sample(const plant::PlantState& truth, ports::SensorReadings& out) const;

 private:
  std::size_t n_wheels_ = 0;
  std::size_t n_joints_ = 0;
};

}  // namespace ccsim::sensors
