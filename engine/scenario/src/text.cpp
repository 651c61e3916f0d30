#include "ccsim/scenario/text.hpp"

#include <cstdint>

namespace ccsim::scenario {

std::size_t utf8SequenceLength(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t n = 0;  // continuation bytes
  std::uint32_t cp = 0;
  if ((c & 0xe0) == 0xc0) {
    n = 1;
    cp = c & 0x1fu;
  } else if ((c & 0xf0) == 0xe0) {
    n = 2;
    cp = c & 0x0fu;
  } else if ((c & 0xf8) == 0xf0) {
    n = 3;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n >= s.size()) return 0;  // truncated
  for (std::size_t k = 1; k <= n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xc0) != 0x80) return 0;
    cp = (cp << 6) | (b & 0x3fu);
  }
  const std::uint32_t least = n == 1 ? 0x80 : n == 2 ? 0x800 : 0x10000;
  if (cp < least || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return 0;
  return n + 1;
}

bool validUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t len = utf8SequenceLength(s, i);
    if (len == 0) return false;
    i += len;
  }
  return true;
}

namespace {

// How printable() ends: the text, and whether it stopped before the end of its input.
struct Shown {
  std::string text;
  bool cut = false;
};

Shown show(const std::string& s, std::size_t max_chars) {
  static const char* const digits = "0123456789abcdef";
  Shown r;
  std::size_t chars = 0, i = 0;
  while (i < s.size() && chars < max_chars) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t len = utf8SequenceLength(s, i);
    if (len == 0 || (len == 1 && (c < 0x20 || c == 0x7f))) {
      r.text += "\\x";
      r.text += digits[c >> 4];
      r.text += digits[c & 15];
      ++i;
    } else {
      r.text.append(s, i, len);
      i += len;
    }
    ++chars;
  }
  r.cut = i < s.size();
  return r;
}

std::string cutNote(const std::string& s) { return "... (" + std::to_string(s.size()) + " bytes)"; }

}  // namespace

std::string printable(const std::string& s, std::size_t max_chars) {
  Shown r = show(s, max_chars);
  return r.cut ? r.text + cutNote(s) : r.text;
}

std::string quoted(const std::string& s) {
  const Shown r = show(s, 80);
  return "'" + r.text + "'" + (r.cut ? cutNote(s) : "");
}

}  // namespace ccsim::scenario
