#pragma once
// A small JSON value for the campaign's files: parses summary.json and run.json, writes campaign.json. Objects keep
// their keys sorted (std::map) and numbers print as the shortest text that reads back to the same double, so that
// the same values always give the same bytes.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ccsim::campaign {

class Json {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Json() = default;
  static Json null() { return {}; }
  static Json boolean(bool b);
  static Json number(double v);
  static Json string(std::string s);
  static Json array();
  static Json object();

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isNumber() const { return kind_ == Kind::Number; }
  bool isBool() const { return kind_ == Kind::Bool; }
  bool isString() const { return kind_ == Kind::String; }
  bool isObject() const { return kind_ == Kind::Object; }
  bool isArray() const { return kind_ == Kind::Array; }
  bool asBool() const { return bool_; }
  double asNumber() const { return number_; }
  const std::string& asString() const { return string_; }
  const std::vector<Json>& items() const { return items_; }
  const std::map<std::string, Json>& members() const { return members_; }

  Json& push(Json v);                           // Array
  Json& set(const std::string& key, Json v);    // Object
  const Json* find(const std::string& key) const;

  std::string dump(int indent = 2) const;  // with a trailing newline at the top level

 private:
  void dumpTo(std::string& out, int indent, int depth) const;
  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<Json> items_;
  std::map<std::string, Json> members_;
};

// Throws std::runtime_error("line L: ...") on malformed input.
Json parseJson(const std::string& text);

// The leaves of nested objects under dotted names ("contact.peak_force_N"); arrays are leaves too.
std::map<std::string, Json> flatten(const Json& object);

// The shortest text that reads back to the same double (std::to_chars); integers without a fraction.
std::string formatNumber(double v);

}  // namespace ccsim::campaign
