#pragma once
// The spatial plant's sensors (docs/sensors.md, "Spatial sensors"): the only path from the spatial plant's true state
// to a spatial law. Table III's figures (sensors.*) in 3-D: camera positions with white noise on each axis, camera
// orientations turned by a small random rotation (each body-axis component of its rotation vector σ_angle), rates by
// the eq. 77 noise model of a first difference, quantised encoders, a 3-axis gyro (eq. 78 on each axis, its own
// random-walk bias) integrated on the quaternion for the attitude, the wrist's force with white noise on each axis.
// Sampled like the planar sensors: the gyro and the attitude on spacecraft ticks, the rest on manipulator ticks, held
// in between. Seeded from simulation.seed: the same seed gives the same readings, bit for bit.
#include <array>

#include "ccsim/plant/spatial.hpp"
#include "ccsim/ports/spatial_ports.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sensors/sensors.hpp"

namespace ccsim::sensors {

class SpatialSensors {
 public:
  // Throws std::invalid_argument for what the spatial sensors do not model (sensors.velocity_model: difference).
  explicit SpatialSensors(const scenario::Scenario& scenario);
  // Samples the true state into `out` (its vectors are resized once, then reused).
  void sample(const plant::SpatialPlantState& truth, bool spacecraft_tick, ports::SpatialSensorReadings& out);
  // Ideal readings of a state (no noise, no hold).
  static void exact(const plant::SpatialPlantState& truth, ports::SpatialSensorReadings& out);

  const std::array<double, 3>& gyroBias() const { return bias_radps_; }

 private:
  const scenario::Sensors cfg_;
  double sc_dt_s_;
  Gaussian rng_;
  // The F/T's moment channel draws from a stream of its own (of the run's seed): a channel added later leaves the
  // others' draws, and every figure measured before it, as they were.
  Gaussian moment_rng_;
  bool first_ = true;
  std::array<double, 3> bias_radps_{};
  ports::Quat attitude_{1, 0, 0, 0};   // held between spacecraft ticks
  ports::Vec3 rate_B_radps_{};
  double noisy(double sigma) { return sigma > 0 ? sigma * rng_.next() : 0.0; }
  ports::Quat turnedByNoise(const ports::Quat& q, double sigma);
};

// q ⊗ Exp(θ): q turned by the rotation vector θ (rad) in its own (body) axes; unit.
ports::Quat rotateBody(const ports::Quat& q, const ports::Vec3& theta);
// The base's rate in its own axes from the true state (R_WBᵀ ω_W).
ports::Vec3 bodyRate(const plant::SpatialPlantState& truth);

}  // namespace ccsim::sensors
