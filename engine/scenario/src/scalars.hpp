#pragma once
#include <filesystem>
#include <string>

#include "ccsim/scenario/files.hpp"
// Scalar parsing shared by validation and struct building (YAML 1.2 core schema spellings).
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

namespace ccsim::scenario {

struct NumberParse {
  enum class Status { Ok, NotANumber, NonFinite };
  Status status = Status::NotANumber;
  double value = 0;
};

inline NumberParse parseNumber(const std::string& text) {
  NumberParse p;
  if (text == ".inf" || text == ".Inf" || text == ".INF" || text == "+.inf" || text == "-.inf" ||
      text == "-.Inf" || text == "-.INF" || text == ".nan" || text == ".NaN" || text == ".NAN") {
    p.status = NumberParse::Status::NonFinite;
    return p;
  }
  std::string t = (!text.empty() && text.front() == '+') ? text.substr(1) : text;
  if (t.empty()) return p;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(first, last, p.value);
  if (ptr != last) return p;  // trailing text, or nothing parsed
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(p.value))) {
    p.status = NumberParse::Status::NonFinite;
    return p;
  }
  if (ec != std::errc()) return p;
  // from_chars accepts "inf" and "nan" spellings: YAML does not treat them as numbers.
  if (t.find_first_of("iInN") != std::string::npos) {
    p.status = NumberParse::Status::NotANumber;
    return p;
  }
  p.status = NumberParse::Status::Ok;
  return p;
}

inline std::optional<bool> parseBool(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

// What is at a path that should be a regular file, for the message that refuses it: "no such file", "a directory, not
// a file", "a FIFO, not a regular file", ... (a directory, FIFO or device is not "no such file").
inline std::string notARegularFile(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(p, ec);
  const std::string what = describeFile(p, st);
  if (st.type() == std::filesystem::file_type::not_found) return what;
  return what + (st.type() == std::filesystem::file_type::directory ? ", not a file" : ", not a regular file");
}

}  // namespace ccsim::scenario
