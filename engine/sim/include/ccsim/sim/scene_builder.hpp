#pragma once
// Turns a plant state into the renderer's GL-free scene snapshot (bodies, camera, caption).
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/render/scene.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::sim {

// The state at t = a.t_s + alpha (b.t_s − a.t_s): positions and angles linearly interpolated
// (angles along the shorter way). Frames are taken at t = k / fps exactly, between plant steps.
plant::PlantState interpolate(const plant::PlantState& a, const plant::PlantState& b, double alpha);

// The camera of the scenario's preset, framing the chaser and the target (top_down, oblique, custom;
// follow_ee and keyframes need the state: see camera.hpp's cameraAt, which buildScene uses).
render::Camera cameraFor(const scenario::Scenario& s);

render::SceneSnapshot buildScene(const scenario::Scenario& s, const plant::PlantState& state,
                                 std::vector<std::string> caption);

}  // namespace ccsim::sim
