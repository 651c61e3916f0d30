#include "ccsim/campaign/svg.hpp"

#include <algorithm>
#include <cmath>

#include "ccsim/plot/plot.hpp"
#include "ccsim/plot/svg_text.hpp"

namespace ccsim::campaign {
namespace {

constexpr double kW = 640, kH = 420, kL = 70, kR = 20, kT = 40, kB = 60;  // size and margins (px)

constexpr auto num = plot::svgNumber;
constexpr auto escape = plot::svgEscape;

struct Axis {
  double lo = 0, hi = 1;
  void fit(const std::vector<double>& v) {
    if (v.empty()) return;
    lo = *std::min_element(v.begin(), v.end());
    hi = *std::max_element(v.begin(), v.end());
    if (hi - lo <= 1e-300 * std::max(1.0, std::fabs(lo))) {  // one value: a unit-wide window around it
      const double pad = lo == 0 ? 1.0 : std::fabs(lo) * 0.05;
      lo -= pad;
      hi += pad;
    }
  }
  // The tick rule of every figure (engine/plot): about five 1-2-5 ticks, and their step for the labels' precision.
  std::vector<double> ticks(double& step) const { return plot::niceTicks(lo, hi, 5, &step); }
};

double px(const Axis& a, double v) { return kL + (v - a.lo) / (a.hi - a.lo) * (kW - kL - kR); }
double py(const Axis& a, double v) { return kH - kB - (v - a.lo) / (a.hi - a.lo) * (kH - kT - kB); }

std::string frame(const std::string& title, const std::string& xlabel, const std::string& ylabel, const Axis& x,
                  const Axis& y) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  num(kW) + "\" height=\"" + num(kH) + "\" viewBox=\"0 0 " + num(kW) + " " + num(kH) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(kW / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" + escape(title) + "</text>\n";
  s += "<rect x=\"" + num(kL) + "\" y=\"" + num(kT) + "\" width=\"" + num(kW - kL - kR) + "\" height=\"" +
       num(kH - kT - kB) + "\" fill=\"none\" stroke=\"black\"/>\n";
  double x_step = 0, y_step = 0;
  const std::vector<double> x_ticks = x.ticks(x_step), y_ticks = y.ticks(y_step);
  for (const double t : x_ticks) {
    s += "<line x1=\"" + num(px(x, t)) + "\" y1=\"" + num(kH - kB) + "\" x2=\"" + num(px(x, t)) + "\" y2=\"" +
         num(kH - kB + 5) + "\" stroke=\"black\"/>";
    s += "<text x=\"" + num(px(x, t)) + "\" y=\"" + num(kH - kB + 18) + "\" text-anchor=\"middle\">" +
         plot::tickLabel(t, x_step) + "</text>\n";
  }
  for (const double t : y_ticks) {
    s += "<line x1=\"" + num(kL - 5) + "\" y1=\"" + num(py(y, t)) + "\" x2=\"" + num(kL) + "\" y2=\"" + num(py(y, t)) +
         "\" stroke=\"black\"/>";
    s += "<text x=\"" + num(kL - 8) + "\" y=\"" + num(py(y, t) + 4) + "\" text-anchor=\"end\">" +
         plot::tickLabel(t, y_step) + "</text>\n";
  }
  s += "<text x=\"" + num((kL + kW - kR) / 2) + "\" y=\"" + num(kH - 15) + "\" text-anchor=\"middle\">" +
       escape(xlabel) + "</text>\n";
  s += "<text x=\"16\" y=\"" + num((kT + kH - kB) / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
       num((kT + kH - kB) / 2) + ")\">" + escape(ylabel) + "</text>\n";
  return s;
}

std::string empty(const std::string& title) {
  Axis a;
  return frame(title + " (no values)", "", "", a, a) + "</svg>\n";
}

}  // namespace

std::string histogramSvg(const std::string& title, const std::string& xlabel, const std::vector<double>& v) {
  if (v.empty()) return empty(title);
  Axis x;
  x.fit(v);
  // Sturges' rule, at least 5 and at most 50 bins.
  const int bins = std::clamp(static_cast<int>(std::ceil(std::log2(static_cast<double>(v.size())))) + 1, 5, 50);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (const double d : v) {
    auto b = static_cast<int>((d - x.lo) / (x.hi - x.lo) * bins);
    ++count[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))];
  }
  Axis y;
  y.lo = 0;
  y.hi = std::max(1, *std::max_element(count.begin(), count.end())) * 1.1;
  std::string s = frame(title + " (n = " + std::to_string(v.size()) + ")", xlabel, "runs", x, y);
  const double w = (x.hi - x.lo) / bins;
  for (int b = 0; b < bins; ++b) {
    const double x0 = px(x, x.lo + w * b), x1 = px(x, x.lo + w * (b + 1));
    const double y0 = py(y, count[static_cast<std::size_t>(b)]);
    s += "<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(x1 - x0) + "\" height=\"" +
         num(py(y, 0) - y0) + "\" fill=\"#4878a8\" stroke=\"white\"/>\n";
  }
  return s + "</svg>\n";
}

std::string cdfSvg(const std::string& title, const std::string& xlabel, const std::vector<double>& values) {
  if (values.empty()) return empty(title);
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  Axis x;
  x.fit(v);
  Axis y;
  y.lo = 0;
  y.hi = 1;
  std::string s = frame(title + " (n = " + std::to_string(v.size()) + ")", xlabel, "fraction of runs <= x", x, y);
  std::string path = "M" + num(px(x, x.lo)) + "," + num(py(y, 0));
  const double n = static_cast<double>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    path += " L" + num(px(x, v[i])) + "," + num(py(y, static_cast<double>(i) / n));
    path += " L" + num(px(x, v[i])) + "," + num(py(y, static_cast<double>(i + 1) / n));
  }
  path += " L" + num(px(x, x.hi)) + "," + num(py(y, 1));
  s += "<path d=\"" + path + "\" fill=\"none\" stroke=\"#4878a8\" stroke-width=\"2\"/>\n";
  return s + "</svg>\n";
}

std::string scatterSvg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                       const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<bool>& passed) {
  if (xs.empty()) return empty(title);
  Axis x, y;
  x.fit(xs);
  y.fit(ys);
  for (Axis* a : {&x, &y}) {  // a margin, so that the extreme points are not cut by the frame
    const double pad = 0.03 * (a->hi - a->lo);
    a->lo -= pad;
    a->hi += pad;
  }
  std::string s = frame(title, xlabel, ylabel, x, y);
  for (std::size_t i = 0; i < xs.size() && i < ys.size() && i < passed.size(); ++i) {
    const double cx = px(x, xs[i]), cy = py(y, ys[i]);
    if (passed[i]) {
      s += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"4\" fill=\"none\" stroke=\"#2a9d4b\" "
           "stroke-width=\"1.5\"/>\n";
    } else {
      s += "<path d=\"M" + num(cx - 4) + "," + num(cy - 4) + " L" + num(cx + 4) + "," + num(cy + 4) + " M" +
           num(cx - 4) + "," + num(cy + 4) + " L" + num(cx + 4) + "," + num(cy - 4) +
           "\" stroke=\"#c0392b\" stroke-width=\"1.5\"/>\n";
    }
  }
  return s + "</svg>\n";
}

}  // namespace ccsim::campaign
