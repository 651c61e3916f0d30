#pragma once
// The readers the fuzzer drives (tests/fuzz/*_fuzz.cpp) and the replay test replays, each from the bytes of one file:
// - JSON (summary.json, run.json, campaign.json, compare's reports: engine/json);
// - PNG (imgdiff's and compare's images: render::readPng, libpng's low-level reader);
// - telemetry.csv (compare's reader, then the comparison of the table with itself);
// - a tolerance file (`compare --tolerances`: YAML through the scenario layer's tree), its globs then matched;
// - log.h5 (`render` and `montage`: the HDF5 reader, the run's scenario inside it, the sizes checked against it, the
//   frames put on a clock and sampled).
// Every input must end in success or the reader's own refusal (the exception types each names); anything else is a
// finding.
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "ccsim/compare/telemetry.hpp"
#include "ccsim/compare/tolerances.hpp"
#include "ccsim/json/json.hpp"
#include "ccsim/log/run_log.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/replay/replay.hpp"
#include "ccsim/scenario/load.hpp"

namespace ccsim::fuzz {

struct ReadResult {
  bool ok = true;      // success or the reader's own refusal
  std::string what;    // the exception's message otherwise
};

// f() returns, or throws one of Refusals (ok), or anything else (a finding).
template <class... Refusals, class F>
ReadResult classifyRead(F&& f) {
  try {
    try {
      f();
      return {};
    } catch (const std::exception& e) {
      if ((dynamic_cast<const Refusals*>(&e) || ...)) return {};
      throw;
    }
  } catch (const std::exception& e) {
    return {false, std::string("std::exception: ") + e.what()};
  } catch (...) {
    return {false, "unknown exception"};
  }
}

inline ReadResult runJson(std::string_view bytes) {
  return classifyRead<json::ParseError>([&] { (void)json::parse(std::string(bytes)); });
}

// The readers that open a path read the input from a file of the process's own (`name` tells the targets apart),
// removed when the process ends.
inline std::string inputFile(std::string_view bytes, const std::string& name) {
  struct File {
    std::filesystem::path path;
    ~File() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static std::vector<File> files;  // one a name
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ccsim-fuzz-" + std::to_string(::getpid()) + "-" + name);
  bool known = false;
  for (const File& f : files) known = known || f.path == path;
  if (!known) files.push_back(File{path});
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

inline ReadResult runPng(std::string_view bytes) {
  const std::string file = inputFile(bytes, "input.png");
  return classifyRead<render::OutputError>([&] { (void)render::readPng(file); });
}

// telemetry.csv as compare reads it, then compared with itself under the default tolerances: that must not fail (a
// table equals itself, NaN where NaN).
inline ReadResult runTelemetry(std::string_view bytes) {
  return classifyRead<compare::UnreadableError>([&] {
    const compare::Table t = compare::parseTelemetry(std::string(bytes), "fuzz/telemetry.csv");
    const compare::FileResult r = compare::compareTelemetry(t, t, compare::defaultTolerances().telemetry);
    if (t.rows.size() > 0 && r.verdict == compare::Verdict::Fail)
      throw std::logic_error("a telemetry table differs from itself");
  });
}

// A tolerance file (YAML), then its rules resolved for a few names and its globs matched against a few paths: the
// globs come from the input, and their matching must stay bounded in time.
inline ReadResult runTolerances(std::string_view bytes) {
  const std::string file = inputFile(bytes, "tolerances.yaml");
  return classifyRead<compare::ToleranceError, compare::UnreadableError>([&] {
    const compare::Tolerances t = compare::loadTolerances(file);
    for (const char* name : {"t_s", "force_N", "joint_1_angle_deg", "snapshots/frame_000012.png", "video.mp4",
                             "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa/b"}) {
      (void)t.telemetry.resolve(name);
      (void)t.summary.resolve(name);
      (void)t.images.resolve(name);
      (void)t.fileIgnored(name);
    }
  });
}

// log.h5 as `ccsim render` reads it before drawing: the reader, the run's scenario text (an effective scenario),
// the sizes against that scenario, then the frames on a clock, sampled at its ends and between frames. The fuzzer
// reads in this process (`in_process`), so that libhdf5's own faults are seen; the replay test reads as render
// does, in the reader process, where such a fault is a LogError.
inline ReadResult runLog(std::string_view bytes, bool in_process = true) {
  const std::string file = inputFile(bytes, "log.h5");
  return classifyRead<log::LogError, scenario::ScenarioError>([&] {
    const log::RunLog run = in_process ? log::readLog(file) : log::readLogProcess(file);
    const scenario::LoadedScenario loaded =
        scenario::loadScenarioText(run.meta.scenario_text, file + ":/scenario", run.meta.source_path, {},
                                   {.rendering = true});
    replay::checkLogMatchesScenario(run, loaded.scenario, file);
    if (run.frames.empty()) return;
    const replay::LogTimeline timeline(run);
    const double t0 = run.frames.front().state.t_s, t1 = run.frames.back().state.t_s;
    for (double u : {0.0, 0.37, 1.0}) (void)timeline.at(t0 + u * (t1 - t0));
  });
}

}  // namespace ccsim::fuzz
