#pragma once
// ccsim's one JSON library: a value (objects keep their members in insertion order), a strict parser with
// "line:col: what" errors, and a writer whose options give each of ccsim's files its exact bytes: summary.json
// (engine/sim), compare's JSON report (engine/compare), campaign.json, run.json and state.json (engine/campaign).
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ccsim::json {

enum class KeyOrder { Insertion, Sorted };  // Sorted: bytewise, as std::string's operator<
enum class NumberStyle {
  Digits17,  // printf's %.17g: 17 significant digits
  Shortest,  // std::to_chars: the shortest text that reads back to the same double
};
// How control characters (below 0x20) in strings are written; '"' and '\\' are always escaped, all else is raw.
enum class Escapes {
  Hex,               // all as \u00xx
  NewlineTab,        // \n and \t, the others as \u00xx
  NewlineTabReturn,  // \n, \t and \r, the others as \u00xx
};

struct WriteOptions {
  KeyOrder key_order = KeyOrder::Insertion;
  NumberStyle numbers = NumberStyle::Shortest;  // non-finite numbers are always written as null
  bool exact_integers = true;         // integers (Json(int), Json(long)) as their digits, not in `numbers`' style
  int indent = 2;                     // spaces per level; 0 writes one line, without spaces after ':' and ','
  bool inline_scalar_arrays = false;  // arrays without arrays or objects on one line: [1, 2, "x"]
  Escapes escapes = Escapes::NewlineTabReturn;
  bool trailing_newline = true;
};

class Json;
using Members = std::vector<std::pair<std::string, Json>>;

class Json {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Json() = default;  // null
  // Implicit on purpose, so that builders read as data: o.set("frames", 15).set("ok", true).
  Json(bool b) : kind_(Kind::Bool), bool_(b) {}                                        // NOLINT
  Json(double d) : kind_(Kind::Number), number_(d) {}                                  // NOLINT
  Json(int i) : Json(static_cast<long>(i)) {}                                          // NOLINT
  Json(long i) : kind_(Kind::Number), integer_(true), number_(static_cast<double>(i)), int_(i) {}  // NOLINT
  Json(std::string s) : kind_(Kind::String), string_(std::move(s)) {}                  // NOLINT
  Json(const char* s) : kind_(Kind::String), string_(s) {}                             // NOLINT
  static Json null() { return {}; }
  static Json boolean(bool b) { return Json(b); }
  static Json number(double d) { return Json(d); }
  static Json string(std::string s) { return Json(std::move(s)); }
  static Json array();
  static Json object();

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isBool() const { return kind_ == Kind::Bool; }
  bool isNumber() const { return kind_ == Kind::Number; }
  bool isInteger() const { return integer_; }  // a Number made from an int or a long (the parser makes doubles)
  bool isString() const { return kind_ == Kind::String; }
  bool isArray() const { return kind_ == Kind::Array; }
  bool isObject() const { return kind_ == Kind::Object; }
  bool asBool() const { return bool_; }
  double asNumber() const { return number_; }
  const std::string& asString() const { return string_; }
  const std::vector<Json>& items() const { return items_; }  // Array
  std::vector<Json>& items() { return items_; }
  const Members& members() const { return members_; }  // Object, in insertion order
  Members& members() { return members_; }

  Json& push(Json v);                           // Array: appends; returns *this
  Json& set(const std::string& key, Json v);    // Object: replaces the member or appends it; returns *this
  const Json* find(std::string_view key) const;  // Object member or nullptr
  Json* find(std::string_view key);

  std::string dump(const WriteOptions& options = {}) const;

 private:
  void dumpTo(std::string& out, const WriteOptions& options, int depth) const;
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  bool integer_ = false;
  double number_ = 0;
  long int_ = 0;
  std::string string_;
  std::vector<Json> items_;
  Members members_;
};
using Kind = Json::Kind;

// A parse error; what() is "line:col: what" (1-based, columns in bytes).
class ParseError : public std::runtime_error {
 public:
  ParseError(int line, int column, const std::string& what);
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_, column_;
};

// Parses one JSON text (RFC 8259) and nothing after it but whitespace. Rejects, with ParseError: malformed numbers
// (leading zeros, '+', '.5', '1.', NaN, Infinity) and numbers out of a double's range, duplicate member names,
// control characters in strings, unknown escapes, bad or unpaired \u surrogates, nesting deeper than 64.
// Numbers read as doubles; \u escapes as UTF-8.
Json parse(std::string_view text);

// A JSON string literal for `s`, quotes included.
std::string quote(std::string_view s, Escapes escapes);
// `v` as a JSON number in `style`; "null" when it is not finite.
std::string formatNumber(double v, NumberStyle style);
// The leaves of nested objects under dotted names ("contact.peak_force_N"): every value that is not an object,
// arrays included (a top that is not an object is the leaf ""); empty objects give nothing.
std::map<std::string, Json> flatten(const Json& object);

}  // namespace ccsim::json
