#pragma once
#include <filesystem>
#include <string>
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

// What is at a path that should be a regular file, for the message that refuses it: "no such file", "a directory",
// "a FIFO", "a character device", ... (a directory, FIFO or device is not "no such file").
inline std::string notARegularFile(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  switch (fs::status(p, ec).type()) {
    case fs::file_type::not_found: return "no such file";
    case fs::file_type::directory: return "a directory, not a file";
    case fs::file_type::character: return "a character device, not a regular file";
    case fs::file_type::block: return "a block device, not a regular file";
    case fs::file_type::fifo: return "a FIFO, not a regular file";
    case fs::file_type::socket: return "a socket, not a regular file";
    default: return "not a regular file";
  }
}

}  // namespace ccsim::scenario
