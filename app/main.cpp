// ccsim: command-line entry point. Thin: parses arguments, dispatches to subcommands; failure.cpp maps failures to
// the documented exit codes (README.md, docs/cli.md).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/schema.hpp"
#include "ccsim/campaign/sweep.hpp"
#include "ccsim/inspect/inspect.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/sim/runner.hpp"
#include "ccsim/version.hpp"
#include "commands.hpp"
#include "failure.hpp"
#include "render_command.hpp"
#include "sweep_commands.hpp"

namespace {

constexpr const char* kMainHelp = R"(ccsim — simulate a space manipulator capturing a target, and film it, headlessly.

usage: ccsim <command> [options]

commands:
  run SCENARIO       simulate a scenario and write its outputs
  validate SCENARIO  check a scenario file (and its extends and overrides) without running it
  inspect SCENARIO --state STATE.json
                     print the controller model's M_q, c_q, J_e and reduced dynamics at a state (JSON)
  schema             print the reference of every scenario key (Markdown)
  render RUN_DIR     film a finished run again from its log.h5 (other camera, window, slow motion)
  montage RUN_A RUN_B...
                     film several runs side by side on one clock, with their figures on shared axes
  compare REF NEW    compare two run directories within tolerances (telemetry, summary, images, video)
  imgdiff EXPECTED.png ACTUAL.png
                     compare two images with the golden-image metric
  sweep CAMPAIGN     run a Monte-Carlo campaign of dispersed runs (docs/campaigns.md)
  sweep-merge OUT DIR...
                     merge the shard directories of a campaign

options:
  --help, -h         show help (also: ccsim <command> --help)
  --version          print the version

exit codes: 0 success, 1 runtime failure (diverged, render or I/O error), 2 bad command line,
            3 invalid scenario, 4 output path refused (exists, not a ccsim output, bad name) or not writable,
            130 / 143 / 129 interrupted by SIGINT / SIGTERM / SIGHUP (nothing is left on disk)
)";

constexpr const char* kRunHelp = R"(usage: ccsim run SCENARIO [--out DIR] [--set key.path=value]... [--no-render] [--force] [--quiet]

Simulates SCENARIO and writes, into DIR (default: out/<scenario name>):
  scenario.yaml   the effective scenario (extends, overrides and defaults applied)
  telemetry.csv   one row per logged control tick, units in the column names
  summary.json    run metrics (docs/outputs.md)
  snapshots/      PNG frames, every outputs.snapshot_every_frames frames
  video.mp4       H.264 video of the run (outputs.video)
The directory is written under a temporary name and renamed when complete.

options:
  --out DIR          output directory
  --set K=V          override a scenario key (V is YAML: 2, true, [0, 1.5]); repeatable
  --no-render        simulate only: no frames, snapshots or video
  --force            replace DIR if it is an output directory of an earlier run (scenario.yaml and
                     summary.json); anything else at DIR is refused (exit 4)
  --quiet            no progress on stderr
)";

constexpr const char* kValidateHelp = R"(usage: ccsim validate SCENARIO [--set key.path=value]...

Composes SCENARIO (extends, overrides), checks every key and prints every problem as
file:line:col: key.path: what is wrong. Exit code 0 if valid, 3 if not. Creates nothing.
A campaign file (base, runs, dispersions...) is checked as `ccsim sweep CAMPAIGN --check` does: the file and every
run's scenario.
)";

constexpr const char* kInspectHelp = R"(usage: ccsim inspect SCENARIO --state STATE.json [--set key.path=value]...

Prints, as JSON, the controller model of SCENARIO's system evaluated at the state in STATE.json:
M_q and c_q (eqs. 3-4), J_e (eq. 11), the EE pose, and the reduced Euler-angle form M_bar_star,
c_bar_star, Jc_bar_star_T, Je_bar_star_T (eqs. 34-37), with every ordering in the output.
STATE.json (planar): {"base": {"position": [x, y], "angle": th, "velocity": [vx, vy],
"angular_velocity": w}, "wheels": {"angle": [...], "rate": [...]}, "joints": {"angle": [...], "rate": [...]}}
in SI units (m, rad, m/s, rad/s). See docs/inspect.md. Exit code 3 for a bad scenario or state file.
)";

constexpr const char* kSchemaHelp = R"(usage: ccsim schema

Prints the reference of every scenario key, type, default and allowed range (Markdown);
docs/scenarios.md embeds it.
)";

struct Args {
  std::string scenario;
  std::string out;
  std::string state;
  std::vector<ccsim::scenario::Override> overrides;
  bool no_render = false, force = false, quiet = false, help = false;
};

int usage(const std::string& message, const char* help) {
  std::fprintf(stderr, "ccsim: %s\n\n%s", message.c_str(), help);
  return kUsage;
}

// Parses the options after the subcommand. Returns a non-negative exit code to stop with, or -1.
int parse(int argc, char** argv, int first, bool allow_run_options, const char* help, Args& a,
          bool allow_state = false) {
  bool positional_only = false;  // after `--`, every argument is the scenario, even one starting with '-'
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!positional_only && arg == "--") {
      positional_only = true;
      continue;
    }
    if (positional_only) {
      if (!a.scenario.empty()) return usage("unexpected argument '" + arg + "'", help);
      a.scenario = arg;
      continue;
    }
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)name;
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg == "--set" || arg.rfind("--set=", 0) == 0) {
      const char* v = arg == "--set" ? value("--set") : argv[i] + 6;
      if (v == nullptr) return usage("--set needs key.path=value", help);
      a.overrides.push_back({v});
    } else if (allow_run_options && (arg == "--out" || arg.rfind("--out=", 0) == 0)) {
      const char* v = arg == "--out" ? value("--out") : argv[i] + 6;
      if (v == nullptr || *v == '\0') return usage("--out needs a directory", help);
      a.out = v;
    } else if (allow_state && (arg == "--state" || arg.rfind("--state=", 0) == 0)) {
      const char* v = arg == "--state" ? value("--state") : argv[i] + 8;
      if (v == nullptr || *v == '\0') return usage("--state needs a file", help);
      a.state = v;
    } else if (allow_run_options && arg == "--no-render") {
      a.no_render = true;
    } else if (allow_run_options && arg == "--force") {
      a.force = true;
    } else if (allow_run_options && arg == "--quiet") {
      a.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage("unknown option '" + arg + "'", help);
    } else if (a.scenario.empty()) {
      a.scenario = arg;
    } else {
      return usage("unexpected argument '" + arg + "'", help);
    }
  }
  if (a.help) {
    std::fputs(help, stdout);
    return kOk;
  }
  if (a.scenario.empty()) return usage("missing SCENARIO", help);
  return -1;
}

int cmdValidate(int argc, char** argv) {
  Args a;
  if (int rc = parse(argc, argv, 2, false, kValidateHelp, a); rc >= 0) return rc;
  if (ccsim::campaign::looksLikeCampaign(a.scenario)) {  // a campaign file: checked as `sweep --check` does
    if (!a.overrides.empty()) return usage("--set applies to a scenario, not to a campaign file", kValidateHelp);
    ccsim::campaign::SweepOptions o;
    o.campaign = a.scenario;
    o.check_only = true;
    o.quiet = true;
    try {
      const auto r = ccsim::campaign::sweep(o);
      std::printf("%s: valid campaign (%zu run%s checked)\n", a.scenario.c_str(), r.runs, r.runs == 1 ? "" : "s");
    } catch (...) {
      return failure(std::current_exception(), true);
    }
    return kOk;
  }
  try {
    ccsim::scenario::loadScenario(a.scenario, a.overrides);
  } catch (const ccsim::scenario::ScenarioError& e) {
    return printScenarioErrors(e);
  }
  std::printf("%s: valid\n", a.scenario.c_str());
  return kOk;
}

int cmdInspect(int argc, char** argv) {
  Args a;
  if (int rc = parse(argc, argv, 2, false, kInspectHelp, a, true); rc >= 0) return rc;
  if (a.state.empty()) return usage("missing --state STATE.json", kInspectHelp);
  try {
    const auto loaded = ccsim::scenario::loadScenario(a.scenario, a.overrides);
    std::fputs(ccsim::inspect::inspectState(loaded.scenario, a.state).c_str(), stdout);
  } catch (...) {
    return failure(std::current_exception(), a.quiet);
  }
  return kOk;
}

int cmdRun(int argc, char** argv) {
  Args a;
  if (int rc = parse(argc, argv, 2, true, kRunHelp, a); rc >= 0) return rc;
  ccsim::scenario::LoadedScenario loaded;
  try {
    loaded = ccsim::scenario::loadScenario(a.scenario, a.overrides, {.rendering = !a.no_render});
  } catch (const ccsim::scenario::ScenarioError& e) {
    return printScenarioErrors(e);
  }
  ccsim::sim::RunOptions opt;
  opt.out_dir = a.out.empty() ? std::filesystem::path("out") / loaded.scenario.name : std::filesystem::path(a.out);
  opt.force = a.force;
  opt.render = !a.no_render;
  opt.quiet = a.quiet;
  try {
    ccsim::outputs::installInterruptHandlers();
    const auto result = ccsim::sim::runScenario(loaded, opt);
    if (!a.quiet)
      std::fprintf(stderr, "ccsim: wrote %s (%ld steps, %ld frames, %.1f s)\n", result.out_dir.c_str(), result.steps,
                   result.frames, result.wall_s);
  } catch (...) {  // a ScenarioError here is what only the run can check (e.g. no frame to render)
    return failure(std::current_exception(), a.quiet);
  }
  return kOk;
}


// Whatever was written to standard output must have reached it: a full disk or a closed pipe is a failure.
int finishStdout(int rc) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "ccsim: cannot write to standard output: %s\n", std::strerror(errno));
    return rc == kOk ? kRuntime : rc;
  }
  return rc;
}

int dispatch(int argc, char** argv);

}  // namespace

// Every exception reaches a handler: no input, however bad, ends in an abort.
int main(int argc, char** argv) {
  try {
    return finishStdout(dispatch(argc, argv));
  } catch (...) {
    return failure(std::current_exception(), true);
  }
}

namespace {

int dispatch(int argc, char** argv) {
  if (argc < 2) return usage("missing command", kMainHelp);
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kMainHelp, stdout);
    return kOk;
  }
  if (cmd == "--version") {
    std::printf("ccsim %s\n", ccsim::kVersion);
    return kOk;
  }
  if (cmd == "run") return cmdRun(argc, argv);
  if (cmd == "validate") return cmdValidate(argc, argv);
  if (cmd == "inspect") return cmdInspect(argc, argv);
  if (cmd == "render") return cmdRender(argc, argv);
  if (cmd == "montage") return cmdMontage(argc, argv);
  if (cmd == "compare") return cmdCompare(argc, argv);
  if (cmd == "imgdiff") return cmdImgdiff(argc, argv);
  if (cmd == "sweep") return cmdSweep(argc, argv);
  if (cmd == "sweep-merge") return cmdSweepMerge(argc, argv);
  if (cmd == "schema") {
    if (argc > 2 && (std::strcmp(argv[2], "--help") == 0 || std::strcmp(argv[2], "-h") == 0)) {
      std::fputs(kSchemaHelp, stdout);
      return kOk;
    }
    if (argc > 2) return usage(std::string("unexpected argument '") + argv[2] + "'", kSchemaHelp);
    std::fputs(ccsim::scenario::schemaMarkdown().c_str(), stdout);
    return kOk;
  }
  return usage("unknown command '" + cmd + "'", kMainHelp);
}

}  // namespace
