#pragma once
// Turns a plant state into the renderer's GL-free scene snapshot (bodies, camera, caption).
#include <array>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/render/scene.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::scene {

// The camera of the scenario's preset, framing the chaser and the target (top_down, oblique, custom;
// follow_ee and keyframes need the state: see camera.hpp's cameraAt, which buildScene uses).
render::Camera cameraFor(const scenario::Scenario& s);

// render.look: plain draws unit boxes and cylinders in one colour each (the paper's figures); realistic draws the
// generated spacecraft meshes below (white bodies: their materials' colours), the panel as a solar array, the EE as
// the plant's tip sphere and the grapple fixture at the target's contact point, in the studio lighting.
render::SceneSnapshot buildScene(const scenario::Scenario& s, const plant::PlantState& state,
                                 std::vector<std::string> caption);

// The generated meshes of the realistic look (scripts/gen_meshes.py, assets/meshes/): the file and its bounds in
// its own frame (m). Modelled at the paper's sizes; a body of another size gets the mesh scaled uniformly by the
// smaller ratio of its footprint (as every Shape::Mesh). tests/scene/spacecraft_look_test.cpp checks them.
struct GeneratedMesh {
  const char* file;
  std::array<double, 3> lo_m, hi_m;
};
// The chaser's bus: footprint centred on the base's CoM, z = 0 on the table, top deck at 0.12 m.
inline constexpr GeneratedMesh kChaserBusMesh{"chaser_bus.obj", {-0.2165, -0.2165, 0.0}, {0.2165, 0.2165, 0.172}};
// The target's bus, likewise (0.379 m square).
inline constexpr GeneratedMesh kTargetBusMesh{"target_bus.obj", {-0.1895, -0.1895, 0.0}, {0.1895, 0.1895, 0.128}};
// The grapple fixture: its tip at the origin (placed on the target's contact point at the EE's drawn height), the
// post along +y (turned onto the contact normal, into the target), the target's deck 0.045 m below.
inline constexpr GeneratedMesh kGrappleFixtureMesh{"grapple_fixture.obj", {-0.032, 0.0, -0.085}, {0.032, 0.128, 0.034}};
inline constexpr double kBodyHeight_m = 0.12;                // the bodies' drawn height above the table
inline constexpr double kArmHeight_m = kBodyHeight_m + 0.045;  // the arm's (and the EE's) drawn height

}  // namespace ccsim::scene
