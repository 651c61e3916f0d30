#pragma once
// Shared fixtures for the render tests: a fixed scene, a config pointing at the repo's shaders, and an
// image comparison with a stated metric.
#include <array>
#include <string>

#include "ccsim/compare/image_metric.hpp"
#include "ccsim/render/renderer.hpp"

namespace ccsim::render::test {

inline constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

RendererConfig makeConfig(int width_px, int height_px, int msaa_samples = 4);
// A body at `position_m`, unrotated.
SceneBody body(std::string name, Shape shape, std::array<double, 3> position_m, std::array<double, 3> size_m,
               std::array<float, 4> color_rgba);
// A few boxes, a cylinder, a sphere, a polyline and a two-line caption, seen from the default camera.
SceneSnapshot makeTestScene();

// The image metric is engine/compare's (the same code as `ccsim compare` and `ccsim imgdiff`): byte comparison
// first; else pixels whose largest channel difference exceeds `threshold` are counted.
using compare::ImageDiff;
using compare::compareImages;
using compare::diffImage;
using compare::psnrRgb;
bool isSingleColour(const Image& image);

// The golden-image check (docs/render.md): `actual` against tests/golden/<file_name>, byte-exact first, else at
// most 0.01 % of pixels may differ by more than 12 in a channel (other CPU feature sets move a few pixels by 1):
// compare::ImageTolerance's defaults, checked by compare::withinTolerance.
// CCSIM_UPDATE_GOLDEN=1 rewrites the reference and skips the test; a failure writes the actual and a diff image
// into <build>/render_golden/. Uses GoogleTest assertions.
void expectMatchesGolden(const Image& actual, const std::string& file_name);

}  // namespace ccsim::render::test
