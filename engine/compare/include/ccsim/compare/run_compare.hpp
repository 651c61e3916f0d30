#pragma once
// `ccsim compare REF NEW`: every output file of two run directories (docs/compare.md). telemetry.csv and
// summary.json always; every PNG (fig8.png, plots/, snapshots/) and video.mp4 present in either run; scenario.yaml
// is noted when it differs (the runs' inputs, never a failure); log.h5 and other files are not compared.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/compare/media.hpp"
#include "ccsim/compare/result.hpp"
#include "ccsim/compare/tolerances.hpp"

namespace ccsim::compare {

// A run directory that is missing, unreadable or not one ccsim wrote (no scenario.yaml, summary.json or
// telemetry.csv): ccsim exits 3.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunComparison {
  std::filesystem::path ref, actual;
  std::vector<FileResult> files;
  std::vector<std::string> not_compared;  // files present but of no compared kind (log.h5, ...)
  Verdict verdict() const;  // Error if any file is, else Fail if any file is, else Pass
};

// Exit code for a verdict: 0 pass, 1 fail, 3 error (a file that cannot be read).
int exitCode(Verdict overall);

// Throws RunError before comparing anything if either directory is not a run; WriteError if a diff image cannot be
// written. `on_file` (optional) sees each file's result as soon as it is known.
RunComparison compareRuns(const std::filesystem::path& ref, const std::filesystem::path& actual,
                          const Tolerances& tolerances, const DiffOutput& diffs,
                          const std::function<void(const FileResult&)>& on_file = {});

// Checks that `dir` is a run directory ("REF" or "NEW" in the message); throws RunError.
void checkRunDirectory(const std::filesystem::path& dir, const std::string& which);

}  // namespace ccsim::compare
