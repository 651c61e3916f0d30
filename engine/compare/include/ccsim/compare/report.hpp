#pragma once
// The reports of `ccsim compare --report FILE` (docs/compare.md, "Reports"): JSON (.json), every file's verdict and
// structured details, or JUnit XML (.xml), one <testcase> per compared file, for CI dashboards.
#include <optional>
#include <string>

#include "ccsim/compare/run_compare.hpp"
#include "ccsim/compare/tolerances.hpp"

namespace ccsim::compare {

enum class ReportFormat { Json, JUnit };

// By the file's extension: ".json" or ".xml" (case-insensitive); nullopt for anything else.
std::optional<ReportFormat> reportFormatFor(const std::string& path);

struct ReportInfo {
  std::string command = "compare";  // "compare" or "imgdiff"
  double seconds = 0;               // wall time of the whole comparison
};

std::string jsonReport(const RunComparison& c, const Tolerances& t, const ReportInfo& info);
std::string junitReport(const RunComparison& c, const Tolerances& t, const ReportInfo& info);
// The tolerances in effect, as the JSON report lists them.
Json tolerancesJson(const Tolerances& t);

// Writes the report in the format its extension names, under a temporary name beside it, renamed when complete.
// Throws WriteError naming the path (also for an unknown extension).
void writeReport(const std::string& path, const RunComparison& c, const Tolerances& t, const ReportInfo& info);

}  // namespace ccsim::compare
