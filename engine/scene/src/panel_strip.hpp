#pragma once
// The flexible panel's strip, as both scenes draw it (docs/render.md): the realistic look a solar array `array_width_m`
// across (the panel's height), the plain look a blue band `plain_width_m` across. Internal to engine/scene.
#include <algorithm>

#include "ccsim/render/scene.hpp"

namespace ccsim::scene::detail {

inline void stylePanelStrip(render::SceneStrip& strip, double array_width_m, double plain_width_m, bool realistic) {
  strip.name = "panel";
  if (realistic) {
    strip.width_m = std::max(array_width_m, 0.01);
    strip.thickness_m = 0.012;
    strip.color_rgba = {1, 1, 1, 1};
    strip.style = render::StripStyle::SolarArray;
  } else {
    strip.width_m = std::max(plain_width_m, 0.01);
    strip.thickness_m = 0.02;
    strip.color_rgba = {0.22f, 0.30f, 0.62f, 1};
  }
}

}  // namespace ccsim::scene::detail
