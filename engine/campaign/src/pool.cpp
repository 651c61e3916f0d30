#include "ccsim/campaign/pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace ccsim::campaign {

ProcessPool::~ProcessPool() {
  for (const auto& c : running_) ::kill(c.pid, SIGKILL);
  for (const auto& c : running_) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

void ProcessPool::start(long tag, const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a run: fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec. Default signal dispositions (the parent's handlers only
    // set a flag), stdin from /dev/null, stdout and stderr to the log.
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) ::signal(sig, SIG_DFL);
    }
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0) ::dup2(in, 0);
    if (out >= 0) {
      ::dup2(out, 1);
      ::dup2(out, 2);
    }
    ::execv(args[0], args.data());
    static const char msg[] = "ccsim sweep: cannot execute the run\n";
    [[maybe_unused]] const auto n = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  running_.push_back({pid, tag, std::chrono::steady_clock::now()});
}

std::optional<ChildEnd> ProcessPool::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (std::size_t i = 0; i < running_.size(); ++i) {
      int status = 0;
      const pid_t r = ::waitpid(running_[i].pid, &status, WNOHANG);
      if (r != running_[i].pid) continue;
      ChildEnd end;
      end.tag = running_[i].tag;
      end.timed_out = running_[i].timed_out;
      end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - running_[i].start).count();
      if (WIFEXITED(status)) {
        end.exit_code = WEXITSTATUS(status);
      } else if (WIFSIGNALED(status)) {
        end.signal = WTERMSIG(status);
        end.exit_code = 128 + end.signal;
      }
      running_.erase(running_.begin() + static_cast<long>(i));
      return end;
    }
    if (running_.empty() || std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ProcessPool::signalAll(int sig) {
  for (const auto& c : running_) ::kill(c.pid, sig);
}

void ProcessPool::enforceTimeLimit(double limit_s, double grace_s) {
  const auto now = std::chrono::steady_clock::now();
  for (auto& c : running_) {
    if (!c.timed_out && std::chrono::duration<double>(now - c.start).count() > limit_s) {
      c.timed_out = true;
      c.terminated = now;
      ::kill(c.pid, SIGTERM);
    } else if (c.timed_out && std::chrono::duration<double>(now - c.terminated).count() > grace_s) {
      ::kill(c.pid, SIGKILL);
    }
  }
}

}  // namespace ccsim::campaign
