#pragma once
// One row of telemetry.csv (docs/outputs.md): its columns, named and filled by the same code, and the target's
// motion relative to the base that the row and the capture metrics share.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/control/controller.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/ports/ports.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

inline constexpr double kRadToDeg = 180.0 / M_PI;

// One telemetry row, defined once for both the header and the values: in naming mode add() records the
// column names, afterwards it fills the values in the same order.
class Row {
 public:
  void add(const char* name, double value) {
    if (naming_) {
      names_.emplace_back(name);
      values_.push_back(0.0);
    } else {
      at() = value;
    }
  }
  // "<prefix><index><suffix>", e.g. q2_deg; the name is only built while naming (not on every logged tick).
  void add(const char* prefix, std::size_t index, const char* suffix, double value) {
    if (naming_) {
      names_.push_back(prefix + std::to_string(index) + suffix);
      values_.push_back(0.0);
    } else {
      at() = value;
    }
  }
  void begin() { i_ = 0; }
  void endNaming() { naming_ = false; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& values() const { return values_; }

 private:
  // The next value's slot: a row that fills more values than it named is a programming error, not a wider row.
  double& at() {
    if (i_ >= values_.size()) throw std::logic_error("telemetry row: more values than the named columns");
    return values_[i_++];
  }
  bool naming_ = true;
  std::size_t i_ = 0;
  std::vector<std::string> names_;
  std::vector<double> values_;
};

// The target's motion relative to the base (W): the speed of its CoM against the base's rigid motion (m/s), and
// its rate (rad/s).
double relativeSpeed(const plant::PlantState& st);
double relativeRate(const plant::PlantState& st);

// The columns of telemetry.csv (docs/outputs.md); which ones exist depends on the law and the system. meas: the
// sensors' readings; seen: what the law saw (the estimate when controller.estimator is on, else the readings).
void fillRow(Row& row, const scenario::Scenario& s, const plant::PlantState& st, const ports::SensorReadings& meas,
             const ports::SensorReadings& seen, const ports::ActuatorCommand& cmd, const control::ControlTargets& tg,
             bool task_law);

}  // namespace ccsim::sim
