#pragma once
// A spatial run's frames (docs/render.md, "Spatial films"): the spatial plant's state drawn in 3-D, every body at its
// full pose, in space (no table), with a perspective camera that follows the stack.
//
// What each body looks like comes from its mass properties, so that a chaser written in the scenario or read from a
// URDF is drawn at its size without drawing data: the base as the uniform box with its mass and principal moments
// (a² = 6 (I_2 + I_3 − I_1) / m, …, on its principal axes: SPART's base gives its URDF's 3.108 × 1.631 × 1.631 m box),
// each wheel as the uniform disk of its mass and spin inertia (r = √(2 I_s / m)), each link as a cylinder from its
// joint to the next joint (the last to the EE) of the radius of a solid rod with its smallest principal moment
// (r = √(2 I_min / m), at most a quarter of its length), the target as its box, the fixture as a marker on it, the
// EE as a sphere. A chaser read from a URDF is drawn with the URDF's visuals where a body has them (boxes, cylinders,
// spheres and meshes: system.spatial.visuals; in their materials' colours under the realistic look), its
// mass-property shapes where it has none.
#include <array>
#include <string>
#include <vector>

#include "ccsim/plant/spatial.hpp"
#include "ccsim/render/scene.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::scene {

struct SpatialGeometry {
  std::array<double, 3> base_size_m{};        // the equivalent box's extents, on its principal axes
  std::array<double, 4> base_principal_wxyz{1, 0, 0, 0};  // the principal axes in the base frame B
  struct Wheel {
    std::array<double, 3> position_B_m{}, axis_B{};
    double diameter_m = 0, thickness_m = 0;
  };
  std::vector<Wheel> wheels;
  std::vector<double> link_radius_m;          // one per link
  double ee_radius_m = 0;
  bool has_target = false;
  std::array<double, 3> target_size_m{};
  std::array<double, 3> fixture_point_m{};    // target frame
};

SpatialGeometry spatialGeometry(const scenario::Scenario& s);

// The scene of `state`: the bodies, the follow camera (spatialCamera), the caption.
render::SceneSnapshot buildSpatialScene(const scenario::Scenario& s, const SpatialGeometry& g,
                                        const plant::SpatialPlantState& state, std::vector<std::string> caption);

// render.camera for a spatial run: keyframes and custom as given; follow_ee looks at the EE from follow_height_m
// above it (world +z); top_down from above the stack's centre; oblique (and the default) follows the stack: it looks
// at the midpoint of the base and the EE (and the target's centre, when there is one) from a fixed direction
// (0.7, 1.6, 1.0), on the key light's side, at the distance that holds the base, the EE and the target in the vertical
// field of view.
render::Camera spatialCamera(const scenario::Scenario& s, const SpatialGeometry& g, const plant::SpatialPlantState& st);

// One camera for several states (a spatial run's Fig. 8): oblique's and top_down's framing of all of them at once
// (their centre, the sphere that holds every state's base, EE and target); keyframes, custom and follow_ee as for the
// first state.
render::Camera spatialOverviewCamera(const scenario::Scenario& s, const SpatialGeometry& g,
                                     const std::vector<const plant::SpatialPlantState*>& states);

}  // namespace ccsim::scene
