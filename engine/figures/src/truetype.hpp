#pragma once
// A TrueType font as the vector PDF embeds it: its metrics, the glyph of a character (the Windows Unicode cmap),
// advances, and a subset font program that holds only the outlines of the glyphs a figure uses (glyph indices kept,
// every other glyph empty; layout tables and glyph names dropped), for a PDF's /FontFile2.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace ccsim::figures {

class TrueTypeFont {
 public:
  // Reads and checks the file; throws std::runtime_error naming it (not a TrueType font, a table missing or cut).
  explicit TrueTypeFont(const std::string& path);

  int unitsPerEm() const { return units_per_em_; }
  int ascent() const { return ascent_; }
  int descent() const { return descent_; }
  int capHeight() const { return cap_height_; }
  const std::vector<int>& bbox() const { return bbox_; }   // xMin, yMin, xMax, yMax (font units)
  const std::string& postScriptName() const { return ps_name_; }

  int glyph(std::uint32_t codepoint) const;  // 0 (.notdef) for a character the font lacks
  int advance(int glyph) const;              // font units

  // The font program with the outlines of `glyphs` (and of .notdef, and of the components of composite glyphs).
  std::string subset(const std::set<int>& glyphs) const;

 private:
  struct Table {
    std::string tag;
    std::uint32_t offset = 0, length = 0;
  };
  const Table* find(const char* tag) const;
  const Table& need(const char* tag) const;
  std::uint32_t glyphOffset(int glyph) const;

  std::string path_, data_;
  std::vector<Table> tables_;
  int units_per_em_ = 1000, ascent_ = 0, descent_ = 0, cap_height_ = 0, loca_format_ = 0, glyphs_ = 0, h_metrics_ = 0;
  std::vector<int> bbox_;
  std::string ps_name_;
  std::uint32_t cmap_ = 0;  // offset of the format 4 Unicode BMP subtable
};

}  // namespace ccsim::figures
