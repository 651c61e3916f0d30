#pragma once
// The text of SVG documents, for every SVG ccsim writes (the run's vector figures, the campaign's plots).
#include <string>

namespace ccsim::plot {

// `text` with XML's markup characters escaped (& < > "): safe in element content and in quoted attributes.
std::string svgEscape(const std::string& text);
// A coordinate or length in px, to 0.01 px ("12.50"): fixed, so that the same figure gives the same bytes.
std::string svgNumber(double px);

}  // namespace ccsim::plot
