#include "ccsim/figures/plot_svg.hpp"

#include <cstdio>
#include <sstream>

#include "ccsim/figures/vector_figure.hpp"
#include "ccsim/plot/svg_text.hpp"

namespace ccsim::figures {
namespace {

constexpr auto esc = plot::svgEscape;
constexpr auto num = plot::svgNumber;

// Opacity and corner radius as short as they are ("0.25", "0.1", "6").
std::string shortNum(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string colour(const vector::Rgb& c) {
  char b[32];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
  return b;
}

const char* anchor(vector::Anchor a) {
  switch (a) {
    case vector::Anchor::Middle: return " text-anchor=\"middle\"";
    case vector::Anchor::End: return " text-anchor=\"end\"";
    case vector::Anchor::Start: break;
  }
  return "";
}

void text(std::ostringstream& o, const vector::Text& t) {
  o << "<text x=\"" << num(t.x) << "\" y=\"" << num(t.y) << "\" font-size=\"" << num(t.size) << "\""
    << anchor(t.anchor) << " fill=\"" << colour(t.fill) << "\">" << esc(t.text) << "</text>\n";
}

void line(std::ostringstream& o, const vector::Line& l) {
  o << "<line x1=\"" << num(l.x1) << "\" y1=\"" << num(l.y1) << "\" x2=\"" << num(l.x2) << "\" y2=\"" << num(l.y2)
    << "\" stroke=\"" << colour(l.stroke) << "\"";
  if (l.width > 0) o << " stroke-width=\"" << num(l.width) << "\"";
  if (l.opacity < 1) o << " stroke-opacity=\"" << shortNum(l.opacity) << "\"";
  o << (l.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
}

void panel(std::ostringstream& o, const vector::Panel& p, int id) {
  o << "<g font-family=\"DejaVu Sans, Arial, sans-serif\">\n";
  o << "<rect x=\"" << num(p.frame.x) << "\" y=\"" << num(p.frame.y) << "\" width=\"" << num(p.frame.width)
    << "\" height=\"" << num(p.frame.height) << "\" rx=\"" << shortNum(p.corner_radius) << "\" fill=\""
    << colour(p.frame_fill) << "\" stroke=\"" << colour(p.frame_stroke) << "\"/>\n";
  for (const auto& m : p.marks) {
    if (const auto* t = std::get_if<vector::Text>(&m)) text(o, *t);
    if (const auto* l = std::get_if<vector::Line>(&m)) line(o, *l);
  }
  if (!p.plotted) {
    o << "</g>\n";
    return;
  }
  const auto& a = p.plot;
  o << "<path d=\"M" << num(a.left) << " " << num(a.top) << "V" << num(a.bottom) << "H" << num(a.right)
    << "\" fill=\"none\" stroke=\"" << colour(p.axis_stroke) << "\"/>\n";
  o << "<clipPath id=\"c" << id << "\"><rect x=\"" << num(a.left) << "\" y=\"" << num(a.top) << "\" width=\""
    << num(a.right - a.left) << "\" height=\"" << num(a.bottom - a.top) << "\"/></clipPath>\n";
  o << "<g clip-path=\"url(#c" << id << ")\" fill=\"none\" stroke-linejoin=\"round\">\n";
  for (const auto& pl : p.polylines) {
    o << "<polyline points=\"";
    for (std::size_t i = 0; i < pl.points.size(); ++i)
      o << (i == 0 ? "" : " ") << num(pl.points[i].first) << "," << num(pl.points[i].second);
    o << "\" stroke=\"" << colour(pl.stroke) << "\" stroke-width=\"" << num(pl.width) << "\""
      << (pl.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n";
  }
  o << "</g>\n";
  if (p.has_no_data) text(o, p.no_data);
  o << "</g>\n";
}

}  // namespace

std::string plotsSvg(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title) {
  const vector::Figure f = vector::layoutFigure(panels, width_px, height_px, font_px, title);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.width_px
    << "\" height=\"" << f.height_px << "\" viewBox=\"0 0 " << f.width_px << " " << f.height_px << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"" << colour(f.background) << "\"/>\n";
  if (f.has_title)
    o << "<text x=\"" << num(f.title.x) << "\" y=\"" << num(f.title.y) << "\" font-family=\"DejaVu Sans, Arial, "
      << "sans-serif\" font-size=\"" << num(f.title.size) << "\" fill=\"" << colour(f.title.fill) << "\">"
      << esc(f.title.text) << "</text>\n";
  int id = 0;
  for (const auto& p : f.panels) panel(o, p, id++);
  o << "</svg>\n";
  return o.str();
}

}  // namespace ccsim::figures
