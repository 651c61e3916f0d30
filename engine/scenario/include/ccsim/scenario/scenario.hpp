#pragma once
// Immutable scenario structs, built once from a validated tree. Units are in the names;
// angles are stored in radians (the files use degrees where the key says _deg).
// Planar systems move in the world x–y plane; angles are counter-clockwise about +z.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ccsim/scenario/tree.hpp"

namespace ccsim::scenario {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;

struct Simulation {
  double step_s = 1e-4;
  double duration_s = 0;
  std::uint64_t seed = 1;
};

struct Base {
  double mass_kg = 0;
  double inertia_kgm2 = 0;       // about the base CoM, z axis
  Vec2 size_m{};                 // box extents (collision and drawing)
  Vec2 position_m{};             // CoM, world
  double angle_rad = 0;
  Vec2 velocity_mps{};
  double angular_velocity_radps = 0;
};

struct Wheel {
  double inertia_kgm2 = 0;       // about its spin axis (z)
  double mass_kg = 0;            // carried by the base; its CoM is the base CoM
  double initial_rate_radps = 0; // relative to the base
  // Drive limits (applied when System::actuators.limits; docs/plant.md "Actuator limits"): the motor torque, and the
  // momentum capacity, which bounds the spin rate relative to the base at max_momentum_Nms / inertia_kgm2.
  double max_torque_Nm = 0.1;
  double max_momentum_Nms = 1.0;
};

struct Link {
  double mass_kg = 0;
  double inertia_kgm2 = 0;       // about the link CoM, z axis
  double joint_to_com_m = 0;     // r_i in Table I
  double com_to_next_m = 0;      // l_i in Table I (to the next joint, or to the EE for the last)
  double width_m = 0.04;         // drawing and collision thickness
  double max_torque_Nm = 3.0;    // the joint drive's torque limit (System::actuators.limits; docs/plant.md)
};

// Joint brakes (docs/plant.md "Joint brakes"): commanded by ActuatorCommand::brake_joints, engaged engage_time_s
// later, then each joint is held by friction up to holding_torque_Nm (it slips above it). Latched: never released.
struct JointBrakes {
  bool enabled = false;
  double holding_torque_Nm = 3.0;  // every joint
  double engage_time_s = 0.03;     // from the command to engaged
};

struct Arm {
  Vec2 mount_m{};                       // joint 1 in the base frame (r0)
  std::vector<Link> links;
  std::vector<double> initial_angles_rad;  // relative joint angles, q = 0: straight along base +y
  JointBrakes brakes;
};

struct Target {
  double mass_kg = 0;
  double inertia_kgm2 = 0;
  Vec2 size_m{};
  Vec2 position_m{};
  double angle_rad = 0;
  Vec2 velocity_mps{};
  double angular_velocity_radps = 0;
  Vec2 contact_point_m{};        // target frame (derived from size_m when not given)
  Vec2 contact_normal{0, 1};     // unit, target frame, into the target
};

struct Contact {
  double stiffness_Npm = 1e6;
  double damping_Nspm = 100;
  double friction = 0;            // Coulomb coefficient, spatial plant only
};

// The flexible solar panel (paper Table II): a cantilever on the base, bending in the x–y plane. Its mass
// rho L W H is carried in addition to the base's mass (docs/plant.md).
struct Panel {
  bool enabled = false;
  double youngs_modulus_Pa = 15e6;
  double density_kgpm3 = 2700;
  double length_m = 0.75;
  double thickness_m = 0.002;      // W: bends across this (in the plane of motion)
  double height_m = 0.3;           // H: out of the plane
  int bays = 10;                   // truss bays along the length
  double chord_spacing_m = 0.02;   // d: distance of the truss chords
  Vec2 mount_m{-0.2165, 0};        // root midpoint in the base frame (the base's -x side)
  double direction_rad = 3.141592653589793;  // panel axis in the base frame, from base +x
  double initial_tip_velocity_mps = 0;       // transverse, along the static deflection shape (excitation)
};

// Fuel slosh (paper Sec. IV): a point mass on a planar spring-damper at the base CoM.
struct Slosh {
  bool enabled = false;
  double mass_kg = 1;
  double stiffness_Npm = 0.41;
  double damping_Nspm = 0.02;
  bool included_in_base_mass = true;   // true: the rigid base carries base.mass_kg - mass_kg
  Vec2 initial_displacement_m{};       // base frame, from the base CoM
};

using Vec6 = std::array<double, 6>;

// dimension: spatial (docs/model.md): the 3D description used by the model and `ccsim inspect`.
struct SpatialWheel {
  Vec3 axis{0, 0, 1};
  Vec3 position_m{};
  double mass_kg = 0, spin_inertia_kgm2 = 0, transverse_inertia_kgm2 = 0;
};
struct SpatialLink {
  Vec3 joint_position_m{};
  Vec3 joint_rpy_rad{};
  Vec3 axis{0, 0, 1};
  Vec3 com_m{};
  double mass_kg = 0;
  Vec6 inertia_kgm2{};  // Ixx, Iyy, Izz, Ixy, Ixz, Iyz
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
  bool enabled = false;
  double mass_kg = 0;
  Vec6 inertia_kgm2{};                 // about its CoM, target axes
  Vec3 size_m{};
  Vec3 position_m{};
  Vec3 rpy_rad{};
  Vec3 velocity_mps{};
  Vec3 angular_velocity_radps{};       // world axes
  Vec3 fixture_point_m{};              // target frame
  Vec3 fixture_normal{0, 0, 1};        // unit, target frame, into the target
};
struct SpatialSystem {
  Vec6 base_inertia_kgm2{1, 1, 1, 0, 0, 0};
  std::vector<SpatialWheel> wheels;
  std::vector<SpatialLink> links;
  Vec3 ee_position_m{};
  Vec3 ee_rpy_rad{};
  SpatialInitial initial;
  SpatialTarget target;
};

// The gripper at the EE (docs/plant.md): commanded closed by the controller (ActuatorCommand::gripper_close), it
// closes over closing_time_s; if the EE tip is then within the capture envelope of the target's contact point it
// holds the target rigidly (a Bullet multibody fixed constraint), otherwise it has closed on nothing.
struct Gripper {
  bool enabled = false;
  double closing_time_s = 0.2;
  double capture_radius_m = 0.01;      // tip to the target's contact point, at closure
  double capture_angle_rad = 0.1745;   // EE axis to the contact normal, at closure
};

// The actuators' limits (docs/plant.md "Actuator limits"): off, every drive gives any torque it is asked for (the
// paper's Simscape model); on, the plant saturates each joint and wheel at its max_torque_Nm and stops driving a
// wheel beyond its momentum capacity.
struct Actuators {
  bool limits = false;
};

struct System {
  std::string dimension = "planar";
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
  double natural_frequency_radps = 1;
  double damping_ratio = 1;
};

struct CccSpec {
  SecondOrderSpec free_space{0.6, 1.0};
  double free_space_mass_kg = 1.0;
  SecondOrderSpec contact{7.5, 1.0};
  double contact_mass_factor = 2.0;
  double desired_force_N = 1.0;
  double a1 = 1e12, a2 = 1e-12;
  double contact_threshold_N = 0;
  bool exact_force = false;
  std::string force_compensation = "cancel";
  std::string target_acceleration = "none";
};

// controller.estimator (docs/estimation.md): between the sensors and the law; none passes the readings through.
struct EstimatorSpec {
  std::string type = "none";            // none | kalman
  double base_bandwidth_radps = 10;     // base position and attitude filters
  double ee_bandwidth_radps = 10;       // EE pose filters (the joint rates follow from them)
  double target_bandwidth_radps = 10;   // target pose filters
  double wheel_bandwidth_radps = 5;     // wheel-rate filter
  double bias_bandwidth_radps = 3;      // the EE filters' acceleration-bias state (the model's persistent error)
};

// controller.ccc_robust (docs/control.md, capture): the CCC with a virtual mass sized against the target.
struct CccRobustSpec {
  double contact_mass_ratio = 2;        // m_d = ratio · m_t (believed); K_p = 0, ω = sqrt(k_e / m_d)
  double contact_damping_ratio = 1;     // ζ of the relative contact loop
  double desired_force_N = 1;
  double contact_threshold_N = 0;       // default: contact_threshold_sigmas · sensors.force_sigma_N
  double contact_latch_s = 0.05;        // contact mode is kept this long after the force falls below threshold
  double approach_speed_mps = 3e-4;     // final approach after the path: EE speed along the normal, relative
  double approach_release_s = 0.001;     // after the touch the approach speed's reference decays with this time constant
  double contact_gap_m = 0.005;         // a force counts as contact only with the EE this close to the face (cameras)
  double force_integral_per_s = 5;      // k_i of the force error's integral
  std::string normal_rate = "force";    // the relative normal speed in contact: force (Ḟ/k_e) | cameras
  std::string target_acceleration = "estimate";   // estimate | none
  std::string wheel_torque_hold = "average";      // average | instantaneous
  double force_ramp_s = 0;              // the desired force ramps from the touch over this time (0: a step)
  double wheel_authority = 0.8;         // rendezvous with limits: the share of the wheel's torque the push's moment takes
};

// controller.capture: when to close the gripper, and the stabilisation after the grasp.
struct CaptureSpec {
  double window_s = 1.0;                // contact held continuously this long (default trajectory.capture_window_s)
  double max_normal_speed_mps = 0.005;  // relative normal speed of the EE to the target's face
  double max_tangential_offset_m = 0.005;
  SecondOrderSpec stabilise{2.0, 1.0};  // the EE held at rest relative to the base after the grasp
  std::vector<double> hold_joint_angles_rad;  // the pose the stack is held in (empty: the pose at the grasp)
  double hold_motion_s = 3.0;           // quintic from the grasp pose to the hold pose
  double detumble_s = 0;                // the relative motion at the grasp decays over this time (0: held at once)
};

// controller.rendezvous (docs/control.md, "Rendezvous with a moving fixture"): ccc_robust's free-space motion to a
// stand-off that moves with the target's fixture, the final approach along its current normal, and the park clear
// of the target while the fixture is out of reach. Off: the path to trajectory.ee_goal_m (a target at rest).
struct RendezvousSpec {
  bool enabled = false;
  double standoff_m = 0.01;             // the stand-off's distance before the face, along the normal
  double min_approach_s = 5.0;          // the approach's duration: trajectory.duration_s, shortened down to this
                                        // when the fixture would be out of reach on arrival
  double replan_s = 4;                  // a back-off to the stand-off
  double settle_position_m = 0.003;     // on the stand-off: pose error, and speed relative to it, within these
  double settle_speed_mps = 0.002;
  double settle_angle_rad = 0.0174533;
  double settle_s = 0.5;                // ... for this long before the final approach
  double glide_rate_per_s = 3.0;        // final approach: closing speed = rate · gap ...
  double glide_max_speed_mps = 0.01;   // ... at most this, at least ccc_robust.approach_speed_mps (the touch)
  double reach_margin_m = 0.03;         // the wrist this far inside the arm's reach annulus
  double reach_horizon_s = 4;           // the fixture must stay in reach this long from the stand-off
  double park_clearance_m = 0.08;       // the park: this far outside the target's swept circle
  double rigidise_speed_mps = 0.001;    // after the grasp, with brakes: the EE's motion relative to the base below
  double rigidise_rate_radps = 1.7453e-3; // these for rigidise_s, then the brakes are commanded
  double rigidise_s = 0.5;
};

// controller.supervisor: the faults and the responses (back off and retry, else abort).
struct SupervisorSpec {
  int max_retries = 2;                  // faults answered by a back-off; the next one aborts
  double closing_margin_mps = 0.002;    // the closing speed above the glide's reference by more than this: a fault
  double saturation_s = 0.5;            // saturation near the target this long: a fault
  double max_joint_rate_radps = 1.5708; // a joint rate estimate above this: unsafe, abort
  double max_command_Nm = 20;           // a commanded torque above this (or not finite): unsafe, abort
};

struct Controller {
  std::string law = "joint_pd";
  double manipulator_rate_hz = 1000;
  double spacecraft_rate_hz = 1000;
  SecondOrderSpec joint_pd{2.0, 1.0};
  SecondOrderSpec attitude{0.6, 1.0};
  SecondOrderSpec mbpd{0.6, 1.0};
  SecondOrderSpec impedance{7.5, 1.0};
  double impedance_mass_factor = 2.0;
  CccSpec ccc;
  EstimatorSpec estimator;
  CccRobustSpec ccc_robust;
  CaptureSpec capture;
  RendezvousSpec rendezvous;
  SupervisorSpec supervisor;
};

struct Trajectory {
  double start_s = 0;
  double duration_s = 0;
  std::vector<double> joint_goal_rad;  // joint_pd: final joint angles
  Vec2 ee_goal_m{};                    // task laws: path end (derived: the contact point at t = 0)
  double ee_goal_angle_rad = 0;        // derived: along the contact normal
  double capture_window_s = 1.0;       // contact must hold this long without a loss
};

struct CameraKeyframe {
  double t_s = 0;
  Vec3 eye_m{};
  Vec3 target_m{};
  double fov_y_deg = 40;
};

struct CameraSpec {
  std::string preset = "top_down";   // top_down, oblique, follow_ee, custom
  Vec3 eye_m{};       // used when preset == custom
  Vec3 target_m{};
  double fov_y_deg = 40;
  double follow_height_m = 1.6;      // follow_ee: height above the EE
  std::vector<CameraKeyframe> keyframes;  // non-empty: overrides the preset; t_s increasing
};

// A live plot over the frames; rect is (left, top, width, height) as fractions of the frame.
struct PlotPanelSpec {
  std::string plot;   // force, ee_error, ee_angle_error, attitude_error, joint_torques, wheel_torques
  std::array<double, 4> rect{0.62, 0.03, 0.36, 0.3};
  double window_s = 0;  // 0: whole run
};

struct Render {
  bool enabled = true;
  int width = 1280;
  int height = 720;
  int fps = 30;
  std::string antialiasing = "fxaa";  // fxaa | msaa (4 samples) | none
  // render.meshes.<role>: resolved path ("" = a box) and where it was set ("file:line:col: render.meshes.<role>")
  struct Mesh {
    std::string path, where;
  };
  Mesh base_mesh, target_mesh;
  std::string font_path;       // resolved absolute path
  double font_size_px = 18;
  CameraSpec camera;
  bool caption = true;
  std::string theme = "presentation";  // presentation | publication
  std::string look = "realistic";      // plain (unit boxes, one colour each) | realistic (spacecraft meshes)
  bool ee_path = true;
  std::vector<PlotPanelSpec> panels;
};

struct Outputs {
  int telemetry_every_ticks = 1;   // one telemetry row every N control ticks
  int snapshot_every_frames = 0;   // 0: no PNG sequence
  bool video = true;
  int video_crf = 20;
  std::string video_preset = "veryfast";
  int video_threads = 1;
  std::vector<double> snapshot_times_s;   // extra snapshots at these times (nearest frame)
  // fig8.png (outputs.fig8, docs/render.md).
  struct Fig8 {
    bool enabled = true;
    std::vector<double> panel_times_s;  // empty: from the run's phases, (a)-(c) and a capture's (d); else 1 to 6
    std::vector<std::string> labels;    // empty: "(a) initial position", ...; else one a panel
    int width_px = 0;                   // 0: each panel at render.width x render.height
    int columns = 0;                    // panels a row; 0: one row
    int font_px = 0;                    // caption size; 0: render.font_size_px, or width_px / 36 with width_px
  } fig8;
  bool plots = true;
  std::array<int, 2> plot_size_px{1600, 1000};
  std::string snapshot_names = "frame";  // frame: frame_NNNNNN.png; time: t_SSS.sss.png
  std::string plot_format = "png";  // png, svg, pdf, both (png, svg), all (png, svg, pdf)
  std::vector<double> plot_window_s;  // [] or [t0, t1]
  bool plot_paper_titles = true;     // outputs.plot_titles: paper
  bool log = true;                 // log.h5
  bool log_ticks = false;          // log.h5 also at every control tick
};

// metrics: how summary.json measures the run (docs/outputs.md); no key of it changes the simulation.
struct CaptureMetricsSpec {
  double hold_s = 2.0;                       // settled: in the band this long after entering it
  double settled_speed_mps = 1e-3;           // capture.settled_time_s: the target's speed relative to the base
  double settled_rate_radps = 1.7453e-3;     // ... and its rate relative to the base (0.1 deg/s)
  double detumbled_rate_radps = 1.7453e-4;   // capture.detumbled_time_s: the base's (the stack's) rate (0.01 deg/s)
  double final_window_s = 2.0;               // capture.relative_*_{rms,max}: the run's last this long
};
struct MetricsSpec {
  CaptureMetricsSpec capture;
};

struct GyroSpec {
  double rate_noise_radps_sqrt_s = 3.1623e-7;     // σ_v
  double bias_walk_radps_per_sqrt_s = 3.1623e-10; // σ_u
  double initial_bias_radps = 0;
};

struct Sensors {
  bool noise = false;
  double encoder_resolution_rad = 0.003;
  double camera_position_sigma_m = 1.5e-5;
  double camera_angle_sigma_rad = 2.1213e-4;
  double force_sigma_N = 0.0077;
  double velocity_difference_period_s = 0.05;
  std::string velocity_model = "noise";
  GyroSpec gyro;
};

struct Uncertainty {
  double base_mass_factor = 1, base_inertia_factor = 1;
  Vec2 base_com_offset_m{};
  double contact_stiffness_factor = 1, contact_damping_factor = 1;
  double target_mass_factor = 1;   // the controller's target mass (and inertia) / true
};

struct Conditions {
  bool ideal = false;
  Uncertainty uncertainty;
};

struct Scenario {
  std::string name;            // file stem of the top-level scenario
  std::string source_path;     // as given on the command line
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
