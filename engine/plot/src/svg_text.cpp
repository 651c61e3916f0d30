#include "ccsim/plot/svg_text.hpp"

#include <cstdio>

namespace ccsim::plot {

std::string svgEscape(const std::string& text) {
  std::string o;
  o.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string svgNumber(double px) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", px);
  return b;
}

}  // namespace ccsim::plot
