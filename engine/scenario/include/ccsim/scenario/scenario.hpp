#pragma once
// Immutable scenario structs, built once from a validated tree. Units are in the names;
// angles are stored in radians (the files use degrees where the key says _deg).
// Planar systems move in the world x–y plane; angles are counter-clockwise about +z.
// No member carries a default value: every one starts at zero (or empty) and buildScenario sets it from the tree the
// schema has filled. The defaults live in one place, the schema table (schema_table.cpp, docs/scenarios.md).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ccsim/scenario/tree.hpp"

namespace ccsim::scenario {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

struct Simulation {
  double step_s{};
  double duration_s{};
  std::uint64_t seed{};
};

struct Base {
  double mass_kg{};
  double inertia_kgm2{};  // about the base CoM, z axis
  Vec2 size_m{};          // box extents (collision and drawing)
  Vec2 position_m{};      // CoM, world
  double angle_rad{};
  Vec2 velocity_mps{};
  double angular_velocity_radps{};
};

struct Wheel {
  double inertia_kgm2{};        // about its spin axis (z)
  double mass_kg{};             // carried by the base; its CoM is the base CoM
  double initial_rate_radps{};  // relative to the base
  // Drive limits (applied when System::actuators.limits; docs/plant.md "Actuator limits"): the motor torque, and the
  // momentum capacity, which bounds the spin rate relative to the base at max_momentum_Nms / inertia_kgm2.
  double max_torque_Nm{};
  double max_momentum_Nms{};
};

struct Link {
  double mass_kg{};
  double inertia_kgm2{};    // about the link CoM, z axis
  double joint_to_com_m{};  // r_i in Table I
  double com_to_next_m{};   // l_i in Table I (to the next joint, or to the EE for the last)
  double width_m{};         // drawing and collision thickness
  double max_torque_Nm{};   // the joint drive's torque limit (System::actuators.limits; docs/plant.md)
};

// Joint brakes (docs/plant.md "Joint brakes"): commanded by ActuatorCommand::brake_joints, engaged engage_time_s
// later, then each joint is held by friction up to holding_torque_Nm (it slips above it). Latched: never released.
struct JointBrakes {
  bool enabled{};
  double holding_torque_Nm{};  // every joint
  double engage_time_s{};      // from the command to engaged
};

struct Arm {
  Vec2 mount_m{};                          // joint 1 in the base frame (r0)
  std::vector<Link> links;
  std::vector<double> initial_angles_rad;  // relative joint angles, q = 0: straight along base +y
  JointBrakes brakes;
};

struct Target {
  double mass_kg{};
  double inertia_kgm2{};
  Vec2 size_m{};
  Vec2 position_m{};
  double angle_rad{};
  Vec2 velocity_mps{};
  double angular_velocity_radps{};
  Vec2 contact_point_m{};  // target frame (derived from size_m when not given)
  Vec2 contact_normal{};   // unit, target frame, into the target
};

struct Contact {
  double stiffness_Npm{};
  double damping_Nspm{};
  double friction{};  // Coulomb coefficient, spatial plant only
};

// The flexible solar panel (paper Table II): a cantilever on the base, bending in the x–y plane. Its mass
// rho L W H is carried in addition to the base's mass (docs/plant.md).
struct Panel {
  bool enabled{};
  double youngs_modulus_Pa{};
  double density_kgpm3{};
  double length_m{};
  double thickness_m{};               // W: bends across this (in the plane of motion)
  double height_m{};                  // H: out of the plane
  int bays{};                         // truss bays along the length
  double chord_spacing_m{};           // d: distance of the truss chords
  Vec2 mount_m{};                     // root midpoint in the base frame (the base's -x side)
  double direction_rad{};             // panel axis in the base frame, from base +x
  double initial_tip_velocity_mps{};  // transverse, along the static deflection shape (excitation)
};

// Fuel slosh (paper Sec. IV): a point mass on a planar spring-damper at the base CoM.
struct Slosh {
  bool enabled{};
  double mass_kg{};
  double stiffness_Npm{};
  double damping_Nspm{};
  bool included_in_base_mass{};   // true: the rigid base carries base.mass_kg - mass_kg
  Vec2 initial_displacement_m{};  // base frame, from the base CoM
};

using Vec6 = std::array<double, 6>;

// dimension: spatial (docs/model.md): the 3D description used by the model and `ccsim inspect`.
struct SpatialWheel {
  Vec3 axis{};
  Vec3 position_m{};
  double mass_kg{}, spin_inertia_kgm2{}, transverse_inertia_kgm2{};
  double max_torque_Nm{}, max_momentum_Nms{};  // with system.actuators.limits; 0: not limited
};
struct SpatialLink {
  Vec3 joint_position_m{};
  Vec3 joint_rpy_rad{};
  Vec3 axis{};
  Vec3 com_m{};
  double mass_kg{};
  Vec6 inertia_kgm2{};  // Ixx, Iyy, Izz, Ixy, Ixz, Iyz
  double max_torque_Nm{};  // with system.actuators.limits; 0: not limited
};
// The spatial plant's state at t = 0 (docs/plant.md, "The spatial plant"); the lists one entry each, or empty (all 0).
struct SpatialInitial {
  Vec3 base_position_m{};
  Vec3 base_rpy_rad{};
  Vec3 base_velocity_mps{};
  Vec3 base_angular_velocity_radps{};  // world axes
  std::vector<double> wheel_rates_radps, joint_angles_rad, joint_rates_radps;
};
// The free target in 3-D (enabled: the spatial plant has one).
struct SpatialTarget {
  bool enabled{};
  double mass_kg{};
  Vec6 inertia_kgm2{};            // about its CoM, target axes
  Vec3 size_m{};
  Vec3 position_m{};
  Vec3 rpy_rad{};
  Vec3 velocity_mps{};
  Vec3 angular_velocity_radps{};  // world axes
  Vec3 fixture_point_m{};         // target frame
  Vec3 fixture_normal{};          // unit, target frame, into the target
};
// A URDF <visual> primitive, for the film (docs/render.md, "Spatial films"): on the base (body −1, its frame B at its
// CoM) or on link `body` (its frame at its joint); its pose in that frame; box extents, or a cylinder's (diameter,
// diameter, length along its z), or a sphere's diameter in size_m; its material's colour (alpha 0: none given).
struct SpatialVisual {
  int body{};
  std::string shape{};  // box, cylinder, sphere, mesh (size_m: the mesh's scale on each axis)
  std::string mesh_file{};  // mesh: absolute
  Vec3 size_m{};
  Vec3 position_m{};
  Vec3 rpy_rad{};
  std::array<double, 4> rgba{};
};

// The panel of a spatial system (system.panel's plate, bays and spacing, enabled there): where it is and how it is
// turned on the base, and what a spatial truss adds (docs/plant.md, "The panel in 3-D").
struct SpatialPanel {
  Vec3 mount_m{};                 // root midpoint, base frame
  Vec3 axis{};                    // root to tip, base frame
  Vec3 normal{};                  // across the thickness (the flatwise bending direction), base frame
  double poisson_ratio{};
  double initial_edgewise_tip_velocity_mps{};
  double initial_tip_twist_rate_radps{};
};

struct SpatialSystem {
  Vec6 base_inertia_kgm2{};
  std::vector<SpatialWheel> wheels;
  std::vector<SpatialLink> links;
  Vec3 ee_position_m{};
  Vec3 ee_rpy_rad{};
  SpatialInitial initial;
  SpatialTarget target;
  SpatialPanel panel;
  std::string urdf_file;      // system.spatial.urdf.file, absolute, or empty: where wheels, links and the base came from
  std::vector<SpatialVisual> visuals;  // the URDF's visuals (boxes, cylinders, spheres, meshes): empty without a URDF
};

// The gripper at the EE (docs/plant.md): commanded closed by the controller (ActuatorCommand::gripper_close), it
// closes over closing_time_s; if the EE tip is then within the capture envelope of the target's contact point it
// holds the target rigidly (a Bullet multibody fixed constraint), otherwise it has closed on nothing.
struct Gripper {
  bool enabled{};
  double closing_time_s{};
  double capture_radius_m{};   // tip to the target's contact point, at closure
  double capture_angle_rad{};  // EE axis to the contact normal, at closure
};

// The actuators' limits (docs/plant.md "Actuator limits"): off, every drive gives any torque it is asked for (the
// paper's Simscape model); on, the plant saturates each joint and wheel at its max_torque_Nm and stops driving a
// wheel beyond its momentum capacity.
struct Actuators {
  bool limits{};
};

struct System {
  std::string dimension{};
  SpatialSystem spatial;
  Base base;
  std::vector<Wheel> wheels;
  Arm arm;
  Target target;
  Contact contact;
  Panel panel;
  Slosh slosh;
  Gripper gripper;
  Actuators actuators;
};

// A desired second-order error behaviour (ω_n, ζ), from which a law's gains are designed.
struct SecondOrderSpec {
  double natural_frequency_radps{};
  double damping_ratio{};
};

struct CccSpec {
  SecondOrderSpec free_space{};
  double free_space_mass_kg{};
  SecondOrderSpec contact{};
  double contact_mass_factor{};
  double desired_force_N{};
  double a1{}, a2{};
  double contact_threshold_N{};
  bool exact_force{};
  std::string force_compensation{};
  std::string target_acceleration{};
};

// controller.estimator (docs/estimation.md): between the sensors and the law; none passes the readings through.
struct EstimatorSpec {
  std::string type{};               // none | kalman
  double base_bandwidth_radps{};    // base position and attitude filters
  double ee_bandwidth_radps{};      // EE pose filters (the joint rates follow from them)
  double target_bandwidth_radps{};  // target pose filters
  double wheel_bandwidth_radps{};   // wheel-rate filter
  double bias_bandwidth_radps{};    // the EE filters' acceleration-bias state (the model's persistent error)
};

// controller.ccc_robust (docs/control.md, capture): the CCC with a virtual mass sized against the target.
struct CccRobustSpec {
  double contact_mass_ratio{};        // m_d = ratio · m_t (believed); K_p = 0, ω = sqrt(k_e / m_d)
  double contact_damping_ratio{};     // ζ of the relative contact loop
  double desired_force_N{};
  double contact_threshold_N{};       // unset in the file: contact_threshold_sigmas · sensors.force_sigma_N
  double contact_latch_s{};           // contact mode is kept this long after the force falls below threshold
  double approach_speed_mps{};        // final approach after the path: EE speed along the normal, relative
  double approach_release_s{};        // after the touch the approach speed's reference decays with this time constant
  double contact_gap_m{};             // a force counts as contact only with the EE this close to the face (cameras)
  double force_integral_per_s{};      // k_i of the force error's integral
  std::string normal_rate{};          // the relative normal speed in contact: force (Ḟ/k_e) | cameras
  std::string target_acceleration{};  // estimate | none
  std::string wheel_torque_hold{};    // average | instantaneous
  double force_ramp_s{};              // the desired force ramps from the touch over this time (0: a step)
  double wheel_authority{};           // rendezvous with limits: the share of the wheel's torque the push's moment takes
};

// controller.capture: when to close the gripper, and the stabilisation after the grasp.
struct CaptureSpec {
  double window_s{};                          // contact held this long (unset: trajectory.capture_window_s)
  double max_normal_speed_mps{};              // relative normal speed of the EE to the target's face
  double max_tangential_offset_m{};
  SecondOrderSpec stabilise{};                // the EE held at rest relative to the base after the grasp
  std::vector<double> hold_joint_angles_rad;  // the pose the stack is held in (empty: the pose at the grasp)
  double hold_motion_s{};                     // quintic from the grasp pose to the hold pose
  double detumble_s{};                        // the relative motion at the grasp decays over this (0: held at once)
};

// controller.rendezvous (docs/control.md, "Rendezvous with a moving fixture"): ccc_robust's free-space motion to a
// stand-off that moves with the target's fixture, the final approach along its current normal, and the park clear
// of the target while the fixture is out of reach. Off: the path to trajectory.ee_goal_m (a target at rest).
struct RendezvousSpec {
  bool enabled{};
  double standoff_m{};      // the stand-off's distance before the face, along the normal
  double min_approach_s{};  // the approach's duration: trajectory.duration_s, shortened down to this
                                        // when the fixture would be out of reach on arrival
  double replan_s{};             // a back-off to the stand-off
  double settle_position_m{};    // on the stand-off: pose error, and speed relative to it, within these
  double settle_speed_mps{};
  double settle_angle_rad{};
  double settle_s{};             // ... for this long before the final approach
  double glide_rate_per_s{};     // final approach: closing speed = rate · gap ...
  double glide_max_speed_mps{};  // ... at most this, at least ccc_robust.approach_speed_mps (the touch)
  double reach_margin_m{};       // the wrist this far inside the arm's reach annulus
  double reach_horizon_s{};      // the fixture must stay in reach this long from the stand-off
  double park_clearance_m{};     // the park: this far outside the target's swept circle
  double rigidise_speed_mps{};   // after the grasp, with brakes: the EE's motion relative to the base below
  double rigidise_rate_radps{};  // these for rigidise_s, then the brakes are commanded
  double rigidise_s{};
};

// controller.supervisor: the faults and the responses (back off and retry, else abort).
struct SupervisorSpec {
  int max_retries{};              // faults answered by a back-off; the next one aborts
  double closing_margin_mps{};    // the closing speed above the glide's reference by more than this: a fault
  double saturation_s{};          // saturation near the target this long: a fault
  double max_joint_rate_radps{};  // a joint rate estimate above this: unsafe, abort
  double max_command_Nm{};        // a commanded torque above this (or not finite): unsafe, abort
};

struct Controller {
  std::string law{};
  std::string spatial_attitude_error{};  // controller.spatial_attitude_error, or empty (quaternion)
  double manipulator_rate_hz{};
  double spacecraft_rate_hz{};
  SecondOrderSpec joint_pd{};
  SecondOrderSpec attitude{};
  SecondOrderSpec mbpd{};
  SecondOrderSpec impedance{};
  double impedance_mass_factor{};
  CccSpec ccc;
  EstimatorSpec estimator;
  CccRobustSpec ccc_robust;
  CaptureSpec capture;
  RendezvousSpec rendezvous;
  SupervisorSpec supervisor;
};

struct Trajectory {
  double start_s{};
  double duration_s{};
  std::vector<double> joint_goal_rad;  // joint_pd: final joint angles
  Vec2 ee_goal_m{};                    // task laws: path end (derived: the contact point at t = 0)
  double ee_goal_angle_rad{};          // derived: along the contact normal
  bool has_ee_goal_xyz{};              // spatial task laws: trajectory.ee_goal_xyz_m given
  Vec3 ee_goal_xyz_m{};
  bool has_ee_goal_rpy{};              // trajectory.ee_goal_rpy_deg given (else the EE keeps its initial orientation)
  Vec3 ee_goal_rpy_rad{};
  double capture_window_s{};           // contact must hold this long without a loss
};

struct CameraKeyframe {
  double t_s{};
  Vec3 eye_m{};
  Vec3 target_m{};
  double fov_y_deg{};
};

struct CameraSpec {
  std::string preset{};                   // top_down, oblique, follow_ee, custom
  Vec3 eye_m{};                           // used when preset == custom
  Vec3 target_m{};
  double fov_y_deg{};
  double follow_height_m{};               // follow_ee: height above the EE
  std::vector<CameraKeyframe> keyframes;  // non-empty: overrides the preset; t_s increasing
};

// A live plot over the frames; rect is (left, top, width, height) as fractions of the frame.
struct PlotPanelSpec {
  std::string plot;   // force, ee_error, ee_angle_error, attitude_error, joint_torques, wheel_torques
  std::array<double, 4> rect{};
  double window_s{};  // 0: whole run
};

struct Render {
  bool enabled{};
  int width{};
  int height{};
  int fps{};
  std::string antialiasing{};  // fxaa | msaa (4 samples) | none
  // render.meshes.<role>: resolved path ("" = a box) and where it was set ("file:line:col: render.meshes.<role>")
  struct Mesh {
    std::string path, where;
  };
  Mesh base_mesh, target_mesh;
  std::string font_path;  // resolved absolute path
  double font_size_px{};
  CameraSpec camera;
  bool caption{};
  std::string theme{};    // presentation | publication
  std::string look{};     // plain (unit boxes, one colour each) | realistic (spacecraft meshes)
  bool ee_path{};
  std::vector<PlotPanelSpec> panels;
};

struct Outputs {
  int telemetry_every_ticks{};           // one telemetry row every N control ticks
  int snapshot_every_frames{};           // 0: no PNG sequence
  bool video{};
  int video_crf{};
  std::string video_preset{};
  int video_threads{};
  std::vector<double> snapshot_times_s;  // extra snapshots at these times (nearest frame)
  // fig8.png (outputs.fig8, docs/render.md).
  struct Fig8 {
    bool enabled{};
    std::vector<double> panel_times_s;  // empty: from the run's phases, (a)-(c) and a capture's (d); else 1 to 6
    std::vector<std::string> labels;    // empty: "(a) initial position", ...; else one a panel
    int width_px{};                     // 0: each panel at render.width x render.height
    int columns{};                      // panels a row; 0: one row
    int font_px{};                      // caption size; 0: render.font_size_px, or width_px / 36 with width_px
  } fig8;
  bool plots{};
  std::array<int, 2> plot_size_px{};
  std::string snapshot_names{};         // frame: frame_NNNNNN.png; time: t_SSS.sss.png
  std::string plot_format{};            // png, svg, pdf, both (png, svg), all (png, svg, pdf)
  std::vector<double> plot_window_s;    // [] or [t0, t1]
  bool plot_paper_titles{};             // outputs.plot_titles: paper
  bool log{};                           // log.h5
  bool log_ticks{};                     // log.h5 also at every control tick
};

// metrics: how summary.json measures the run (docs/outputs.md); no key of it changes the simulation.
struct CaptureMetricsSpec {
  double hold_s{};                // settled: in the band this long after entering it
  double settled_speed_mps{};     // capture.settled_time_s: the target's speed relative to the base
  double settled_rate_radps{};    // ... and its rate relative to the base
  double detumbled_rate_radps{};  // capture.detumbled_time_s: the base's (the stack's) rate
  double final_window_s{};        // capture.relative_*_{rms,max}: the run's last this long
};
struct MetricsSpec {
  CaptureMetricsSpec capture;
};

struct GyroSpec {
  double rate_noise_radps_sqrt_s{};     // σ_v
  double bias_walk_radps_per_sqrt_s{};  // σ_u
  double initial_bias_radps{};
};

struct Sensors {
  bool noise{};
  double encoder_resolution_rad{};
  double camera_position_sigma_m{};
  double camera_angle_sigma_rad{};
  double force_sigma_N{};
  double moment_sigma_Nm{};           // the spatial six-axis F/T's moment channel
  double velocity_difference_period_s{};
  std::string velocity_model{};
  GyroSpec gyro;
};

struct Uncertainty {
  double base_mass_factor{}, base_inertia_factor{};
  Vec2 base_com_offset_m{};
  double contact_stiffness_factor{}, contact_damping_factor{};
  double target_mass_factor{};  // the controller's target mass (and inertia) / true
};

struct Conditions {
  bool ideal{};
  Uncertainty uncertainty;
};

struct Scenario {
  std::string name;         // file stem of the top-level scenario
  std::string source_path;  // as given on the command line
  Simulation simulation;
  System system;
  Sensors sensors;
  Conditions conditions;
  Controller controller;
  Trajectory trajectory;
  Render render;
  Outputs outputs;
  MetricsSpec metrics;
};

// A composed, validated scenario: the structs and the effective tree (defaults filled in),
// which is what gets written next to the outputs as scenario.yaml.
struct LoadedScenario {
  Scenario scenario;
  Node effective;
};

}  // namespace ccsim::scenario
