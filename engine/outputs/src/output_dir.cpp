#include "ccsim/outputs/output_dir.hpp"

#include "ccsim/scenario/files.hpp"

#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

namespace ccsim::outputs {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPartialTag = ".partial-";
constexpr const char* kOldTag = ".old-";

// ".name.tag-pid" beside the final directory (built with appends: GCC 12 warns falsely on "." + s).
std::string siblingName(const fs::path& final_dir, const char* tag, long pid) {
  std::string name(".");
  name += final_dir.filename().string();
  name += tag;
  name += std::to_string(pid);
  return name;
}
fs::path sibling(const fs::path& final_dir, const char* tag) {
  return final_dir.parent_path() / siblingName(final_dir, tag, static_cast<long>(::getpid()));
}

// "out/" -> "out", "out//" -> "out" (not the root).
fs::path stripTrailingSeparators(fs::path p) {
  while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
  return p;
}

fs::path parentOf(const fs::path& final_dir) {
  return final_dir.parent_path().empty() ? fs::path(".") : final_dir.parent_path();
}

bool isRegular(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}

// A directory a ccsim run wrote: itself a directory (not a link to one), with scenario.yaml and summary.json.
bool isCcsimOutput(const fs::path& p, const fs::file_status& st) {
  return st.type() == fs::file_type::directory && isRegular(p / "scenario.yaml") && isRegular(p / "summary.json");
}

// Why --force refuses what is at `p` (empty: it may be replaced).
std::string forceRefusal(const fs::path& p, const fs::file_status& st, Replace replace) {
  if (isCcsimOutput(p, st)) return {};
  if (replace == Replace::kAnyDirectory && st.type() == fs::file_type::directory) return {};
  if (st.type() == fs::file_type::directory)
    return "output directory " + p.string() +
           " is a directory that no ccsim run wrote (it has no scenario.yaml and summary.json): --force replaces "
           "only a ccsim output directory; refusing to replace it";
  return "output path " + p.string() + " is " + scenario::describeFile(p, st) +
         ", not a ccsim output directory: --force replaces only a directory a ccsim run wrote; refusing to replace it";
}

long nameMax(const fs::path& dir) {
  errno = 0;
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? n : NAME_MAX;
}

// The first existing ancestor of `p` (or "." / the root).
fs::path existingAncestor(fs::path p) {
  std::error_code ec;
  while (!p.empty()) {
    if (fs::symlink_status(p, ec).type() != fs::file_type::not_found) return p;
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  return fs::path(".");
}

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free to be async-signal-safe");

extern "C" void onInterrupt(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);  // the first signal wins
}

}  // namespace

namespace {

// `inner` is `outer` or below it (both resolved).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  // "dir/" and "dir" are one directory.
  if (!r.has_filename() && r.has_parent_path()) r = r.parent_path();
  return r;
}

}  // namespace

void refuseInputAsOutput(const fs::path& output, const std::vector<fs::path>& inputs, const std::string& what) {
  const fs::path out = resolved(output);
  for (const auto& input : inputs) {
    const fs::path in = resolved(input);
    if (within(out, in))
      throw OutputDirError(what + " " + output.string() + (out == in ? " is " : " is inside ") + "the input " +
                           input.string() + ": a command never writes into one of its inputs");
    if (within(in, out))
      throw OutputDirError(what + " " + output.string() + " holds the input " + input.string() +
                           ": replacing it would delete the input");
  }
}

void checkOutputPath(const fs::path& final_dir_in, bool force, Replace replace) {
  const fs::path final_dir = stripTrailingSeparators(final_dir_in);
  const std::string name = final_dir.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw OutputDirError("output directory " + final_dir_in.string() +
                         ": the path must end in a directory name (not '" + (name.empty() ? final_dir_in.string() : name) +
                         "'): the output is renamed into place under that name");
  const long max = nameMax(existingAncestor(parentOf(final_dir)));
  for (const auto& component : final_dir) {
    const std::string c = component.string();
    if (static_cast<long>(c.size()) > max)
      throw OutputDirError("output directory " + final_dir.string() + ": the name component '" + c + "' is " +
                           std::to_string(c.size()) + " bytes long, over NAME_MAX (" + std::to_string(max) + ")");
  }
  const std::string staging = siblingName(final_dir, kPartialTag, static_cast<long>(::getpid()));
  if (static_cast<long>(staging.size()) > max)
    throw OutputDirError("output directory " + final_dir.string() + ": its name is " + std::to_string(name.size()) +
                         " bytes long; with the staging directory's '.' and '" + kPartialTag + "PID' it is over NAME_MAX (" +
                         std::to_string(max) + "): at most " + std::to_string(max - (staging.size() - name.size())) +
                         " bytes");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_dir, ec);
  if (st.type() == fs::file_type::not_found) return;
  if (ec) throw OutputDirError("cannot examine the output path " + final_dir.string() + ": " + ec.message());
  if (!force) {
    if (st.type() == fs::file_type::directory)
      throw OutputDirError("output directory " + final_dir.string() + " already exists (use --force to replace it)");
    throw OutputDirError("output path " + final_dir.string() + " already exists and is " +
                         scenario::describeFile(final_dir, st) +
                         " (--force replaces only a ccsim output directory)");
  }
  if (std::string why = forceRefusal(final_dir, st, replace); !why.empty()) throw OutputDirError(why);
}

int removeStaleStaging(const fs::path& final_dir_in) {
  const fs::path final_dir = stripTrailingSeparators(final_dir_in);
  const std::string name = final_dir.filename().string();
  if (name.empty() || name == "." || name == "..") return 0;
  std::string prefixes[2] = {".", "."};
  prefixes[0] += name;
  prefixes[0] += kPartialTag;
  prefixes[1] += name;
  prefixes[1] += kOldTag;
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(parentOf(final_dir), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    for (const auto& prefix : prefixes) {
      if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string digits = entry.substr(prefix.size());
      if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      const long pid = std::stol(digits);
      if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
      if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
      std::error_code sec;
      if (fs::symlink_status(it->path(), sec).type() == fs::file_type::directory) stale.push_back(it->path());
    }
  }
  int removed = 0;
  for (const auto& p : stale) {
    std::error_code rec;
    fs::remove_all(p, rec);
    if (!rec) ++removed;
  }
  return removed;
}

StagedOutputDir::StagedOutputDir(fs::path final_dir, bool force, Replace replace)
    : final_(stripTrailingSeparators(std::move(final_dir))), force_(force), replace_(replace) {
  checkOutputPath(final_, force_, replace_);
  std::error_code ec;
  const fs::path parent = parentOf(final_);
  // The missing parents, outermost last; created one by one so that only those this run made are removed again.
  std::vector<fs::path> missing;
  for (fs::path p = parent; !p.empty(); p = p.parent_path()) {
    if (fs::symlink_status(p, ec).type() != fs::file_type::not_found) break;
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    const bool made = fs::create_directory(*it, ec);
    if (ec) {
      for (const auto& p : created_parents_) fs::remove(p, ec);
      throw OutputDirError("cannot create " + it->string() + ": " + ec.message());
    }
    if (made) created_parents_.insert(created_parents_.begin(), *it);
  }
  if (!fs::is_directory(parent, ec)) {
    for (const auto& p : created_parents_) fs::remove(p, ec);
    throw OutputDirError("cannot create the output directory in " + parent.string() + ": not a directory");
  }
  removeStaleStaging(final_);
  staging_ = parent / sibling(final_, kPartialTag).filename();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    const std::string why = ec ? ec.message() : std::string("unknown error");
    for (const auto& p : created_parents_) fs::remove(p, ec);
    throw OutputDirError("cannot create the output directory in " + parent.string() + ": " + why);
  }
  if (::access(staging_.c_str(), W_OK) != 0) {
    fs::remove_all(staging_, ec);
    for (const auto& p : created_parents_) fs::remove(p, ec);
    throw OutputDirError("output directory " + parent.string() + " is not writable");
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    for (const auto& p : created_parents_) fs::remove(p, ec);  // innermost first; only if empty
  }
}

void StagedOutputDir::commit() {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_, ec);
  if (st.type() != fs::file_type::not_found) {
    if (!force_) throw OutputDirError("output directory " + final_.string() + " appeared during the run");
    if (std::string why = forceRefusal(final_, st, replace_); !why.empty())
      throw OutputDirError(why + " (it changed during the run)");
    // One atomic step: the new directory takes the name, the old one the staging name; then the old one goes.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ec);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS)
      throw OutputDirError("cannot replace " + final_.string() + ": " + std::strerror(errno));
    // No RENAME_EXCHANGE on this file system: move the old one aside first.
    const fs::path old = sibling(final_, kOldTag);
    fs::rename(final_, old, ec);
    if (ec) throw OutputDirError("cannot move the old " + final_.string() + " aside: " + ec.message());
    fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_, back);
      throw OutputDirError("cannot rename " + staging_.string() + " to " + final_.string() + ": " + ec.message());
    }
    committed_ = true;
    fs::remove_all(old, ec);
    return;
  }
  // Nothing there: an atomic rename that never replaces what appeared meanwhile (an empty directory included).
  int rc = ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_NOREPLACE);
  if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = ::rename(staging_.c_str(), final_.c_str());
  if (rc != 0) {
    if (errno == EEXIST || errno == ENOTEMPTY)
      throw OutputDirError("output directory " + final_.string() + " appeared during the run");
    throw OutputDirError("cannot rename " + staging_.string() + " to " + final_.string() + ": " + std::strerror(errno));
  }
  committed_ = true;
}

Interrupted::Interrupted(int signal, double t_s)
    : std::runtime_error("interrupted by signal " + std::to_string(signal)), signal_(signal), t_s_(t_s) {}

void installInterruptHandlers() {
  static const bool installed = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;  // nohup, background jobs
      struct sigaction sa {};
      sa.sa_handler = onInterrupt;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESTART | SA_RESETHAND;  // a second signal of the kind takes its default action
      ::sigaction(sig, &sa, nullptr);
    }
    return true;
  }();
  (void)installed;
}

int interruptSignal() { return g_signal.load(std::memory_order_relaxed); }

void throwIfInterrupted(double t_s) {
  if (const int sig = interruptSignal(); sig != 0) throw Interrupted(sig, t_s);
}

void linkOrCopyFiles(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (!e.is_regular_file()) continue;
    std::error_code ec;
    fs::create_hard_link(e.path(), to / e.path().filename(), ec);
    if (ec) fs::copy_file(e.path(), to / e.path().filename(), fs::copy_options::overwrite_existing);
  }
}

std::string readTextFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFileAtomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
}

void writeTextFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace ccsim::outputs
