#pragma once
// The plant: a Bullet Featherstone multibody world (double precision) of the chaser (floating
// base, reaction wheels, arm) and the free-floating target. Bullet stays behind this header.
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/plant/description.hpp"
#include "ccsim/ports/ports.hpp"

namespace ccsim::plant {

// A planar rigid-body pose: world position of the body frame origin (m) and angle (rad).
struct Pose2 {
  std::array<double, 2> position_m{};
  double angle_rad = 0;
};

// The true state, as the plant integrates it. Only sensors and logging read this; never the controller.
struct PlantState {
  double t_s = 0;
  Pose2 base;                                  // base CoM
  std::array<double, 2> base_velocity_mps{};
  double base_rate_radps = 0;
  std::vector<double> wheel_angle_rad, wheel_rate_radps;   // relative to the base
  std::vector<double> joint_angle_rad, joint_rate_radps;   // relative joint angles
  std::vector<Pose2> link_com;                 // each arm link's CoM frame (y along the link)
  Pose2 ee;                                    // end-effector frame: angle of the last link's axis from world x
  Pose2 target;                                // target CoM
  std::array<double, 2> target_velocity_mps{};
  double target_rate_radps = 0;
  double contact_force_N = 0;                  // true normal force, EE on target (>0 pressing)
  std::array<double, 2> contact_force_W_N{};   // the same force as a vector in W (EE on target)
  std::array<double, 2> contact_point_W_m{NAN, NAN};  // where it acts (between the tip and the face), W; NaN: none
  // Flexible panel (system.panel.enabled; empty otherwise): truss node positions in W (x, y), two per
  // station from root (0) to tip (bays): [2i] on the chord at +d/2 along the panel normal (the axis turned
  // +90 deg), [2i+1] on the chord at -d/2. The root pair is anchored to the base.
  std::vector<std::array<double, 2>> panel_nodes_m;
  double panel_tip_deflection_m = 0;           // tip midpoint off the undeformed axis, along the normal (m)
  // Fuel slosh (system.slosh.enabled; zero otherwise): the mass relative to the base CoM, base frame.
  std::array<double, 2> slosh_displacement_m{};
  std::array<double, 2> slosh_velocity_mps{};  // rate of the displacement in the base frame
  // Gripper (system.gripper.enabled; docs/plant.md): 0 open, 1 closing, 2 holding the target (a Bullet multibody
  // fixed constraint between the last link and the target, frames from the relative pose at closure), 3 closed on
  // nothing (the target was outside the capture envelope when the fingers closed).
  int gripper_state = 0;
  double gripper_closure = 0;                  // 0 open .. 1 closed (linear over system.gripper.closing_time_s)
  double grasp_time_s = -1;                    // when the constraint engaged (-1: not yet)
  // The constraint's force and moment on the target (the applied impulses / dt), W; zero unless holding.
  std::array<double, 2> grasp_force_W_N{};
  double grasp_torque_Nm = 0;                  // about +z, at the target's CoM
  // Actuation (docs/plant.md "Actuator limits"): the torques the drives applied in the last step (= the command
  // without system.actuators.limits), joints 1.. and wheels 1.., and whether each drive limited its output then: the
  // torque clamped at max_torque_Nm, a wheel held at its momentum capacity (no torque drove it further).
  std::vector<double> joint_torque_applied_Nm, wheel_torque_applied_Nm;
  std::vector<bool> joint_torque_saturated, wheel_torque_saturated, wheel_speed_saturated;
  // Joint brakes (system.arm.brakes.enabled; docs/plant.md "Joint brakes"): 0 released, 1 engaging (commanded, within
  // engage_time_s), 2 engaged (every joint held up to holding_torque_Nm); when they engaged (-1: not yet).
  int brake_state = 0;
  double brake_engaged_time_s = -1;
  // Momentum totals include the panel nodes and the slosh mass.
  std::array<double, 2> momentum_Ns{};         // total linear momentum of every body
  double angular_momentum_z_Nms = 0;           // total angular momentum about the world origin
  double momentum_scale_Ns = 0;                // sum of the bodies' |m v|: the scale for relative drift
  double angular_momentum_scale_Nms = 0;       // sum of the bodies' |m r x v| + |I w|
};

// Thrown when the integration produced a non-finite or absurd value; names time, body and coordinate.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlantOptions {
  // Step the rigid plant (no panel) through btMultiBodyDynamicsWorld::stepSimulation instead of calling Bullet's
  // Featherstone routines directly. Both give the same numbers bit for bit (tests/plant); the world path is the
  // reference for that test and the floor the benchmarks measure against. With a panel the deformable world is
  // always stepped (it couples the soft body and the multibody in one solve). Once the gripper holds the target,
  // or the joint brakes have engaged, every step goes through the world too: its solver enforces the grasp constraint
  // and the brakes, the direct path has neither.
  bool step_through_world = false;
};

// The state at t = a.t_s + alpha (b.t_s − a.t_s): positions and angles linearly interpolated (angles the shorter way
// round); the rest is b's. The frames are taken at t = k / fps exactly, between plant steps.
PlantState interpolate(const PlantState& a, const PlantState& b, double alpha);

// One thread at a time: state() fills a cache on first use after a step (the runner owns the plant on its thread;
// frames get copies of the state).
class Plant {
 public:
  explicit Plant(const Description& description, const PlantOptions& options = {});
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Holds the command until the next call; applied before every step (Bullet clears applied
  // torques at each step). Sizes must match the wheels and joints.
  void setCommand(const ports::ActuatorCommand& command);
  // Advances one fixed step of the description's step_s. Throws DivergenceError.
  void step();
  // The whole true state after the last step, computed on the first call after it (a step computes only
  // what it needs itself: the link kinematics and the contact).
  const PlantState& state() const;
  // Bullet's joint-space mass matrix of the rigid chaser at the current state, row-major nv × nv in the
  // model's ordering v_q = [v_x, v_y, ω_z, q̇_rw, q̇] (base CoM velocity and rate in W), from the
  // articulated-body routines (M⁻¹ column by column, inverted). Does not change the simulation.
  // Throws std::logic_error when the slosh or the panel is enabled (their coordinates are not in v_q).
  std::vector<double> massMatrix() const;
  double time_s() const;
  // The true contact force magnitude after the last step (= state().contact_force_N, without the rest).
  double contactForce_N() const;
  // Whether the gripper holds the target after the last step (= state().gripper_state == 2, without the rest).
  bool gripperHolding() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable PlantState state_;
  mutable long state_steps_ = -1;  // the step state_ was read at
};

}  // namespace ccsim::plant
