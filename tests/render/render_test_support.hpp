#pragma once
// Shared fixtures for the render tests: a fixed scene, a config pointing at the repo's shaders, and an
// image comparison with a stated metric.
#include <array>
#include <string>

#include "ccsim/render/renderer.hpp"

namespace ccsim::render::test {

inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

RendererConfig makeConfig(int width_px, int height_px, int msaa_samples = 4);
// A body at `position_m`, unrotated.
SceneBody body(std::string name, Shape shape, std::array<double, 3> position_m, std::array<double, 3> size_m,
               std::array<float, 4> color_rgba);
// A few boxes, a cylinder, a sphere, a polyline and a two-line caption, seen from the default camera.
SceneSnapshot makeTestScene();

// Byte comparison first; else pixels whose largest channel difference exceeds `threshold` are counted.
struct ImageDiff {
  bool same_size = false;
  bool identical = false;
  long pixels_over = 0;       // pixels with max channel difference > threshold
  double fraction_over = 0;   // pixels_over / pixel count
  double psnr_db = 0;         // over RGB; +inf when identical
  int min_x = -1, min_y = -1, max_x = -1, max_y = -1;  // bounding box of differing pixels (any difference)
  std::string describe() const;
};
ImageDiff compareImages(const Image& actual, const Image& expected, int threshold);
// |a - b| per channel, scaled x4 for visibility, alpha opaque.
Image diffImage(const Image& actual, const Image& expected);
double psnrRgb(const Image& a, const Image& b);
bool isSingleColour(const Image& image);

// The golden-image check (docs/render.md): `actual` against tests/golden/<file_name>, byte-exact first, else at
// most 0.01 % of pixels may differ by more than 12 in a channel (other CPU feature sets move a few pixels by 1).
// CCSIM_UPDATE_GOLDEN=1 rewrites the reference and skips the test; a failure writes the actual and a diff image
// into <build>/render_golden/. Uses GoogleTest assertions.
void expectMatchesGolden(const Image& actual, const std::string& file_name);

}  // namespace ccsim::render::test
