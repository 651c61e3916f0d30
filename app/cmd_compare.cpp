// ccsim compare and ccsim imgdiff: argument parsing, the one-line verdicts on stderr, reports, exit codes.
// The comparisons themselves are engine/compare's.
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ccsim/compare/media.hpp"
#include "ccsim/compare/report.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/compare/run_compare.hpp"
#include "ccsim/compare/tolerances.hpp"
#include "ccsim/scenario/files.hpp"
#include "commands.hpp"

namespace {

namespace cmp = ccsim::compare;
namespace fs = std::filesystem;

enum CompareExit : int { kOk = 0, kOutside = 1, kUsage = 2, kUnreadable = 3, kNotWritable = 4 };

constexpr const char* kCompareHelp = R"(usage: ccsim compare REF NEW [--tolerances FILE] [--report FILE.json|FILE.xml]... [--diff-dir DIR] [--verbose]

Compares the run directory NEW against REF (both written by ccsim run):
  telemetry.csv   column by column, |ref - new| <= max(abs, rel * max(|ref|, |new|)); NaN equals NaN
  summary.json    key by key (timing.wall_s and timing.real_time_factor excluded)
  *.png           fig8.png, plots/, snapshots/: byte-identical, or at most max_fraction of the pixels
                  over threshold in a channel (default 12 and 0.01 %, the golden images' metric)
  video.mp4       decoded frame by frame with the same metric; the frame counts must match
A file present in one run only fails; scenario.yaml is only noted when it differs. One line per file on
stderr: PASS, FAIL, ERROR (unreadable), SKIP (ignored) or NOTE. Defaults and the tolerance file's format:
docs/compare.md.

options:
  --tolerances FILE  YAML: telemetry/summary {default, columns|keys, units, ignore}, images {threshold,
                     max_fraction, min_psnr_db, files}, ignore (files)
  --report FILE      write a report: JSON if FILE ends in .json, JUnit XML if .xml; repeatable
  --diff-dir DIR     for each failing image (and a failing video's first and worst frames), write
                     <name>.actual.png, <name>.expected.png and <name>.diff.png (|difference| x 4) into DIR
  --verbose, -v      print every problem of a failing file under its line

exit codes: 0 within tolerances, 1 outside, 2 bad command line, 3 a run directory missing or not a ccsim run,
            a file unreadable or a bad tolerance file, 4 a report or diff image cannot be written
)";

constexpr const char* kImgdiffHelp = R"(usage: ccsim imgdiff EXPECTED.png ACTUAL.png [--threshold N] [--max-fraction F] [--min-psnr DB]
                     [--tolerances FILE] [--diff-dir DIR] [--report FILE.json|FILE.xml]...

Compares ACTUAL against EXPECTED with the metric of ccsim compare and the golden images: byte-identical, or
the same size with at most F of the pixels differing by more than N in a channel (default 12 and 1e-4), and
a PSNR over RGB of at least DB when given. Prints one line on stderr.

options:
  --threshold N      0..255 (default 12)
  --max-fraction F   0..1 (default 1e-4)
  --min-psnr DB      required PSNR in dB when the images are not identical (default: not checked)
  --tolerances FILE  take the defaults of the above from FILE's images section (the options win)
  --diff-dir DIR     on failure, write <name>.actual.png, <name>.expected.png and <name>.diff.png into DIR
  --report FILE      JSON (.json) or JUnit XML (.xml); repeatable

exit codes: 0 within tolerance, 1 outside, 2 bad command line, 3 an image or the tolerance file unreadable,
            4 a report or diff image cannot be written
)";

struct Options {
  std::vector<std::string> positional;
  std::string tolerances, diff_dir;
  std::vector<std::string> reports;
  std::optional<std::string> threshold, max_fraction, min_psnr;
  bool verbose = false, help = false;
};

int usage(const std::string& message, const char* help) {
  std::fprintf(stderr, "ccsim: %s\n\n%s", message.c_str(), help);
  return kUsage;
}

// Returns an exit code to stop with, or -1 to go on.
int parse(int argc, char** argv, const char* help, bool imgdiff, Options& o) {
  bool positional_only = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (positional_only || arg.empty() || arg[0] != '-' || arg == "-") {
      o.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      positional_only = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      o.help = true;
      continue;
    }
    if (!imgdiff && (arg == "--verbose" || arg == "-v")) {
      o.verbose = true;
      continue;
    }
    // Options with a value: --name VALUE or --name=VALUE.
    const std::size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    std::string* target = nullptr;
    std::optional<std::string>* optional_target = nullptr;
    bool repeatable = false;
    if (name == "--tolerances") target = &o.tolerances;
    else if (name == "--diff-dir") target = &o.diff_dir;
    else if (name == "--report") repeatable = true;
    else if (imgdiff && name == "--threshold") optional_target = &o.threshold;
    else if (imgdiff && name == "--max-fraction") optional_target = &o.max_fraction;
    else if (imgdiff && name == "--min-psnr") optional_target = &o.min_psnr;
    else return usage("unknown option '" + arg + "'", help);
    std::string value;
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      return usage(name + " needs a value", help);
    }
    if (value.empty()) return usage(name + " needs a non-empty value", help);
    if (repeatable) {
      if (!cmp::reportFormatFor(value))
        return usage("--report " + value + ": the name must end in .json (JSON) or .xml (JUnit XML)", help);
      o.reports.push_back(value);
    } else if (target != nullptr) {
      if (!target->empty()) return usage(name + " given twice", help);
      *target = value;
    } else {
      if (optional_target->has_value()) return usage(name + " given twice", help);
      *optional_target = value;
    }
  }
  if (o.help) {
    std::fputs(help, stdout);
    return kOk;
  }
  const char* what = imgdiff ? "EXPECTED.png and ACTUAL.png" : "REF and NEW run directories";
  if (o.positional.size() < 2) return usage("missing " + std::string(what), help);
  if (o.positional.size() > 2) return usage("unexpected argument '" + o.positional[2] + "'", help);
  return -1;
}

// The tolerances: the file's, or the defaults. Prints the problems and returns false when the file is bad.
bool loadTolerances(const std::string& path, cmp::Tolerances& t) {
  if (path.empty()) {
    t = cmp::defaultTolerances();
    return true;
  }
  try {
    t = cmp::loadTolerances(path);
    return true;
  } catch (const cmp::ToleranceError& e) {
    for (const auto& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    std::fprintf(stderr, "ccsim: bad tolerance file %s (%zu problem%s)\n", path.c_str(), e.messages().size(),
                 e.messages().size() == 1 ? "" : "s");
    return false;
  }
}

int finish(const cmp::RunComparison& c, const cmp::Tolerances& t, const Options& o, const char* command,
           std::chrono::steady_clock::time_point start) {
  cmp::ReportInfo info;
  info.command = command;
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    for (const auto& r : o.reports) cmp::writeReport(r, c, t, info);
  } catch (const cmp::WriteError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kNotWritable;
  }
  return cmp::exitCode(c.verdict());
}

void printResult(const cmp::FileResult& r, bool verbose) {
  std::fprintf(stderr, "%s\n", r.line().c_str());
  if (verbose && (r.verdict == cmp::Verdict::Fail || r.verdict == cmp::Verdict::Error)) {
    for (const auto& d : r.details) std::fprintf(stderr, "    %s\n", d.c_str());
  }
}

bool parseNumber(const std::string& text, double lo, double hi, double& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && out >= lo && out <= hi;
}

// No report or diff image is written into (or over) one of the inputs: exit 4 naming it, -1 when none is.
int refuseInputs(const Options& o) {
  const std::vector<fs::path> inputs = {o.positional[0], o.positional[1]};
  try {
    for (const auto& r : o.reports) ccsim::outputs::refuseInputAsOutput(r, inputs, "--report");
    if (!o.diff_dir.empty()) ccsim::outputs::refuseInputAsOutput(o.diff_dir, inputs, "--diff-dir");
  } catch (const ccsim::outputs::OutputDirError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kNotWritable;
  }
  return -1;
}

}  // namespace

int cmdCompare(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Options o;
  if (int rc = parse(argc, argv, kCompareHelp, false, o); rc >= 0) return rc;
  if (int rc = refuseInputs(o); rc >= 0) return rc;
  cmp::Tolerances t;
  if (!loadTolerances(o.tolerances, t)) return kUnreadable;
  cmp::DiffOutput diffs{o.diff_dir};
  try {
    const cmp::RunComparison c = cmp::compareRuns(o.positional[0], o.positional[1], t, diffs,
                                                  [&](const cmp::FileResult& r) { printResult(r, o.verbose); });
    long counts[5] = {};
    for (const auto& f : c.files) ++counts[static_cast<int>(f.verdict)];
    std::fprintf(stderr, "ccsim compare: %s: %zu files, %ld pass, %ld fail, %ld unreadable, %ld skipped\n",
                 cmp::verdictName(c.verdict()), c.files.size(), counts[0] + counts[4], counts[1], counts[2],
                 counts[3]);
    return finish(c, t, o, "compare", start);
  } catch (const cmp::RunError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kUnreadable;
  } catch (const cmp::WriteError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kNotWritable;
  }
}

int cmdImgdiff(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Options o;
  if (int rc = parse(argc, argv, kImgdiffHelp, true, o); rc >= 0) return rc;
  if (int rc = refuseInputs(o); rc >= 0) return rc;
  double value = 0;
  cmp::Tolerances t;
  cmp::ImageTolerance image;
  if (o.threshold && (!parseNumber(*o.threshold, 0, 255, value) || value != static_cast<int>(value)))
    return usage("--threshold " + *o.threshold + ": expected an integer in 0..255", kImgdiffHelp);
  const int threshold = static_cast<int>(value);
  double max_fraction = 0, min_psnr = 0;
  if (o.max_fraction && !parseNumber(*o.max_fraction, 0, 1, max_fraction))
    return usage("--max-fraction " + *o.max_fraction + ": expected a number in [0, 1]", kImgdiffHelp);
  if (o.min_psnr && !parseNumber(*o.min_psnr, 0, 1000, min_psnr))
    return usage("--min-psnr " + *o.min_psnr + ": expected a number in [0, 1000] (dB)", kImgdiffHelp);
  if (!loadTolerances(o.tolerances, t)) return kUnreadable;
  const std::string& expected = o.positional[0];
  const std::string& actual = o.positional[1];
  const std::string name = fs::path(actual).filename().string();
  image = t.images.resolve(name);
  if (o.threshold) image.threshold = threshold;
  if (o.max_fraction) image.max_fraction = max_fraction;
  if (o.min_psnr) image.min_psnr_db = min_psnr;
  t.images.defaults = image;  // what the report lists
  t.images.files.clear();
  for (const auto& [which, path] : {std::pair{"EXPECTED", expected}, std::pair{"ACTUAL", actual}}) {
    std::error_code ec;
    const auto st = fs::status(path, ec);
    if (!fs::is_regular_file(st)) {
      std::fprintf(stderr, "ccsim: %s %s: not an image file: %s\n", which, path.c_str(),
                   ccsim::scenario::describeFile(path, st).c_str());
      return kUnreadable;
    }
  }
  cmp::RunComparison c;
  c.ref = expected;
  c.actual = actual;
  try {
    c.files.push_back(cmp::compareImageFiles(expected, actual, name, image, cmp::DiffOutput{o.diff_dir}));
  } catch (const cmp::WriteError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kNotWritable;
  }
  c.files.back().seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printResult(c.files.back(), true);
  return finish(c, t, o, "imgdiff", start);
}
