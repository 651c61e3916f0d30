// The figures as vector files: the SVG pinned byte for byte (tests/golden/plot_svg_*.svg), and the PDF checked
// against the SVG of the same panels and against the PDF file format itself. GL-free: no renderer is started.
#include <gtest/gtest.h>
#include <sstream>
#include <set>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "ccsim/figures/plot_pdf.hpp"
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
#include <zlib.h>
#include "ccsim/figures/plot_svg.hpp"
#include "test_support.hpp"

namespace ccsim::sim {
using figures::plotsSvg;
namespace {

// The frames' font (render.font_path's default, Debian's fonts-dejavu-core): what the PDF embeds.
const std::string kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::string plotsPdf(const std::vector<plot::Panel>& panels, int w, int h, float font_px, const std::string& title) {
  return figures::plotsPdf(panels, w, h, font_px, title, kFontFile);
}

plot::Series series(const std::string& label, std::array<float, 4> rgba, float width, bool dashed, int n,
                          double t0, double t1, double (*f)(double)) {
  plot::Series s;
  s.label = label;
  s.color_rgba = rgba;
  s.width_px = width;
  s.dashed = dashed;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + (t1 - t0) * i / (n - 1);
    s.x.push_back(static_cast<float>(t));
    s.y.push_back(static_cast<float>(f(t)));
  }
  return s;
}

// Inputs that reach every branch of the layout: a title to escape, a wrapped legend with a dashed entry, a line
// broken by NaN, a fixed x window, a flat series (widened range), an empty panel (no data) and one too small to
// plot, a second font scale.
std::vector<std::vector<plot::Panel>> cases() {
  std::vector<std::vector<plot::Panel>> out;
  {
    plot::Panel p;
    p.x_px = 19;
    p.y_px = 53;
    p.width_px = 1562;
    p.height_px = 928;
    p.theme = plot::Theme::Light;
    p.title = "Contact force <F> & \"f_d\"";
    p.y_label = "F (N)";
    p.series.push_back(series("true", {0.12f, 0.47f, 0.71f, 1}, 2.0f, false, 400, 0, 20,
                              [](double t) { return t < 5 ? 0.0 : 3.0 * (1 - std::exp(-(t - 5))); }));
    p.series.push_back(series("measured (50 Hz, noisy)", {1.0f, 0.5f, 0.05f, 1}, 1.5f, false, 200, 0, 20,
                              [](double t) { return t < 5 ? 0.0 : 3.0 + 0.2 * std::sin(7 * t); }));
    p.series.push_back(series("desired f_d", {0.2f, 0.2f, 0.2f, 1}, 2.0f, true, 50, 0, 20,
                              [](double t) { return t < 5 ? NAN : 3.0; }));
    p.series.push_back(series("a fourth label, long enough to wrap the legend line", {0.5f, 0.1f, 0.6f, 1}, 2.5f,
                              false, 30, 0, 20, [](double t) { return -0.5 + 0.01 * t; }));
    p.series[0].y[200] = NAN;
    out.push_back({p});
  }
  {
    std::vector<plot::Panel> ps;
    plot::Panel a;
    a.x_px = 13;
    a.y_px = 35;
    a.width_px = 380;
    a.height_px = 220;
    a.title = "(a) EE x error";
    a.y_label = "e_x (mm)";
    a.x_min = 9;
    a.x_max = 11;
    a.font_scale = 0.9f;
    a.series.push_back(series("", {0.9f, 0.1f, 0.1f, 1}, 2.0f, false, 100, 8, 12, [](double t) { return 1e3 * std::sin(t); }));
    ps.push_back(a);
    plot::Panel flat = a;
    flat.x_px = 406;
    flat.title = "(b) flat";
    flat.x_min = flat.x_max = NAN;
    flat.series = {series("x", {0, 0, 1, 1}, 1.0f, false, 20, 0, 4, [](double) { return -2.5; })};
    ps.push_back(flat);
    plot::Panel empty = a;
    empty.y_px = 268;
    empty.title = "(c) empty";
    empty.series = {};
    empty.no_data_text = "no data yet";
    ps.push_back(empty);
    plot::Panel tiny = a;
    tiny.x_px = 406;
    tiny.y_px = 268;
    tiny.height_px = 40;
    tiny.title = "(d) too small";
    ps.push_back(tiny);
    out.push_back(ps);
  }
  return out;
}

const char* const kTitles[] = {"Figs. 4/5: contact force (true, measured) & desired force f_d", ""};
const int kSize[][2] = {{1600, 1000}, {800, 520}};
const float kFont[] = {24.0f, 16.0f};

std::filesystem::path golden(std::size_t i) {
  return std::filesystem::path(CCSIM_SOURCE_DIR) / "tests" / "golden" / ("plot_svg_" + std::to_string(i) + ".svg");
}

// The SVG writer's output, byte for byte, against golden files (what the figures in papers are made from), so a
// change to the layout (vector_figure.cpp) cannot alter it unnoticed. Regenerate with CCSIM_UPDATE_GOLDEN=1 only for
// an intended change.
TEST(PlotSvg, OutputIsPinnedByteForByte) {
  const auto cs = cases();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string svg = plotsSvg(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]);
    if (std::getenv("CCSIM_UPDATE_GOLDEN") != nullptr) {
      std::ofstream(golden(i), std::ios::binary) << svg;
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(golden(i))) << golden(i) << " is missing; regenerate with CCSIM_UPDATE_GOLDEN=1";
    EXPECT_TRUE(svg == test::readFile(golden(i))) << "case " << i << " differs from " << golden(i);
  }
}

// --- The PDF, read back by a minimal parser of its own: the file structure, and the content stream's operators. ---

struct PdfText {
  std::string bytes;  // the shown string, unescaped (WinAnsi bytes)
  double x = 0, y = 0, size = 0;
};

struct PdfPage {
  std::string content;
  std::vector<PdfText> texts;
  std::vector<std::size_t> clipped_paths;  // points of each path stroked inside a clip (the series)
  std::size_t strokes = 0;                 // every S
};

std::string between(const std::string& s, const std::string& a, const std::string& b, std::size_t from = 0) {
  const std::size_t i = s.find(a, from);
  if (i == std::string::npos) return "";
  const std::size_t j = s.find(b, i + a.size());
  return j == std::string::npos ? "" : s.substr(i + a.size(), j - i - a.size());
}

// The content stream's tokens: ( ) strings unescaped (marked by a leading '('), [ and ] alone, the rest split at
// white space.
std::vector<std::string> tokens(const std::string& c) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < c.size();) {
    const char ch = c[i];
    if (std::isspace(static_cast<unsigned char>(ch))) {
      ++i;
    } else if (ch == '(') {
      std::string s = "(";
      int depth = 1;
      for (++i; i < c.size() && depth > 0; ++i) {
        if (c[i] == '\\') {
          ++i;
          if (c[i] >= '0' && c[i] <= '7') {
            int v = 0;
            for (int k = 0; k < 3 && c[i] >= '0' && c[i] <= '7'; ++k, ++i) v = v * 8 + (c[i] - '0');
            --i;
            s += static_cast<char>(v);
          } else {
            s += c[i];
          }
        } else if (c[i] == '(') {
          ++depth;
          s += c[i];
        } else if (c[i] == ')') {
          if (--depth > 0) s += c[i];
        } else {
          s += c[i];
        }
      }
      out.push_back(s);
    } else if (ch == '[' || ch == ']') {
      out.emplace_back(1, ch);
      ++i;
    } else {
      std::size_t j = i;
      while (j < c.size() && !std::isspace(static_cast<unsigned char>(c[j])) && c[j] != '(' && c[j] != '[' && c[j] != ']')
        ++j;
      out.push_back(c.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

PdfPage readPdf(const std::string& pdf) {
  PdfPage page;
  const std::size_t at = pdf.find("/Length ");
  EXPECT_NE(at, std::string::npos);
  const std::size_t length = std::stoul(pdf.substr(at + 8));
  const std::size_t data = pdf.find("stream\n", at) + 7;
  page.content = pdf.substr(data, length);
  EXPECT_EQ(pdf.compare(data + length, 10, "\nendstream"), 0) << "/Length " << length << " is not the stream's size";
  std::vector<std::string> stack;
  PdfText pending;
  int depth = 0, clip_depth = -1;
  bool clip_next = false;
  std::size_t points = 0;
  for (const auto& t : tokens(page.content)) {
    const bool operand = t[0] == '(' || t[0] == '[' || t[0] == ']' || t[0] == '/' || t[0] == '-' || t[0] == '.' ||
                         std::isdigit(static_cast<unsigned char>(t[0]));
    if (operand) {
      stack.push_back(t);
      continue;
    }
    auto arg = [&](std::size_t k) { return std::stod(stack[stack.size() - k]); };
    if (t == "Tf") pending.size = arg(1);
    if (t == "Td") {
      pending.x = arg(2);
      pending.y = arg(1);
    }
    if (t == "Tj") {
      pending.bytes = stack.back().substr(1);
      page.texts.push_back(pending);
    }
    if (t == "q") ++depth;
    if (t == "Q") {
      if (depth == clip_depth) clip_depth = -1;
      --depth;
    }
    if (t == "W") clip_next = true;
    if (t == "n" && clip_next) {
      clip_depth = depth;
      clip_next = false;
    }
    if (t == "m") points = 1;
    if (t == "l") ++points;
    if (t == "S") {
      ++page.strokes;
      if (clip_depth >= 0) page.clipped_paths.push_back(points);
    }
    stack.clear();
  }
  EXPECT_EQ(depth, 0) << "q and Q do not balance";
  return page;
}

struct SvgText {
  std::string text;
  double x = 0, y = 0, size = 0;
  std::string anchor;
};

std::string attr(const std::string& element, const std::string& name) {
  return between(element, " " + name + "=\"", "\"");
}

std::vector<SvgText> svgTexts(const std::string& svg) {
  std::vector<SvgText> out;
  for (std::size_t at = svg.find("<text "); at != std::string::npos; at = svg.find("<text ", at + 1)) {
    const std::size_t gt = svg.find('>', at);
    const std::string el = svg.substr(at, gt - at);
    std::string t = svg.substr(gt + 1, svg.find("</text>", gt) - gt - 1);
    for (const auto& [e, c] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
      for (std::size_t i = t.find(e); i != std::string::npos; i = t.find(e, i + 1)) t.replace(i, e.size(), c);
    out.push_back({t, std::stod(attr(el, "x")), std::stod(attr(el, "y")), std::stod(attr(el, "font-size")),
                   attr(el, "text-anchor")});
  }
  return out;
}

std::vector<std::size_t> svgPolylinePoints(const std::string& svg) {
  std::vector<std::size_t> out;
  for (std::size_t at = svg.find("<polyline "); at != std::string::npos; at = svg.find("<polyline ", at + 1)) {
    const std::string pts = attr(svg.substr(at, svg.find("/>", at) - at), "points");
    out.push_back(static_cast<std::size_t>(std::count(pts.begin(), pts.end(), ',')));
  }
  return out;
}

TEST(PlotPdf, XrefOffsetsAndStreamLengthAreExact) {
  const auto cs = cases();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string pdf = plotsPdf(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]);
    EXPECT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
    ASSERT_GE(pdf.size(), 6u);
    EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
    const std::size_t sx = pdf.rfind("startxref\n");
    ASSERT_NE(sx, std::string::npos);
    const std::size_t xref = std::stoul(pdf.substr(sx + 10));
    ASSERT_EQ(pdf.compare(xref, 5, "xref\n"), 0) << "startxref does not point at the xref table";
    std::size_t first = 0, count = 0;
    ASSERT_EQ(std::sscanf(pdf.c_str() + xref + 5, "%zu %zu", &first, &count), 2);
    EXPECT_EQ(first, 0u);
    const std::size_t entries = pdf.find('\n', xref + 5) + 1;
    EXPECT_EQ(pdf.substr(entries, 20), "0000000000 65535 f \n");
    for (std::size_t n = 1; n < count; ++n) {
      const std::string e = pdf.substr(entries + 20 * n, 20);  // each entry exactly 20 bytes
      ASSERT_EQ(e.substr(10), " 00000 n \n") << "entry " << n;
      const std::size_t off = std::stoul(e.substr(0, 10));
      const std::string head = std::to_string(n) + " 0 obj";
      EXPECT_EQ(pdf.compare(off, head.size(), head), 0) << "object " << n << " is not at " << off;
      EXPECT_NE(pdf.find(std::to_string(n) + " 0 R"), std::string::npos) << "object " << n << " is never used";
    }
    EXPECT_EQ(pdf.compare(entries + 20 * count, 8, "trailer\n"), 0);
    EXPECT_NE(pdf.find("/Size " + std::to_string(count) + " "), std::string::npos);
    EXPECT_NE(pdf.find("/MediaBox [0 0 " + std::to_string(kSize[i][0]) + " " + std::to_string(kSize[i][1]) + "]"),
              std::string::npos);
    EXPECT_NE(pdf.find("/Subtype /TrueType /BaseFont /"), std::string::npos);
    EXPECT_NE(pdf.find("+DejaVuSans /FirstChar 32 /LastChar 255 /Widths ["), std::string::npos);
    EXPECT_NE(pdf.find("/FontFile2 8 0 R"), std::string::npos);
    EXPECT_NE(pdf.find("/Encoding /WinAnsiEncoding"), std::string::npos);
    readPdf(pdf);  // /Length against the bytes up to endstream
  }
}

// Every text of the SVG (titles, legend, axis labels, tick labels, no data) is shown in the PDF, in the same order,
// at the same baseline (y flipped) and size; and each polyline of the SVG is one stroked path in a clip, with the
// same points.
TEST(PlotPdf, DrawsWhatTheSvgDraws) {
  const auto cs = cases();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string svg = plotsSvg(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]);
    const PdfPage page = readPdf(plotsPdf(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]));
    const auto st = svgTexts(svg);
    ASSERT_EQ(page.texts.size(), st.size()) << "case " << i;
    for (std::size_t k = 0; k < st.size(); ++k) {
      EXPECT_EQ(page.texts[k].bytes, st[k].text);
      EXPECT_NEAR(page.texts[k].y, kSize[i][1] - st[k].y, 0.011) << st[k].text;
      EXPECT_NEAR(page.texts[k].size, st[k].size, 0.006) << st[k].text;
    }
    EXPECT_EQ(page.clipped_paths, svgPolylinePoints(svg)) << "case " << i;
    EXPECT_GT(page.strokes, page.clipped_paths.size());  // grid, legend swatches, axes, frames besides
  }
  // The cases reach a split polyline, the no-data text and a panel too small to plot.
  const std::string svg1 = plotsSvg(cs[1], kSize[1][0], kSize[1][1], kFont[1], kTitles[1]);
  EXPECT_NE(svg1.find(">no data yet<"), std::string::npos);
  EXPECT_EQ(svgPolylinePoints(plotsSvg(cs[0], 1600, 1000, 24, "")).size(), 5u);  // 4 series, one split by NaN
}

// Anchored text: x plus the string's advance in the embedded font (its hmtx advance in 1/1000 em, rounded as the PDF's
// /Widths; read here with stb_truetype, not ccsim's reader) is the SVG's anchor for text-anchor="end" (the y tick
// labels), x plus half of it for "middle" (x ticks, x label, no data).
TEST(PlotPdf, AnchoredTextUsesTheEmbeddedFontsWidths) {
  const std::string ttf = test::readFile(kFontFile);
  stbtt_fontinfo info;
  ASSERT_TRUE(stbtt_InitFont(&info, reinterpret_cast<const unsigned char*>(ttf.data()), 0));
  const double em_scale = stbtt_ScaleForMappingEmToPixels(&info, 1.0f);  // 1 / unitsPerEm
  auto advance = [&](char c) {
    int adv = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&info, static_cast<unsigned char>(c), &adv, &lsb);
    return std::lround(1000.0 * adv * em_scale);
  };
  const auto cs = cases();
  std::size_t ends = 0, middles = 0;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto st = svgTexts(plotsSvg(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]));
    const PdfPage page = readPdf(plotsPdf(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]));
    ASSERT_EQ(page.texts.size(), st.size());
    for (std::size_t k = 0; k < st.size(); ++k) {
      double w = 0;
      for (const char c : st[k].text) w += st[k].anchor.empty() ? 0 : static_cast<double>(advance(c));
      // Both files round to 0.01 px: the anchor, the PDF's x and its font size (which the width scales).
      const double tolerance = 0.0101 + 0.0051 * w / 1000.0;
      w *= page.texts[k].size / 1000.0;
      if (st[k].anchor == "end") {
        EXPECT_NEAR(page.texts[k].x + w, st[k].x, tolerance) << st[k].text;
        ++ends;
      } else if (st[k].anchor == "middle") {
        EXPECT_NEAR(page.texts[k].x + 0.5 * w, st[k].x, tolerance) << st[k].text;
        ++middles;
      } else {
        EXPECT_NEAR(page.texts[k].x, st[k].x, 0.006) << st[k].text;
      }
    }
  }
  EXPECT_GT(ends, 10u);
  EXPECT_GT(middles, 10u);
}

// The embedded program is a subset: inflated (zlib) and read with stb_truetype, every character the figure shows has
// its outline and the original's advance, a character it does not show ('Q', '@') has none; it is far smaller than
// the font file.
TEST(PlotPdf, EmbedsASubsetOfTheFont) {
  const std::string pdf = plotsPdf(cases()[0], 1600, 1000, 24, kTitles[0]);
  const std::size_t obj = pdf.find("8 0 obj\n");
  ASSERT_NE(obj, std::string::npos);
  const std::size_t len_at = pdf.find("/Length ", obj), len1_at = pdf.find("/Length1 ", obj);
  const std::size_t length = std::stoul(pdf.substr(len_at + 8)), length1 = std::stoul(pdf.substr(len1_at + 9));
  const std::size_t data = pdf.find("stream\n", obj) + 7;
  std::string program(length1, '\0');
  uLongf got = static_cast<uLongf>(length1);
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(program.data()), &got,
                       reinterpret_cast<const Bytef*>(pdf.data() + data), static_cast<uLong>(length)), Z_OK);
  ASSERT_EQ(got, length1);
  const std::string ttf = test::readFile(kFontFile);
  EXPECT_LT(program.size(), ttf.size() / 4);
  stbtt_fontinfo sub, full;
  ASSERT_TRUE(stbtt_InitFont(&sub, reinterpret_cast<const unsigned char*>(program.data()), 0));
  ASSERT_TRUE(stbtt_InitFont(&full, reinterpret_cast<const unsigned char*>(ttf.data()), 0));
  auto outline = [](const stbtt_fontinfo& f, int cp) {
    stbtt_vertex* v = nullptr;
    const int n = stbtt_GetCodepointShape(&f, cp, &v);
    stbtt_FreeShape(&f, v);
    return n;
  };
  std::set<char> shown;  // the characters of the page's texts (WinAnsi: ASCII here)
  for (const auto& t : readPdf(pdf).texts) shown.insert(t.bytes.begin(), t.bytes.end());
  ASSERT_GT(shown.size(), 20u);
  for (const char c : shown) {
    int a_sub = 0, a_full = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&sub, c, &a_sub, &lsb);
    stbtt_GetCodepointHMetrics(&full, c, &a_full, &lsb);
    EXPECT_EQ(a_sub, a_full) << c;
    if (c != ' ') {
      EXPECT_GT(outline(sub, c), 0) << "no outline for '" << c << "'";
    }
  }
  for (const char c : {'Q', '@', '%'}) {
    ASSERT_EQ(shown.count(c), 0u) << c;
    EXPECT_GT(outline(full, c), 0);
    EXPECT_EQ(outline(sub, c), 0) << "'" << c << "' is not shown but embedded";
  }
}

TEST(PlotPdf, IsDeterministic) {
  const auto cs = cases();
  const std::string a = plotsPdf(cs[0], 1600, 1000, 24, kTitles[0]);
  const std::string other = plotsPdf(cs[1], 800, 520, 16, "");
  EXPECT_EQ(plotsPdf(cs[0], 1600, 1000, 24, kTitles[0]), a);
  EXPECT_NE(other, a);
  EXPECT_EQ(a.find("CreationDate"), std::string::npos);
  EXPECT_EQ(a.find("/ID"), std::string::npos);
}

// Strings: ( ) \ escaped; the labels' Latin-1 characters (degree, micro, middle dot) in WinAnsi; the rest '?'.
// Opacity: the grid's 0.25 and 0.1 as ExtGStates. Dashes: the desired force's [6 4].
TEST(PlotPdf, EncodesTextColourOpacityAndDashes) {
  auto p = cases()[0][0];
  p.title = "a\\b (c) 5\xC2\xB0 \xC2\xB5m x\xC2\xB7y \xE2\x80\x93 \xE2\x86\x92 \xF0\x9F\x98\x80";  // ° µ · – → 😀
  const std::string pdf = plotsPdf({p}, 1600, 1000, 24, "T\xC2\xB0");
  const PdfPage page = readPdf(pdf);
  EXPECT_NE(page.content.find("(a\\\\b \\(c\\) 5\\260 \\265m x\\267y \\226 ? ?) Tj"), std::string::npos);
  EXPECT_NE(pdf.find("/Title <FEFF005400B0>"), std::string::npos);  // UTF-16BE beyond ASCII
  EXPECT_NE(plotsPdf({p}, 1600, 1000, 24, "(x) \\").find("/Title (\\(x\\) \\\\)"), std::string::npos);
  EXPECT_TRUE(std::all_of(page.content.begin(), page.content.end(),
                          [](char c) { return c == '\n' || (c >= 0x20 && c < 0x7F); }));
  EXPECT_NE(pdf.find("/CA 0.25"), std::string::npos);
  EXPECT_NE(pdf.find("/CA 0.1 "), std::string::npos);
  EXPECT_NE(page.content.find("[6 4] 0 d"), std::string::npos);
  EXPECT_NE(page.content.find("re W n"), std::string::npos);
  EXPECT_NE(page.content.find(" 1 j"), std::string::npos);
  // The first series' colour (0.12, 0.47, 0.71 as 8-bit, as the SVG's #1f78b5).
  EXPECT_NE(page.content.find("0.1216 0.4706 0.7098 RG"), std::string::npos);
}

// Independent readers, where installed (scripts/install-deps.sh installs both): qpdf finds no error, and poppler's
// pdftotext extracts the labels, non-ASCII ones included.
bool have(const char* tool) { return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0; }

TEST(PlotPdf, QpdfFindsNoErrors) {
  if (!have("qpdf")) GTEST_SKIP() << "qpdf is not installed";
  const test::TempDir dir;
  const auto cs = cases();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto f = dir.write("f" + std::to_string(i) + ".pdf", plotsPdf(cs[i], kSize[i][0], kSize[i][1], kFont[i], kTitles[i]));
    const auto out = dir.path() / "qpdf.txt";
    const int rc = std::system(("qpdf --check '" + f.string() + "' > '" + out.string() + "' 2>&1").c_str());
    const std::string log = test::readFile(out);
    EXPECT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("No syntax or stream encoding errors found"), std::string::npos) << log;
    EXPECT_EQ(log.find("WARNING"), std::string::npos) << log;
  }
}

TEST(PlotPdf, PdffontsFindsTheFontEmbeddedAsASubset) {
  if (!have("pdffonts")) GTEST_SKIP() << "pdffonts (poppler-utils) is not installed";
  const test::TempDir dir;
  const auto f = dir.write("f.pdf", plotsPdf(cases()[0], 1600, 1000, 24, kTitles[0]));
  const auto out = dir.path() / "fonts.txt";
  ASSERT_EQ(std::system(("pdffonts '" + f.string() + "' > '" + out.string() + "' 2>&1").c_str()), 0);
  const std::string text = test::readFile(out);
  // The font's line: name, type, encoding, emb, sub, uni, object ("XXXXXX+DejaVuSans TrueType WinAnsi yes yes no 4 0").
  const std::size_t at = text.find("+DejaVuSans");
  ASSERT_NE(at, std::string::npos) << text;
  std::istringstream line(text.substr(at, text.find('\n', at) - at));
  std::string name, type, encoding, emb, sub;
  line >> name >> type >> encoding >> emb >> sub;
  EXPECT_EQ(type, "TrueType") << text;
  EXPECT_EQ(encoding, "WinAnsi") << text;
  EXPECT_EQ(emb, "yes") << text;
  EXPECT_EQ(sub, "yes") << text;
}

TEST(PlotPdf, PdftotextReadsTheLabels) {
  if (!have("pdftotext")) GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  const test::TempDir dir;
  auto p = cases()[0][0];
  p.y_label = "angle (\xC2\xB0)";
  const auto f = dir.write("f.pdf", plotsPdf({p}, 1600, 1000, 24, kTitles[0]));
  const auto out = dir.path() / "f.txt";
  ASSERT_EQ(std::system(("pdftotext -enc UTF-8 '" + f.string() + "' '" + out.string() + "' 2>&1").c_str()), 0);
  const std::string text = test::readFile(out);
  for (const char* s : {"Figs. 4/5: contact force (true, measured) & desired force f_d", "Contact force <F> & \"f_d\"",
                        "measured (50 Hz, noisy)", "desired f_d", "angle (\xC2\xB0)", "t (s)"})
    EXPECT_NE(text.find(s), std::string::npos) << s << " not in:\n" << text;
}

}  // namespace
}  // namespace ccsim::sim
