// The gripper (system.gripper) against independent truth: the closing schedule in plant steps, the capture
// envelope, a grasp that neither snaps nor slips, momentum through and after the grasp, and the reported constraint
// force and moment against Newton's and Euler's laws on the target. Rigid and with the flexible panel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

constexpr double kDegToRad = M_PI / 180;

// The demo system with the arm bent at [20, -40, 20] deg: the EE axis points along world +y (90 deg + the sum of
// the joint angles). The target is placed in front of the tip in test code.
scenario::Scenario demo(const std::vector<scenario::Override>& o) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

struct GraspSetup {
  double step_s = 1e-4;
  bool panel = false;
  // The target's contact point (the middle of its -y face, normal +y into it) relative to the EE tip, W, and the
  // target's angle; its velocity and rate.
  std::array<double, 2> contact_from_tip_m{};
  double target_angle_deg = 0;
  std::array<double, 2> target_velocity_mps{};
  double target_rate_dps = 0;
};

scenario::Scenario graspScenario(const GraspSetup& g) {
  std::vector<scenario::Override> o = {{"system.arm.initial_angles_deg=[20, -40, 20]"},
                                       {"system.gripper.enabled=true"},
                                       {"simulation.step_s=" + std::to_string(g.step_s)}};
  if (g.panel) {
    o.push_back({"system.panel.enabled=true"});
    o.push_back({"system.panel.initial_tip_velocity_mps=0.02"});  // swinging when the grasp comes
  }
  auto s = demo(o);
  const auto tip = plant::Plant(plant::describe(s)).state().ee.position_m;
  const double a = g.target_angle_deg * kDegToRad, c = std::cos(a), sn = std::sin(a);
  const auto& cp = s.system.target.contact_point_m;  // default: (0, -size/2), target frame
  const double cx = tip[0] + g.contact_from_tip_m[0], cy = tip[1] + g.contact_from_tip_m[1];
  s.system.target.position_m = {cx - (c * cp[0] - sn * cp[1]), cy - (sn * cp[0] + c * cp[1])};
  s.system.target.angle_rad = a;
  s.system.target.velocity_mps = g.target_velocity_mps;
  s.system.target.angular_velocity_radps = g.target_rate_dps * kDegToRad;
  return s;
}

// The EE tip in the target frame and the EE angle relative to the target's.
std::array<double, 3> tipInTarget(const plant::PlantState& st) {
  const double c = std::cos(st.target.angle_rad), sn = std::sin(st.target.angle_rad);
  const double dx = st.ee.position_m[0] - st.target.position_m[0], dy = st.ee.position_m[1] - st.target.position_m[1];
  return {c * dx + sn * dy, -sn * dx + c * dy, std::remainder(st.ee.angle_rad - st.target.angle_rad, 2 * M_PI)};
}

// Internal, sign-changing wheel and joint torques (they cannot change the total momentum).
ports::ActuatorCommand torques(double t_s) {
  const double ph = std::sin(2 * M_PI * 0.5 * t_s), ph2 = std::cos(2 * M_PI * 0.5 * t_s);
  return ports::ActuatorCommand{{0.01 * ph}, {0.05 * ph, -0.03 * ph2, 0.02 * ph}, false};
}

// The pressing grasp: the target approaches the tip at 1 cm/s (and slides across it at 1 mm/s, turning at 1 deg/s)
// from a gap it closes 3 ms before the fingers do (closing_time_s = 0.2 s, commanded at t = 0), so at closure the
// tip is 3 ms into the compliant contact (k = 1e6 N/m: half a bounce lasts ~9 ms), pressing with ~10 N.
GraspSetup pressing(double step_s, bool panel) {
  GraspSetup g;
  g.step_s = step_s;
  g.panel = panel;
  g.contact_from_tip_m = {0, 0.01 * (0.2 - 0.003)};
  g.target_velocity_mps = {0.001, -0.01};
  g.target_rate_dps = 1;
  return g;
}

struct Grasp {
  double contact_at_grasp_N = 0;
  double relative_speed_mps = 0;       // of the tip in the target frame, the step before the grasp
  double relative_rate_radps = 0;
  double first_step_m = 0;             // tip offset from its grasp position after the first held step
  double max_offset_m = 0, max_angle_rad = 0, end_offset_m = 0;  // over the hold
  double jump_p_Ns = 0, jump_l_Nms = 0;        // momentum change over the first held step
  double grasp_impulse_Ns = 0;                 // |F_grasp| dt of that step
  double drift_p_Ns = 0, drift_l_Nms = 0;      // max change after the first held step
  double scale_p_Ns = 0, scale_l_Nms = 0;      // max momentum scales over the run
  double newton_N = 0, max_force_N = 0;        // max |m a - F_contact - F_grasp|, max |F_grasp| over the hold
};

// Closes at t = 0, then holds for hold_s with internal torques applied (the commands after the close are `false`:
// the latch ignores them).
Grasp runGrasp(const GraspSetup& g, double hold_s) {
  const auto s = graspScenario(g);
  const double dt = s.simulation.step_s, m = s.system.target.mass_kg;
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, true});
  const long n_close = std::lround(s.system.gripper.closing_time_s / dt);
  const long n = n_close + std::lround(hold_s / dt);
  Grasp out;
  std::array<double, 3> rel0{}, rel_prev{};
  std::array<double, 2> p_ref{};
  double l_ref = 0;
  for (long k = 0; k < n; ++k) {
    const plant::PlantState before = p.state();
    if (k >= n_close) p.setCommand(torques(before.t_s));
    if (k == n_close) {
      EXPECT_EQ(before.gripper_state, 2) << "the grasp did not engage";
      rel0 = tipInTarget(before);
      out.relative_speed_mps = std::hypot(rel0[0] - rel_prev[0], rel0[1] - rel_prev[1]) / dt;
      out.relative_rate_radps = std::fabs(rel0[2] - rel_prev[2]) / dt;
      out.contact_at_grasp_N = before.contact_force_N;
      p_ref = before.momentum_Ns;
      l_ref = before.angular_momentum_z_Nms;
    }
    rel_prev = tipInTarget(before);
    p.step();
    const auto& st = p.state();
    out.scale_p_Ns = std::max(out.scale_p_Ns, st.momentum_scale_Ns);
    out.scale_l_Nms = std::max(out.scale_l_Nms, st.angular_momentum_scale_Nms);
    if (k < n_close) continue;
    const auto rel = tipInTarget(st);
    const double offset = std::hypot(rel[0] - rel0[0], rel[1] - rel0[1]);
    out.max_offset_m = std::max(out.max_offset_m, offset);
    out.max_angle_rad = std::max(out.max_angle_rad, std::fabs(rel[2] - rel0[2]));
    out.end_offset_m = offset;
    const double dp = std::hypot(st.momentum_Ns[0] - p_ref[0], st.momentum_Ns[1] - p_ref[1]);
    const double dl = std::fabs(st.angular_momentum_z_Nms - l_ref);
    if (k == n_close) {
      out.first_step_m = offset;
      out.jump_p_Ns = dp;
      out.jump_l_Nms = dl;
      out.grasp_impulse_Ns = std::hypot(st.grasp_force_W_N[0], st.grasp_force_W_N[1]) * dt;
      p_ref = st.momentum_Ns;
      l_ref = st.angular_momentum_z_Nms;
    } else {
      out.drift_p_Ns = std::max(out.drift_p_Ns, dp);
      out.drift_l_Nms = std::max(out.drift_l_Nms, dl);
    }
    // Newton on the target over this step: the contact force it felt is the one computed after the last step.
    for (int i = 0; i < 2; ++i) {
      const double ma = m * (st.target_velocity_mps[i] - before.target_velocity_mps[i]) / dt;
      out.newton_N = std::max(out.newton_N, std::fabs(ma - before.contact_force_W_N[i] - st.grasp_force_W_N[i]));
      out.max_force_N = std::max(out.max_force_N, std::fabs(st.grasp_force_W_N[i]));
    }
  }
  return out;
}

void report(const std::string& label, const Grasp& r) {
  std::printf("%s: contact at grasp %.2f N, relative speed %.3e m/s rate %.3e rad/s; tip offset first step %.3e m, "
              "max %.3e m, end %.3e m, angle max %.3e rad; momentum jump %.3e N s / %.3e N m s "
              "(grasp impulse %.3e N s), drift %.3e N s / %.3e N m s (scales %.3e / %.3e); "
              "Newton residual %.3e N of max %.3e N\n",
              label.c_str(), r.contact_at_grasp_N, r.relative_speed_mps, r.relative_rate_radps, r.first_step_m,
              r.max_offset_m, r.end_offset_m, r.max_angle_rad, r.jump_p_Ns, r.jump_l_Nms, r.grasp_impulse_Ns,
              r.drift_p_Ns, r.drift_l_Nms, r.scale_p_Ns, r.scale_l_Nms, r.newton_N, r.max_force_N);
}

// Nothing snaps, nothing slips: the constraint is built on the current relative pose, so the only motion of the tip
// in the target frame it allows is the part of the relative velocity locked in at closure that the first step's
// solve leaves (it cannot be more than a free step's v_rel dt); Baumgarte stabilisation then pulls that out, so the
// offset must not grow over the hold. The relative angle likewise stays within the first step's ω_rel dt.
void expectHeld(const Grasp& r, const scenario::Scenario& s) {
  const double dt = s.simulation.step_s;
  EXPECT_GT(r.contact_at_grasp_N, 1.0) << "the tip should be pressing on the face at closure";
  EXPECT_GT(r.relative_speed_mps, 1e-3) << "the bodies should be moving relative to each other at closure";
  EXPECT_LT(r.max_offset_m, r.relative_speed_mps * dt);
  EXPECT_LE(r.end_offset_m, r.max_offset_m);
  EXPECT_LT(r.end_offset_m, 1e-9);  // < 1 % of the first step's offset: pulled out, not accumulating
  EXPECT_LT(r.max_angle_rad, r.relative_rate_radps * dt);
  // Newton on the target, m a = F_contact + F_grasp, from finite differences of its velocity. Bullet's Euler step
  // gives the target's velocity change exactly (dt times the applied force over m, plus the constraint's velocity
  // delta, which the reported force is); what remains is rounding: m ε |v| / dt ≈ 16.7 · 1e-16 · 0.01 / 1e-4
  // ≈ 2e-13 N. A wrong sign, row or frame would show at the size of the force itself (10–130 N).
  EXPECT_LT(r.newton_N, 1e-9);
  EXPECT_GT(r.max_force_N, 5.0);
}

}  // namespace

TEST(Gripper, ClosesOverClosingTimeInPlantStepsThenHolds) {
  GraspSetup g;
  g.contact_from_tip_m = {0, 0.002};  // 2 mm off the face: inside the envelope, no contact
  auto s = graspScenario(g);
  s.system.gripper.closing_time_s = 0.05;  // 500 steps of 1e-4 s
  const long n_close = 500, k0 = 100;
  plant::Plant p(plant::describe(s));
  EXPECT_EQ(p.state().gripper_state, 0);
  EXPECT_EQ(p.state().gripper_closure, 0.0);
  EXPECT_EQ(p.state().grasp_time_s, -1.0);
  const ports::ActuatorCommand open{{0.0}, {0.0, 0.0, 0.0}, false}, close{{0.0}, {0.0, 0.0, 0.0}, true};
  for (long k = 0; k < k0; ++k) {
    p.setCommand(open);
    p.step();
    ASSERT_EQ(p.state().gripper_state, 0) << "step " << k;
  }
  p.setCommand(close);
  EXPECT_EQ(p.state().gripper_state, 1) << "closing starts with the command";
  EXPECT_EQ(p.state().gripper_closure, 0.0);
  for (long j = 1; j < n_close; ++j) {
    p.setCommand(open);  // latched: ignored
    p.step();
    ASSERT_EQ(p.state().gripper_state, 1) << "step " << j << " after the command";
    ASSERT_DOUBLE_EQ(p.state().gripper_closure, static_cast<double>(j) / n_close);
  }
  p.step();  // step n_close after the command: closed, and the target inside the envelope
  EXPECT_EQ(p.state().gripper_state, 2);
  EXPECT_EQ(p.state().gripper_closure, 1.0);
  EXPECT_NEAR(p.state().grasp_time_s, (k0 + n_close) * 1e-4, 1e-12);
  EXPECT_EQ(p.state().grasp_force_W_N, (std::array<double, 2>{0, 0})) << "no constraint force before its first step";
  for (int k = 0; k < 100; ++k) p.step();
  EXPECT_EQ(p.state().gripper_state, 2);
  EXPECT_NEAR(p.state().grasp_time_s, (k0 + n_close) * 1e-4, 1e-12);
}

TEST(Gripper, PressingGraspHoldsWithoutSnappingAndItsForceIsNewtonsOnTheTarget) {
  const GraspSetup g = pressing(1e-4, false);
  const Grasp r = runGrasp(g, 5.0);
  report("rigid, 5 s", r);
  expectHeld(r, graspScenario(g));
}

TEST(Gripper, MomentumThroughAndAfterTheGraspRigid) {
  // Zero external force: the grasp impulses and the contact are equal and opposite, the torques internal. What is
  // left is Bullet's first-order integration drift (bullet-facts.md: ~1.6e-4 relative in 30 s at dt = 1e-4): it must
  // halve with the step, the jump at the grasp as well (the impulse changes the velocities, the step then moves the
  // configuration with them), and stay below that documented rate over the 2 s hold (1.6e-4 · 2 / 30 = 1.1e-5).
  const Grasp coarse = runGrasp(pressing(1e-4, false), 2.0);
  const Grasp fine = runGrasp(pressing(5e-5, false), 2.0);
  report("rigid, dt 1e-4, 2 s", coarse);
  report("rigid, dt 5e-5, 2 s", fine);
  EXPECT_NEAR(coarse.jump_p_Ns / fine.jump_p_Ns, 2.0, 0.2);
  EXPECT_NEAR(coarse.drift_p_Ns / fine.drift_p_Ns, 2.0, 0.2);
  EXPECT_NEAR(coarse.drift_l_Nms / fine.drift_l_Nms, 2.0, 0.2);
  const double rate = 1.6e-4 * 2.0 / 30.0;
  EXPECT_LT((coarse.jump_p_Ns + coarse.drift_p_Ns) / coarse.scale_p_Ns, rate);
  EXPECT_LT((coarse.jump_l_Nms + coarse.drift_l_Nms) / coarse.scale_l_Nms, rate);
}

TEST(Gripper, HoldsAndConservesMomentumWithThePanelInTheDeformableWorld) {
  // The deformable world solves multibody constraints in the same solver call as the panel's anchors
  // (btDeformableMultiBodyConstraintSolver::solveDeformableBodyGroup: the multibody solver's setup, rows and finish
  // around its own iterations). Same truths as the rigid grasp, the panel swinging.
  const Grasp coarse = runGrasp(pressing(1e-4, true), 2.0);
  const Grasp fine = runGrasp(pressing(5e-5, true), 2.0);
  report("panel, dt 1e-4, 2 s", coarse);
  report("panel, dt 5e-5, 2 s", fine);
  expectHeld(coarse, graspScenario(pressing(1e-4, true)));
  EXPECT_NEAR(coarse.jump_p_Ns / fine.jump_p_Ns, 2.0, 0.2);
  EXPECT_NEAR(coarse.drift_p_Ns / fine.drift_p_Ns, 2.0, 0.2);
  EXPECT_NEAR(coarse.drift_l_Nms / fine.drift_l_Nms, 2.0, 0.2);
  const double rate = 1.6e-4 * 2.0 / 30.0;
  EXPECT_LT((coarse.jump_p_Ns + coarse.drift_p_Ns) / coarse.scale_p_Ns, rate);
  EXPECT_LT((coarse.jump_l_Nms + coarse.drift_l_Nms) / coarse.scale_l_Nms, rate);
}

TEST(Gripper, GraspMomentIsEulersOnTheTargetWithoutContact) {
  // Tip 2 mm off the face (inside the envelope, no contact): the constraint is the only force on the target, so
  // m a = F_grasp and I α = τ_grasp (isotropic inertia, planar: no gyroscopic term), from finite differences.
  GraspSetup g;
  g.contact_from_tip_m = {0.003, 0.002};
  g.target_velocity_mps = {0.002, -0.003};
  g.target_rate_dps = 2;
  const auto s = graspScenario(g);
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.0, 0.0, 0.0}, true});
  const long n_close = std::lround(s.system.gripper.closing_time_s / s.simulation.step_s);
  for (long k = 0; k < n_close; ++k) p.step();
  ASSERT_EQ(p.state().gripper_state, 2);
  const double dt = s.simulation.step_s, m = s.system.target.mass_kg, inertia = s.system.target.inertia_kgm2;
  double max_f = 0, max_tau = 0, res_f = 0, res_tau = 0;
  for (int k = 0; k < 2000; ++k) {
    const plant::PlantState before = p.state();
    p.setCommand(torques(before.t_s));
    p.step();
    const auto& st = p.state();
    ASSERT_EQ(st.contact_force_N, 0.0);
    for (int i = 0; i < 2; ++i) {
      res_f = std::max(res_f, std::fabs(m * (st.target_velocity_mps[i] - before.target_velocity_mps[i]) / dt -
                                        st.grasp_force_W_N[i]));
      max_f = std::max(max_f, std::fabs(st.grasp_force_W_N[i]));
    }
    res_tau = std::max(res_tau, std::fabs(inertia * (st.target_rate_radps - before.target_rate_radps) / dt -
                                          st.grasp_torque_Nm));
    max_tau = std::max(max_tau, std::fabs(st.grasp_torque_Nm));
  }
  std::printf("no contact: Newton residual %.3e N of max %.3e N; Euler residual %.3e N m of max %.3e N m\n", res_f,
              max_f, res_tau, max_tau);
  // Rounding only (see expectHeld): m ε |v| / dt ≈ 1e-13 N, I ε |ω| / dt ≈ 1e-14 N m.
  EXPECT_LT(res_f, 1e-9);
  EXPECT_LT(res_tau, 1e-9);
  EXPECT_GT(max_f, 0.1);
  EXPECT_GT(max_tau, 0.01);
}

namespace {

// Steps a plant with the gripper enabled (closed at t = 0) and its twin with the gripper disabled through the same
// torques; returns whether every coordinate stayed bit-identical, and the gripper's final state.
struct Twins {
  bool identical = true;
  plant::PlantState last;
};
Twins stepTwins(const scenario::Scenario& s, bool close, int steps) {
  auto off = s;
  off.system.gripper.enabled = false;
  plant::Plant a(plant::describe(s)), b(plant::describe(off));
  Twins out;
  for (int k = 0; k < steps; ++k) {
    auto cmd = torques(static_cast<double>(k) * s.simulation.step_s);
    cmd.gripper_close = close;
    a.setCommand(cmd);
    b.setCommand(cmd);
    a.step();
    b.step();
    const auto &x = a.state(), &y = b.state();
    out.identical = out.identical && x.target.position_m == y.target.position_m &&
                    x.target_velocity_mps == y.target_velocity_mps && x.target_rate_radps == y.target_rate_radps &&
                    x.ee.position_m == y.ee.position_m && x.joint_angle_rad == y.joint_angle_rad &&
                    x.joint_rate_radps == y.joint_rate_radps && x.base.position_m == y.base.position_m &&
                    x.angular_momentum_z_Nms == y.angular_momentum_z_Nms && x.contact_force_N == y.contact_force_N;
  }
  out.last = a.state();
  return out;
}

}  // namespace

TEST(Gripper, MissedGraspAttachesNothing) {
  // Outside the capture radius: the contact point 2 cm beside the tip (radius 1 cm), 2 mm off.
  GraspSetup wide;
  wide.contact_from_tip_m = {0.02, 0.002};
  wide.target_velocity_mps = {0.0, 0.001};
  // Outside the capture angle: the face turned 15 deg (limit 10 deg), the tip 2 mm in front of the contact point.
  GraspSetup turned;
  turned.target_angle_deg = 15;
  turned.contact_from_tip_m = {-0.002 * std::sin(15 * kDegToRad), 0.002 * std::cos(15 * kDegToRad)};
  turned.target_velocity_mps = {0.0, 0.001};
  // Inside both (the face turned 5 deg): the envelope test is not simply failing everything.
  GraspSetup inside = turned;
  inside.target_angle_deg = 5;
  inside.contact_from_tip_m = {-0.002 * std::sin(5 * kDegToRad), 0.002 * std::cos(5 * kDegToRad)};
  for (const auto& [label, g] : {std::pair{"radius", wide}, std::pair{"angle", turned}}) {
    // A miss attaches nothing: the trajectory stays that of the plant without a gripper, bit for bit (the target
    // drifts away freely at 1 mm/s; the direct stepping path goes on).
    const Twins t = stepTwins(graspScenario(g), true, 3000);
    EXPECT_TRUE(t.identical) << label;
    EXPECT_EQ(t.last.gripper_state, 3) << label;
    EXPECT_EQ(t.last.gripper_closure, 1.0) << label;
    EXPECT_EQ(t.last.grasp_time_s, -1.0) << label;
    EXPECT_EQ(t.last.grasp_force_W_N, (std::array<double, 2>{0, 0})) << label;
    EXPECT_EQ(t.last.grasp_torque_Nm, 0.0) << label;
  }
  const Twins held = stepTwins(graspScenario(inside), true, 3000);
  EXPECT_EQ(held.last.gripper_state, 2);
  EXPECT_FALSE(held.identical);
}

TEST(Gripper, EnabledButNeverClosedChangesNothing) {
  // An open gripper adds nothing to Bullet's world: bit-identical to the plant without one (rigid and panel).
  GraspSetup g = pressing(1e-4, false);
  EXPECT_TRUE(stepTwins(graspScenario(g), false, 3000).identical);
  g.panel = true;
  EXPECT_TRUE(stepTwins(graspScenario(g), false, 1000).identical);
}
