#pragma once
// The outcome of comparing one file of two runs: a verdict, the one-line message `ccsim compare` prints on stderr,
// detail lines and structured data for the reports.
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/compare/report_json.hpp"

namespace ccsim::compare {

enum class Verdict {
  Pass,     // within tolerances
  Fail,     // outside tolerances, or present in one run only
  Error,    // could not be read (a malformed CSV, a corrupt PNG)
  Skipped,  // ignored by the tolerance file
  Note,     // reported, never a failure (scenario.yaml differs: the runs' inputs)
};
const char* verdictName(Verdict v);  // "PASS", "FAIL", "ERROR", "SKIP", "NOTE"

struct FileResult {
  std::string file;     // path inside the run: "telemetry.csv", "snapshots/frame_000005.png"
  std::string kind;     // "telemetry", "summary", "image", "video", "scenario"
  Verdict verdict = Verdict::Pass;
  std::string message;  // e.g. "53 columns, 1401 rows; worst contact_force_N |Δ| 3e-12 at t = 9.87 s"
  std::vector<std::string> details;  // one line per problem (failures), for --verbose and the reports
  Json data = Json::object();        // structured details for the JSON report
  double seconds = 0;                // time taken
  std::string line() const;          // "PASS telemetry.csv (message)"
};

// An output of compare (a report, a diff image) could not be written: ccsim exits 4.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number in a message: %.6g, and "inf", "nan" spelled out.
std::string fmtNumber(double v);

}  // namespace ccsim::compare
