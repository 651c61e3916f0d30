#pragma once
// Synthetic images and videos for the compare tests: content known exactly, so every expected count is too.
#include <cstdint>
#include <string>

#include "ccsim/render/image_io.hpp"

namespace ccsim::compare::test {

// A smooth gradient with a square whose position depends on `k`, so that consecutive frames differ.
inline render::Image pattern(int width, int height, int k = 0) {
  render::Image im;
  im.width = width;
  im.height = height;
  im.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 4];
      const bool square = x >= 4 + 2 * k && x < 14 + 2 * k && y >= 8 && y < 18;
      p[0] = static_cast<std::uint8_t>(square ? 230 : 40 + (x * 150) / width);
      p[1] = static_cast<std::uint8_t>(square ? 60 : 60 + (y * 120) / height);
      p[2] = static_cast<std::uint8_t>(square ? 50 : 120);
      p[3] = 255;
    }
  }
  return im;
}

// Sets the block [x0, x0 + w) × [y0, y0 + h) to one colour.
inline void fill(render::Image& im, int x0, int y0, int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) + x) * 4];
      p[0] = r;
      p[1] = g;
      p[2] = b;
    }
  }
}

// A lossless (crf 0) H.264 video of `frames` pattern frames at 10 fps; frame `changed` (if >= 0) gets a white block,
// so decoded frames other than that one are identical between two such videos.
inline void writeVideo(const std::string& path, int frames, int changed = -1, int width = 64, int height = 48) {
  render::VideoConfig config;
  config.width = width;
  config.height = height;
  config.fps = 10;
  config.crf = 0;
  config.preset = "ultrafast";
  render::VideoWriter w(path, config);
  for (int k = 0; k < frames; ++k) {
    render::Image im = pattern(width, height, k);
    if (k == changed) fill(im, 30, 20, 20, 16, 255, 255, 255);
    w.addFrame(im);
  }
  w.finish();
}

}  // namespace ccsim::compare::test
