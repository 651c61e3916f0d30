#include "plot_draw.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccsim::render::detail {
namespace {

ImU32 rgba(const std::array<float, 4>& c, float alpha_scale = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3] * alpha_scale));
}

struct Theme {
  ImU32 background, border, text, dim, grid, axis;
};

Theme themeFor(plot::Theme t) {
  if (t == plot::Theme::Light)
    return {IM_COL32(255, 255, 255, 255), IM_COL32(200, 202, 208, 255), IM_COL32(25, 27, 32, 255),
            IM_COL32(85, 88, 96, 255),    IM_COL32(0, 0, 0, 26),        IM_COL32(60, 62, 70, 255)};
  return {IM_COL32(12, 14, 20, 200),    IM_COL32(255, 255, 255, 40), IM_COL32(236, 238, 244, 255),
          IM_COL32(178, 184, 196, 255), IM_COL32(255, 255, 255, 30), IM_COL32(255, 255, 255, 120)};
}

// Along a polyline, dashes of `on` px with gaps of `off` px.
void dashedPolyline(ImDrawList& dl, const std::vector<ImVec2>& pts, ImU32 col, float width, float on, float off) {
  float phase = 0.0f;  // distance into the current on+off period
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const ImVec2 a = pts[i - 1], b = pts[i];
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::sqrt(dx * dx + dy * dy);
    float pos = 0.0f;
    while (pos < len) {
      const bool drawing = phase < on;
      const float left = drawing ? on - phase : on + off - phase;
      const float step = std::min(left, len - pos);
      if (drawing) {
        const float t0 = pos / len, t1 = (pos + step) / len;
        dl.AddLine(ImVec2(a.x + dx * t0, a.y + dy * t0), ImVec2(a.x + dx * t1, a.y + dy * t1), col, width);
      }
      pos += step;
      phase += step;
      if (phase >= on + off) phase -= on + off;
    }
  }
}

// A polyline, with its tall reversals drawn to their tips. ImGui joins every vertex by its averaged normal, a miter
// capped at 10x: at a near reversal (a turn of more than ~168 degrees, where the normals almost cancel) both edges of
// the stroke close in on the tip, so a one-sample spike is drawn as a wedge whose upper part vanishes and the spike
// stops short of its value (fig5b's 8.04 N touch would show as 6.9 N). There, the long segments beside the tip are
// drawn again as plain lines and the tip as a dot of the line's width, like SVG's round joins. Everywhere else
// (smooth curves, reversals a few pixels tall) the polyline is ImGui's stroke alone.
void strokeWithRoundTurns(ImDrawList& dl, const std::vector<ImVec2>& pts, ImU32 col, float width) {
  dl.AddPolyline(pts.data(), static_cast<int>(pts.size()), col, ImDrawFlags_None, width);
  const float tall = 3.0f * std::max(1.0f, width);
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const float ax = pts[i].x - pts[i - 1].x, ay = pts[i].y - pts[i - 1].y;
    const float bx = pts[i + 1].x - pts[i].x, by = pts[i + 1].y - pts[i].y;
    const float la = std::sqrt(ax * ax + ay * ay), lb = std::sqrt(bx * bx + by * by);
    if (!(la > 0 && lb > 0) || (ax * bx + ay * by) > -0.98f * la * lb || std::max(la, lb) < tall) continue;
    if (la >= tall) dl.AddLine(pts[i - 1], pts[i], col, width);
    if (lb >= tall) dl.AddLine(pts[i], pts[i + 1], col, width);
    dl.AddCircleFilled(pts[i], 0.5f * width, col, 8);
  }
}

}  // namespace

namespace {

// One panel's drawing: its list, font, theme and text sizes, and the text it draws.
struct Painter {
  ImDrawList& dl;
  ImFont* font;
  const plot::Panel& p;
  Theme th;
  float fs, small, pad;  // text size, tick labels, inner margin
  ImVec2 p0, p1;         // the panel's corners

  ImVec2 textSize(float size, const std::string& s) const {
    return font->CalcTextSizeA(size, 1e9f, 0.0f, s.c_str(), s.c_str() + s.size());
  }
  void text(float size, ImVec2 at, ImU32 col, const std::string& s) const {
    dl.AddText(font, size, ImVec2(std::round(at.x), std::round(at.y)), col, s.c_str(), s.c_str() + s.size());
  }

  // The title row, then the legend (wrapping), then the y label; returns the height below them.
  float header() const {
    float y = p0.y + pad;
    if (!p.title.empty()) {
      text(fs, ImVec2(p0.x + pad, y), th.text, p.title);
      y += fs * 1.2f;
    }
    const float swatch = fs * 1.4f;
    float x = p0.x + pad;
    bool any = false;
    for (const auto& s : p.series) {
      if (s.label.empty()) continue;
      const float w = swatch + fs * 0.35f + textSize(small, s.label).x + fs * 0.9f;
      if (any && x + w > p1.x - pad) {
        x = p0.x + pad;
        y += small * 1.25f;
      }
      const float cy = y + small * 0.55f;
      if (s.dashed)
        dashedPolyline(dl, {ImVec2(x, cy), ImVec2(x + swatch, cy)}, rgba(s.color_rgba), s.width_px, 5, 3);
      else
        dl.AddLine(ImVec2(x, cy), ImVec2(x + swatch, cy), rgba(s.color_rgba), std::max(2.0f, s.width_px));
      text(small, ImVec2(x + swatch + fs * 0.35f, y), th.dim, s.label);
      x += w;
      any = true;
    }
    if (any) y += small * 1.35f;
    if (!p.y_label.empty()) {
      text(small, ImVec2(p0.x + pad, y), th.dim, p.y_label);
      y += small * 1.3f;
    }
    return y;
  }
};

using plot::Window;

// The plot area in pixels and the data window it maps.
struct Area {
  float left, right, top, bottom;
  Window w;
  float sx(double v) const { return static_cast<float>(left + (v - w.x0) / (w.x1 - w.x0) * (right - left)); }
  float sy(double v) const { return static_cast<float>(bottom - (v - w.y0) / (w.y1 - w.y0) * (bottom - top)); }
};

// The grid, the tick labels, the zero line, the axes and the x label.
void drawAxes(const Painter& pt, const Area& a, const std::vector<double>& yt, double y_step,
              const std::vector<double>& xt, double x_step) {
  const Theme& th = pt.th;
  ImDrawList& dl = pt.dl;
  for (double v : yt) {
    const float py = std::round(a.sy(v)) + 0.5f;
    dl.AddLine(ImVec2(a.left, py), ImVec2(a.right, py), th.grid, 1.0f);
    const std::string s = plot::tickLabel(v, y_step);
    pt.text(pt.small, ImVec2(a.left - pt.fs * 0.3f - pt.textSize(pt.small, s).x, py - pt.small * 0.5f), th.dim, s);
  }
  for (double v : xt) {
    const float px = std::round(a.sx(v)) + 0.5f;
    dl.AddLine(ImVec2(px, a.top), ImVec2(px, a.bottom), th.grid, 1.0f);
    dl.AddLine(ImVec2(px, a.bottom), ImVec2(px, a.bottom + pt.fs * 0.25f), th.axis, 1.0f);
    const std::string s = plot::tickLabel(v, x_step);
    pt.text(pt.small, ImVec2(px - pt.textSize(pt.small, s).x * 0.5f, a.bottom + pt.fs * 0.3f), th.dim, s);
  }
  if (a.w.y0 < 0 && a.w.y1 > 0) {  // the zero line, a little stronger than the grid
    const float py = std::round(a.sy(0.0)) + 0.5f;
    dl.AddLine(ImVec2(a.left, py), ImVec2(a.right, py), th.grid, 1.5f);
  }
  dl.AddLine(ImVec2(a.left, a.bottom), ImVec2(a.right, a.bottom), th.axis, 1.0f);
  dl.AddLine(ImVec2(a.left, a.top), ImVec2(a.left, a.bottom), th.axis, 1.0f);
  if (!pt.p.x_label.empty()) {
    const float w = pt.textSize(pt.small, pt.p.x_label).x;
    pt.text(pt.small, ImVec2((a.left + a.right) * 0.5f - w * 0.5f, pt.p1.y - pt.pad - pt.small * 1.05f), th.dim,
            pt.p.x_label);
  }
}

// One series as polylines broken at its non-finite points. A dense series keeps per pixel column its first, lowest,
// highest and last point (the envelope stays, spikes too).
void drawSeries(ImDrawList& dl, const plot::Series& s, const Area& a, std::vector<ImVec2>& run) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  const ImU32 col = rgba(s.color_rgba);
  auto flush = [&] {
    if (run.size() >= 2) {
      if (s.dashed)
        dashedPolyline(dl, run, col, s.width_px, 9.0f, 6.0f);
      else
        strokeWithRoundTurns(dl, run, col, s.width_px);
    } else if (run.size() == 1) {
      dl.AddCircleFilled(run[0], s.width_px, col);
    }
    run.clear();
  };
  int column = -1 << 30;
  float cmin = 0, cmax = 0, cfirst = 0, clast = 0;
  std::size_t in_column = 0;
  auto emitColumn = [&] {
    if (in_column == 0) return;
    const float cx = static_cast<float>(column) + 0.5f;
    run.emplace_back(cx, cfirst);
    if (in_column > 1) {
      const bool rising = clast < cfirst;  // screen y grows downwards
      run.emplace_back(cx, rising ? cmax : cmin);
      run.emplace_back(cx, rising ? cmin : cmax);
      run.emplace_back(cx, clast);
    }
    in_column = 0;
  };
  const bool dense = n > static_cast<std::size_t>(2 * (a.right - a.left));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      emitColumn();
      flush();
      continue;
    }
    const float px = a.sx(s.x[i]), py = a.sy(s.y[i]);
    if (!dense) {
      run.emplace_back(px, py);
      continue;
    }
    const int c = static_cast<int>(std::floor(px));
    if (c != column) {
      emitColumn();
      column = c;
      cfirst = cmin = cmax = py;
    }
    cmin = std::min(cmin, py);
    cmax = std::max(cmax, py);
    clast = py;
    ++in_column;
  }
  emitColumn();
  flush();
}

}  // namespace

void drawPlot(ImDrawList& dl, ImFont* font, float font_px, const plot::Panel& p) {
  const float fs = font_px * p.font_scale;
  const Painter pt{dl, font, p, themeFor(p.theme), fs, fs * 0.86f, std::round(fs * 0.55f),
                   ImVec2(p.x_px, p.y_px), ImVec2(p.x_px + p.width_px, p.y_px + p.height_px)};
  const float small = pt.small, pad = pt.pad;
  dl.AddRectFilled(pt.p0, pt.p1, pt.th.background, 6.0f);
  dl.AddRect(pt.p0, pt.p1, pt.th.border, 6.0f);
  dl.PushClipRect(pt.p0, pt.p1, true);
  const float y = pt.header();
  const Window w = plot::dataWindow(p);

  // Plot area: left margin fits the widest y tick label.
  const float x_label_h = p.x_label.empty() ? 0.0f : small * 1.2f;
  const float bottom = pt.p1.y - pad - x_label_h - small * 1.25f;
  const float top = y + small * 0.3f;
  const float avail_h = bottom - top;
  const int y_target = std::clamp(static_cast<int>(avail_h / (small * 2.6f)), 2, 8);
  const auto yt = plot::niceTicks(w.y0, w.y1, y_target);
  const double y_step = yt.size() >= 2 ? yt[1] - yt[0] : (w.y1 - w.y0);
  float label_w = 0.0f;
  for (double v : yt) label_w = std::max(label_w, pt.textSize(small, plot::tickLabel(v, y_step)).x);
  const float left = pt.p0.x + pad + label_w + fs * 0.4f;
  const float right = pt.p1.x - pad - fs * 0.6f;
  if (!(right - left > 8.0f) || !(avail_h > 8.0f)) {
    dl.PopClipRect();
    return;
  }
  const Area area{left, right, top, bottom, w};
  if (!w.has_data) {  // no ticks for an empty panel: only the frame and the message
    dl.AddLine(ImVec2(left, bottom), ImVec2(right, bottom), pt.th.axis, 1.0f);
    dl.AddLine(ImVec2(left, top), ImVec2(left, bottom), pt.th.axis, 1.0f);
    const float tw = pt.textSize(fs, p.no_data_text).x;
    pt.text(fs, ImVec2((left + right) * 0.5f - tw * 0.5f, (top + bottom) * 0.5f - fs * 0.5f), pt.th.dim,
            p.no_data_text);
    dl.PopClipRect();
    return;
  }
  const int x_target = std::clamp(static_cast<int>((right - left) / (small * 5.5f)), 2, 10);
  const auto xt = plot::niceTicks(w.x0, w.x1, x_target);
  const double x_step = xt.size() >= 2 ? xt[1] - xt[0] : (w.x1 - w.x0);
  drawAxes(pt, area, yt, y_step, xt, x_step);

  dl.PushClipRect(ImVec2(left, top - 1), ImVec2(right + 1, bottom + 1), true);
  std::vector<ImVec2> run;
  for (const auto& s : p.series) drawSeries(dl, s, area, run);
  if (std::isfinite(p.cursor_x) && p.cursor_x >= w.x0 && p.cursor_x <= w.x1) {
    const float px = std::round(area.sx(p.cursor_x)) + 0.5f;
    dl.AddLine(ImVec2(px, top), ImVec2(px, bottom), pt.th.axis, 1.0f);
  }
  dl.PopClipRect();
  dl.PopClipRect();
}

}  // namespace ccsim::render::detail
