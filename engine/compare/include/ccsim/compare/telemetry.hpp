#pragma once
// telemetry.csv: reading (header with units in the names, one row of shortest round-trip doubles per logged tick)
// and the column-by-column comparison of two runs.
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/compare/result.hpp"
#include "ccsim/compare/tolerances.hpp"

namespace ccsim::compare {

// A file that cannot be read as what it should be ("path:line:col: what"), or not at all.
class UnreadableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // rows[i][j]: row i, column j; "nan", "inf", "-inf" read as such
  int columnIndex(const std::string& name) const;  // -1 when absent
};

// Parses CSV text (no quoting: ccsim never writes any). Throws UnreadableError "file:line:col: what" for an empty
// file, a duplicate or empty column name, a row of the wrong length or a field that is not a number.
Table parseTelemetry(const std::string& text, const std::string& file);
Table readTelemetry(const std::string& path);  // also throws UnreadableError when the file cannot be read

// Compares `actual` (NEW) against `ref` (REF) column by column, matched by name: columns in one run only, a
// different row count or time base (t_s) fail; every other column fails when some row is outside its tolerance.
// Per column the data holds the tolerance, the largest |Δ| and where (t), the largest relative error, and the
// rows outside.
FileResult compareTelemetry(const Table& ref, const Table& actual, const NumericTolerances& tolerances,
                            const std::string& file = "telemetry.csv");

}  // namespace ccsim::compare
