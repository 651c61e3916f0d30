// readLogProcess (run_log.hpp): the log read by `ccsim-log-writer --read PATH` and streamed back through a pipe.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "wire.hpp"

extern char** environ;

namespace ccsim::log {

RunLog readLogProcess(const std::filesystem::path& path) {
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw LogError(path.string() + ": cannot create the log reader's pipe");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  const std::string file = path.string();
  char* const argv[] = {const_cast<char*>(CCSIM_LOG_WRITER), const_cast<char*>("--read"),
                        const_cast<char*>(file.c_str()), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, CCSIM_LOG_WRITER, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  if (rc != 0) {
    ::close(out[0]);
    throw LogError(std::string("cannot start the log reader ") + CCSIM_LOG_WRITER + ": " + std::strerror(rc));
  }
  // The pipe closed and the reader reaped however this ends (a failed allocation of a huge answer included).
  struct Child {
    int fd;
    pid_t pid;
    int status = 0;
    bool reaped = false;
    int reap() {
      if (fd >= 0) ::close(fd);
      fd = -1;
      while (!reaped && waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      reaped = true;
      return status;
    }
    ~Child() {
      if (reaped) return;
      ::kill(pid, SIGKILL);
      reap();
    }
  } child{out[0], pid};
  std::string data;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(child.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.append(buf, static_cast<std::size_t>(n));
  }
  const int status = child.reap();
  if (WIFSIGNALED(status))
    throw LogError(path.string() + ": the log reader was killed by signal " + std::to_string(WTERMSIG(status)) +
                   " (" + strsignal(WTERMSIG(status)) + ") reading it: libhdf5 failed on a damaged or crafted file");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || data.empty())
    throw LogError(path.string() + ": the log reader " + CCSIM_LOG_WRITER + " gave no log (exit status " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  std::size_t at = 1;
  wire::Reader reader([&](void* p, std::size_t n) {
    if (n > data.size() - at) throw LogError(path.string() + ": the log reader's answer is cut short");
    std::memcpy(p, data.data() + at, n);
    at += n;
  });
  try {
    if (data[0] == 'E') throw LogError(reader.str());  // the reader's own refusal, its message as it was
    if (data[0] != 'O') throw LogError(path.string() + ": the log reader answered what is not a log");
    return reader.log();
  } catch (const LogError&) {
    throw;
  } catch (const std::exception& e) {
    throw LogError(path.string() + ": the log reader's answer: " + e.what());
  }
}

}  // namespace ccsim::log
