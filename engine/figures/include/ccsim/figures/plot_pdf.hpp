#pragma once
// The figures (plots/) as PDF: the same primitives as the SVG (vector_figure.hpp), for papers whose toolchain
// takes PDF figures (`outputs.plot_format: pdf | all`). Hand-written PDF 1.4, one page: the page is width x height pt
// (1 px = 1 pt), the text in the frames' font (render.font_path), embedded as a TrueType subset of the glyphs the
// figure uses (WinAnsiEncoding; journals refuse PDFs whose fonts are not embedded), the content stream uncompressed.
// Deterministic: no dates or IDs, the same panels give the same bytes. Part of ccsim_figures.
#include <string>
#include <vector>

#include "ccsim/plot/plot.hpp"

namespace ccsim::figures {

// A standalone PDF document of `panels` on a white page of width x height pt, `title` at the top left (also the
// document's /Title). Text is UTF-8; characters outside WinAnsiEncoding (Latin-1, the euro sign, dashes, curly
// quotes, bullet, ellipsis, ...) are drawn as '?'. `font_path`: a TrueType font file; throws std::runtime_error
// naming it when it cannot be read or is no TrueType font.
std::string plotsPdf(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title, const std::string& font_path);

}  // namespace ccsim::figures
