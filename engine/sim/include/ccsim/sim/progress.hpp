#pragma once
// Progress on stderr: a line rewritten in place on a terminal (twice a second), one plain line
// every few seconds otherwise, nothing when quiet.
#include <chrono>

namespace ccsim::sim {

class Progress {
 public:
  Progress(double duration_s, bool quiet);
  void update(double t_s);  // cheap to call every step
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double duration_s_;
  bool quiet_, tty_;
  Clock::time_point start_, last_;
  long calls_ = 0;
  bool printed_ = false;
  void print(double t_s, bool final);
};

}  // namespace ccsim::sim
