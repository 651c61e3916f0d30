#pragma once
// A small JSON value for what compare reads (summary.json) and writes (the JSON report): objects keep their
// members in insertion order; numbers are doubles, written with 17 significant digits, non-finite ones as null.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ccsim::compare {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> items;                           // Array
  std::vector<std::pair<std::string, Json>> members;  // Object, in order

  Json() = default;
  Json(bool b) : type(Type::Bool), boolean(b) {}                     // NOLINT: implicit on purpose
  Json(double d) : type(Type::Number), number(d) {}                  // NOLINT
  Json(int i) : type(Type::Number), number(i) {}                     // NOLINT
  Json(long i) : type(Type::Number), number(static_cast<double>(i)) {}  // NOLINT
  Json(std::string s) : type(Type::String), string(std::move(s)) {}  // NOLINT
  Json(const char* s) : type(Type::String), string(s) {}             // NOLINT
  static Json object();
  static Json array();

  // Object: appends (or replaces) a member and returns *this for chaining.
  Json& set(const std::string& key, Json value);
  // Array: appends.
  Json& push(Json value);
  const Json* find(const std::string& key) const;  // Object member or nullptr

  // Pretty-printed with two-space indentation (no trailing newline).
  std::string dump() const;
};

// Parses one JSON text; throws JsonError "line:col: what" (1-based) on anything malformed.
Json parseJson(const std::string& text);
// A JSON string literal for `s` (quotes included).
std::string jsonQuote(const std::string& s);

}  // namespace ccsim::compare
