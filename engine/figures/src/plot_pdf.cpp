#include "ccsim/figures/plot_pdf.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

#include <zlib.h>

#include "ccsim/figures/vector_figure.hpp"
#include "truetype.hpp"

namespace ccsim::figures {
namespace {

// WinAnsi codes 0x80..0x9F as Unicode (0: undefined); 0xA0..0xFF are Latin-1's own.
constexpr std::uint16_t kWinAnsi80[32] = {
    0x20AC, 0,      0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160,
    0x2039, 0x0152, 0,      0x017D, 0,      0,      0x2018, 0x2019, 0x201C, 0x201D, 0x2022,
    0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0,      0x017E, 0x0178};

// Unicode code points of UTF-8 `s`; a malformed byte is U+FFFD.
std::vector<std::uint32_t> decodeUtf8(std::string_view s) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const int n = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    std::uint32_t cp = n == 0 ? b : n == 1 ? (b & 0x1Fu) : n == 2 ? (b & 0x0Fu) : (b & 0x07u);
    bool ok = n >= 0 && i + static_cast<std::size_t>(n) < s.size();
    for (int k = 1; ok && k <= n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      ok = (c >> 6) == 0x2;
      cp = (cp << 6) | (c & 0x3Fu);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

// `s` in WinAnsiEncoding: printable ASCII as it is, Latin-1 and the WinAnsi extras mapped, anything else '?'.
std::string winAnsi(std::string_view s) {
  std::string out;
  for (const std::uint32_t cp : decodeUtf8(s)) {
    char c = '?';
    if (cp >= 0x20 && cp <= 0x7E) c = static_cast<char>(cp);
    else if (cp >= 0xA0 && cp <= 0xFF) c = static_cast<char>(static_cast<unsigned char>(cp));
    else
      for (std::size_t k = 0; k < 32; ++k)
        if (kWinAnsi80[k] != 0 && kWinAnsi80[k] == cp) c = static_cast<char>(static_cast<unsigned char>(0x80 + k));
    out += c;
  }
  return out;
}

// The Unicode character of WinAnsi code b (32..255; 0 where WinAnsi defines none).
std::uint32_t unicodeOf(unsigned char b) {
  if (b >= 0x80 && b <= 0x9F) return kWinAnsi80[b - 0x80];
  return b == 0x7F ? 0 : b;
}

// The embedded font's side of the PDF: the advance of every WinAnsi code (1/1000 em, the PDF's /Widths, which the
// anchored text is placed with), and the glyphs the figure's text uses (the subset embedded).
struct FontUse {
  explicit FontUse(const TrueTypeFont& f) : font(f) {
    for (int b = 32; b <= 255; ++b) {
      const std::uint32_t cp = unicodeOf(static_cast<unsigned char>(b));
      widths[b - 32] = cp == 0 ? 0 : static_cast<int>(std::lround(1000.0 * f.advance(f.glyph(cp)) / f.unitsPerEm()));
    }
  }
  double width(std::string_view s) {
    double w = 0;
    for (const char c : s) {
      const auto b = static_cast<unsigned char>(c);
      if (b < 32) continue;
      w += widths[b - 32];
      glyphs.insert(font.glyph(unicodeOf(b)));
    }
    return w;
  }
  const TrueTypeFont& font;
  int widths[224] = {};
  std::set<int> glyphs;
};

// A PDF literal string: ( ) \ escaped, bytes outside printable ASCII as octal, so the file stays 7-bit.
std::string literal(std::string_view s) {
  std::string o = "(";
  for (const char c : s) {
    const auto b = static_cast<unsigned char>(c);
    if (c == '(' || c == ')' || c == '\\') {
      o += '\\';
      o += c;
    } else if (b < 0x20 || b > 0x7E) {
      char e[8];
      std::snprintf(e, sizeof e, "\\%03o", b);
      o += e;
    } else {
      o += c;
    }
  }
  return o + ")";
}

// A UTF-16BE text string (for a /Title beyond ASCII): any character, exactly.
std::string utf16(std::string_view s) {
  std::string o = "<FEFF";
  char b[8];
  for (std::uint32_t cp : decodeUtf8(s)) {
    if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) cp = 0xFFFD;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      std::snprintf(b, sizeof b, "%04X", 0xD800u + (cp >> 10));
      o += b;
      cp = 0xDC00u + (cp & 0x3FFu);
    }
    std::snprintf(b, sizeof b, "%04X", cp);
    o += b;
  }
  return o + ">";
}

// A number with at most 2 decimals, trailing zeros dropped ("12.5", "3", "-0.25").
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s(b);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string colour(const vector::Rgb& c) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4g %.4g %.4g", c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  return b;
}

class Content {
 public:
  Content(double height_pt, std::vector<double>& alphas, FontUse& font) : h_(height_pt), alphas_(alphas), font_(font) {}
  std::string& str() { return o_; }

  void text(const vector::Text& t) {
    const std::string s = winAnsi(t.text);
    const double w = font_.width(s) * t.size / 1000.0;
    const double x = t.anchor == vector::Anchor::End ? t.x - w : t.anchor == vector::Anchor::Middle ? t.x - 0.5 * w : t.x;
    o_ += colour(t.fill) + " rg BT /F1 " + num(t.size) + " Tf " + num(x) + " " + num(h_ - t.y) + " Td " + literal(s) +
          " Tj ET\n";
  }

  void line(const vector::Line& l) {
    o_ += "q " + state(l.stroke, l.width > 0 ? l.width : 1.0, l.opacity, l.dashed) + num(l.x1) + " " + num(h_ - l.y1) +
          " m " + num(l.x2) + " " + num(h_ - l.y2) + " l S Q\n";
  }

  void polyline(const vector::Polyline& p) {
    o_ += "q " + state(p.stroke, p.width, 1.0, p.dashed) + "\n";
    for (std::size_t i = 0; i < p.points.size(); ++i)
      o_ += num(p.points[i].first) + " " + num(h_ - p.points[i].second) + (i == 0 ? " m\n" : " l\n");
    o_ += "S Q\n";
  }

  // The panel's frame: a rectangle with round corners of `r`, filled and stroked (1 pt).
  void frame(const vector::Rect& f, double radius, const vector::Rgb& fill, const vector::Rgb& stroke) {
    const double x0 = f.x, x1 = f.x + f.width, y0 = h_ - f.y - f.height, y1 = h_ - f.y;
    const double r = std::max(0.0, std::min({radius, 0.5 * f.width, 0.5 * f.height})), k = 0.5523 * r;
    auto pt = [&](double x, double y) { return num(x) + " " + num(y) + " "; };
    o_ += "q " + colour(fill) + " rg " + colour(stroke) + " RG 1 w\n" + pt(x0 + r, y0) + "m " + pt(x1 - r, y0) + "l " +
          pt(x1 - r + k, y0) + pt(x1, y0 + r - k) + pt(x1, y0 + r) + "c " + pt(x1, y1 - r) + "l " + pt(x1, y1 - r + k) +
          pt(x1 - r + k, y1) + pt(x1 - r, y1) + "c " + pt(x0 + r, y1) + "l " + pt(x0 + r - k, y1) + pt(x0, y1 - r + k) +
          pt(x0, y1 - r) + "c " + pt(x0, y0 + r) + "l " + pt(x0, y0 + r - k) + pt(x0 + r - k, y0) + pt(x0 + r, y0) +
          "c h B Q\n";
  }

  void axes(const vector::Edges& a, const vector::Rgb& stroke) {
    o_ += "q " + colour(stroke) + " RG 1 w " + num(a.left) + " " + num(h_ - a.top) + " m " + num(a.left) + " " +
          num(h_ - a.bottom) + " l " + num(a.right) + " " + num(h_ - a.bottom) + " l S Q\n";
  }

  void beginClip(const vector::Edges& a) {
    o_ += "q " + num(a.left) + " " + num(h_ - a.bottom) + " " + num(a.right - a.left) + " " + num(a.bottom - a.top) +
          " re W n 1 j\n";
  }
  void endClip() { o_ += "Q\n"; }

 private:
  std::string state(const vector::Rgb& c, double w, double alpha, bool dashed) {
    std::string s = colour(c) + " RG " + num(w) + " w ";
    if (dashed) s += "[6 4] 0 d ";
    if (alpha < 1) {
      const auto i = static_cast<std::size_t>(std::find(alphas_.begin(), alphas_.end(), alpha) - alphas_.begin());
      if (i == alphas_.size()) alphas_.push_back(alpha);
      s += "/A" + std::to_string(i) + " gs ";
    }
    return s;
  }

  double h_;
  std::vector<double>& alphas_;
  FontUse& font_;
  std::string o_;
};

// A subset's PDF name: six capital letters from its glyphs (ISO 32000-1, 9.6.4), '+', the font's name.
std::string subsetName(const TrueTypeFont& f, const std::set<int>& glyphs) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (const int g : glyphs) h = (h ^ static_cast<std::uint64_t>(g)) * 1099511628211ull;
  std::string tag;
  for (int i = 0; i < 6; ++i, h /= 26) tag += static_cast<char>('A' + h % 26);
  return tag + "+" + f.postScriptName();
}

// The font program, deflated (zlib, level 9: the same bytes every time).
std::string deflate(const std::string& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                static_cast<uLong>(data.size()), 9) != Z_OK)
    throw std::runtime_error("cannot compress the PDF's font");
  out.resize(size);
  return out;
}

// The font's dictionary, descriptor and program (objects 4, 7 and 8): a TrueType subset, WinAnsiEncoding, its
// /Widths those the text was placed with.
std::vector<std::string> fontObjects(const FontUse& use) {
  const TrueTypeFont& f = use.font;
  const std::string name = subsetName(f, use.glyphs);
  const double k = 1000.0 / f.unitsPerEm();
  auto scaled = [&](int v) { return std::to_string(std::lround(v * k)); };
  std::string widths;
  for (int i = 0; i < 224; ++i) widths += (i ? " " : "") + std::to_string(use.widths[i]);
  const std::string program = f.subset(use.glyphs), packed = deflate(program);
  const auto& b = f.bbox();
  return {"<< /Type /Font /Subtype /TrueType /BaseFont /" + name + " /FirstChar 32 /LastChar 255 /Widths [" + widths +
              "] /FontDescriptor 7 0 R /Encoding /WinAnsiEncoding >>",
          "<< /Type /FontDescriptor /FontName /" + name + " /Flags 32 /FontBBox [" + scaled(b[0]) + " " + scaled(b[1]) +
              " " + scaled(b[2]) + " " + scaled(b[3]) + "] /ItalicAngle 0 /Ascent " + scaled(f.ascent()) +
              " /Descent " + scaled(f.descent()) + " /CapHeight " + scaled(f.capHeight()) +
              " /StemV 80 /FontFile2 8 0 R >>",
          "<< /Length " + std::to_string(packed.size()) + " /Length1 " + std::to_string(program.size()) +
              " /Filter /FlateDecode >>\nstream\n" + packed + "\nendstream"};
}

}  // namespace

std::string plotsPdf(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title, const std::string& font_path) {
  const vector::Figure f = vector::layoutFigure(panels, width_px, height_px, font_px, title);
  std::vector<double> alphas;  // the stroke opacities used, each an ExtGState /A<i>
  const TrueTypeFont font(font_path);
  FontUse use(font);
  Content c(f.height_px, alphas, use);
  c.str() += colour(f.background) + " rg 0 0 " + std::to_string(f.width_px) + " " + std::to_string(f.height_px) +
             " re f 4 M\n";
  if (f.has_title) c.text(f.title);
  for (const auto& p : f.panels) {
    c.frame(p.frame, p.corner_radius, p.frame_fill, p.frame_stroke);
    for (const auto& m : p.marks) {
      if (const auto* t = std::get_if<vector::Text>(&m)) c.text(*t);
      if (const auto* l = std::get_if<vector::Line>(&m)) c.line(*l);
    }
    if (!p.plotted) continue;
    c.axes(p.plot, p.axis_stroke);
    c.beginClip(p.plot);
    for (const auto& pl : p.polylines) c.polyline(pl);
    c.endClip();
    if (p.has_no_data) c.text(p.no_data);
  }

  std::string gstates;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, " /A%zu << /Type /ExtGState /CA %.4g >>", i, alphas[i]);
    gstates += b;
  }
  const std::string& content = c.str();
  const bool ascii = std::all_of(title.begin(), title.end(), [](char ch) { return ch >= 0x20 && ch < 0x7F; });
  const std::vector<std::string> font_objects = fontObjects(use);
  const std::vector<std::string> objects{
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + std::to_string(f.width_px) + " " + std::to_string(f.height_px) +
          "] /Resources << /Font << /F1 4 0 R >> /ExtGState <<" + gstates + " >> >> /Contents 5 0 R >>",
      font_objects[0],
      "<< /Length " + std::to_string(content.size()) + " >>\nstream\n" + content + "\nendstream",
      "<< /Producer (ccsim)" + (title.empty() ? std::string() : " /Title " + (ascii ? literal(title) : utf16(title))) +
          " >>",
      font_objects[1],
      font_objects[2]};
  // A binary comment after the header marks the file as binary for transfer tools (PDF 1.4, 7.5.2).
  std::string pdf = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (const std::size_t o : offsets) {
    char b[32];
    std::snprintf(b, sizeof b, "%010zu 00000 n \n", o);
    pdf += b;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R /Info 6 0 R >>\nstartxref\n" +
         std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

}  // namespace ccsim::figures
