// How `ccsim run` fails (docs/outputs.md, "Failure behaviour"): a signal stops the run and leaves nothing;
// a SIGKILLed run's staging directory is removed by the next run; --force replaces only a ccsim output
// directory; output paths that cannot work are refused before anything is simulated.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_ccsim.hpp"

namespace fs = std::filesystem;
using ccsim::test::readFile;
using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
using Clock = std::chrono::steady_clock;

namespace {

// A run that would take far longer than any test: only a signal or a refusal ends it in time.
std::vector<std::string> longRun(const fs::path& out, bool render) {
  std::vector<std::string> args = {"run", sourcePath("scenarios/tests/smoke.yaml"), "--out", out.string(),
                                   "--set", "simulation.duration_s=80000"};
  if (render) {
    for (const char* s : {"render.width=96", "render.height=72", "outputs.snapshot_every_frames=1", "outputs.plots=false"}) {
      args.emplace_back("--set");
      args.emplace_back(s);
    }
  } else {
    args.emplace_back("--no-render");
  }
  return args;
}

// ccsim started with fork + exec, stdout and stderr into files.
struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

Child spawn(const std::vector<std::string>& args, const fs::path& capture_dir) {
  Child c;
  c.out = capture_dir / "stdout.txt";
  c.err = capture_dir / "stderr.txt";
  std::vector<char*> argv;
  std::string exe = CCSIM_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  c.pid = ::fork();
  if (c.pid == 0) {
    // As from an interactive shell: a signal ignored here (nohup, a background job) would stay ignored in ccsim.
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return c;
}

// Exit code (128 + N when killed by signal N, as a shell reports it), or -1 after `timeout_s` (then killed).
int waitExit(pid_t pid, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status) + 1000;
    if (Clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// The staging directory of a run into `out`, once it holds telemetry.csv (the run loop is under way).
fs::path waitForStaging(const fs::path& out, pid_t pid, double timeout_s) {
  const fs::path staging = out.parent_path() / ("." + out.filename().string() + ".partial-" + std::to_string(pid));
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    if (fs::exists(staging / "telemetry.csv")) return staging;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return {};  // it ended on its own: a failure
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {};
}

int countOccurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

void expectInterruptLeavesNothing(int sig, int expected_exit, bool render) {
  TempDir capture, dir;
  const fs::path out = dir.path() / "a" / "b" / "out";  // a and b are created by the run: they go too
  const Child c = spawn(longRun(out, render), capture.path());
  ASSERT_GT(c.pid, 0);
  const fs::path staging = waitForStaging(out, c.pid, 60);
  ASSERT_FALSE(staging.empty()) << readFile(c.err);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // in the middle of the run (and its frames)
  const auto sent = Clock::now();
  ::kill(c.pid, sig);
  const int rc = waitExit(c.pid, 30);
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  const std::string err = readFile(c.err);
  EXPECT_EQ(rc, expected_exit) << err;
  EXPECT_LT(took, 10.0);
  EXPECT_EQ(countOccurrences(err, "ccsim: interrupted at t = "), 1) << err;
  EXPECT_NE(err.find(" s\n", err.find("interrupted at t = ")), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(fs::is_empty(dir.path())) << "something was left in " << dir.path();
}

}  // namespace

TEST(Failure, SigintStopsTheRunAndLeavesNothing) { expectInterruptLeavesNothing(SIGINT, 130, false); }
TEST(Failure, SigtermStopsTheRunAndLeavesNothing) { expectInterruptLeavesNothing(SIGTERM, 143, false); }
TEST(Failure, SighupStopsTheRunAndLeavesNothing) { expectInterruptLeavesNothing(SIGHUP, 129, false); }
// Rendering: the render and encoder threads are writing snapshots and video into the staging directory.
TEST(Failure, SigintStopsARenderedRunAndLeavesNothing) { expectInterruptLeavesNothing(SIGINT, 130, true); }

// The run's log writer (a child process, ccsim-log-writer), found through /proc: the child of `parent` running it.
pid_t logWriterOf(pid_t parent, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    for (const auto& e : fs::directory_iterator("/proc")) {
      const std::string name = e.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(e.path() / "stat");
      std::string line;
      if (!std::getline(stat, line)) continue;
      const auto close = line.rfind(')');
      if (close == std::string::npos || line.find("ccsim-log-writ") == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 2));
      char state = 0;
      long ppid = 0;
      rest >> state >> ppid;
      if (ppid == parent) return static_cast<pid_t>(std::stol(name));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

// A run that logs every tick (a writer that stops reading soon fills the socket).
std::vector<std::string> loggedRun(const fs::path& out) {
  auto args = longRun(out, false);
  for (const char* s : {"outputs.log=true", "outputs.log_ticks=true"}) {
    args.emplace_back("--set");
    args.emplace_back(s);
  }
  return args;
}

// A logged run started, once it is under way, and its writer.
void startLoggedRun(const fs::path& out, const fs::path& capture, Child& c, pid_t& writer) {
  c = spawn(loggedRun(out), capture);
  ASSERT_GT(c.pid, 0);
  ASSERT_FALSE(waitForStaging(out, c.pid, 60).empty()) << readFile(c.err);
  writer = logWriterOf(c.pid, 10);
  ASSERT_GT(writer, 0);
}

// A stopped log writer (kill -STOP) held the run in a socket send, deaf to SIGTERM until the writer resumed. Now the
// signal stops the run at once (exit 143), the writer is killed and nothing is left.
TEST(Failure, AStoppedLogWriterDoesNotHoldTheRunPastASignal) {
  TempDir capture, dir;
  Child c;
  pid_t writer = -1;
  ASSERT_NO_FATAL_FAILURE(startLoggedRun(dir.path() / "out", capture.path(), c, writer));
  ::kill(writer, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the socket fills
  const auto sent = Clock::now();
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(waitExit(c.pid, 20), 143) << readFile(c.err);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 5.0);
  ::kill(writer, SIGKILL);  // should it have survived
  EXPECT_TRUE(fs::is_empty(dir.path())) << "something was left in " << dir.path();
}

// A writer that dies (kill -9) fails the run when it happens, not at the end: exit 1 naming the writer, nothing left.
TEST(Failure, ALogWriterThatDiesFailsTheRunAtOnce) {
  TempDir capture, dir;
  Child c;
  pid_t writer = -1;
  ASSERT_NO_FATAL_FAILURE(startLoggedRun(dir.path() / "out", capture.path(), c, writer));
  ::kill(writer, SIGKILL);
  EXPECT_EQ(waitExit(c.pid, 20), 1) << readFile(c.err);
  EXPECT_NE(readFile(c.err).find("log writer"), std::string::npos) << readFile(c.err);
  EXPECT_TRUE(fs::is_empty(dir.path())) << "something was left in " << dir.path();
}

// SIGKILL cannot be caught: the staging directory stays, and the next run into the same --out removes it (and
// any other of a dead process), but not those of live processes.
TEST(Failure, NextRunRemovesStagingOfKilledRuns) {
  TempDir capture, dir;
  const fs::path out = dir.path() / "out";
  const Child c = spawn(longRun(out, false), capture.path());
  ASSERT_GT(c.pid, 0);
  const fs::path staging = waitForStaging(out, c.pid, 60);
  ASSERT_FALSE(staging.empty()) << readFile(c.err);
  ::kill(c.pid, SIGKILL);
  EXPECT_EQ(waitExit(c.pid, 30), 128 + SIGKILL + 1000);
  ASSERT_TRUE(fs::exists(staging));

  const pid_t dead = ::fork();  // a PID that was just in use and is now free
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path dead_old = dir.path() / (".out.old-" + std::to_string(dead));
  const fs::path live = dir.path() / (".out.partial-" + std::to_string(::getpid()));
  const fs::path other = dir.path() / ".other.partial-1";
  fs::create_directories(dead_old / "x");
  fs::create_directories(live);
  fs::create_directories(other);

  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --no-render --quiet --out '" +
                          out.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(dead_old));
  EXPECT_TRUE(fs::exists(live));   // this test is alive
  EXPECT_TRUE(fs::exists(other));  // another output's
}

namespace {

// Runs a long ccsim into `out`; it must be refused (exit 4) at once, naming `out` and `what`.
void expectRefusedAtStart(const fs::path& out, const std::vector<std::string>& extra, const std::string& what) {
  TempDir capture;
  auto args = longRun(out, false);
  args.emplace_back("--quiet");
  for (const auto& e : extra) args.push_back(e);
  const Child c = spawn(args, capture.path());
  ASSERT_GT(c.pid, 0);
  const int rc = waitExit(c.pid, 30);
  const std::string err = readFile(c.err);
  EXPECT_EQ(rc, 4) << err;
  EXPECT_NE(err.find(out.string()), std::string::npos) << err;
  EXPECT_NE(err.find(what), std::string::npos) << err;
}

}  // namespace

TEST(Failure, ForceRefusesARegularFile) {
  TempDir dir;
  const auto file = dir.write("results", "precious");
  expectRefusedAtStart(file, {"--force"}, "a regular file");
  EXPECT_EQ(readFile(file), "precious");
  expectRefusedAtStart(file, {}, "a regular file");  // without --force: already exists, and what it is
  EXPECT_EQ(readFile(file), "precious");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(Failure, ForceRefusesTheInputScenarioItself) {
  TempDir dir;
  const std::string text = "extends: '" + sourcePath("scenarios/tests/smoke.yaml") + "'\n";
  const auto scenario = dir.write("mine.yaml", text);
  TempDir capture;
  const Child c = spawn({"run", scenario.string(), "--no-render", "--quiet", "--force", "--out", scenario.string()},
                        capture.path());
  EXPECT_EQ(waitExit(c.pid, 60), 4) << readFile(c.err);
  EXPECT_NE(readFile(c.err).find(scenario.string() + " is a regular file"), std::string::npos) << readFile(c.err);
  EXPECT_EQ(readFile(scenario), text);
}

TEST(Failure, ForceRefusesAFifoASymlinkAndAForeignDirectory) {
  TempDir dir;
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefusedAtStart(fifo, {"--force"}, "a FIFO");
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);

  const auto link = dir.path() / "null";
  fs::create_symlink("/dev/null", link);
  expectRefusedAtStart(link, {"--force"}, "a symbolic link (to /dev/null)");
  EXPECT_TRUE(fs::is_symlink(link));

  const auto mine = dir.path() / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "scenario.yaml") << "not from ccsim";  // but no summary.json
  expectRefusedAtStart(mine, {"--force"}, "no ccsim run wrote");
  EXPECT_EQ(readFile(mine / "scenario.yaml"), "not from ccsim");
}

TEST(Failure, ForceReplacesAnEarlierOutput) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const std::string run = "run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --no-render --quiet --out '" +
                          out.string() + "'";
  ASSERT_EQ(runCcsim(run).exit_code, 0);
  std::ofstream(out / "extra.txt") << "old";
  const auto r = runCcsim(run + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "extra.txt"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);  // no staging or set-aside directory left
}

TEST(Failure, DanglingSymlinkIsRefusedBeforeTheRun) {
  TempDir dir;
  const auto link = dir.path() / "out";
  fs::create_symlink(dir.path() / "nowhere", link);
  expectRefusedAtStart(link, {}, "a dangling symbolic link");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir.path() / "nowhere"));
}

TEST(Failure, DotDotIsRefusedBeforeTheRunAndCreatesNothing) {
  TempDir dir;
  expectRefusedAtStart(dir.path() / "new" / "..", {}, "must end in a directory name");
  expectRefusedAtStart(dir.path() / ".", {"--force"}, "must end in a directory name");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(Failure, OverlongNamesAreRefusedBeforeTheRun) {
  TempDir dir;
  const std::string huge(300, 'n');
  expectRefusedAtStart(dir.path() / huge / "out", {}, "NAME_MAX");
  // Fits NAME_MAX itself, but not with the staging directory's ".NAME.partial-PID".
  expectRefusedAtStart(dir.path() / std::string(250, 'n'), {}, "NAME_MAX");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}
