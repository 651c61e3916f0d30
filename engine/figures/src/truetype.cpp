// TrueType tables as the OpenType specification (1.9) lays them out: big-endian, a table directory of 16-byte records,
// head / hhea / maxp / hmtx / loca / glyf / cmap (format 4) read, the subset written with the same layout.
#include "truetype.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace ccsim::figures {
namespace {

std::uint32_t u16(const std::string& d, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(d[at])) << 8) | static_cast<unsigned char>(d[at + 1]);
}
std::int32_t i16(const std::string& d, std::size_t at) { return static_cast<std::int16_t>(u16(d, at)); }
std::uint32_t u32(const std::string& d, std::size_t at) { return (u16(d, at) << 16) | u16(d, at + 2); }

void put16(std::string& d, std::uint32_t v) {
  d += static_cast<char>((v >> 8) & 0xFF);
  d += static_cast<char>(v & 0xFF);
}
void put32(std::string& d, std::uint32_t v) {
  put16(d, v >> 16);
  put16(d, v & 0xFFFF);
}
void set16(std::string& d, std::size_t at, std::uint32_t v) {
  d[at] = static_cast<char>((v >> 8) & 0xFF);
  d[at + 1] = static_cast<char>(v & 0xFF);
}
void set32(std::string& d, std::size_t at, std::uint32_t v) {
  set16(d, at, v >> 16);
  set16(d, at + 2, v & 0xFFFF);
}

// The table checksum: the sum of its big-endian 32-bit words, zero-padded to a whole word.
std::uint32_t checksum(const std::string& t) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < t.size(); i += 4) {
    std::uint32_t w = 0;
    for (std::size_t k = 0; k < 4; ++k) w = (w << 8) | (i + k < t.size() ? static_cast<unsigned char>(t[i + k]) : 0u);
    sum += w;
  }
  return sum;
}

// The tables a PDF's TrueType font program needs (ISO 32000-1, 9.9: head, hhea, loca, maxp, cvt, prep, glyf, hmtx,
// fpgm; cmap for a nonsymbolic font) and OS/2; GSUB, GPOS, kern, name and the rest are not read by a PDF renderer.
const std::set<std::string> kKept = {"head", "hhea", "maxp", "loca", "glyf", "hmtx", "cmap", "cvt ", "fpgm", "prep",
                                     "OS/2", "post"};

}  // namespace

TrueTypeFont::TrueTypeFont(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the font " + path);
  data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& what) { return std::runtime_error("font " + path + ": " + what); };
  if (data_.size() < 12 || u32(data_, 0) != 0x00010000u) throw bad("not a TrueType font (no 0x00010000 sfnt version)");
  const std::uint32_t n = u16(data_, 4);
  if (data_.size() < 12 + 16 * n) throw bad("its table directory is cut");
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::size_t r = 12 + 16 * i;
    Table t{data_.substr(r, 4), u32(data_, r + 8), u32(data_, r + 12)};
    if (static_cast<std::uint64_t>(t.offset) + t.length > data_.size()) throw bad("table '" + t.tag + "' is cut");
    tables_.push_back(t);
  }
  const Table& head = need("head");
  const Table& hhea = need("hhea");
  const Table& maxp = need("maxp");
  need("hmtx");
  need("loca");
  need("glyf");
  if (head.length < 54 || hhea.length < 36 || maxp.length < 6) throw bad("a head, hhea or maxp table is too short");
  units_per_em_ = static_cast<int>(u16(data_, head.offset + 18));
  bbox_ = {i16(data_, head.offset + 36), i16(data_, head.offset + 38), i16(data_, head.offset + 40),
           i16(data_, head.offset + 42)};
  loca_format_ = i16(data_, head.offset + 50);
  ascent_ = i16(data_, hhea.offset + 4);
  descent_ = i16(data_, hhea.offset + 6);
  h_metrics_ = static_cast<int>(u16(data_, hhea.offset + 34));
  glyphs_ = static_cast<int>(u16(data_, maxp.offset + 4));
  if (units_per_em_ <= 0 || h_metrics_ < 1 || h_metrics_ > glyphs_ || need("hmtx").length < 4u * h_metrics_ ||
      need("loca").length < (loca_format_ ? 4u : 2u) * (glyphs_ + 1))
    throw bad("inconsistent head, hhea, maxp, hmtx or loca");
  // The Windows Unicode BMP cmap (3, 1), or Unicode's own (0, 3), format 4.
  const Table& cmap = need("cmap");
  for (std::uint32_t i = 0, m = u16(data_, cmap.offset + 2); i < m && cmap_ == 0; ++i) {
    const std::size_t r = cmap.offset + 4 + 8 * i;
    const std::uint32_t platform = u16(data_, r), encoding = u16(data_, r + 2), off = cmap.offset + u32(data_, r + 4);
    if (((platform == 3 && encoding == 1) || (platform == 0 && encoding == 3)) && off + 14 < data_.size() &&
        u16(data_, off) == 4)
      cmap_ = off;
  }
  if (cmap_ == 0) throw bad("no Unicode (3, 1) format 4 cmap");
  // The cap height: OS/2's sCapHeight (version 2 on), else the top of 'H'.
  const Table* os2 = find("OS/2");
  if (os2 != nullptr && os2->length >= 90 && u16(data_, os2->offset) >= 2) cap_height_ = i16(data_, os2->offset + 88);
  const int h = glyph('H');
  if (cap_height_ == 0 && h != 0 && glyphOffset(h + 1) > glyphOffset(h))
    cap_height_ = i16(data_, need("glyf").offset + glyphOffset(h) + 8);
  // The PostScript name: the file's stem, letters and digits only (PDF names need no escapes then).
  std::string stem = path.substr(path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.rfind('.'));
  for (const char c : stem)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ps_name_ += c;
  if (ps_name_.empty()) ps_name_ = "Font";
}

const TrueTypeFont::Table* TrueTypeFont::find(const char* tag) const {
  for (const auto& t : tables_)
    if (t.tag == tag) return &t;
  return nullptr;
}

const TrueTypeFont::Table& TrueTypeFont::need(const char* tag) const {
  if (const Table* t = find(tag)) return *t;
  throw std::runtime_error("font " + path_ + ": no '" + tag + "' table");
}

std::uint32_t TrueTypeFont::glyphOffset(int g) const {
  const Table& loca = need("loca");
  return loca_format_ ? u32(data_, loca.offset + 4u * g) : 2u * u16(data_, loca.offset + 2u * g);
}

int TrueTypeFont::glyph(std::uint32_t cp) const {
  if (cp > 0xFFFF) return 0;
  const std::uint32_t seg_x2 = u16(data_, cmap_ + 6);
  const std::size_t ends = cmap_ + 14, starts = ends + seg_x2 + 2, deltas = starts + seg_x2, ranges = deltas + seg_x2;
  if (ranges + seg_x2 > data_.size()) return 0;
  for (std::uint32_t s = 0; s < seg_x2; s += 2) {
    if (cp > u16(data_, ends + s)) continue;
    const std::uint32_t start = u16(data_, starts + s);
    if (cp < start) return 0;
    const std::uint32_t range = u16(data_, ranges + s);
    std::uint32_t g = 0;
    if (range == 0) {
      g = (cp + u16(data_, deltas + s)) & 0xFFFF;
    } else {
      const std::size_t at = ranges + s + range + 2 * (cp - start);
      if (at + 2 > data_.size()) return 0;
      g = u16(data_, at);
      if (g != 0) g = (g + u16(data_, deltas + s)) & 0xFFFF;
    }
    return static_cast<int>(g) < glyphs_ ? static_cast<int>(g) : 0;
  }
  return 0;
}

int TrueTypeFont::advance(int g) const {
  const Table& hmtx = need("hmtx");
  return static_cast<int>(u16(data_, hmtx.offset + 4u * static_cast<std::uint32_t>(std::min(g, h_metrics_ - 1))));
}

std::string TrueTypeFont::subset(const std::set<int>& used) const {
  const Table& glyf = need("glyf");
  // The glyphs kept: .notdef, the used ones, and every component of a kept composite glyph (transitively).
  std::set<int> keep{0};
  std::vector<int> todo(used.begin(), used.end());
  while (!todo.empty()) {
    const int g = todo.back();
    todo.pop_back();
    if (g < 0 || g >= glyphs_ || !keep.insert(g).second) continue;
    const std::uint32_t a = glyphOffset(g), b = glyphOffset(g + 1);
    if (b <= a || i16(data_, glyf.offset + a) >= 0) continue;  // empty, or a simple glyph
    for (std::size_t at = glyf.offset + a + 10;;) {           // a composite: its components
      const std::uint32_t flags = u16(data_, at);
      todo.push_back(static_cast<int>(u16(data_, at + 2)));
      at += 4 + ((flags & 0x1) ? 4 : 2) + ((flags & 0x8) ? 2 : (flags & 0x40) ? 4 : (flags & 0x80) ? 8 : 0);
      if (!(flags & 0x20) || at + 4 > glyf.offset + b) break;
    }
  }
  // glyf with only the kept outlines (each 4-byte aligned), loca in the long format.
  std::string new_glyf, new_loca;
  for (int g = 0; g < glyphs_; ++g) {
    put32(new_loca, static_cast<std::uint32_t>(new_glyf.size()));
    if (keep.count(g) == 0) continue;
    const std::uint32_t a = glyphOffset(g), b = glyphOffset(g + 1);
    if (b > a) new_glyf.append(data_, glyf.offset + a, b - a);
    while (new_glyf.size() % 4 != 0) new_glyf += '\0';
  }
  put32(new_loca, static_cast<std::uint32_t>(new_glyf.size()));
  std::map<std::string, std::string> out;
  for (const auto& t : tables_) {
    if (kKept.count(t.tag) == 0) continue;
    std::string d = data_.substr(t.offset, t.length);
    if (t.tag == "glyf") d = new_glyf;
    if (t.tag == "loca") d = new_loca;
    if (t.tag == "head") {
      set32(d, 8, 0);   // checkSumAdjustment, set last
      set16(d, 50, 1);  // indexToLocFormat: long
    }
    if (t.tag == "post" && d.size() >= 32) {  // format 3: no glyph names
      d.resize(32);
      set32(d, 0, 0x00030000u);
    }
    out[t.tag] = d;
  }
  // The table directory (tags sorted, as std::map keeps them), the tables 4-byte aligned, then head's adjustment.
  const auto n = static_cast<std::uint32_t>(out.size());
  std::uint32_t pow2 = 1, log2 = 0;
  while (pow2 * 2 <= n) pow2 *= 2, ++log2;
  std::string font;
  put32(font, 0x00010000u);
  put16(font, n);
  put16(font, pow2 * 16);
  put16(font, log2);
  put16(font, n * 16 - pow2 * 16);
  std::uint32_t offset = 12 + 16 * n;
  std::size_t head_at = 0;
  for (const auto& [tag, d] : out) {
    font += tag;
    put32(font, checksum(d));
    put32(font, offset);
    put32(font, static_cast<std::uint32_t>(d.size()));
    if (tag == "head") head_at = offset;
    offset += static_cast<std::uint32_t>((d.size() + 3) / 4 * 4);
  }
  for (const auto& [tag, d] : out) {
    font += d;
    while (font.size() % 4 != 0) font += '\0';
  }
  if (head_at != 0) set32(font, head_at + 8, 0xB1B0AFBAu - checksum(font));
  return font;
}

}  // namespace ccsim::figures
