#include "ccsim/json/json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace ccsim::json {

Json Json::array() {
  Json v;
  v.kind_ = Kind::Array;
  return v;
}

Json Json::object() {
  Json v;
  v.kind_ = Kind::Object;
  return v;
}

Json& Json::push(Json v) {
  items_.push_back(std::move(v));
  return *this;
}

Json& Json::set(const std::string& key, Json v) {
  if (Json* m = find(key)) {
    *m = std::move(v);
  } else {
    members_.emplace_back(key, std::move(v));
  }
  return *this;
}

const Json* Json::find(std::string_view key) const {
  for (const auto& [k, v] : members_) {
    if (k == key) return &v;
  }
  return nullptr;
}

Json* Json::find(std::string_view key) { return const_cast<Json*>(std::as_const(*this).find(key)); }

// ---- writing ---------------------------------------------------------------------------------------------------

namespace {

void quoteTo(std::string& out, std::string_view s, Escapes escapes) {
  out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n' && escapes != Escapes::Hex) {
      out += "\\n";
    } else if (c == '\t' && escapes != Escapes::Hex) {
      out += "\\t";
    } else if (c == '\r' && escapes == Escapes::NewlineTabReturn) {
      out += "\\r";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  out += '"';
}

}  // namespace

std::string quote(std::string_view s, Escapes escapes) {
  std::string out;
  quoteTo(out, s, escapes);
  return out;
}

std::string formatNumber(double v, NumberStyle style) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  if (style == NumberStyle::Digits17) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void Json::dumpTo(std::string& out, const WriteOptions& o, int depth) const {
  const auto newline = [&](int d) {
    if (o.indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(o.indent * d), ' ');
  };
  switch (kind_) {
    case Kind::Null: out += "null"; return;
    case Kind::Bool: out += bool_ ? "true" : "false"; return;
    case Kind::Number:
      out += integer_ && o.exact_integers ? std::to_string(int_) : formatNumber(number_, o.numbers);
      return;
    case Kind::String: quoteTo(out, string_, o.escapes); return;
    case Kind::Array: {
      if (items_.empty()) {
        out += "[]";
        return;
      }
      const auto scalar = [](const Json& i) { return !i.isArray() && !i.isObject(); };
      const bool flat = o.inline_scalar_arrays && std::all_of(items_.begin(), items_.end(), scalar);
      out += '[';
      for (std::size_t k = 0; k < items_.size(); ++k) {
        if (k > 0) out += flat ? ", " : ",";
        if (!flat) newline(depth + 1);
        items_[k].dumpTo(out, o, depth + 1);
      }
      if (!flat) newline(depth);
      out += ']';
      return;
    }
    case Kind::Object: {
      if (members_.empty()) {
        out += "{}";
        return;
      }
      std::vector<const Members::value_type*> order;
      order.reserve(members_.size());
      for (const auto& m : members_) order.push_back(&m);
      if (o.key_order == KeyOrder::Sorted)
        std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
      out += '{';
      for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0) out += ',';
        newline(depth + 1);
        quoteTo(out, order[k]->first, o.escapes);
        out += o.indent > 0 ? ": " : ":";
        order[k]->second.dumpTo(out, o, depth + 1);
      }
      newline(depth);
      out += '}';
      return;
    }
  }
}

std::string Json::dump(const WriteOptions& options) const {
  std::string out;
  dumpTo(out, options, 0);
  if (options.trailing_newline) out += '\n';
  return out;
}

// ---- parsing ---------------------------------------------------------------------------------------------------

ParseError::ParseError(int line, int column, const std::string& what)
    : std::runtime_error(std::to_string(line) + ":" + std::to_string(column) + ": " + what),
      line_(line),
      column_(column) {}

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  Json document() {
    Json v = value(1);
    space();
    if (i_ != s_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  static constexpr int kMaxDepth = 64;  // the top-level value is at depth 1
  std::string_view s_;
  std::size_t i_ = 0;

  [[noreturn]] void failAt(std::size_t at, const std::string& what) const {
    int line = 1, col = 1;
    for (std::size_t k = 0; k < at && k < s_.size(); ++k) {
      if (s_[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw ParseError(line, col, what);
  }
  [[noreturn]] void fail(const std::string& what) const { failAt(i_, what); }

  bool more() const { return i_ < s_.size(); }
  bool at(char c) const { return i_ < s_.size() && s_[i_] == c; }

  void space() {
    while (more() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }

  bool literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }

  Json value(int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    space();
    if (!more()) fail("unexpected end of the text");
    const char c = s_[i_];
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return Json(str());
    if (literal("true")) return Json(true);
    if (literal("false")) return Json(false);
    if (literal("null")) return Json();
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    fail(std::string("unexpected character '") + c + "'");
  }

  Json object(int depth) {
    Json o = Json::object();
    Members& members = o.members();
    std::unordered_set<std::string> names;  // for the duplicate check once an object is large
    ++i_;
    space();
    if (at('}')) {
      ++i_;
      return o;
    }
    for (;;) {
      space();
      if (!at('"')) fail("expected a member name in quotes");
      std::string key = str();
      space();
      if (!at(':')) fail("expected ':' after the member name");
      ++i_;
      if (members.size() < 16) {
        if (o.find(key) != nullptr) fail("duplicate member \"" + key + "\"");
      } else {
        if (names.empty())
          for (const auto& m : members) names.insert(m.first);
        if (!names.insert(key).second) fail("duplicate member \"" + key + "\"");
      }
      members.emplace_back(std::move(key), value(depth + 1));
      space();
      if (at(',')) {
        ++i_;
        continue;
      }
      if (at('}')) {
        ++i_;
        return o;
      }
      fail("expected ',' or '}'");
    }
  }

  Json array(int depth) {
    Json a = Json::array();
    ++i_;
    space();
    if (at(']')) {
      ++i_;
      return a;
    }
    for (;;) {
      a.items().push_back(value(depth + 1));
      space();
      if (at(',')) {
        ++i_;
        continue;
      }
      if (at(']')) {
        ++i_;
        return a;
      }
      fail("expected ',' or ']'");
    }
  }

  Json number() {
    // JSON's grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = i_;
    auto digits = [&] {
      const std::size_t from = i_;
      while (more() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      return i_ > from;
    };
    if (at('-')) ++i_;
    if (at('0')) {
      ++i_;
    } else if (!digits()) {
      fail("malformed number");
    }
    if (at('.')) {
      ++i_;
      if (!digits()) fail("malformed number");
    }
    if (at('e') || at('E')) {
      ++i_;
      if (at('+') || at('-')) ++i_;
      if (!digits()) fail("malformed number");
    }
    double d = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + i_, d);
    if (r.ec == std::errc::result_out_of_range) failAt(start, "number out of range");
    if (r.ec != std::errc() || r.ptr != s_.data() + i_) fail("malformed number");
    return Json(d);
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  unsigned hex4() {
    if (i_ + 4 > s_.size()) fail("truncated \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = s_[i_++];
      v <<= 4;
      if (h >= '0' && h <= '9') v |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') v |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') v |= static_cast<unsigned>(h - 'A' + 10);
      else fail("bad hex digit in a \\u escape");
    }
    return v;
  }

  std::string str() {
    ++i_;  // the opening quote
    std::string out;
    for (;;) {
      if (!more()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (!more()) fail("unterminated string");
      const char e = s_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xDC00 && cp < 0xE000) fail("unpaired surrogate in a \\u escape");
          if (cp >= 0xD800 && cp < 0xDC00) {
            if (s_.substr(i_, 2) != "\\u") fail("unpaired surrogate in a \\u escape");
            i_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("bad low surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default: --i_; fail(std::string("bad escape '\\") + e + "'");
      }
    }
  }
};

void flattenInto(const Json& v, const std::string& prefix, std::map<std::string, Json>& out) {
  if (!v.isObject()) {
    out[prefix] = v;
    return;
  }
  for (const auto& [k, m] : v.members()) flattenInto(m, prefix.empty() ? k : prefix + "." + k, out);
}

}  // namespace

Json parse(std::string_view text) { return Parser(text).document(); }

std::map<std::string, Json> flatten(const Json& object) {
  std::map<std::string, Json> out;
  flattenInto(object, "", out);
  return out;
}

}  // namespace ccsim::json
