#pragma once
// Streaming CSV telemetry: one header row with units in the names, then one row per logged tick.
// Rows go straight to disk, so memory stays flat however long the run.
#include <cstdio>
#include <string>
#include <vector>

namespace ccsim::sim {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::vector<std::string> columns);  // throws std::runtime_error
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  std::size_t columns() const { return n_; }
  // Values in column order; each printed as the shortest text that reads back to the same double.
  void row(const std::vector<double>& values);
  void close();  // flushes and checks for write errors; throws std::runtime_error

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::size_t n_ = 0;
  std::string line_;  // one row's text, reused
};

}  // namespace ccsim::sim
