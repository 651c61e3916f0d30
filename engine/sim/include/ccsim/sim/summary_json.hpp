#pragma once
// summary.json's builder: nested keys written as "a.b" become nested objects; numbers are printed with 17
// significant digits so the file is deterministic (ccsim/json/json.hpp writes it).
#include <map>
#include <string>

#include "ccsim/json/json.hpp"

namespace ccsim::sim {

class JsonObject {
 public:
  void set(const std::string& dotted_key, double value);
  void set(const std::string& dotted_key, long value);
  void set(const std::string& dotted_key, const std::string& value);
  void set(const std::string& dotted_key, bool value);
  std::string dump() const;  // pretty-printed, keys sorted, trailing newline

 private:
  std::map<std::string, json::Json> values_;
};

}  // namespace ccsim::sim
