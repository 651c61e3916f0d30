#include "ccsim/sim/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace ccsim::sim {

Progress::Progress(double duration_s, bool quiet)
    : duration_s_(duration_s), quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_(start_) {}

void Progress::update(double t_s) {
  if (quiet_ || (++calls_ & 1023) != 0) return;  // look at the clock only every 1024 steps
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.5 : 5.0)) return;
  last_ = now;
  print(t_s, false);
}

void Progress::print(double t_s, bool final) {
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = wall > 0 ? t_s / wall : 0;
  const double eta = rate > 0 ? (duration_s_ - t_s) / rate : 0;
  std::fprintf(stderr, "%st = %.2f / %.2f s  (%.1fx real time, ETA %.0f s)%s", tty_ ? "\r" : "", t_s, duration_s_,
               rate, final ? 0.0 : eta, tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (quiet_ || !printed_) return;
  print(duration_s_, true);
}

}  // namespace ccsim::sim
