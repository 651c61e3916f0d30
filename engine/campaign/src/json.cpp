#include "ccsim/campaign/json.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ccsim::campaign {

Json Json::boolean(bool b) {
  Json j;
  j.kind_ = Kind::Bool;
  j.bool_ = b;
  return j;
}
Json Json::number(double v) {
  Json j;
  j.kind_ = Kind::Number;
  j.number_ = v;
  return j;
}
Json Json::string(std::string s) {
  Json j;
  j.kind_ = Kind::String;
  j.string_ = std::move(s);
  return j;
}
Json Json::array() {
  Json j;
  j.kind_ = Kind::Array;
  return j;
}
Json Json::object() {
  Json j;
  j.kind_ = Kind::Object;
  return j;
}

Json& Json::push(Json v) {
  items_.push_back(std::move(v));
  return items_.back();
}
Json& Json::set(const std::string& key, Json v) { return members_[key] = std::move(v); }
const Json* Json::find(const std::string& key) const {
  const auto it = members_.find(key);
  return it == members_.end() ? nullptr : &it->second;
}

std::string formatNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

void escape(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}
  Json document() {
    Json v = value();
    ws();
    if (i_ != t_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    for (std::size_t k = 0; k < i_ && k < t_.size(); ++k) line += t_[k] == '\n';
    throw std::runtime_error("line " + std::to_string(line) + ": " + what);
  }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (t_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  Json value() {
    if (++depth_ > 64) fail("nested too deeply");
    ws();
    if (i_ >= t_.size()) fail("unexpected end");
    Json v;
    const char c = t_[i_];
    if (c == '{') {
      ++i_;
      v = Json::object();
      ws();
      if (i_ < t_.size() && t_[i_] == '}') {
        ++i_;
      } else {
        for (;;) {
          ws();
          if (i_ >= t_.size() || t_[i_] != '"') fail("expected a key");
          std::string key = str();
          ws();
          if (i_ >= t_.size() || t_[i_] != ':') fail("expected ':'");
          ++i_;
          v.set(key, value());
          ws();
          if (i_ < t_.size() && t_[i_] == ',') {
            ++i_;
            continue;
          }
          if (i_ < t_.size() && t_[i_] == '}') {
            ++i_;
            break;
          }
          fail("expected ',' or '}'");
        }
      }
    } else if (c == '[') {
      ++i_;
      v = Json::array();
      ws();
      if (i_ < t_.size() && t_[i_] == ']') {
        ++i_;
      } else {
        for (;;) {
          v.push(value());
          ws();
          if (i_ < t_.size() && t_[i_] == ',') {
            ++i_;
            continue;
          }
          if (i_ < t_.size() && t_[i_] == ']') {
            ++i_;
            break;
          }
          fail("expected ',' or ']'");
        }
      }
    } else if (c == '"') {
      v = Json::string(str());
    } else if (literal("true")) {
      v = Json::boolean(true);
    } else if (literal("false")) {
      v = Json::boolean(false);
    } else if (literal("null")) {
      v = Json::null();
    } else {
      const std::size_t start = i_;
      while (i_ < t_.size() && (std::isdigit(static_cast<unsigned char>(t_[i_])) || t_[i_] == '-' || t_[i_] == '+' ||
                                t_[i_] == '.' || t_[i_] == 'e' || t_[i_] == 'E'))
        ++i_;
      double d = 0;
      const auto r = std::from_chars(t_.data() + start, t_.data() + i_, d);
      if (start == i_ || r.ec != std::errc() || r.ptr != t_.data() + i_) fail("expected a value");
      v = Json::number(d);
    }
    --depth_;
    return v;
  }
  std::string str() {
    ++i_;  // opening quote
    std::string s;
    while (i_ < t_.size() && t_[i_] != '"') {
      char c = t_[i_++];
      if (c == '\\') {
        if (i_ >= t_.size()) fail("unterminated string");
        const char e = t_[i_++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u': {
            if (i_ + 4 > t_.size()) fail("bad \\u escape");
            const unsigned code = static_cast<unsigned>(std::stoul(t_.substr(i_, 4), nullptr, 16));
            i_ += 4;
            if (code < 0x80) {
              c = static_cast<char>(code);
            } else {  // UTF-8 for the basic plane (no surrogate pairs in ccsim's own files)
              if (code < 0x800) {
                s += static_cast<char>(0xC0 | (code >> 6));
              } else {
                s += static_cast<char>(0xE0 | (code >> 12));
                s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
              }
              c = static_cast<char>(0x80 | (code & 0x3F));
            }
            break;
          }
          default: c = e;
        }
      }
      s += c;
    }
    if (i_ >= t_.size()) fail("unterminated string");
    ++i_;
    return s;
  }
  const std::string& t_;
  std::size_t i_ = 0;
  int depth_ = 0;
};

void flattenInto(const Json& j, const std::string& prefix, std::map<std::string, Json>& out) {
  if (!j.isObject()) {
    out[prefix] = j;
    return;
  }
  for (const auto& [k, v] : j.members()) flattenInto(v, prefix.empty() ? k : prefix + "." + k, out);
}

}  // namespace

void Json::dumpTo(std::string& out, int indent, int depth) const {
  const auto newline = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * d), ' ');
  };
  switch (kind_) {
    case Kind::Null: out += "null"; break;
    case Kind::Bool: out += bool_ ? "true" : "false"; break;
    case Kind::Number: out += formatNumber(number_); break;
    case Kind::String: escape(out, string_); break;
    case Kind::Array: {
      if (items_.empty()) {
        out += "[]";
        break;
      }
      // Arrays of scalars stay on one line; others get a line per item.
      bool flat = true;
      for (const auto& i : items_) flat = flat && !i.isArray() && !i.isObject();
      out += '[';
      for (std::size_t k = 0; k < items_.size(); ++k) {
        if (k > 0) out += flat ? ", " : ",";
        if (!flat) newline(depth + 1);
        items_[k].dumpTo(out, indent, depth + 1);
      }
      if (!flat) newline(depth);
      out += ']';
      break;
    }
    case Kind::Object: {
      if (members_.empty()) {
        out += "{}";
        break;
      }
      out += '{';
      bool first = true;
      for (const auto& [k, v] : members_) {
        if (!first) out += ',';
        first = false;
        newline(depth + 1);
        escape(out, k);
        out += indent > 0 ? ": " : ":";
        v.dumpTo(out, indent, depth + 1);
      }
      newline(depth);
      out += '}';
      break;
    }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dumpTo(out, indent, 0);
  out += '\n';
  return out;
}

Json parseJson(const std::string& text) { return Parser(text).document(); }

std::map<std::string, Json> flatten(const Json& object) {
  std::map<std::string, Json> out;
  flattenInto(object, "", out);
  return out;
}

}  // namespace ccsim::campaign
