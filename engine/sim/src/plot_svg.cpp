#include "ccsim/sim/plot_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ccsim::sim {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (const char c : s) {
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

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string colour(const std::array<float, 4>& c) {
  char b[32];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(std::lround(std::clamp(c[0], 0.0f, 1.0f) * 255)),
                static_cast<int>(std::lround(std::clamp(c[1], 0.0f, 1.0f) * 255)),
                static_cast<int>(std::lround(std::clamp(c[2], 0.0f, 1.0f) * 255)));
  return b;
}

// The renderer's axis rules (engine/render/src/plot_draw.cpp): x tight or as given, y padded by 8 %, a zero-width
// range widened.
void widen(double& lo, double& hi) {
  if (hi - lo > 1e-12 * std::max(1.0, std::fabs(lo))) return;
  const double pad = std::fabs(lo) > 1e-9 ? std::fabs(lo) * 0.1 : 1.0;
  lo -= pad;
  hi += pad;
}

// Nice ticks (1, 2, 5 x 10^k), as the renderer's niceTicks (which lives beside ImGui code the module links anyway,
// but this file stays GL-free to be testable alone).
std::vector<double> ticks(double lo, double hi, int target, double& step) {
  std::vector<double> t;
  step = 0;
  if (!(std::isfinite(lo) && std::isfinite(hi)) || !(hi > lo)) return t;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9 && t.size() < 100; k += 1.0)
    t.push_back(std::fabs(k * step) < step * 1e-9 ? 0.0 : k * step);
  return t;
}

std::string label(double v, double step) {
  const int decimals = step > 0 ? std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 9) : 0;
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s(b);
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";
  return s;
}

void panel(std::ostringstream& o, const render::PlotPanel& p, float font_px, int id) {
  const double fs = font_px * p.font_scale, small = fs * 0.86, pad = std::round(fs * 0.55);
  const double x0 = p.x_px, y0 = p.y_px, w = p.width_px, h = p.height_px;
  o << "<g font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(w) << "\" height=\"" << num(h)
    << "\" rx=\"6\" fill=\"#ffffff\" stroke=\"#c8cad0\"/>\n";
  double y = y0 + pad;
  if (!p.title.empty()) {
    o << "<text x=\"" << num(x0 + pad) << "\" y=\"" << num(y + fs * 0.85) << "\" font-size=\"" << num(fs)
      << "\" fill=\"#191b20\">" << esc(p.title) << "</text>\n";
    y += fs * 1.2;
  }
  // Legend: a swatch and the label per named series, wrapping (text width estimated at 0.56 em a character).
  double x = x0 + pad;
  bool any = false;
  for (const auto& s : p.series) {
    if (s.label.empty()) continue;
    const double sw = fs * 1.4, wd = sw + fs * 0.35 + 0.56 * small * static_cast<double>(s.label.size()) + fs * 0.9;
    if (any && x + wd > x0 + w - pad) {
      x = x0 + pad;
      y += small * 1.25;
    }
    const double cy = y + small * 0.55;
    o << "<line x1=\"" << num(x) << "\" y1=\"" << num(cy) << "\" x2=\"" << num(x + sw) << "\" y2=\"" << num(cy)
      << "\" stroke=\"" << colour(s.color_rgba) << "\" stroke-width=\"" << num(std::max(2.0f, s.width_px)) << "\""
      << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
    o << "<text x=\"" << num(x + sw + fs * 0.35) << "\" y=\"" << num(y + small * 0.9) << "\" font-size=\"" << num(small)
      << "\" fill=\"#555860\">" << esc(s.label) << "</text>\n";
    x += wd;
    any = true;
  }
  if (any) y += small * 1.4;
  if (!p.y_label.empty()) {
    o << "<text x=\"" << num(x0 + pad) << "\" y=\"" << num(y + small * 0.9) << "\" font-size=\"" << num(small)
      << "\" fill=\"#555860\">" << esc(p.y_label) << "</text>\n";
    y += small * 1.3;
  }
  // Ranges.
  double dx0 = INFINITY, dx1 = -INFINITY, dy0 = INFINITY, dy1 = -INFINITY;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        dx0 = std::min(dx0, double(s.x[i]));
        dx1 = std::max(dx1, double(s.x[i]));
        dy0 = std::min(dy0, double(s.y[i]));
        dy1 = std::max(dy1, double(s.y[i]));
      }
  const bool data = dx0 <= dx1;
  double ax0 = std::isfinite(p.x_min) ? p.x_min : (data ? dx0 : 0), ax1 = std::isfinite(p.x_max) ? p.x_max : (data ? dx1 : 1);
  double ay0 = std::isfinite(p.y_min) ? p.y_min : (data ? dy0 - 0.08 * (dy1 - dy0) : 0);
  double ay1 = std::isfinite(p.y_max) ? p.y_max : (data ? dy1 + 0.08 * (dy1 - dy0) : 1);
  widen(ax0, ax1);
  widen(ay0, ay1);
  // The renderer's tick density: a y tick every 2.6 small text heights, an x tick every 5.5.
  const double top = y + small * 0.3, bottom = y0 + h - pad - small * 2.45;
  double ystep = 0, xstep = 0;
  const auto yt = ticks(ay0, ay1, std::clamp(static_cast<int>((bottom - top) / (small * 2.6)), 2, 8), ystep);
  double label_w = 0;
  for (const double v : yt) label_w = std::max(label_w, 0.56 * small * static_cast<double>(label(v, ystep).size()));
  const double left = x0 + pad + label_w + fs * 0.4, right = x0 + w - pad - fs * 0.6;
  if (bottom - top < 8 || right - left < 8) {
    o << "</g>\n";
    return;
  }
  const auto xt = ticks(ax0, ax1, std::clamp(static_cast<int>((right - left) / (small * 5.5)), 2, 10), xstep);
  auto px = [&](double v) { return left + (v - ax0) / (ax1 - ax0) * (right - left); };
  auto py = [&](double v) { return bottom - (v - ay0) / (ay1 - ay0) * (bottom - top); };
  for (const double v : yt) {
    o << "<line x1=\"" << num(left) << "\" y1=\"" << num(py(v)) << "\" x2=\"" << num(right) << "\" y2=\"" << num(py(v))
      << "\" stroke=\"#000000\" stroke-opacity=\"" << (v == 0.0 ? "0.25" : "0.1") << "\"/>\n";
    o << "<text x=\"" << num(left - fs * 0.3) << "\" y=\"" << num(py(v) + small * 0.35) << "\" font-size=\"" << num(small)
      << "\" text-anchor=\"end\" fill=\"#555860\">" << label(v, ystep) << "</text>\n";
  }
  for (const double v : xt) {
    o << "<line x1=\"" << num(px(v)) << "\" y1=\"" << num(top) << "\" x2=\"" << num(px(v)) << "\" y2=\"" << num(bottom)
      << "\" stroke=\"#000000\" stroke-opacity=\"0.1\"/>\n";
    o << "<text x=\"" << num(px(v)) << "\" y=\"" << num(bottom + small * 1.2) << "\" font-size=\"" << num(small)
      << "\" text-anchor=\"middle\" fill=\"#555860\">" << label(v, xstep) << "</text>\n";
  }
  o << "<text x=\"" << num(0.5 * (left + right)) << "\" y=\"" << num(bottom + small * 2.4) << "\" font-size=\""
    << num(small) << "\" text-anchor=\"middle\" fill=\"#555860\">" << esc(p.x_label) << "</text>\n";
  o << "<path d=\"M" << num(left) << " " << num(top) << "V" << num(bottom) << "H" << num(right)
    << "\" fill=\"none\" stroke=\"#3c3e46\"/>\n";
  o << "<clipPath id=\"c" << id << "\"><rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\""
    << num(right - left) << "\" height=\"" << num(bottom - top) << "\"/></clipPath>\n";
  o << "<g clip-path=\"url(#c" << id << ")\" fill=\"none\" stroke-linejoin=\"round\">\n";
  for (const auto& s : p.series) {
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        o << "<polyline points=\"" << pts << "\" stroke=\"" << colour(s.color_rgba) << "\" stroke-width=\""
          << num(s.width_px) << "\"" << (s.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
      pts.clear();
    };
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts += (pts.empty() ? "" : " ") + num(px(s.x[i])) + "," + num(py(s.y[i]));
    }
    flush();
  }
  o << "</g>\n";
  if (!data && !p.no_data_text.empty())
    o << "<text x=\"" << num(0.5 * (left + right)) << "\" y=\"" << num(0.5 * (top + bottom)) << "\" font-size=\""
      << num(fs) << "\" text-anchor=\"middle\" fill=\"#555860\">" << esc(p.no_data_text) << "</text>\n";
  o << "</g>\n";
}

}  // namespace

std::string plotsSvg(const std::vector<render::PlotPanel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px
    << "\" height=\"" << height_px << "\" viewBox=\"0 0 " << width_px << " " << height_px << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (!title.empty())
    o << "<text x=\"" << num(font_px * 0.8) << "\" y=\"" << num(font_px * 1.4) << "\" font-family=\"DejaVu Sans, Arial, "
      << "sans-serif\" font-size=\"" << num(font_px) << "\" fill=\"#191b20\">" << esc(title) << "</text>\n";
  int id = 0;
  for (const auto& p : panels) panel(o, p, font_px, id++);
  o << "</svg>\n";
  return o.str();
}

}  // namespace ccsim::sim
