#pragma once
// The frames' clock of a run, planar or spatial (docs/render.md): frame j is the state at exactly t = j / fps,
// interpolated (plant::interpolate) between the ends of the plant step it falls in. Internal to engine/sim.
#include <algorithm>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/spatial.hpp"

namespace ccsim::sim {

class FrameClock {
 public:
  FrameClock(double fps, long frames) : fps_(fps), frames_(frames) {}
  double time(long j) const { return static_cast<double>(j) / fps_; }
  long next() const { return next_; }
  // Frame 0, the state at t = 0: emit(state, 0.0, 0).
  template <typename State, typename Emit>
  void start(const State& st, Emit&& emit) {
    if (frames_ > 0 && next_ == 0) emit(st, 0.0, next_++);
  }
  // Whether a frame falls inside plant step k of dt, (k dt, (k + 1) dt]: the state before it must then be kept.
  bool inStep(long k, double dt) const {
    return next_ < frames_ && time(next_) <= static_cast<double>(k + 1) * dt + 1e-12;
  }
  // After the step, at t_now: every frame due, emit(state at its time, its time, its index), the state interpolated
  // between `previous` (before the step) and now() (after it).
  template <typename State, typename Now, typename Emit>
  void due(const State& previous, double t_now, Now&& now, Emit&& emit) {
    while (next_ < frames_) {
      const double t_frame = time(next_);
      if (t_frame > t_now + 1e-12) break;
      const double alpha = (t_frame - previous.t_s) / (t_now - previous.t_s);
      emit(plant::interpolate(previous, now(), std::clamp(alpha, 0.0, 1.0)), t_frame, next_++);
    }
  }

 private:
  double fps_;
  long frames_;
  long next_ = 0;
};

}  // namespace ccsim::sim
