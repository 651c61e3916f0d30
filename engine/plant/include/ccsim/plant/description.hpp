#pragma once
// What the plant builds: the planar chaser (base, wheels, arm), the target and its fixture, the contact law, the
// options (panel, slosh, gripper, brakes, drive limits) and the step, in the plant's own terms. The plant reads
// nothing else; from_scenario.hpp builds one from a scenario, and a URDF reader can build one without a scenario.
// Units in the names; angles in rad; "base frame" and "target frame" are the bodies' CoM frames.
#include <array>
#include <optional>
#include <vector>

namespace ccsim::plant {

using Vec2 = std::array<double, 2>;

// A rigid body's mass properties, its box (the target's is its collision shape; the base's carries the panel's
// anchors) and its initial state: CoM position and velocity in W, angle and rate about +z.
struct BodyDescription {
  double mass_kg = 0;
  double inertia_kgm2 = 0;   // about the CoM, z axis
  Vec2 size_m{};
  Vec2 position_m{};
  double angle_rad = 0;
  Vec2 velocity_mps{};
  double rate_radps = 0;
};

// A reaction wheel at the base CoM, spinning about z; its mass is carried by the base.
struct WheelDescription {
  double spin_inertia_kgm2 = 0;
  double mass_kg = 0;                 // 0: massless (Bullet gets a placeholder mass, taken from the base)
  double initial_rate_radps = 0;      // relative to the base
  double max_torque_Nm = 0;           // with drive limits on
  double max_momentum_Nms = 0;        // with drive limits on: |rate| ≤ max_momentum_Nms / spin_inertia_kgm2
};

// An arm link (Table I's conventions): the joint at the previous link's end (joint 1 at the arm's mount), the CoM
// joint_to_com_m along the link, the next joint (or the EE) com_to_next_m further.
struct LinkDescription {
  double mass_kg = 0;
  double inertia_kgm2 = 0;            // about the CoM, z axis
  double joint_to_com_m = 0;
  double com_to_next_m = 0;
  double max_torque_Nm = 0;           // the joint drive's limit, with drive limits on
};

struct ArmDescription {
  Vec2 mount_m{};                     // joint 1 in the base frame
  std::vector<LinkDescription> links;
  std::vector<double> initial_angles_rad;  // relative joint angles; q = 0: straight along the base's +y
};

// The target: a free body with a fixture on its face.
struct TargetDescription {
  BodyDescription body;
  Vec2 fixture_point_m{};             // target frame
  Vec2 fixture_normal{0, 1};          // unit, target frame, into the target
};

// The paper's compliant contact at the EE tip: F = k_e δ + b_e δ̇ while δ > 0, never pulling.
struct ContactDescription {
  double stiffness_Npm = 0;
  double damping_Nspm = 0;
};

// The flexible solar panel (docs/plant.md "Panel"): a truss soft body anchored to the base.
struct PanelDescription {
  double youngs_modulus_Pa = 0;
  double density_kgpm3 = 0;
  double length_m = 0;
  double thickness_m = 0;             // bends across this (in the plane)
  double height_m = 0;                // out of the plane
  int bays = 1;
  double chord_spacing_m = 0;
  Vec2 mount_m{};                     // root midpoint, base frame
  double direction_rad = 0;           // panel axis in the base frame, from base +x
  double initial_tip_velocity_mps = 0;
};

// Fuel slosh: a point mass on a spring-damper, relative to the base CoM.
struct SloshDescription {
  double mass_kg = 0;
  double stiffness_Npm = 0;
  double damping_Nspm = 0;
  bool included_in_base_mass = true;  // true: the rigid base carries the base's mass less this one
  Vec2 initial_displacement_m{};      // base frame
};

// The gripper at the EE (docs/plant.md "Gripper").
struct GripperDescription {
  double closing_time_s = 0;
  double capture_radius_m = 0;        // tip to the fixture point, at closure
  double capture_angle_rad = 0;       // EE axis to the fixture normal, at closure
};

// The arm's joint brakes (docs/plant.md "Joint brakes").
struct BrakesDescription {
  double holding_torque_Nm = 0;       // every joint
  double engage_time_s = 0;
};

struct Description {
  double step_s = 0;                  // the fixed step of every Plant::step()
  BodyDescription base;
  std::vector<WheelDescription> wheels;
  ArmDescription arm;
  TargetDescription target;
  ContactDescription contact;
  std::optional<PanelDescription> panel;
  std::optional<SloshDescription> slosh;
  std::optional<GripperDescription> gripper;
  std::optional<BrakesDescription> brakes;
  bool drive_limits = false;          // the wheels' and joints' torque and the wheels' momentum limits applied
};

}  // namespace ccsim::plant
