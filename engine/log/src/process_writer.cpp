// The run's side of a log written by another process (openLogWriterProcess, run_log.hpp; writer_main.cpp).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "ccsim/outputs/output_dir.hpp"
#include "wire.hpp"

extern char** environ;

namespace ccsim::log {
namespace {

class ProcessLogWriter final : public LogWriter {
 public:
  ProcessLogWriter(const std::filesystem::path& path, const LogMeta& meta)
      : fields_(detail::stateFields(detail::dims(meta))),
        spatial_fields_(detail::spatialStateFields(detail::dims(meta))),
        spatial_(meta.spatial),
        path_(path) {
    int sock[2], out[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sock) != 0) fail("cannot create the log's socket");
    if (pipe2(out, O_CLOEXEC) != 0) {
      ::close(sock[0]);
      ::close(sock[1]);
      fail("cannot create the log's pipe");
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, sock[1], 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    char* const argv[] = {const_cast<char*>(CCSIM_LOG_WRITER), nullptr};
    const int rc = posix_spawn(&pid_, CCSIM_LOG_WRITER, &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(sock[1]);
    ::close(out[1]);
    sock_ = sock[0];
    status_ = out[0];
    if (rc != 0) {
      pid_ = -1;
      throw LogError(std::string("cannot start the log writer ") + CCSIM_LOG_WRITER + ": " + std::strerror(rc));
    }
    wire::putMeta(buffer_, path.string(), meta);
  }

  ~ProcessLogWriter() override {
    // Without close() the run failed or was interrupted, and its staging directory goes with the file: the writer is
    // killed rather than waited for (a stopped or stalled writer would hold the run's exit forever).
    if (pid_ > 0) ::kill(pid_, SIGKILL);
    if (sock_ >= 0) ::close(sock_);
    if (status_ >= 0) ::close(status_);
    reap();
  }

  void frame(long index, std::int64_t telemetry_rows, const std::string& phase, const plant::PlantState& s) override {
    putFrame(index, telemetry_rows, phase, fields_, s, false);
  }
  void tick(const plant::PlantState& s) override { putTick(fields_, s, false); }
  void frame(long index, std::int64_t telemetry_rows, const std::string& phase,
             const plant::SpatialPlantState& s) override {
    putFrame(index, telemetry_rows, phase, spatial_fields_, s, true);
  }
  void tick(const plant::SpatialPlantState& s) override { putTick(spatial_fields_, s, true); }
  void row(const std::vector<double>& values) override {
    buffer_ += wire::kRow;
    wire::putU64(buffer_, values.size());
    wire::put(buffer_, values.data(), values.size() * sizeof(double));
    maybeSend();
  }
  void close() override {
    buffer_ += wire::kClose;
    send();
    if (broken_ && outputs::interruptSignal() != 0) return;  // abandoned: the run's next check throws Interrupted
    ::shutdown(sock_, SHUT_WR);
    const std::string message = statusMessage();
    const int status = reap();
    if (!message.empty()) throw LogError(message);
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) throw LogError(failure(status));
    // A writer that says it succeeded has written the file: one that exits 0 without it is a failure too.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec))
      throw LogError(std::string("the log writer ") + CCSIM_LOG_WRITER + " exited 0 without writing " +
                     path_.string());
  }

 private:
  static constexpr std::size_t kSendAt = 16 * 1024;

  [[noreturn]] static void fail(const std::string& what) { throw LogError(what + ": " + std::strerror(errno)); }

  // A state of the other dimension than the log's would be read by the writer as garbage: refused here.
  void checkDimension(bool spatial) const {
    if (spatial != spatial_)
      throw LogError(path_.string() + ": a " + (spatial ? "spatial" : "planar") + " state written to a " +
                     (spatial_ ? "spatial" : "planar") + " run's log");
  }
  template <typename State>
  void putFrame(long index, std::int64_t telemetry_rows, const std::string& phase,
                const std::vector<detail::StateFieldOf<State>>& fields, const State& s, bool spatial) {
    checkDimension(spatial);
    buffer_ += wire::kFrame;
    wire::putI64(buffer_, index);
    wire::putI64(buffer_, telemetry_rows);
    wire::putStr(buffer_, phase);
    wire::putState(buffer_, fields, s, scratch_);
    maybeSend();
  }
  template <typename State>
  void putTick(const std::vector<detail::StateFieldOf<State>>& fields, const State& s, bool spatial) {
    checkDimension(spatial);
    buffer_ += wire::kTick;
    wire::putState(buffer_, fields, s, scratch_);
    maybeSend();
  }

  void maybeSend() {
    if (buffer_.size() >= kSendAt) send();
  }
  // Sends what is buffered, never blocking past an interruption: while the writer does not read (stalled, stopped),
  // the socket is polled and the run's interrupt flag checked, and once a signal came the log is abandoned so the
  // run can stop at its next check (its staging directory goes, and the destructor kills the writer). A writer that
  // has gone or stopped reading fails the run now, with what it said.
  void send() {
    std::size_t at = 0;
    while (at < buffer_.size() && !broken_) {
      const ssize_t sent = ::send(sock_, buffer_.data() + at, buffer_.size() - at, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (sent >= 0) {
        at += static_cast<std::size_t>(sent);
        continue;
      }
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        if (outputs::interruptSignal() != 0) {
          broken_ = true;
          break;
        }
        pollfd p{sock_, POLLOUT, 0};
        ::poll(&p, 1, 100);
        continue;
      }
      broken_ = true;
      writerGone();
    }
    buffer_.clear();
  }
  // What the writer said on its status pipe, to its end (empty when it succeeded).
  std::string statusMessage() {
    std::string message;
    char chunk[4096];
    for (;;) {
      const ssize_t got = ::read(status_, chunk, sizeof chunk);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;
      message.append(chunk, static_cast<std::size_t>(got));
    }
    return message;
  }
  // The writer stopped reading: its message (it failed), or how it ended.
  [[noreturn]] void writerGone() {
    const std::string message = statusMessage();
    const int status = reap();
    throw LogError(!message.empty() ? message : failure(status));
  }
  static std::string failure(int status) {
    return std::string("the log writer ") + CCSIM_LOG_WRITER + " failed (" +
           (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                : "exit " + std::to_string(WEXITSTATUS(status))) +
           ")";
  }
  int reap() {
    int status = 0;
    if (pid_ > 0) {
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
    }
    return status;
  }

  std::vector<detail::StateField> fields_;
  detail::SpatialFields spatial_fields_;
  bool spatial_ = false;
  std::filesystem::path path_;
  std::string buffer_;
  std::vector<double> scratch_;
  pid_t pid_ = -1;
  int sock_ = -1, status_ = -1;
  bool broken_ = false;
};

}  // namespace

std::unique_ptr<LogWriter> openLogWriterProcess(const std::filesystem::path& path, const LogMeta& meta) {
  return std::make_unique<ProcessLogWriter>(path, meta);
}

}  // namespace ccsim::log
