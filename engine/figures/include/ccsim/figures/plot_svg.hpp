#pragma once
// The figures (plots/) as SVG: the same panels as the PNGs (plot::Panel, laid out by paperFigures), drawn
// as vector paths for papers and slides (`outputs.plot_format: svg | both | all`). The primitives come from
// vector_figure.hpp's layout, shared with the PDF writer (plot_pdf.hpp). Part of ccsim_scene.
#include <string>
#include <vector>

#include "ccsim/plot/plot.hpp"

namespace ccsim::figures {

// A standalone SVG document of `panels` on a white page of width x height px, `title` at the top left.
std::string plotsSvg(const std::vector<plot::Panel>& panels, int width_px, int height_px, float font_px,
                     const std::string& title);

}  // namespace ccsim::figures
