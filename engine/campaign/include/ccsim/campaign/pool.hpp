#pragma once
// Runs child processes, at most N at once: fork + execv, stdout and stderr to a log file, reaped with waitpid.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ccsim::campaign {

struct ChildEnd {
  long tag = 0;          // what the caller started it for (the run index)
  int exit_code = -1;    // the exit status, or 128 + the signal that killed it
  int signal = 0;        // the signal that killed it, or 0
  double wall_s = 0;
  bool timed_out = false;  // stopped by enforceTimeLimit
};

class ProcessPool {
 public:
  explicit ProcessPool(int max_jobs) : max_(max_jobs < 1 ? 1 : max_jobs) {}
  ~ProcessPool();  // kills (SIGKILL) and reaps whatever still runs
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  bool full() const { return static_cast<int>(running_.size()) >= max_; }
  std::size_t running() const { return running_.size(); }
  // Starts argv[0] with argv, its output to `log` (created or truncated). Throws std::runtime_error if fork fails.
  void start(long tag, const std::vector<std::string>& argv, const std::filesystem::path& log);
  // Reaps one finished child, waiting at most `timeout`. Empty when none finished in that time.
  std::optional<ChildEnd> wait(std::chrono::milliseconds timeout);
  // Sends `sig` to every running child.
  void signalAll(int sig);
  // A child running longer than limit_s gets SIGTERM (a `ccsim run` removes its staging directory and exits), and
  // SIGKILL if it still runs grace_s later; its end says timed_out. Call it between waits.
  void enforceTimeLimit(double limit_s, double grace_s);

 private:
  struct Child {
    pid_t pid;
    long tag;
    std::chrono::steady_clock::time_point start;
    bool timed_out = false;
    std::chrono::steady_clock::time_point terminated{};  // when SIGTERM went (timed_out)
  };
  int max_;
  std::vector<Child> running_;
};

}  // namespace ccsim::campaign
