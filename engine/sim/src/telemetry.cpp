#include "ccsim/sim/telemetry.hpp"

#include <charconv>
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
  // The shortest text that reads back to the same double (std::to_chars), a few times faster than printf's %.17g.
  line_.clear();
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_.push_back(',');
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[i]);
    if (ec != std::errc()) throw std::logic_error("telemetry: number does not fit its buffer");
    line_.append(buf, end);
  }
  line_.push_back('\n');
  std::fwrite(line_.data(), 1, line_.size(), f_);
}

void CsvWriter::close() {
  if (f_ == nullptr) return;
  const bool failed = std::ferror(f_) != 0;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (failed || rc != 0) throw std::runtime_error("error while writing " + path_);
}

}  // namespace ccsim::sim
