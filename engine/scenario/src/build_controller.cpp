// buildScenario's controller section (the laws, the estimator, ccc_robust, the rendezvous, the supervisor, the
// capture), and the sensors and conditions.
#include "build_common.hpp"

namespace ccsim::scenario::build {

void buildController(const Node& root, Scenario& s) {
  const Node& ctl = at(root, "controller");
  s.controller.law = text(ctl, "law");
  s.controller.spatial_attitude_error = ctl.find("spatial_attitude_error") ? text(ctl, "spatial_attitude_error") : "";
  s.controller.manipulator_rate_hz = number(ctl, "manipulator_rate_hz");
  s.controller.spacecraft_rate_hz = number(ctl, "spacecraft_rate_hz");
  auto spec = [&](const Node& n) {
    return SecondOrderSpec{number(n, "natural_frequency_radps"), number(n, "damping_ratio")};
  };
  s.controller.joint_pd = spec(at(ctl, "joint_pd"));
  s.controller.attitude = spec(at(ctl, "attitude"));
  s.controller.mbpd = spec(at(ctl, "mbpd"));
  s.controller.impedance = spec(at(ctl, "impedance"));
  s.controller.impedance_mass_factor = number(at(ctl, "impedance"), "desired_mass_factor");
  const Node& ccc = at(ctl, "ccc");
  auto& c = s.controller.ccc;
  c.free_space = spec(at(ccc, "free_space"));
  c.free_space_mass_kg = number(at(ccc, "free_space"), "desired_mass_kg");
  c.contact = spec(at(ccc, "contact"));
  c.contact_mass_factor = number(at(ccc, "contact"), "desired_mass_factor");
  c.desired_force_N = number(ccc, "desired_force_N");
  c.a1 = number(ccc, "a1");
  c.a2 = number(ccc, "a2");
  c.contact_threshold_N = number(ccc, "contact_threshold_N");
  c.exact_force = flag(ccc, "exact_force");
  c.force_compensation = text(ccc, "force_compensation");
  c.target_acceleration = text(ccc, "target_acceleration");
  const Node& est = at(ctl, "estimator");
  s.controller.estimator = EstimatorSpec{text(est, "type"), number(est, "base_bandwidth_radps"),
                                         number(est, "ee_bandwidth_radps"), number(est, "target_bandwidth_radps"),
                                         number(est, "wheel_bandwidth_radps"), number(est, "bias_bandwidth_radps")};
  const Node& rob = at(ctl, "ccc_robust");
  s.controller.ccc_robust = CccRobustSpec{number(rob, "contact_mass_ratio"), number(rob, "contact_damping_ratio"),
                                          number(rob, "desired_force_N"),
                                          rob.find("contact_threshold_N")
                                              ? number(rob, "contact_threshold_N")
                                              : number(rob, "contact_threshold_sigmas") *
                                                    number(at(root, "sensors"), "force_sigma_N"),
                                          number(rob, "contact_latch_s"), number(rob, "approach_speed_mps"),
                                          number(rob, "approach_release_s"), number(rob, "contact_gap_m"),
                                          number(rob, "force_integral_per_s"), text(rob, "normal_rate"),
                                          text(rob, "target_acceleration"),
                                          text(rob, "wheel_torque_hold"), number(rob, "force_ramp_s"),
                                          number(rob, "wheel_authority")};
  const Node& rv = at(ctl, "rendezvous");
  s.controller.rendezvous = RendezvousSpec{flag(rv, "enabled"), number(rv, "standoff_m"), number(rv, "min_approach_s"),
                                           number(rv, "replan_s"), number(rv, "settle_position_m"),
                                           number(rv, "settle_speed_mps"), number(rv, "settle_angle_deg") * kDegToRad,
                                           number(rv, "settle_s"), number(rv, "glide_rate_per_s"),
                                           number(rv, "glide_max_speed_mps"), number(rv, "reach_margin_m"),
                                           number(rv, "reach_horizon_s"), number(rv, "park_clearance_m"),
                                           number(rv, "rigidise_speed_mps"), number(rv, "rigidise_rate_dps") * kDegToRad,
                                           number(rv, "rigidise_s")};
  const Node& sup = at(ctl, "supervisor");
  s.controller.supervisor = SupervisorSpec{static_cast<int>(number(sup, "max_retries")),
                                           number(sup, "closing_margin_mps"), number(sup, "saturation_s"),
                                           number(sup, "max_joint_rate_dps") * kDegToRad,
                                           number(sup, "max_command_Nm")};
  const Node& cap = at(ctl, "capture");
  auto& cs = s.controller.capture;
  cs.window_s = cap.find("window_s") ? number(cap, "window_s") : number(at(root, "trajectory"), "capture_window_s");
  cs.max_normal_speed_mps = number(cap, "max_normal_speed_mps");
  cs.max_tangential_offset_m = number(cap, "max_tangential_offset_m");
  cs.stabilise = spec(at(cap, "stabilise"));
  if (cap.find("hold_joint_angles_deg") != nullptr) cs.hold_joint_angles_rad = numbers(cap, "hold_joint_angles_deg", kDegToRad);
  cs.hold_motion_s = number(cap, "hold_motion_s");
  cs.detumble_s = number(cap, "detumble_s");
}

void buildSensorsAndConditions(const Node& root, Scenario& s) {
  const Node& sens = at(root, "sensors");
  auto& se = s.sensors;
  se.noise = flag(sens, "noise");
  se.encoder_resolution_rad = number(sens, "encoder_resolution_rad");
  se.camera_position_sigma_m = number(sens, "camera_position_sigma_m");
  se.camera_angle_sigma_rad = number(sens, "camera_angle_sigma_rad");
  se.force_sigma_N = number(sens, "force_sigma_N");
  se.moment_sigma_Nm = number(sens, "moment_sigma_Nm");
  se.velocity_difference_period_s = number(sens, "velocity_difference_period_s");
  se.velocity_model = text(sens, "velocity_model");
  const Node& gyro = at(sens, "gyro");
  se.gyro = GyroSpec{number(gyro, "rate_noise_radps_sqrt_s"), number(gyro, "bias_walk_radps_per_sqrt_s"),
                     number(gyro, "initial_bias_deg_per_hr") * kDegToRad / 3600.0};
  const Node& cond = at(root, "conditions");
  const Node& unc = at(cond, "uncertainty");
  s.conditions.ideal = flag(cond, "ideal");
  s.conditions.uncertainty = Uncertainty{number(unc, "base_mass_factor"), number(unc, "base_inertia_factor"),
                                         vec2(unc, "base_com_offset_m"), number(unc, "contact_stiffness_factor"),
                                         number(unc, "contact_damping_factor"), number(unc, "target_mass_factor")};
  if (s.conditions.ideal) {  // the paper's ideal conditions: every non-ideal effect off
    s.system.panel.enabled = false;
    s.system.slosh.enabled = false;
    s.sensors.noise = false;
    s.controller.spacecraft_rate_hz = s.controller.manipulator_rate_hz;
    s.conditions.uncertainty = Uncertainty{1, 1, {0, 0}, 1, 1, 1};  // the controller's model is the truth
  }
}

}  // namespace ccsim::scenario::build
