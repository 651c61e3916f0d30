#include "ccsim/compare/image_metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace ccsim::compare {

double psnrRgb(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) return 0.0;
  double se = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = static_cast<double>(a.rgba[i]) - static_cast<double>(b.rgba[i]);
    se += d * d;
  }
  const double mse = se / (static_cast<double>(a.rgba.size()) * 0.75);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

ImageDiff compareImages(const Image& actual, const Image& expected, int threshold) {
  ImageDiff d;
  d.width = actual.width;
  d.height = actual.height;
  d.threshold = threshold;
  d.same_size = actual.width == expected.width && actual.height == expected.height &&
                actual.rgba.size() == expected.rgba.size();
  if (!d.same_size) return d;
  d.identical = actual.rgba == expected.rgba;
  d.psnr_db = psnrRgb(actual, expected);
  if (d.identical) return d;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(y) * static_cast<std::size_t>(actual.width) + x) * 4;
      int worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(actual.rgba[o + c] - expected.rgba[o + c]));
      if (worst == 0) continue;
      d.max_channel_diff = std::max(d.max_channel_diff, worst);
      if (d.min_x < 0) {
        d.min_x = d.max_x = x;
        d.min_y = d.max_y = y;
      }
      d.min_x = std::min(d.min_x, x);
      d.max_x = std::max(d.max_x, x);
      d.min_y = std::min(d.min_y, y);
      d.max_y = std::max(d.max_y, y);
      if (worst > threshold) ++d.pixels_over;
    }
  }
  const double pixels = static_cast<double>(actual.width) * actual.height;
  d.fraction_over = pixels > 0 ? static_cast<double>(d.pixels_over) / pixels : 0.0;
  return d;
}

bool withinTolerance(const ImageDiff& d, const ImageTolerance& t) {
  if (!d.same_size) return false;
  if (d.identical) return true;
  if (d.fraction_over > t.max_fraction) return false;
  return t.min_psnr_db <= 0 || d.psnr_db >= t.min_psnr_db;
}

std::string ImageDiff::describe() const {
  std::ostringstream s;
  if (!same_size) return "images differ in size";
  if (identical) return "byte-identical";
  s << pixels_over << " pixels over " << threshold << " (" << 100.0 * fraction_over << " %), PSNR " << psnr_db
    << " dB, largest channel difference " << max_channel_diff << ", changes in x " << min_x << ".." << max_x << ", y "
    << min_y << ".." << max_y;
  return s.str();
}

Image diffImage(const Image& actual, const Image& expected) {
  Image d;
  d.width = actual.width;
  d.height = actual.height;
  d.rgba.assign(actual.rgba.size(), 255);
  if (actual.rgba.size() != expected.rgba.size()) return d;
  for (std::size_t i = 0; i < actual.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    d.rgba[i] = static_cast<std::uint8_t>(std::min(255, 4 * std::abs(actual.rgba[i] - expected.rgba[i])));
  }
  return d;
}

}  // namespace ccsim::compare
