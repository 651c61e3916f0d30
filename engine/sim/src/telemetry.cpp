#include "ccsim/sim/telemetry.hpp"

#include <stdexcept>

namespace ccsim::sim {

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), n_(columns.size()) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot write " + path);
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', f_);
}

CsvWriter::~CsvWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != n_) throw std::logic_error("telemetry row has the wrong number of columns");
  for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(f_, "%s%.17g", i ? "," : "", values[i]);
  std::fputc('\n', f_);
}

void CsvWriter::close() {
  if (f_ == nullptr) return;
  const bool failed = std::ferror(f_) != 0;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (failed || rc != 0) throw std::runtime_error("error while writing " + path_);
}

}  // namespace ccsim::sim
