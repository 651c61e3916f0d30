// The scenario schema: every key a scenario file may hold. docs/scenarios.md is generated from it
// (`ccsim schema`), and a test checks that the document is up to date.
#include "ccsim/scenario/schema.hpp"
#include "schema_fields.hpp"

namespace ccsim::scenario {
using namespace schema_fields;

namespace {

Field buildSchema() {
  const Range angle_deg = angleDeg();
  return section("", "a ccsim scenario", {
    optional(text("name", "the run's name: the caption, summary.json's scenario.name and `ccsim run`'s default output "
                  "directory out/<name>; letters, digits, '.', '_' and '-', at most 100; absent: the scenario file's "
                  "name without .yaml (a run's scenario.yaml records it, so re-running that file keeps the name)",
                  "")),
    section("simulation", "time stepping and randomness", {
      num("step_s", "plant integration step (s); the stiff contact needs about 1e-4; duration_s must be a whole "
          "number of steps, 1 to 1e10", "1.0e-4",
          Range{0.0, 0.01, true, false}),
      num("duration_s", "simulated time (s)", "", Range{0.0, 86400.0, true, false}),
      integer("seed", "seed of every random generator of the run", "1", between(0, 9.0e15)),
    }, true),
    systemSchema(),
    section("controller", "the control law and its loops", {
      choice("law", "control law: joint_pd (baseline), mbpd (eqs. 81–84), impedance (85–90), ccc (38–76), "
             "ccc_robust (the CCC for a free target, with capture: docs/control.md), none (the actuators off: "
             "spatial systems only); a spatial system runs none, joint_pd, mbpd, impedance and ccc so far",
             "joint_pd", {"joint_pd", "mbpd", "impedance", "ccc", "ccc_robust", "none"}),
      optional(choice("spatial_attitude_error", "spatial task laws' attitude rows: quaternion (rotation-vector errors "
                      "in the twist form, no singular pitch; used when absent) or euler (the ZYX Euler angles of eqs. "
                      "31–37 as written)", "", {"quaternion", "euler"})),
      num("manipulator_rate_hz", "rate of the joint-torque loop (Hz)", "1000", Range{0.0, 1.0e5, true, false}),
      num("spacecraft_rate_hz", "rate of the wheel-torque (attitude) loop (Hz); slower: torque and attitude held; "
          "its period a whole number of manipulator periods",
          "1000", Range{0.0, 1.0e5, true, false}),
      section("attitude", "spacecraft attitude loop (eqs. 53–54; joint_pd's wheel PD)", {
        num("natural_frequency_radps", "ω_n,b (rad/s)", "0.6", positive()),
        num("damping_ratio", "ζ_b", "1.0", positive()),
      }),
      section("joint_pd", "joint_pd: per-joint PD on the path, gains from the joint's own inertia", {
        num("natural_frequency_radps", "closed-loop natural frequency (rad/s)", "2.0", positive()),
        num("damping_ratio", "closed-loop damping ratio", "1.0", positive()),
      }),
      section("mbpd", "model-based PD (eqs. 81–84): unit-mass PD on [θ_b, x_e]", {
        num("natural_frequency_radps", "ω_n (rad/s)", "0.6", positive()),
        num("damping_ratio", "ζ", "1.0", positive()),
      }),
      section("impedance", "classical impedance (eqs. 85–90), the same gains on all of [θ_b, x_e]", {
        num("natural_frequency_radps", "ω_n (rad/s)", "7.5", positive()),
        num("damping_ratio", "ζ", "1.0", positive()),
        num("desired_mass_factor", "m_d / m_d,min (eq. 90 uses 2)", "2", Range{1.0, 1.0e6, false, false}),
      }),
      section("ccc", "Coordinated Compliant Control (eqs. 38–49, 66–76)", {
        section("free_space", "EE gains in free space (eqs. 58–60)", {
          num("natural_frequency_radps", "ω_n,e^f (rad/s)", "0.6", positive()),
          num("damping_ratio", "ζ_e^f", "1.0", positive()),
          num("desired_mass_kg", "m_d,e^f, arbitrary > 0 (kg)", "1.0", positive()),
        }),
        section("contact", "EE gains in contact (eqs. 67–70)", {
          num("natural_frequency_radps", "ω_n,e^c (rad/s)", "7.5", positive()),
          num("damping_ratio", "ζ_e^c", "1.0", positive()),
          num("desired_mass_factor", "m_d,e^c / m_d,e,min^c", "2", Range{1.0, 1.0e6, false, false}),
        }),
        num("desired_force_N", "f_d, desired steady contact force (N) (eq. 66)", "1.0", nonNegative()),
        num("a1", "blending parameter a1 (eq. 75), large", "1.0e12", positive()),
        num("a2", "blending parameter a2 (eq. 75), small", "1.0e-12", positive()),
        num("contact_threshold_N", "measured |F| at or below this is not contact (sensor noise, docs/control.md)",
            "0", nonNegative()),
        boolean("exact_force", "scale F_des so the steady wall force is f_d instead of f_d k_e/(K_p + k_e)", "false"),
        choice("force_compensation", "eq. 38's force term: cancel (+J̄e*ᵀF, removes the contact force), "
               "literal (−J̄e*ᵀF as printed), none", "cancel", {"cancel", "literal", "none"}),
        choice("target_acceleration", "ẍ_e,d in contact: none (as written, eq. 76) or from_force (F_ext / m_t, "
               "the free target's acceleration under the push; docs/control.md point 17)", "none",
               {"none", "from_force"}),
      }),
      section("estimator", "state estimation between the sensors and the law (docs/estimation.md)", {
        choice("type", "none (the law sees the readings) or kalman (model-based Kalman filters on the camera poses, "
               "attitude and gyro, driven by the commanded torques through the controller's model)", "none",
               {"none", "kalman"}),
        num("base_bandwidth_radps", "bandwidth of the base position and attitude filters (rad/s)", "10", positive()),
        num("ee_bandwidth_radps", "bandwidth of the EE pose filters, from which the joint rates follow (rad/s)", "10",
            positive()),
        num("target_bandwidth_radps", "bandwidth of the target pose filters (rad/s)", "10", positive()),
        num("wheel_bandwidth_radps", "bandwidth of the wheel-rate filter (rad/s)", "5", positive()),
        num("bias_bandwidth_radps", "bandwidth of the EE filters' acceleration-bias state, which learns the model's "
            "persistent acceleration error (rad/s)", "3", positive()),
      }),
      section("ccc_robust", "ccc_robust: the CCC against a free-floating target (docs/control.md, capture); free-space "
              "gains from ccc.free_space, attitude gains from controller.attitude", {
        num("contact_mass_ratio", "virtual mass in contact over the believed target mass, m_d / m_t; K_p = 0 and "
            "ω = sqrt(k_e / m_d)", "2", Range{0.01, 1.0e6, false, false}),
        num("contact_damping_ratio", "ζ of the relative contact loop", "1.0", positive()),
        num("desired_force_N", "f_d, the steady contact force (N)", "1.0", nonNegative()),
        optional(num("contact_threshold_N", "measured |F| at or below this is not contact (N); default "
                     "contact_threshold_sigmas · sensors.force_sigma_N", "", nonNegative())),
        num("contact_threshold_sigmas", "the default threshold in F/T noise σ: at 5σ the magnitude of the two-axis "
            "noise (Rayleigh) exceeds it once in 2.7e5 samples, and the contact gap check rejects those",
            "5", nonNegative()),
        num("contact_latch_s", "contact mode holds this long after |F| falls to the threshold (s)", "0.05",
            nonNegative()),
        num("approach_speed_mps", "final approach, from the end of the path to the touch: the EE's speed towards the "
            "target's face along the normal, relative to the target (m/s)", "3.0e-4", nonNegative()),
        num("approach_release_s", "from the touch, the approach speed's reference decays to zero with this time "
            "constant (s); 1 ms: at once", "0.001", positive()),
        num("contact_gap_m", "a measured force counts as contact only while the cameras put the EE within this distance "
            "of the target's face (m)", "0.005", positive()),
        num("force_integral_per_s", "gain k_i of the integral of f_d − F_n in contact (1/s; 0: none)", "5",
            nonNegative()),
        choice("normal_rate", "the relative normal speed the contact loop damps: force (Ḟ_n / k_e, from the F/T "
               "sensor) or cameras (the estimated EE and target velocities)", "force", {"force", "cameras"}),
        choice("target_acceleration", "ẍ_e,d in contact: estimate (the estimator's target acceleration, or F/m_t "
               "without one) or none", "estimate", {"estimate", "none"}),
        choice("wheel_torque_hold", "the wheel torque held between spacecraft ticks: average (allocated against the "
               "joint torques' mean over the last hold) or instantaneous (against this tick's, as the ccc)", "average",
               {"average", "instantaneous"}),
        num("force_ramp_s", "the desired force rises from zero at the touch to desired_force_N over this time, so "
            "the push's moment about the chaser grows at a pace the spacecraft loop follows (s; 0: a step)", "0",
            nonNegative()),
        num("wheel_authority", "with controller.rendezvous and system.actuators.limits: the push is limited so that its "
            "moment about the chaser's CoM takes at most this share of the wheel's torque limit (never below 3 "
            "contact thresholds)", "0.8", Range{0.0, 1.0, true, false}),
      }),
      section("rendezvous", "ccc_robust: the free-space motion to a stand-off moving with the target's fixture, the "
              "final approach along its normal, and the park while it is out of reach (docs/control.md, "
              "rendezvous); off: the path to trajectory.ee_goal_m", {
        boolean("enabled", "plan to the moving fixture, with the supervisor's fault responses", "false"),
        num("standoff_m", "the stand-off's distance before the fixture's face, along its normal (m)", "0.01",
            positive()),
        num("min_approach_s", "the approach lasts trajectory.duration_s, shortened in 0.5 s steps while the fixture "
            "would be out of reach on arrival, never below this (s), and with system.actuators.limits never so short "
            "that holding the attitude would ask the wheel for more than ccc_robust.wheel_authority of its torque "
            "limit (the demand, ~1/T², predicted from the controller's model: summary.json "
            "capture.approach_wheel_torque_Nm); at 5 s the EE's peak speed over robust_nonideal's 0.6 m is 0.23 m/s, "
            "twice the paper's path", "5", positive()),
        num("replan_s", "duration of a back-off to the stand-off (s); the park and the abort's stow take "
            "trajectory.duration_s, the approach from the park is sized as the first", "4", positive()),
        num("settle_position_m", "on the stand-off: the EE's position error before the final approach (m)", "0.003",
            positive()),
        num("settle_speed_mps", "on the stand-off: the EE's speed relative to it (m/s)", "0.002", positive()),
        num("settle_angle_deg", "on the stand-off: the EE's angle error (deg)", "1", positive()),
        num("settle_s", "the stand-off's tolerances hold this long before the final approach (s)", "0.5",
            nonNegative()),
        num("glide_rate_per_s", "final approach: the closing speed is this rate times the gap (1/s) ...", "3.0",
            positive()),
        num("glide_max_speed_mps", "... at most this, at least ccc_robust.approach_speed_mps (the touch) (m/s)",
            "0.01", positive()),
        num("reach_margin_m", "the wrist must be this far inside the arm's reach annulus (m)", "0.03", nonNegative()),
        num("reach_horizon_s", "from the stand-off, the fixture must stay in reach this long (s): the settle, the final "
            "approach, the capture window and the closing", "4", positive()),
        num("park_clearance_m", "the park, while the fixture is out of reach: this far outside the target's swept "
            "circle (m)", "0.08", positive()),
        num("rigidise_speed_mps", "after the grasp, with system.arm.brakes: the EE's speed relative to the base below "
            "which the arm may be braked (m/s) ...", "0.001", positive()),
        num("rigidise_rate_dps", "... and its rate relative to the base (deg/s) ...", "0.1", positive()),
        num("rigidise_s", "... both for this long; then the brakes are commanded, and once engaged the wheel alone "
            "holds the locked stack's attitude (s)", "0.5", nonNegative()),
      }),
      section("supervisor", "ccc_robust: the faults and the responses (with rendezvous: back off to the stand-off and "
              "retry; abort when the retries are spent)", {
        integer("max_retries", "faults answered by a back-off and a retry; the next fault aborts", "2",
                Range{0, 100, false, false}),
        num("closing_margin_mps", "the closing speed above the final approach's reference by more than this is a "
            "fault (m/s)", "0.002", positive()),
        num("saturation_s", "an actuator saturated this long between the stand-off and the grasp is a fault (s)",
            "0.5", positive()),
        num("max_joint_rate_dps", "a joint rate estimate above this is unsafe: abort (deg/s); robust_nonideal's joints "
            "peak at 28 deg/s", "90", positive()),
        num("max_command_Nm", "a commanded joint or wheel torque above this, or a non-finite one, is unsafe: abort; "
            "the paper's and the capture's cases command at most 1.6 N m", "20", positive()),
      }),
      section("capture", "ccc_robust: when the gripper closes, and the stabilisation after the grasp", {
        optional(num("window_s", "contact held continuously this long before the close command (s); default "
                     "trajectory.capture_window_s", "", nonNegative())),
        num("max_normal_speed_mps", "largest relative normal speed of the EE to the target's face (m/s)", "0.005",
            positive()),
        num("max_tangential_offset_m", "largest offset of the EE from the contact point along the face (m)", "0.005",
            positive()),
        section("stabilise", "after the grasp: the EE held at rest relative to the base (unit-mass PD on the stack's "
                "reduced dynamics), which brings the target to rest relative to the base", {
          num("natural_frequency_radps", "closed-loop natural frequency (rad/s)", "2.0", positive()),
          num("damping_ratio", "closed-loop damping ratio", "1.0", positive()),
        }),
        optional(numbers("hold_joint_angles_deg", "the joint angles the stack is held in (deg), one per link; "
                         "default: the pose at the grasp", "", 1, 7, angle_deg)),
        num("hold_motion_s", "duration of the quintic from the grasp pose to the hold pose (s)", "3", positive()),
        num("detumble_s", "the EE's motion relative to the base at the grasp (a moving fixture's) is brought to rest "
            "along a quintic over this time, so the wheel takes the target's momentum without a kick (s; 0: at once)",
            "0", nonNegative()),
      }),
    }),
    section("sensors", "what the controller measures (paper Table III, eqs. 77–78; docs/sensors.md)", {
      boolean("noise", "false: exact readings (ideal conditions); true: the noise models below", "false"),
      num("encoder_resolution_rad", "encoder quantum q (rad); 500 counts: 0.003", "0.003", positive()),
      num("camera_position_sigma_m", "camera position noise σ for base, EE and target (m)", "1.5e-5", nonNegative()),
      num("camera_angle_sigma_rad", "camera angle noise σ for EE and target (rad): √2 σ_p / 0.1 m marker baseline",
          "2.1213e-4", nonNegative()),
      num("force_sigma_N", "F/T force noise σ per component (N)", "0.0077", nonNegative()),
      num("moment_sigma_Nm", "F/T moment noise σ per component (N m), a spatial run's six-axis F/T: Table III has no "
          "moment channel; σ_F times 0.1 m, the marker baseline of the camera's figures (docs/sensors.md)", "7.7e-4",
          nonNegative()),
      num("velocity_difference_period_s", "ΔT of the first-difference rate estimates (eq. 77) (s)", "0.05", positive()),
      choice("velocity_model", "rates: noise (true rate + the eq. 77 noise, no lag) or difference (actual first "
             "differences of the noisy positions over ΔT)", "noise", {"noise", "difference"}),
      section("gyro", "base rate gyro, eq. 78 (Crassidis–Markley; units as corrected in paper-notes point 8)", {
        num("rate_noise_radps_sqrt_s", "angle random walk σ_v (rad/s^½)", "3.1623e-7", nonNegative()),
        num("bias_walk_radps_per_sqrt_s", "bias random walk σ_u (rad/s^3/2)", "3.1623e-10", nonNegative()),
        num("initial_bias_deg_per_hr", "initial bias b_0 (deg/hr)", "0.1"),
      }),
    }),
    section("conditions", "ideal or non-ideal operating conditions and the controller's model uncertainty", {
      boolean("ideal", "true: no panel, no slosh, no noise, one loop rate, no uncertainty (overrides those keys)",
              "false"),
      section("uncertainty", "the controller's model vs the plant (±10 % in the paper)", {
        num("base_mass_factor", "controller's base mass / true", "1.0", positive()),
        num("base_inertia_factor", "controller's base inertia / true", "1.0", positive()),
        vec("base_com_offset_m", "error of the controller's base CoM, base frame (m): its joint-1 mount is r0 − offset",
            2, "[0, 0]"),
        num("contact_stiffness_factor", "controller's k_e / true", "1.0", positive()),
        num("contact_damping_factor", "controller's b_e / true", "1.0", positive()),
        num("target_mass_factor", "controller's target mass and inertia / true", "1.0", positive()),
      }),
    }),
    section("trajectory", "the desired path (quintic rest-to-rest, eq. 57 with its sign fixed)", {
      num("start_s", "when the motion starts (s)", "0", nonNegative()),
      num("duration_s", "duration of the motion (s)", "", positive()),
      optional(numbers("joint_goal_deg", "joint_pd: final relative joint angles (deg), one per link (of system.spatial's "
                       "arm for a spatial system)", "", 1, 7,
                       angle_deg)),
      optional(vec("ee_goal_m", "task laws: EE path end, world (m); default: the target's contact point at t = 0",
                   2, "")),
      optional(num("ee_goal_angle_deg", "task laws: EE angle at the path end (deg); default: along the contact normal",
                   "", angle_deg)),
      optional(vec("ee_goal_xyz_m", "spatial task laws: the EE point's path end, world (m); needed by a spatial task law",
                   3, "")),
      optional(vec("ee_goal_rpy_deg", "spatial task laws: the EE frame at the path end, roll, pitch, yaw about world "
                   "x, y, z (deg; R = Rz Ry Rx); default: the EE's orientation at t = 0", 3, "")),
      num("capture_window_s", "how long contact must hold without a loss for the capture to count (s)", "1.0",
          nonNegative()),
    }, true),
    section("render", "offscreen frames", {
      boolean("enabled", "render frames at all (false: telemetry only, like --no-render)", "true"),
      integer("width", "frame width (px), even", "1280", between(16, 7680), true),
      integer("height", "frame height (px), even", "720", between(16, 4320), true),
      integer("fps", "frames per simulated second; frame k shows t = k / fps", "30", between(1, 240)),
      choice("antialiasing", "fxaa (post-process over the rectangle that holds the bodies and the path: the "
             "fast default), msaa (4 samples: ~1.5x the render time on llvmpipe), or none", "fxaa",
             {"fxaa", "msaa", "none"}),
      path("font", "TTF font of the overlays", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"),
      num("font_size_px", "overlay font size (px)", "18", between(6, 96)),
      section("camera", "the view", {
        choice("preset", "top_down (like the paper's Fig. 8), oblique, follow_ee (looks down at the end effector), "
               "or custom (eye/target below)", "top_down", {"top_down", "oblique", "follow_ee", "custom"}),
        vec("eye_m", "custom: camera position, world (m)", 3, "[0, 0.5, 6]"),
        vec("target_m", "custom: point looked at, world (m)", 3, "[0, 0.5, 0]"),
        num("fov_y_deg", "vertical field of view (deg)", "40", Range{1.0, 170.0, false, false}),
        num("follow_height_m", "follow_ee: camera height above the end effector (m)", "1.6",
            Range{0.05, 1000.0, false, false}),
        list("keyframes", "camera keyframes over time: when given they override the preset; eye, target and "
             "field of view are interpolated (smoothstep) between neighbours and held before the first and "
             "after the last", 0, 1000, {
          num("t_s", "time of the keyframe (s), increasing", "", nonNegative()),
          vec("eye_m", "camera position, world (m)", 3, ""),
          vec("target_m", "point looked at, world (m)", 3, ""),
          num("fov_y_deg", "vertical field of view (deg)", "40", Range{1.0, 170.0, false, false}),
        }, false),
      }),
      section("meshes", "meshes (OBJ, glTF or GLB, read with assimp; z up) drawn instead of boxes; each is "
              "scaled uniformly to fit the body's footprint (its size_m) and centred on the body", {
        optional(path("base", "the chaser base's mesh; default: a box", "")),
        optional(path("target", "the target's mesh; default: a box", "")),
      }),
      boolean("caption", "draw the caption (time, phase, controller) top-left", "true"),
      choice("theme", "presentation: dark background, grid, full shadows, version in the caption; publication: light "
             "background and panels, a faint grid, soft shadows, no version, text scaled with the frame height "
             "(render.font_size_px at 720 px)", "presentation", {"presentation", "publication"}),
      choice("look", "the bodies' models: realistic (the generated spacecraft meshes of assets/meshes/: a chaser bus in "
             "gold MLI with a radiator deck, adapter ring, star tracker and antenna, a target bus in black MLI with a "
             "grapple fixture on its contact point, the panel as a solar array, the EE as the plant's tip sphere, "
             "studio lighting) or plain (unit boxes and cylinders in one colour each, as the paper's figures; the "
             "paper's cases set it); render.meshes replaces a body's mesh in either", "realistic",
             {"plain", "realistic"}),
      boolean("ee_path", "draw the end effector's path so far in every frame", "true"),
      list("panels", "live plot panels drawn over the frames (none by default)", 0, 16, {
        choice("plot", "what the panel shows: force (true, measured, f_d; Fig. 4/5), ee_error (x and y; Fig. 6 a-b), "
               "ee_error_x, ee_error_y, "
               "ee_angle_error (Fig. 6 c), attitude_error (Fig. 6 d), joint_torques, wheel_torques (Fig. 7)", "",
               {"force", "ee_error", "ee_error_x", "ee_error_y", "ee_angle_error", "attitude_error", "joint_torques",
                "wheel_torques"}),
        vec("rect", "left, top, width, height as fractions of the frame (0..1)", 4, "[0.62, 0.03, 0.36, 0.3]",
            between(0, 1)),
        num("window_s", "time axis span: the last window_s seconds (0: the whole run)", "0", nonNegative()),
      }, false),
    }),
    section("outputs", "what a run writes besides telemetry.csv, summary.json and scenario.yaml", {
      integer("telemetry_every_ticks", "one telemetry row every N manipulator control ticks", "1", between(1, 1.0e6)),
      integer("snapshot_every_frames", "write snapshots/frame_NNNNNN.png every N frames (0: none)", "0",
              between(0, 1.0e6)),
      boolean("video", "encode video.mp4 (H.264) from the frames", "true"),
      integer("video_crf", "libx264 constant rate factor (0 lossless .. 51 worst)", "20", between(0, 51)),
      choice("video_preset", "libx264 speed preset", "veryfast",
             {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow"}),
      integer("video_threads", "encoder threads (the file is bit-identical for a fixed count)", "1", between(1, 16)),
      numbers("snapshot_times_s", "also write snapshots/frame_NNNNNN.png at these times (s): the frame "
              "k = round(t fps)", "[]", 0, 10000, nonNegative()),
      shorthand(section("fig8", "fig8.png, the paper's Fig. 8: the run at a few times, top-down, with the EE path "
                        "(`fig8: true` or `false` alone sets `enabled`)", {
        boolean("enabled", "write fig8.png", "true"),
        numbers("panel_times_s", "the panels' times (s), 1 to 6; empty: (a) the start, (b) free-space motion, (c) the "
                "first contact and, for a capture run that grasps, (d) captured, from the run's phases", "[]", 0, 6,
                nonNegative()),
        strings("labels", "the panels' captions, one a panel; empty: (a) initial position, (b) free-space motion, "
                "(c) contact (no contact when the run never touched), (d) captured; without panel_times_s: 3, or 4 "
                "for a gripper run", "[]", 0, 6),
        integer("width_px", "the figure's width (px): its panels are drawn at their size in it (not scaled down) and "
                "the captions' font follows font_px; 0: every panel at render.width x render.height", "0",
                between(0, 16384)),
        integer("columns", "panels a row (2 for a 2 x 2 figure of four); 0: one row", "0", between(0, 6)),
        integer("font_px", "the captions' size (px); 0: render.font_size_px, or with width_px, width_px / 36 (7 pt "
                "when the figure is printed one 3.5 in column wide)", "0", between(0, 400)),
      }), "enabled"),
      boolean("plots", "write plots/: force.png (Figs. 4/5), errors.png (Fig. 6), torques.png (Fig. 7)", "true"),
      integers(vec("plot_size_px", "width and height of each plots/ PNG (px)", 2, "[1600, 1000]", between(64, 8192))),
      choice("snapshot_names", "snapshot file names: frame (frame_NNNNNN.png, the frame number) or time "
             "(t_SSS.sss.png, the frame's run time in seconds: names that survive another fps or a slow-motion "
             "`ccsim render`)", "frame", {"frame", "time"}),
      choice("plot_format", "plots/ as PNG images, SVG or PDF vector files: png, svg, pdf, both (png and svg) or "
             "all (png, svg and pdf)", "png", {"png", "svg", "pdf", "both", "all"}),
      numbers("plot_window_s", "plots/ only from t0 to t1 (s): [t0, t1], e.g. the contact; empty: the whole run", "[]",
              0, 2, nonNegative()),
      choice("plot_titles", "the figures' titles: paper (\"Figs. 4/5: ...\", the paper's numbers) or plain", "paper",
             {"paper", "plain"}),
      boolean("log", "write log.h5: the state at every frame time (render.fps, also with --no-render) and the "
              "telemetry, for `ccsim render` and analysis (docs/outputs.md)", "true"),
      boolean("log_ticks", "log.h5 also holds the state at every manipulator control tick (/ticks)", "false"),
    }),
    section("metrics", "how summary.json measures the run (docs/outputs.md); no key here changes the simulation or "
            "telemetry.csv", {
      section("capture", "gripper runs: when the stack settled and detumbled after the grasp (a quantity settles when "
              "it enters its band and then stays in it for hold_s, inside the run), and the end of the run", {
        num("hold_s", "how long a quantity must stay in its band after entering it to have settled (s)", "2",
            nonNegative()),
        num("settled_speed_mps", "capture.settled_time_s: band of the target's CoM speed relative to the base's "
            "rigid motion (m/s)", "0.001", positive()),
        num("settled_rate_dps", "capture.settled_time_s: band of the target's rate relative to the base (deg/s)",
            "0.1", positive()),
        num("detumbled_rate_dps", "capture.detumbled_time_s: band of the base's rate, the stack's after the grasp "
            "(deg/s)", "0.01", positive()),
        num("final_window_s", "capture.relative_speed_rms_mps and _max_mps, relative_rate_rms_dps and _max_dps: over "
            "the run's last final_window_s (s)", "2", positive()),
      }),
    }),
  });
}

}  // namespace

const Field& scenarioSchema() {
  static const Field schema = buildSchema();
  return schema;
}

}  // namespace ccsim::scenario
