#pragma once
// A minimal JSON object builder for summary.json: nested keys written as "a.b" become nested
// objects; numbers are printed with 17 significant digits so the file is deterministic.
#include <map>
#include <string>
#include <variant>

namespace ccsim::sim {

class JsonObject {
 public:
  void set(const std::string& dotted_key, double value);
  void set(const std::string& dotted_key, long value);
  void set(const std::string& dotted_key, const std::string& value);
  void set(const std::string& dotted_key, bool value);
  std::string dump() const;  // pretty-printed, keys sorted, trailing newline

 private:
  using Value = std::variant<double, long, std::string, bool>;
  std::map<std::string, Value> values_;
};

}  // namespace ccsim::sim
