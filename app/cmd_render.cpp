// `ccsim render RUN_DIR [--out DIR] [--set render.…|outputs.…=V]... [--from T0] [--to T1] [--speed S] [--force]
// [--quiet]`: re-films a finished run from its log.h5 (engine/sim/src/replay.cpp, docs/outputs.md).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "ccsim/log/run_log.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/scenario/text.hpp"
#include "ccsim/replay/montage.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/replay/replay.hpp"
#include "failure.hpp"
#include "render_command.hpp"

namespace {

constexpr const char* kRenderHelp = R"(usage: ccsim render RUN_DIR [--out DIR] [--set render.KEY=V | outputs.KEY=V]... [--from T0] [--to T1]
                    [--speed S] [--force] [--quiet]

Films a finished run again from RUN_DIR/log.h5, without simulating, into DIR (default: RUN_DIR-render beside it):
snapshots/, video.mp4, fig8.png and plots/ as the scenario's outputs.* say, scenario.yaml (the effective scenario of
the re-render) and summary.json (what was filmed). With the run's own settings every output is the run's, byte for
byte. The directory is written under a temporary name and renamed when complete.

options:
  --out DIR          output directory
  --set K=V          change a render.* or outputs.* key (camera, keyframes, width, height, fps, panels, caption,
                     snapshots, video, plots...); keys that change the run itself are refused (exit 2)
  --from T0          first frame at run time T0 (s; default 0)
  --to T1            last frame at run time T1 at most (s; default the run's last frame)
  --speed S          S run seconds per second of film (0.25: 4x slow motion, 4 times the frames of the same span);
                     frames between logged states are interpolated (finer with outputs.log_ticks: true);
                     a film has at most 1,000,000 frames
  --force            replace DIR if it is an output directory of ccsim
  --quiet            no messages on stderr but errors

exit codes: 0 written, 1 runtime failure (render or I/O error), 2 bad command line or a key that cannot be
            changed, 3 unreadable log (missing, truncated, foreign, newer version) or bad --set value,
            4 output path refused, 130 / 143 / 129 interrupted (nothing is left on disk)
)";

constexpr const char* kMontageHelp = R"(usage: ccsim montage RUN_A RUN_B [RUN...] [--layout CxR] [--labels A,B,...] [--out DIR]
                     [--set render.KEY=V | outputs.KEY=V]... [--force] [--quiet]

Films 2 to 6 finished runs side by side from their log.h5 files, on one clock (the first run's render.fps; a run
that ends earlier holds its last frame, marked "ended"), each tile with its run's name, and draws their force and
error figures on shared axes. Writes into DIR (default out/montage): video.mp4, snapshots/ (every
outputs.snapshot_every_frames frames), plots/force.png and plots/errors.png with one curve a run, scenario.yaml (the
film's settings: the first run's render.* and outputs.* with --set) and summary.json.

options:
  --layout CxR       tiles: columns x rows (default 2x1 for two runs, 3x1 for three, 2x2 for four, 3x2 beyond), or
                     overlay: one picture, the first run as it is and the others' bodies and paths ghosted over it
  --labels A,B,...   the runs' names on their tiles and in the legends (default: each run directory's name)
  --label NAME       one run's name (repeatable, in the runs' order; a name may hold commas)
  --out DIR          output directory
  --set K=V          a render.* or outputs.* key of the film (render.width/height are the whole film's size)
  --force            replace DIR if it is an output directory of ccsim
  --quiet            no messages on stderr but errors

exit codes: as `ccsim render`.
)";

int usage(const std::string& message, const char* help = kRenderHelp) {
  std::fprintf(stderr, "ccsim: %s\n\n%s", message.c_str(), help);
  return kUsage;
}

// The exit code for a failure of a re-render or a montage (docs: ccsim render --help): a key that cannot be changed
// is a bad command line, an unreadable log an invalid input; the rest as every command's (failure.hpp).
int renderFailure(const std::exception_ptr& error, bool quiet) {
  try {
    std::rethrow_exception(error);
  } catch (const ccsim::replay::ReplayError& e) {
    std::fprintf(stderr, "ccsim: render: %s\n", e.what());
    return kUsage;
  } catch (const ccsim::log::LogError& e) {
    std::fprintf(stderr, "ccsim: render: %s\n", e.what());
    return kInvalid;
  } catch (...) {
    return failure(std::current_exception(), quiet);
  }
}

bool number(const char* text, double& out) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text, &end);
  return errno == 0 && *end == '\0' && std::isfinite(out);
}

// The options `render` and `montage` share: --help, --set, --out, --force, --quiet. Returns -1 when argv[i] is none of
// them (i unchanged), else the exit code to stop with (0 after --help, 2 for a missing value) or -2 to go on.
struct SharedOptions {
  std::vector<ccsim::scenario::Override>& overrides;
  std::filesystem::path& out_dir;
  bool& force;
  bool& quiet;
};
int sharedOption(int argc, char** argv, int& i, const SharedOptions& o, const char* help) {
  const std::string arg = argv[i];
  if (arg == "--help" || arg == "-h") {
    std::fputs(help, stdout);
    return kOk;
  }
  if (arg == "--set" || arg == "--out") {
    const char* v = i + 1 < argc ? argv[++i] : nullptr;
    if (arg == "--set") {
      if (v == nullptr) return usage("--set needs key.path=value", help);
      o.overrides.push_back({v});
    } else {
      if (v == nullptr || *v == '\0') return usage("--out needs a directory", help);
      o.out_dir = v;
    }
    return -2;
  }
  if (arg == "--force" || arg == "--quiet") {
    (arg == "--force" ? o.force : o.quiet) = true;
    return -2;
  }
  return -1;
}

// argv[2..] of `render` or `montage`: "--" ends the options, the shared ones are taken here, and `own(arg, option,
// value)` takes the rest (option: arg may be an option, not after "--"; value(): the next argument, nullptr at the end).
// `own` and this return -1 to go on, else the exit code to stop with.
template <class Own>
int parseCommandLine(int argc, char** argv, const SharedOptions& shared, const char* help, Own own) {
  bool positional_only = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!positional_only && arg == "--") {
      positional_only = true;
      continue;
    }
    if (!positional_only) {
      const int rc = sharedOption(argc, argv, i, shared, help);
      if (rc == -2) continue;
      if (rc >= 0) return rc;
    }
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const int rc = own(arg, !positional_only, value);
    if (rc >= 0) return rc;
  }
  return -1;
}

// --label NAME (one label, commas and all) or --labels NAME,NAME,... of `montage`.
int montageLabels(ccsim::replay::MontageOptions& opt, const std::string& arg, const char* v) {
  if (v == nullptr) return usage(arg + " needs " + (arg == "--label" ? "NAME" : "NAME,NAME,..."), kMontageHelp);
  std::vector<std::string> names;
  if (arg == "--label") {
    names.emplace_back(v);
  } else {
    std::string one;
    for (const char c : std::string(v) + ",") {
      if (c != ',') {
        one += c;
        continue;
      }
      names.push_back(one);
      one.clear();
    }
  }
  for (const auto& n : names) {
    if (n.empty()) return usage(arg + ": an empty label (a tile's and a legend's name)", kMontageHelp);
    if (!ccsim::scenario::validUtf8(n)) return usage(arg + ": a label is not valid UTF-8 text", kMontageHelp);
    opt.labels.push_back(n);
  }
  return -1;
}

}  // namespace

int cmdRender(int argc, char** argv) {
  ccsim::replay::ReplayOptions opt;
  std::string run_dir;
  const int rc = parseCommandLine(
      argc, argv, {opt.overrides, opt.out_dir, opt.force, opt.quiet}, kRenderHelp,
      [&](const std::string& arg, bool option, auto&& value) -> int {
        if (option && (arg == "--from" || arg == "--to" || arg == "--speed")) {
          double x = 0;
          if (!number(value(), x)) return usage(arg + " needs a number");
          (arg == "--from" ? opt.from_s : arg == "--to" ? opt.to_s : opt.speed) = x;
        } else if (option && !arg.empty() && arg[0] == '-') {
          return usage("unknown option '" + arg + "'");
        } else if (run_dir.empty()) {
          run_dir = arg;
        } else {
          return usage("unexpected argument '" + arg + "'");
        }
        return -1;
      });
  if (rc >= 0) return rc;
  if (run_dir.empty()) return usage("missing RUN_DIR");
  opt.run_dir = run_dir;
  try {
    ccsim::outputs::installInterruptHandlers();
    const auto r = ccsim::replay::replayRun(opt);
    if (!opt.quiet)
      std::fprintf(stderr, "ccsim: wrote %s (%ld frames%s, %.1f s)\n", r.out_dir.c_str(), r.frames,
                   r.exact ? "" : ", some interpolated", r.wall_s);
  } catch (...) {
    return renderFailure(std::current_exception(), opt.quiet);
  }
  return kOk;
}

int cmdMontage(int argc, char** argv) {
  ccsim::replay::MontageOptions opt;
  const int rc = parseCommandLine(
      argc, argv, {opt.overrides, opt.out_dir, opt.force, opt.quiet}, kMontageHelp,
      [&](const std::string& arg, bool option, auto&& value) -> int {
        if (option && arg == "--layout") {
          const char* v = value();
          if (v == nullptr) return usage("--layout needs COLUMNSxROWS", kMontageHelp);
          opt.layout = v;
        } else if (option && (arg == "--labels" || arg == "--label")) {
          return montageLabels(opt, arg, value());
        } else if (option && !arg.empty() && arg[0] == '-') {
          return usage("unknown option '" + arg + "'", kMontageHelp);
        } else {
          opt.runs.emplace_back(arg);
        }
        return -1;
      });
  if (rc >= 0) return rc;
  if (opt.runs.size() < 2) return usage("a montage needs two runs at least", kMontageHelp);
  try {
    ccsim::outputs::installInterruptHandlers();
    const auto r = ccsim::replay::montageRuns(opt);
    if (!opt.quiet)
      std::fprintf(stderr, "ccsim: wrote %s (%zu runs, %ld frames, %.1f s)\n", r.out_dir.c_str(), opt.runs.size(),
                   r.frames, r.wall_s);
  } catch (...) {
    return renderFailure(std::current_exception(), opt.quiet);
  }
  return kOk;
}
