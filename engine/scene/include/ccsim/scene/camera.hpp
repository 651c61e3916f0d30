#pragma once
// The scenario's camera at a time: a preset (top_down, oblique, follow_ee, custom) or keyframes.
#include "ccsim/plant/plant.hpp"
#include "ccsim/render/scene.hpp"
#include "ccsim/scenario/scenario.hpp"

namespace ccsim::scene {

// Camera keyframes: eye, target and field of view eased (smoothstep) between neighbouring keyframes,
// held before the first and after the last. Precondition: keys non-empty, t_s increasing.
render::Camera cameraFromKeyframes(const std::vector<scenario::CameraKeyframe>& keys, double t_s);

// The camera for the state `st` (its time and, for follow_ee, its end effector).
// Keyframes, when the scenario has any, override the preset.
render::Camera cameraAt(const scenario::Scenario& s, const plant::PlantState& st);

}  // namespace ccsim::scene
