// The campaign's SVG plots: their axes follow every figure's tick rule (engine/plot), and their text cannot break the
// document.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "ccsim/campaign/svg.hpp"

namespace ccsim::campaign {
namespace {

// The tick labels of an SVG: the text of every element anchored at the middle (x axis) or the end (y axis).
std::vector<std::string> labels(const std::string& svg, const std::string& anchor) {
  std::vector<std::string> out;
  const std::regex re("text-anchor=\"" + anchor + "\">([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// Peak forces of 16.0 to 17.0 N (the histogram's x range, unpadded): plot::niceTicks(16, 17, 5) steps by 0.2, and
// every label has the step's one decimal, as the run's figures have ("16.0", not "16").
TEST(CampaignSvg, AxesUseTheFiguresTickRule) {
  const std::string svg = histogramSvg("peak force", "F (N)", {16.0, 16.2, 16.4, 16.9, 17.0});
  std::vector<std::string> x = labels(svg, "middle");  // the ticks, then the x label (the titles have more attributes)
  ASSERT_GE(x.size(), 1u);
  EXPECT_EQ(x.back(), "F (N)");
  x.pop_back();
  EXPECT_EQ(x, (std::vector<std::string>{"16.0", "16.2", "16.4", "16.6", "16.8", "17.0"}));
  // The y axis counts runs (0 to 2, padded to 2.2): step 0.5, "0" for zero.
  EXPECT_EQ(labels(svg, "end"), (std::vector<std::string>{"0", "0.5", "1.0", "1.5", "2.0"}));
}

TEST(CampaignSvg, TitlesAreEscaped) {
  const std::string svg = cdfSvg("a < b & \"c\"", "x", {1, 2, 3});
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
}

}  // namespace
}  // namespace ccsim::campaign
