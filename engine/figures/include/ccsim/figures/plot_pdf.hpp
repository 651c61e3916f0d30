#pragma once
// The figures (plots/) as PDF: the same primitives as the SVG (vector_figure.hpp), for papers whose toolchain
// takes PDF figures (`outputs.plot_format: pdf | all`). Hand-written PDF 1.4, one page, no library: the page is
// width x height pt (1 px = 1 pt), text in the standard Helvetica (not embedded, WinAnsiEncoding), the content
// stream uncompressed. Deterministic: no dates or IDs, the same panels give the same bytes. Part of ccsim_scene.
#include <string>
#include <vector>

#include "ccsim/render/plot.hpp"

namespace ccsim::figures {

// A standalone PDF document of `panels` on a white page of width x height pt, `title` at the top left (also the
// document's /Title). Text is UTF-8; characters outside WinAnsiEncoding (Latin-1, the euro sign, dashes, curly
// quotes, bullet, ellipsis, ...) are drawn as '?'.
std::string plotsPdf(const std::vector<render::PlotPanel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title);

}  // namespace ccsim::figures
