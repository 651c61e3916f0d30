#pragma once
// The image metric shared by the golden-image tests, `ccsim compare` and `ccsim imgdiff` (docs/compare.md):
// byte comparison first; else pixels whose largest channel difference (R, G, B or A) exceeds a threshold are
// counted, and the fraction of such pixels, the PSNR over RGB and the bounding box of every difference reported.
#include <string>

#include "ccsim/render/scene.hpp"

namespace ccsim::compare {

using render::Image;

struct ImageDiff {
  bool same_size = false;
  bool identical = false;
  int width = 0, height = 0;  // of the actual image
  int threshold = 0;          // the threshold the counts below used
  long pixels_over = 0;       // pixels with max channel difference > threshold
  double fraction_over = 0;   // pixels_over / pixel count
  double psnr_db = 0;         // over RGB; +inf when identical
  int max_channel_diff = 0;   // largest channel difference anywhere
  int min_x = -1, min_y = -1, max_x = -1, max_y = -1;  // bounding box of differing pixels (any difference)
  std::string describe() const;  // "byte-identical", or counts, PSNR and the box
};

// What an image may differ by. The defaults are the golden tests' (docs/render.md): other CPU feature sets move a
// few llvmpipe pixels by 1, so 0.01 % of pixels may differ by more than 12 in a channel.
struct ImageTolerance {
  int threshold = 12;          // 0..255: a pixel counts when a channel differs by more
  double max_fraction = 1e-4;  // 0..1: the fraction of pixels allowed over the threshold
  double min_psnr_db = 0;      // RGB PSNR required when not identical; 0: not checked
};

// `actual` against `expected` (sizes may differ: then only same_size is set).
ImageDiff compareImages(const Image& actual, const Image& expected, int threshold);
// Byte-identical, or the same size with at most max_fraction over the threshold and the PSNR at least min_psnr_db.
// `d` must come from compareImages with tolerance.threshold (its counts are for the threshold it was given).
bool withinTolerance(const ImageDiff& d, const ImageTolerance& tolerance);
// |a - b| per channel, scaled x4 for visibility, alpha opaque (the actual's size; all white if the sizes differ).
Image diffImage(const Image& actual, const Image& expected);
// PSNR over the RGB channels in dB; +inf when equal, 0 when the sizes differ.
double psnrRgb(const Image& a, const Image& b);

}  // namespace ccsim::compare
