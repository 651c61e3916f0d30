#include "ccsim/compare/run_compare.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "ccsim/compare/summary.hpp"
#include "ccsim/compare/telemetry.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/scenario/files.hpp"

namespace ccsim::compare {
namespace fs = std::filesystem;

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Fail: return "FAIL";
    case Verdict::Error: return "ERROR";
    case Verdict::Skipped: return "SKIP";
    case Verdict::Note: return "NOTE";
  }
  return "?";
}

std::string FileResult::line() const {
  return std::string(verdictName(verdict)) + " " + file + (message.empty() ? "" : " (" + message + ")");
}

std::string fmtNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Verdict RunComparison::verdict() const {
  bool fail = false;
  for (const auto& f : files) {
    if (f.verdict == Verdict::Error) return Verdict::Error;
    fail = fail || f.verdict == Verdict::Fail;
  }
  return fail ? Verdict::Fail : Verdict::Pass;
}

int exitCode(Verdict overall) {
  switch (overall) {
    case Verdict::Fail: return 1;
    case Verdict::Error: return 3;
    default: return 0;
  }
}

namespace {

constexpr const char* kRequired[] = {"scenario.yaml", "summary.json", "telemetry.csv"};

// The run's regular files, relative, '/'-separated; `skip` (the diff directory) left out.
std::set<std::string> listFiles(const fs::path& root, const fs::path& skip) {
  std::set<std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
  if (ec) throw RunError(root.string() + ": cannot be listed: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw RunError(root.string() + ": cannot be listed: " + ec.message());
    const fs::path p = it->path();
    if (!skip.empty() && fs::weakly_canonical(p, ec) == skip) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec)) out.insert(p.lexically_relative(root).generic_string());
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Compared in this order: the numbers first, then the pictures (cheapest first), then the video.
int rank(const std::string& f) {
  if (f == "telemetry.csv") return 0;
  if (f == "summary.json") return 1;
  if (f == "scenario.yaml") return 2;
  if (endsWith(f, ".png")) return 3;
  if (endsWith(f, ".mp4")) return 4;
  return -1;
}

FileResult scenarioNote(const fs::path& ref, const fs::path& actual) {
  FileResult r;
  r.file = "scenario.yaml";
  r.kind = "scenario";
  std::string a, b;
  try {
    a = outputs::readTextFile(ref);
    b = outputs::readTextFile(actual);
  } catch (const std::exception& e) {
    r.verdict = Verdict::Error;
    r.message = e.what();
    return r;
  }
  if (a == b) {
    r.message = "identical";
    return r;
  }
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  int line = 0;
  for (;;) {
    ++line;
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga) la = "(end of file)";
    if (!gb) lb = "(end of file)";
    if (la != lb || (!ga && !gb)) break;
  }
  r.verdict = Verdict::Note;
  r.message = "differs from line " + std::to_string(line) + ": REF '" + la + "', NEW '" + lb +
              "'; the runs' inputs, not compared";
  r.data.set("first_difference_line", line).set("ref", la).set("new", lb);
  return r;
}

}  // namespace

void checkRunDirectory(const fs::path& dir, const std::string& which) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (!fs::is_directory(st))
    throw RunError(which + " " + dir.string() + ": not a run directory: " + scenario::describeFile(dir, st));
  for (const char* name : kRequired) {
    const fs::path p = dir / name;
    const auto fst = fs::status(p, ec);
    if (!fs::is_regular_file(fst))
      throw RunError(which + " " + dir.string() + ": not a ccsim run directory: " + name + " is " +
                     scenario::describeFile(p, fst));
    std::ifstream probe(p, std::ios::binary);
    if (!probe) throw RunError(which + " " + p.string() + ": cannot be read");
  }
}

RunComparison compareRuns(const fs::path& ref, const fs::path& actual, const Tolerances& tol, const DiffOutput& diffs,
                          const std::function<void(const FileResult&)>& on_file) {
  checkRunDirectory(ref, "REF");
  checkRunDirectory(actual, "NEW");
  RunComparison out;
  out.ref = ref;
  out.actual = actual;
  std::error_code ec;
  const fs::path skip = diffs.dir.empty() ? fs::path() : fs::weakly_canonical(diffs.dir, ec);
  const auto in_ref = listFiles(ref, skip), in_new = listFiles(actual, skip);
  std::vector<std::string> all;
  for (const auto& f : in_ref) all.push_back(f);
  for (const auto& f : in_new) {
    if (in_ref.count(f) == 0) all.push_back(f);
  }
  std::stable_sort(all.begin(), all.end(), [](const std::string& a, const std::string& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
  });

  for (const std::string& f : all) {
    const int kind = rank(f);
    if (kind < 0) {
      out.not_compared.push_back(f);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    FileResult r;
    r.file = f;
    r.kind = kind == 0 ? "telemetry" : kind == 1 ? "summary" : kind == 2 ? "scenario" : kind == 3 ? "image" : "video";
    const bool a = in_ref.count(f) != 0, b = in_new.count(f) != 0;
    const std::string pa = (ref / f).string(), pb = (actual / f).string();
    if (kind != 2 && tol.fileIgnored(f)) {
      r.verdict = Verdict::Skipped;
      r.message = "ignored by the tolerance file";
    } else if (!a || !b) {
      r.verdict = kind == 2 ? Verdict::Note : Verdict::Fail;
      r.message = a ? "missing in NEW" : "not in REF";
      r.details.push_back(f + (a ? " is in REF but not in NEW" : " is in NEW but not in REF"));
    } else if (kind == 0) {
      try {
        r = compareTelemetry(readTelemetry(pa), readTelemetry(pb), tol.telemetry, f);
      } catch (const UnreadableError& e) {
        r.verdict = Verdict::Error;
        r.message = e.what();
      }
    } else if (kind == 1) {
      try {
        r = compareSummary(readSummary(pa), readSummary(pb), tol.summary, f);
      } catch (const UnreadableError& e) {
        r.verdict = Verdict::Error;
        r.message = e.what();
      }
    } else if (kind == 2) {
      r = scenarioNote(pa, pb);
    } else if (kind == 3) {
      r = compareImageFiles(pa, pb, f, tol.images.resolve(f), diffs);
    } else {
      r = compareVideoFiles(pa, pb, f, tol.images.resolve(f), diffs);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (on_file) on_file(r);
    out.files.push_back(std::move(r));
  }
  return out;
}

}  // namespace ccsim::compare
