#pragma once
// The campaign's plots, as SVG text written directly (no renderer): a histogram, an empirical CDF and a pass/fail
// scatter. Deterministic: the same values give the same bytes.
#include <string>
#include <vector>

namespace ccsim::campaign {

std::string histogramSvg(const std::string& title, const std::string& xlabel, const std::vector<double>& values);
std::string cdfSvg(const std::string& title, const std::string& xlabel, const std::vector<double>& values);
// Passed points as green circles, failed ones as red crosses.
std::string scatterSvg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                       const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& passed);

}  // namespace ccsim::campaign
