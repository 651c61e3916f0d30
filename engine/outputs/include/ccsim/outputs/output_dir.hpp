#pragma once
// An output directory that appears only when complete: everything is written into a temporary
// sibling directory, renamed to the final name by commit(). Destroyed without commit(), it leaves nothing:
// neither the staging directory nor the parent directories it created (docs/outputs.md, "Failure behaviour").
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ccsim::outputs {

class OutputDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What --force may replace: any directory (never a file, a link or a device), or only one a ccsim run wrote.
enum class Replace { kAnyDirectory, kCcsimOutput };

// Checks, before anything is simulated or created, that a run may write `final_dir`: its name is a name
// (not ".", "..", or the root), no component is over NAME_MAX (nor the staging directory's name), and whatever is
// at the path (a symbolic link, even a dangling one, counts) is refused unless `force` and it is a directory (not a
// link to one) that `replace` allows: kCcsimOutput, one a ccsim run wrote (scenario.yaml and summary.json, both
// regular files). Throws OutputDirError naming the path and what is there.
void checkOutputPath(const std::filesystem::path& final_dir, bool force, Replace replace = Replace::kCcsimOutput);

// No command writes into, or replaces, one of its inputs: throws OutputDirError when `output` (a directory or a file
// the command is to write) is one of `inputs`, lies inside one (writing into it), or holds one (replacing it would
// delete it). Paths are compared resolved (symbolic links and "..", as far as they exist). `what` names the option.
void refuseInputAsOutput(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs,
                         const std::string& what);

// Removes the staging (".NAME.partial-PID") and set-aside (".NAME.old-PID") directories beside `final_dir` that
// processes now dead left (SIGKILL, a crash): the PID is in the name, and one is dead when kill(pid, 0) fails with
// ESRCH. Those of live processes (this one included) are left alone. Returns how many were removed.
int removeStaleStaging(const std::filesystem::path& final_dir);

class StagedOutputDir {
 public:
  // Runs checkOutputPath() and removeStaleStaging(), creates the missing parent directories and the staging dir.
  // Throws OutputDirError if `final_dir` is refused, or if the staging dir cannot be created. `ccsim run` asks
  // for Replace::kCcsimOutput; forced, commit() checks that again.
  StagedOutputDir(std::filesystem::path final_dir, bool force, Replace replace = Replace::kAnyDirectory);
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final() const { return final_; }
  // Moves the staging dir into place, atomically: forced, the old directory is exchanged with the new one in one
  // rename (RENAME_EXCHANGE) and then removed. Throws OutputDirError (what is at the path is checked again).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> created_parents_;  // innermost first: removed again if never committed
  bool force_ = false;
  Replace replace_ = Replace::kAnyDirectory;
  bool committed_ = false;
};

// Writes `text` to `path` (in a staging directory); throws std::runtime_error naming the path.
void writeTextFile(const std::filesystem::path& path, const std::string& text);
// Replaces `path` whole: written to a hidden temporary beside it, then renamed over it, so that no reader (and no
// interruption) ever sees it half written. Throws std::runtime_error naming the path.
void writeFileAtomic(const std::filesystem::path& path, const std::string& text);
// The whole of a file's bytes; throws std::runtime_error("cannot read PATH").
std::string readTextFile(const std::filesystem::path& path);
// Every regular file directly in `from`, hard-linked into `to` (created), or copied where a link cannot be made (another
// file system): a recorded run carried into a staging directory without copying its bytes.
void linkOrCopyFiles(const std::filesystem::path& from, const std::filesystem::path& to);

// Interruption by SIGINT, SIGTERM or SIGHUP. The handler only records the signal (async-signal-safe); a run polls
// interruptSignal() every plant step and throws Interrupted, whose unwinding stops the render and encoder threads
// and then removes the staging directory. A second signal of the same kind kills the process at once.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, double t_s);
  int signal() const { return signal_; }
  double time_s() const { return t_s_; }

 private:
  int signal_;
  double t_s_;
};

// Installs the handlers (once per process).
void installInterruptHandlers();
// The first signal caught, or 0.
int interruptSignal();
// Throws Interrupted(signal, t_s) if a signal was caught.
void throwIfInterrupted(double t_s);

}  // namespace ccsim::outputs
