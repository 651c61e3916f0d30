#include "ccsim/figures/vector_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccsim::figures::vector {
namespace {

constexpr Rgb kTitleInk{25, 27, 32}, kLabelInk{85, 88, 96}, kBlack{0, 0, 0};

Rgb rgb(const std::array<float, 4>& c) {
  auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return {b(c[0]), b(c[1]), b(c[2])};
}

std::vector<double> ticks(double lo, double hi, int target, double& step) {
  return plot::niceTicks(lo, hi, target, &step);
}

std::string label(double v, double step) { return plot::tickLabel(v, step); }

Text text(double x, double y, double size, Anchor anchor, Rgb fill, std::string s) {
  return {x, y, size, anchor, fill, std::move(s)};
}

Panel layoutPanel(const plot::Panel& p, float font_px) {
  Panel out;
  const double fs = font_px * p.font_scale, small = fs * 0.86, pad = std::round(fs * 0.55);
  const double x0 = p.x_px, y0 = p.y_px, w = p.width_px, h = p.height_px;
  out.frame = {x0, y0, w, h};
  auto& m = out.marks;
  double y = y0 + pad;
  if (!p.title.empty()) {
    m.emplace_back(text(x0 + pad, y + fs * 0.85, fs, Anchor::Start, kTitleInk, p.title));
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
    m.emplace_back(Line{x, cy, x + sw, cy, rgb(s.color_rgba), std::max(2.0f, s.width_px), 1.0, s.dashed});
    m.emplace_back(text(x + sw + fs * 0.35, y + small * 0.9, small, Anchor::Start, kLabelInk, s.label));
    x += wd;
    any = true;
  }
  if (any) y += small * 1.4;
  if (!p.y_label.empty()) {
    m.emplace_back(text(x0 + pad, y + small * 0.9, small, Anchor::Start, kLabelInk, p.y_label));
    y += small * 1.3;
  }
  // The data window (engine/plot: the renderer's rule).
  const plot::Window win = plot::dataWindow(p);
  const bool data = win.has_data;
  const double ax0 = win.x0, ax1 = win.x1, ay0 = win.y0, ay1 = win.y1;
  // The renderer's tick density: a y tick every 2.6 small text heights, an x tick every 5.5.
  const double top = y + small * 0.3, bottom = y0 + h - pad - small * 2.45;
  double ystep = 0, xstep = 0;
  const auto yt = ticks(ay0, ay1, std::clamp(static_cast<int>((bottom - top) / (small * 2.6)), 2, 8), ystep);
  double label_w = 0;
  for (const double v : yt) label_w = std::max(label_w, 0.56 * small * static_cast<double>(label(v, ystep).size()));
  const double left = x0 + pad + label_w + fs * 0.4, right = x0 + w - pad - fs * 0.6;
  if (bottom - top < 8 || right - left < 8) return out;
  out.plotted = true;
  const auto xt = ticks(ax0, ax1, std::clamp(static_cast<int>((right - left) / (small * 5.5)), 2, 10), xstep);
  auto px = [&](double v) { return left + (v - ax0) / (ax1 - ax0) * (right - left); };
  auto py = [&](double v) { return bottom - (v - ay0) / (ay1 - ay0) * (bottom - top); };
  for (const double v : yt) {
    m.emplace_back(Line{left, py(v), right, py(v), kBlack, 0.0, v == 0.0 ? 0.25 : 0.1, false});
    m.emplace_back(text(left - fs * 0.3, py(v) + small * 0.35, small, Anchor::End, kLabelInk, label(v, ystep)));
  }
  for (const double v : xt) {
    m.emplace_back(Line{px(v), top, px(v), bottom, kBlack, 0.0, 0.1, false});
    m.emplace_back(text(px(v), bottom + small * 1.2, small, Anchor::Middle, kLabelInk, label(v, xstep)));
  }
  m.emplace_back(text(0.5 * (left + right), bottom + small * 2.4, small, Anchor::Middle, kLabelInk, p.x_label));
  out.plot = {left, top, right, bottom};
  for (const auto& s : p.series) {
    Polyline pl{{}, rgb(s.color_rgba), s.width_px, s.dashed};
    auto flush = [&] {
      if (!pl.points.empty()) out.polylines.push_back(pl);
      pl.points.clear();
    };
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pl.points.emplace_back(px(s.x[i]), py(s.y[i]));
    }
    flush();
  }
  if (!data && !p.no_data_text.empty()) {
    out.has_no_data = true;
    out.no_data = text(0.5 * (left + right), 0.5 * (top + bottom), fs, Anchor::Middle, kLabelInk, p.no_data_text);
  }
  return out;
}

}  // namespace

Figure layoutFigure(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                    const std::string& title) {
  Figure f;
  f.width_px = width_px;
  f.height_px = height_px;
  if (!title.empty()) {
    f.has_title = true;
    f.title = text(font_px * 0.8, font_px * 1.4, font_px, Anchor::Start, kTitleInk, title);
  }
  for (const auto& p : panels) f.panels.push_back(layoutPanel(p, font_px));
  return f;
}

}  // namespace ccsim::figures::vector
