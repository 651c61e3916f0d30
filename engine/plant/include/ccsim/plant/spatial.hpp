#pragma once
// The spatial plant (docs/plant.md, "The spatial plant"): the chaser of system.spatial as a free-floating Bullet
// Featherstone multibody in 3-D (double precision): a 6-DoF base, reaction wheels on any axes, an N-joint revolute
// arm, with wheel and joint torques as its only inputs. Its own description (SpatialDescription, filled from a
// scenario by plant::describeSpatial, from_scenario.hpp); the controller's model is built independently from the
// same scenario (engine/model), which is what the tests compare it with. Bullet stays behind this header.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "ccsim/plant/description.hpp"
#include "ccsim/plant/plant.hpp"

namespace ccsim::plant {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;   // row-major
using Quat = std::array<double, 4>;   // w, x, y, z; a body-to-world rotation

inline constexpr Mat3 kIdentity3{1, 0, 0, 0, 1, 0, 0, 0, 1};

struct SpatialBodyInertia {
  double mass_kg = 0;
  Vec3 com_m{};          // in the body's frame
  Mat3 inertia_kgm2{};   // about the CoM, body-frame axes (any symmetric positive definite tensor)
};

// A reaction wheel on the base: its CoM at position_B_m, spinning about axis_B (unit, base frame).
struct SpatialWheelDescription {
  Vec3 axis_B{0, 0, 1};
  Vec3 position_B_m{};
  double mass_kg = 0;                   // 0: massless (Bullet gets a placeholder mass, taken from the base)
  double spin_inertia_kgm2 = 0;
  double transverse_inertia_kgm2 = 0;   // about any axis through its CoM normal to the spin axis
  double max_torque_Nm = 0, max_momentum_Nms = 0;  // with drive_limits; 0: not limited
};

// Revolute joint i at joint_position_parent_m in its parent's frame (the base's, B, for the first), the joint frame
// turned by joint_rotation_parent from the parent's; link i's frame is the joint frame turned by q_i about `axis`.
struct SpatialLinkDescription {
  Vec3 joint_position_parent_m{};
  Mat3 joint_rotation_parent = kIdentity3;
  Vec3 axis{0, 0, 1};                   // unit, joint frame
  SpatialBodyInertia inertia;
  double max_torque_Nm = 0;             // with drive_limits; 0: not limited
};

// The state at t = 0: the base CoM's pose and twist in W, the wheels' rates relative to the base, the joints.
struct SpatialInitialState {
  Vec3 base_position_m{};
  Quat base_orientation{1, 0, 0, 0};
  Vec3 base_velocity_mps{};
  Vec3 base_angular_velocity_W_radps{};
  std::vector<double> wheel_rate_radps;    // one per wheel, or empty (all 0)
  std::vector<double> joint_angle_rad;     // one per link, or empty (all 0)
  std::vector<double> joint_rate_radps;    // one per link, or empty (all 0)
};

// The free target: a rigid body with a full inertia tensor, its pose and twist at t = 0, a grapple fixture on it.
struct SpatialTargetDescription {
  SpatialBodyInertia inertia;           // com_m must be zero: the target frame T is at its CoM
  Vec3 size_m{};                        // box extents (contact and drawing), T axes
  Vec3 position_m{};                    // CoM, W
  Quat orientation{1, 0, 0, 0};
  Vec3 velocity_mps{};
  Vec3 angular_velocity_W_radps{};
  Vec3 fixture_point_m{};               // T
  Vec3 fixture_normal{0, 0, 1};         // unit, T, into the target
};

// The flexible solar panel in 3-D (docs/plant.md, "The panel in 3-D"): a cantilevered plate L long, W thick, H wide,
// clamped on the base at its root, as a spatial mass-spring truss soft body (engine/plant/src/spatial_truss.hpp) that
// bends flatwise (across W) and edgewise (across H) and twists as the plate does. Its panel frame P: x along `axis_B`
// (root to tip), z along `normal_B` (across the thickness), y = z × x (across the width).
// The panel's truss nodes as the state carries them (SpatialPlantState::panel_nodes_m): four a station, station by
// station from the root, in this order (docs/plant.md, "The panel in 3-D").
enum SpatialPanelNode : int { kPanelEdgePlus = 0, kPanelEdgeMinus = 1, kPanelCentrePlus = 2, kPanelCentreMinus = 3 };
inline constexpr int kPanelNodesPerStation = 4;

struct SpatialPanelDescription {
  double youngs_modulus_Pa = 0, poisson_ratio = 0.3, density_kgpm3 = 0;
  double length_m = 0, thickness_m = 0, height_m = 0;
  int bays = 1;
  double chord_spacing_m = 0;           // the truss's centre nodes' spacing through the thickness
  Vec3 mount_B_m{};                     // the root's midpoint, base frame
  Vec3 axis_B{-1, 0, 0};                // unit, base frame
  Vec3 normal_B{0, -1, 0};              // unit, base frame, normal to axis_B (the planar panel's: z_B × axis_B)
  // The excitation at t = 0, on top of the base's rigid motion: tip velocities along the static tip-load shape
  // ξ²(3 − ξ)/2 (ξ = s/L), flatwise (along z) and edgewise (along y), and a twist rate growing linearly to the tip's.
  double initial_tip_velocity_mps = 0, initial_edgewise_tip_velocity_mps = 0, initial_tip_twist_rate_radps = 0;
};

struct SpatialDescription {
  double step_s = 0;
  double base_mass_kg = 0;
  Mat3 base_inertia_kgm2{};             // about the base CoM (the base frame B's origin), B axes
  std::vector<SpatialWheelDescription> wheels;
  std::vector<SpatialLinkDescription> links;
  Vec3 ee_position_last_m{};            // the EE in the last link's frame
  Mat3 ee_rotation_last = kIdentity3;
  SpatialInitialState initial;
  std::optional<SpatialTargetDescription> target;
  // The contact of the EE tip (a sphere of kSpatialTipRadius_m on the EE frame's +z axis, touching the EE point) with
  // the target's box: the paper's normal spring-damper F = max(0, k_e δ + b_e δ̇), and Coulomb friction of
  // coefficient `friction` against the sliding (0: frictionless, no tangential force).
  ContactDescription contact{1e6, 100};
  double friction = 0;
  // The gripper at the EE (docs/plant.md, "Gripper", the same as the plane's): closed by setGripperClose, the capture
  // envelope tested at closure on the EE point against the fixture and on the EE's +z against its normal, then a
  // fixed constraint between the last link and the target from their relative pose. Needs a target.
  std::optional<GripperDescription> gripper;
  // Fuel slosh in 3-D (docs/plant.md, "The spatial plant"): the point mass on an isotropic spring-damper at the base's
  // CoM, free along the base's three axes; its initial displacement's x and y in the base frame (z = 0).
  std::optional<SloshDescription> slosh;
  std::optional<SpatialPanelDescription> panel;
  // The joint brakes (docs/plant.md, "Joint brakes"; the planar plant's, on every arm joint): engaged engage_time_s
  // after setBrakes(true), then each joint held up to its holding torque, slipping above it.
  std::optional<BrakesDescription> brakes;
  // The drives' limits (system.actuators.limits, docs/plant.md "Actuator limits"; the planar plant's drives): each
  // wheel and joint torque clamped to its max_torque_Nm, no wheel torque that would spin a wheel beyond
  // max_momentum_Nms / spin inertia relative to the base. A limit of 0 does not limit.
  bool drive_limits = false;
};

inline constexpr double kSpatialTipRadius_m = 0.01;
// Below this sliding speed the friction force grows linearly from zero (a regularised Coulomb law: no chattering at
// the reversal of a sliding direction).
inline constexpr double kStictionSpeed_mps = 1e-5;

struct SpatialPose {
  Vec3 position_m{};
  Quat orientation{1, 0, 0, 0};
};

// The true state, as the plant integrates it. Only sensors and logging read it; never the controller.
struct SpatialPlantState {
  double t_s = 0;
  SpatialPose base;                                   // the base frame B (at its CoM)
  Vec3 base_velocity_mps{};                           // of the base CoM, W
  Vec3 base_angular_velocity_W_radps{};
  std::vector<double> wheel_angle_rad, wheel_rate_radps;   // relative to the base
  std::vector<double> joint_angle_rad, joint_rate_radps;
  std::vector<SpatialPose> link;                      // each link's frame (at its joint), W
  SpatialPose ee;
  // The target (none without one): its frame T at its CoM, its twist in W.
  bool has_target = false;
  SpatialPose target;
  Vec3 target_velocity_mps{};
  Vec3 target_angular_velocity_W_radps{};
  double contact_force_N = 0;                         // the normal force, EE on target (> 0 pressing)
  Vec3 contact_force_W_N{};                           // as a vector in W, EE on target
  Vec3 contact_point_W_m{};                           // where it acts (between the tip and the face); 0 without
  Vec3 contact_moment_W_Nm{};                         // its moment about the EE point (the wrist F/T's), EE on target
  double kinetic_energy_J = 0;                        // every body's, summed
  // The panel (none without one): its truss's nodes (W) and its tip's deflection from the undeformed panel the base
  // carries, in the panel frame: flatwise (z), edgewise (y), and its twist about the axis; its springs' energy.
  bool has_panel = false;
  std::vector<Vec3> panel_nodes_m;
  double panel_tip_deflection_m = 0, panel_tip_edgewise_m = 0, panel_tip_twist_rad = 0;
  double panel_potential_J = 0;
  bool has_slosh = false;                             // the slosh mass relative to the base CoM, base axes
  Vec3 slosh_displacement_m{}, slosh_velocity_mps{};
  double slosh_potential_J = 0;                       // its spring's, ½ k_s |d|² (with kinetic_energy_J: the energy)
  // The drives (with drive_limits): the torques applied over the last step, and whether each drive limited them.
  std::vector<double> wheel_torque_applied_Nm, joint_torque_applied_Nm;
  std::vector<bool> wheel_torque_saturated, wheel_speed_saturated, joint_torque_saturated;
  int gripper_state = 0;                              // 0 open, 1 closing, 2 holding, 3 closed on nothing
  int brake_state = 0;                                // 0 released, 1 engaging, 2 engaged (as the planar plant's)
  double brake_engaged_time_s = -1;
  double gripper_closure = 0, grasp_time_s = -1;
  Vec3 grasp_force_W_N{}, grasp_torque_Nm{};          // the grasp constraint's on the target (about its CoM, W); 0 unless holding
  // Every body's momentum, summed here (Bullet's getAngularMomentum omits the Σ m (c_i − c) × v_i term, Bullet
  // issue 2725): linear (W) and angular about the W origin, and the sums of the bodies' magnitudes (the scales).
  Vec3 momentum_Ns{};
  Vec3 angular_momentum_Nms{};
  double momentum_scale_Ns = 0, angular_momentum_scale_Nms = 0;
};

// The state at t = a.t_s + alpha (b.t_s − a.t_s), for frames taken between plant steps (the run's and a re-render's):
// positions, joint and wheel angles, the contact force and moment and the slosh mass linearly interpolated, every
// orientation along the great circle between its two (slerp, the shorter way round); the rest is b's (as the planar
// interpolate).
SpatialPlantState interpolate(const SpatialPlantState& a, const SpatialPlantState& b, double alpha);

class SpatialPlant {
 public:
  // Throws std::invalid_argument naming the problem. options.step_through_world: every step through Bullet's world
  // (the reference the direct step is tested against; the same numbers bit for bit).
  explicit SpatialPlant(const SpatialDescription& description, const PlantOptions& options = {});
  ~SpatialPlant();
  SpatialPlant(const SpatialPlant&) = delete;
  SpatialPlant& operator=(const SpatialPlant&) = delete;

  // Held until the next call, applied before every step; sizes must match the wheels and joints.
  void setTorques(const std::vector<double>& wheel_Nm, const std::vector<double>& joint_Nm);
  // The gripper's close command (latched; ignored without a gripper or once it has closed).
  void setGripperClose(bool close);
  // The brakes' engage command (latched; ignored without brakes or once commanded).
  void setBrakes(bool engage);
  void step();  // one step of step_s; throws DivergenceError (plant.hpp) on a non-finite state
  SpatialPlantState state() const;
  double time_s() const;
  // Whether the next step is the direct multibody step (direct_step.hpp) rather than Bullet's world's: until the gripper
  // holds, unless PlantOptions::step_through_world; never with the panel (the deformable world steps it).
  bool stepsDirectly() const;
  // The chaser's joint-space mass matrix at the current configuration (the target is not part of it; refused with
  // slosh or the panel, which the model has not: std::logic_error), row-major,
  // in the model's ordering v_q = [v_b (W), ω_b (W), q̇_rw, q̇] (engine/model): what the tests compare with the model's
  // M_q. Massless wheels count with their placeholder mass (kPlaceholderMass_kg in the plant, 1e-9 kg).
  std::vector<double> massMatrix() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ccsim::plant
