#pragma once
// What two runs may differ by (docs/compare.md, "Tolerance file"): numbers in telemetry.csv and summary.json
// within max(abs, rel · max(|ref|, |new|)), images within the golden-image metric, and what is not compared.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ccsim/compare/image_metric.hpp"

namespace ccsim::compare {

// Each field unset means "taken from the next less specific level".
struct PartialTolerance {
  std::optional<double> abs, rel;
};

// A resolved numeric tolerance: |a - b| <= max(abs, rel · max(|a|, |b|)); NaN equals NaN, ±inf only itself.
struct Tolerance {
  double abs = 1e-6;
  double rel = 1e-6;
  std::string source = "default";  // which entry set it, for reports: "default", "units._deg", "columns.q1_deg"
  bool accepts(double ref, double actual) const;
  // |a - b| / max(abs, rel · max(|a|, |b|)): <= 1 within; inf for NaN against a number.
  double ratio(double ref, double actual) const;
};

// Numeric tolerances of one file: precedence, per field (abs and rel separately), columns/keys by exact name, then
// the first matching glob pattern among them, then units (the longest matching name suffix), then default.
struct NumericTolerances {
  PartialTolerance defaults;
  std::vector<std::pair<std::string, PartialTolerance>> names;  // telemetry "columns", summary "keys"
  std::vector<std::pair<std::string, PartialTolerance>> units;  // name suffixes: "_deg", "_N"
  std::vector<std::string> ignore;                              // glob patterns of names not compared
  std::string names_key = "columns";                            // how the file calls `names`: columns, keys
  Tolerance resolve(const std::string& name) const;
  bool ignored(const std::string& name) const;
};

struct ImageRule {
  std::string pattern;  // glob on the file's path in the run ("snapshots/*.png", "video.mp4")
  std::optional<int> threshold;
  std::optional<double> max_fraction, min_psnr_db;
};

struct ImageTolerances {
  ImageTolerance defaults;
  std::vector<ImageRule> files;  // first matching rule wins, field by field
  ImageTolerance resolve(const std::string& file) const;
};

// Summary keys never compared: wall-clock time differs from run to run by nature, and provenance (the ccsim version,
// the scenario's hash) says where a run came from, not what it did (docs/outputs.md).
inline const std::vector<std::string> kWallClockSummaryKeys = {"timing.wall_s", "timing.real_time_factor", "provenance.*"};

struct Tolerances {
  NumericTolerances telemetry;
  NumericTolerances summary;
  ImageTolerances images;
  std::vector<std::string> ignore;  // glob patterns of files (paths in the run) not compared
  std::string source;               // the tolerance file, or "" for the built-in defaults
  bool fileIgnored(const std::string& relative_path) const;
};

// Defaults (docs/compare.md): numbers abs 1e-6, rel 1e-6; images the golden metric; nothing ignored but the
// wall-clock summary keys.
Tolerances defaultTolerances();

class ToleranceError : public std::runtime_error {
 public:
  explicit ToleranceError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

// Reads a tolerance file over the defaults. Throws ToleranceError with every problem as
// "file:line:col: key.path: what is wrong" (unknown keys with a did-you-mean, wrong types, out-of-range values).
Tolerances loadTolerances(const std::string& path);

// Shell-style glob: '*' any run of characters (also '/'), '?' one character, '[...]' a set; anything else literal.
bool globMatch(const std::string& pattern, const std::string& text);

}  // namespace ccsim::compare
