// The cameras: presets, keyframes (held outside, eased between) and which wins. GL-free: no renderer is started.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "ccsim/scene/camera.hpp"

namespace ccsim::sim {
using scene::cameraAt;
using scene::cameraFromKeyframes;
namespace {

scenario::CameraKeyframe key(double t, double x, double fov) { return {t, {x, 0, 5}, {x, 0, 0}, fov}; }

TEST(Camera, KeyframesHoldOutsideAndEaseBetween) {
  const std::vector<scenario::CameraKeyframe> keys{key(1, 0, 40), key(3, 2, 20)};
  EXPECT_DOUBLE_EQ(cameraFromKeyframes(keys, 0.0).eye_m[0], 0.0);
  EXPECT_DOUBLE_EQ(cameraFromKeyframes(keys, 9.0).eye_m[0], 2.0);
  EXPECT_DOUBLE_EQ(cameraFromKeyframes(keys, 9.0).fov_y_deg, 20.0);
  EXPECT_NEAR(cameraFromKeyframes(keys, 2.0).eye_m[0], 1.0, 1e-12);  // smoothstep is symmetric
  EXPECT_NEAR(cameraFromKeyframes(keys, 2.0).fov_y_deg, 30.0, 1e-12);
  // Eased: a quarter of the way in time is less than a quarter of the way in space.
  EXPECT_LT(cameraFromKeyframes(keys, 1.5).eye_m[0], 0.5);
  EXPECT_GT(cameraFromKeyframes(keys, 1.5).eye_m[0], 0.0);
  // Looking straight down: y is up.
  EXPECT_EQ(cameraFromKeyframes(keys, 2.0).up, (std::array<double, 3>{0, 1, 0}));
}

TEST(Camera, PresetsAndKeyframesOverride) {
  scenario::Scenario s;
  s.system.base.position_m = {0, 0};
  s.system.target.position_m = {0, 1.5};
  plant::PlantState st;
  st.t_s = 2.0;
  st.ee.position_m = {0.4, 0.9};
  s.render.camera.preset = "follow_ee";
  s.render.camera.follow_height_m = 1.2;
  render::Camera c = cameraAt(s, st);
  EXPECT_EQ(c.eye_m, (std::array<double, 3>{0.4, 0.9, 1.2}));
  EXPECT_EQ(c.target_m, (std::array<double, 3>{0.4, 0.9, 0.0}));
  s.render.camera.preset = "top_down";
  c = cameraAt(s, st);
  EXPECT_DOUBLE_EQ(c.target_m[1], 0.75);  // between base and target
  EXPECT_GT(c.eye_m[2], 1.0);
  s.render.camera.preset = "oblique";
  c = cameraAt(s, st);
  EXPECT_LT(c.eye_m[1], c.target_m[1]);  // from in front, looking back and down
  EXPECT_EQ(c.up, (std::array<double, 3>{0, 0, 1}));
  s.render.camera.keyframes = {key(0, 7, 33)};
  c = cameraAt(s, st);
  EXPECT_DOUBLE_EQ(c.eye_m[0], 7.0);
  EXPECT_DOUBLE_EQ(c.fov_y_deg, 33.0);
}

}  // namespace
}  // namespace ccsim::sim
