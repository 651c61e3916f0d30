// The ccc_robust law (capture_law.hpp) with the controller's own rigid-body model as the plant (model_plant.hpp:
// RK4 on the model's forward dynamics, ideal readings) against a FREE target: a rigid body of the scenario's mass
// m_t = 16.7 kg translating along the contact normal (world +y), pushed by the paper's contact force
// F = max(0, k_e δ + b_e δ̇) and integrated in the same RK4 state; the EE feels −F through J_eᵀ.
//
// The law linearises the model exactly (v̇_cont = u, the force cancelled), so along the normal the EE's
// acceleration is u_n, the target's F/m_t, and the penetration δ = (x_e − x_c)·n obeys, in contact,
//   u_n − ẍ_c = a_c − F/m_t + (−K_dn (δ̇ − v_ref) − F + f_d + I) / m_n,
// m_n = ratio · m_t, K_dn = 2ζω m_n − b_e, ω = √(k_e/m_n), v_ref(t) = v_app e^{−(t − t_s)/τ_r} after the touch at t_s
// (τ_r = approach_release_s), I = k_i ∫(f_d − F) dt. Each test derives the loop it expects and compares the
// force with the loop's exact solution.
//
// The law at every RK4 stage (continuous feedback) runs with force_integral_per_s = 0: the law advances its integral
// by k_i (f_d − F) / manipulator_rate_hz per call, one call per manipulator tick, which four calls per RK4 step do not
// respect. The sampled (1 kHz, command held over 1 ms) tests call it once per tick and keep its k_i.
// wheel_torque_hold = instantaneous in the continuous tests: with every call a spacecraft tick, "average" solves the
// wheel's row against the previous call's joint torques (at RK4 stages, the previous stage's), so the attitude row,
// and through M̄*⁻¹ the EE rows, are not realised exactly within a stage (measured: 5.7e-7 N off the loop of the test
// without the target acceleration, against 7e-9 N with instantaneous). The sampled tests keep the default.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "ccsim/control/capture_law.hpp"
#include "ccsim/control/controller.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "model_plant.hpp"

using namespace ccsim;
using modelplant::FreeTarget;
using modelplant::ModelPlant;

namespace {

std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

// The gap between the EE and the target's face at t = 0 (m): the final approach closes it in ~55 ms.
constexpr double kGap = 2e-5;

// fig5a's system and contact (ideal conditions) with the EE at rest kGap before the face of a target at rest: the arm
// starts at the demo's joint goal (the IK of the EE at (0, 0.88) m, 90°), the target is placed so that its contact
// point is kGap above the EE on the EE's x, and the path holds the EE where it is (goal = the initial pose) and ends
// at once (duration 1e-9 s), so the law is in its final approach from the first RK4 stage on.
struct Case {
  scenario::Scenario s;
  FreeTarget target;
};

Case freeTargetCase(const std::string& law, const std::vector<scenario::Override>& extra, bool hold_path = true) {
  const std::string path = std::string(CCSIM_SOURCE_DIR) + "/scenarios/paper/fig5a_ccc_ideal.yaml";
  std::vector<scenario::Override> o = {{"controller.law=" + law},
                                       {"system.arm.initial_angles_deg=[39.588, -95.12, 55.532]"}};
  const scenario::Scenario s0 = scenario::loadScenario(path, o).scenario;
  ModelPlant probe(s0, modelplant::Wall{});
  const ports::SensorReadings r0 = probe.read(probe.state(), 0);
  const double xe = r0.ee_position_m[0], ye = r0.ee_position_m[1];
  const Eigen::Vector2d cp(s0.system.target.contact_point_m[0], s0.system.target.contact_point_m[1]);
  o.push_back({"system.target.position_m=[" + num(xe - cp.x()) + ", " + num(ye + kGap - cp.y()) + "]"});
  o.push_back({"trajectory.ee_goal_angle_deg=" + num(r0.ee_angle_rad * 180 / M_PI)});
  o.push_back({"trajectory.start_s=0"});
  if (hold_path) {
    o.push_back({"trajectory.ee_goal_m=[" + num(xe) + ", " + num(ye) + "]"});
    o.push_back({"trajectory.duration_s=1e-9"});
  } else {  // a 0.1 s quintic to 1 µm beyond the face (the paper's scenarios end 1 µm beyond it)
    o.push_back({"trajectory.ee_goal_m=[" + num(xe) + ", " + num(ye + kGap + 1e-6) + "]"});
    o.push_back({"trajectory.duration_s=0.1"});
  }
  o.insert(o.end(), extra.begin(), extra.end());
  Case c{scenario::loadScenario(path, o).scenario, {}};
  c.target.mass_kg = c.s.system.target.mass_kg;
  c.target.position_m = Eigen::Vector2d(c.s.system.target.position_m[0], c.s.system.target.position_m[1]);
  c.target.contact_point_m = cp;
  c.target.k_e = c.s.system.contact.stiffness_Npm;
  c.target.b_e = c.s.system.contact.damping_Nspm;
  return c;
}

// The keys every ccc_robust case sets, so that the derivations do not depend on the defaults.
std::vector<scenario::Override> robustKeys(const std::string& release_s, const std::string& k_i,
                                           const std::string& hold, const std::string& target_accel = "estimate") {
  return {{"controller.ccc_robust.contact_mass_ratio=2"},     {"controller.ccc_robust.contact_damping_ratio=1"},
          {"controller.ccc_robust.desired_force_N=1"},        {"controller.ccc_robust.contact_threshold_N=0"},
          {"controller.ccc_robust.approach_speed_mps=3e-4"},  {"controller.ccc_robust.approach_release_s=" + release_s},
          {"controller.ccc_robust.force_integral_per_s=" + k_i},
          {"controller.ccc_robust.wheel_torque_hold=" + hold},
          {"controller.ccc_robust.target_acceleration=" + target_accel},
          // The derivations damp the exact δ̇ of the readings (the cameras' rates); the law's default takes δ̇ from
          // the F/T's first difference, one per manipulator tick (ForceRateDampingAtOneKilohertzHoldsAndSettles).
          {"controller.ccc_robust.normal_rate=cameras"},
          {"controller.capture.window_s=10"}};  // no grasp decision inside these runs
}

// m δ̈ + c δ̇ + k δ = f + g e^{−(t − t_s)/τ_r} (g = 0: no forcing), solved exactly from δ(t0) = d0, δ̇(t0) = v0.
struct Loop {
  double m = 1, c = 0, k = 0, f = 0, g = 0, tau_r = 1, t_s = 0;
  double omega() const { return std::sqrt(k / m); }
  double zeta() const { return c / (2 * std::sqrt(k * m)); }
};

class Response {
 public:
  Response(const Loop& L, double t0, double d0, double v0) : L_(L), t0_(t0) {
    ds_ = L.f / L.k;
    if (L.g != 0) C_ = L.g * std::exp(-(t0 - L.t_s) / L.tau_r) / (L.m / (L.tau_r * L.tau_r) - L.c / L.tau_r + L.k);
    const double h0 = d0 - ds_ - C_, hd0 = v0 + C_ / L.tau_r;
    disc_ = L.c * L.c - 4 * L.m * L.k;
    if (std::fabs(disc_) <= 1e-12 * L.c * L.c) {  // critically damped
      kind_ = 0;
      l1_ = -L.c / (2 * L.m);
      A_ = h0;
      B_ = hd0 - l1_ * h0;
    } else if (disc_ < 0) {  // underdamped
      kind_ = 1;
      l1_ = L.c / (2 * L.m);                  // σ
      l2_ = std::sqrt(-disc_) / (2 * L.m);    // ω_d
      A_ = h0;
      B_ = (hd0 + l1_ * h0) / l2_;
    } else {  // overdamped
      kind_ = 2;
      l1_ = (-L.c + std::sqrt(disc_)) / (2 * L.m);
      l2_ = (-L.c - std::sqrt(disc_)) / (2 * L.m);
      A_ = (hd0 - l2_ * h0) / (l1_ - l2_);
      B_ = h0 - A_;
    }
  }
  double delta(double t) const {
    const double s = t - t0_;
    double h = 0;
    if (kind_ == 0) h = (A_ + B_ * s) * std::exp(l1_ * s);
    if (kind_ == 1) h = std::exp(-l1_ * s) * (A_ * std::cos(l2_ * s) + B_ * std::sin(l2_ * s));
    if (kind_ == 2) h = A_ * std::exp(l1_ * s) + B_ * std::exp(l2_ * s);
    return ds_ + C_ * std::exp(-s / L_.tau_r) + h;
  }
  double rate(double t) const {
    const double s = t - t0_;
    double hd = 0;
    if (kind_ == 0) hd = (B_ + l1_ * (A_ + B_ * s)) * std::exp(l1_ * s);
    if (kind_ == 1)
      hd = std::exp(-l1_ * s) * ((-l1_ * A_ + l2_ * B_) * std::cos(l2_ * s) + (-l1_ * B_ - l2_ * A_) * std::sin(l2_ * s));
    if (kind_ == 2) hd = A_ * l1_ * std::exp(l1_ * s) + B_ * l2_ * std::exp(l2_ * s);
    return -C_ / L_.tau_r * std::exp(-s / L_.tau_r) + hd;
  }
  // The contact force k_e δ + b_e δ̇ (the spring-damper, before the max(0, ·)).
  double force(double k_e, double b_e, double t) const { return k_e * delta(t) + b_e * rate(t); }
  double forcedAmplitude() const { return C_; }

 private:
  Loop L_;
  double t0_, ds_ = 0, C_ = 0, disc_ = 0, l1_ = 0, l2_ = 0, A_ = 0, B_ = 0;
  int kind_ = 0;
};

// One run against the free target. hold_steps > 0: the law sampled every hold_steps plant steps, its command held.
struct FreeRun {
  double t_touch = -1;                  // end of the first step whose state is in contact
  double t_s = -1;                      // the first reading with a force that went to the law (its touch time)
  double v_before = 0;                  // δ̇ at the start of that step (the approach speed)
  double t0 = 0, d0 = 0, dd0 = 0;       // state at t_touch
  double peak = 0, min_after = 1e9, final_N = 0, t_lost = -1;
  std::vector<double> t, F, d, dd;     // after every step: time, force, δ, δ̇
  std::size_t i_touch = 0;              // index of t_touch
};

FreeRun runFree(const Case& c, double t_end, double dt, int hold_steps, bool report_accel = true) {
  FreeTarget tg = c.target;
  tg.report_acceleration = report_accel;
  ModelPlant plant(c.s, tg);
  auto law = control::makeController(c.s);
  FreeRun out;
  ports::ActuatorCommand held;
  const int n = static_cast<int>(std::lround(t_end / dt));
  double v_prev = plant.penetrationRate();
  for (int k = 0; k < n; ++k) {
    if (hold_steps > 0) {
      if (k % hold_steps == 0) law->update(plant.sample(k * dt), true, held);
      plant.step(*law, k * dt, dt, &held);
    } else {
      plant.step(*law, k * dt, dt);
    }
    const double t = (k + 1) * dt, f = plant.force();
    out.t.push_back(t);
    out.F.push_back(f);
    out.d.push_back(plant.penetration());
    out.dd.push_back(plant.penetrationRate());
    if (f > 0 && out.t_touch < 0) {
      out.t_touch = out.t0 = t;
      out.i_touch = out.t.size() - 1;
      out.v_before = v_prev;
      out.d0 = out.d.back();
      out.dd0 = out.dd.back();
    }
    if (out.t_touch > 0) {
      out.peak = std::max(out.peak, f);
      out.min_after = std::min(out.min_after, f);
      if (f <= 0 && out.t_lost < 0) out.t_lost = t;
    }
    v_prev = out.dd.back();
  }
  out.t_s = plant.firstForceReadS();
  out.final_N = plant.force();
  return out;
}

// The force at the first logged time at or after t.
double forceAt(const FreeRun& r, double t) {
  const auto it = std::lower_bound(r.t.begin(), r.t.end(), t - 1e-12);
  return it == r.t.end() ? std::nan("") : r.F[static_cast<std::size_t>(it - r.t.begin())];
}

// The largest |F_measured − F_loop| from step `from` on, and the loop's peak force over the same steps.
struct Fit {
  double worst = 0, peak = 0, min = 1e9;
};
Fit compare(const FreeRun& r, std::size_t from, const Response& resp, double k_e, double b_e) {
  Fit fit;
  for (std::size_t i = from; i < r.t.size(); ++i) {
    const double f = std::max(0.0, resp.force(k_e, b_e, r.t[i]));
    fit.worst = std::max(fit.worst, std::fabs(r.F[i] - f));
    fit.peak = std::max(fit.peak, f);
    fit.min = std::min(fit.min, f);
  }
  return fit;
}

// The design numbers (capture_law.hpp), from the law itself and the scenario.
struct Design {
  double m_t, k_e, b_e, f_d, v_app, ratio, m_n, K_dn, omega;
};
Design design(const Case& c) {
  Design d{};
  d.m_t = c.s.system.target.mass_kg;
  d.k_e = c.s.system.contact.stiffness_Npm;
  d.b_e = c.s.system.contact.damping_Nspm;
  d.f_d = c.s.controller.ccc_robust.desired_force_N;
  d.v_app = c.s.controller.ccc_robust.approach_speed_mps;
  d.ratio = c.s.controller.ccc_robust.contact_mass_ratio;
  const control::ImpedanceGains g = control::robustContactGains(d.ratio, c.s.controller.ccc_robust.contact_damping_ratio,
                                                                d.m_t, d.k_e, d.b_e);
  d.m_n = g.m_d;
  d.K_dn = g.k_d;
  d.omega = std::sqrt(d.k_e / d.m_n);
  return d;
}

}  // namespace


// Tolerance of the continuous runs against the exact loop, 1e-6 N: RK4's local error on the fastest mode (ω h ≤ 0.03
// at h = 1e-4 s) is ~(ω h)⁵/120 ≤ 2e-10 of the state per step and, the mode being damped, stays at ~1/(ω h) times that:
// a few 1e-9 N on forces of ~1 N; the round-off of δ, a difference of ~0.9 m positions integrated over ~10⁴ steps, is
// ~1e-14 m, 1e-8 N. 1e-6 N is two orders above both and four below the forces compared.
constexpr double kForceTol_N = 1e-6;
constexpr double kStep_s = 1e-4;

TEST(CaptureOnTheModel, FinalApproachClosesAtTheSetSpeedAndTheTouchIsTheCriticallyDampedOne) {
  // The reference's release made a step (approach_release_s = 1e-7 s, below any RK4 stage spacing after the touch),
  // so that after the touch the loop is the designed one alone.
  const Case c = freeTargetCase("ccc_robust", robustKeys("1e-7", "0", "instantaneous"));
  const Design D = design(c);
  // The design (capture_law.hpp): m_n = ratio · m_t, K_pn = 0, K_dn = 2ζω m_n − b_e, as the law holds them.
  EXPECT_DOUBLE_EQ(D.m_n, 2 * 16.7);
  EXPECT_NEAR(D.K_dn, 2 * std::sqrt(1e6 / 33.4) * 33.4 - 100, 1e-9);
  {
    auto law = control::makeController(c.s);
    const auto& cap = dynamic_cast<const control::CaptureController&>(*law);
    EXPECT_DOUBLE_EQ(cap.normalGains().m_d, D.m_n);
    EXPECT_DOUBLE_EQ(cap.normalGains().k_d, D.K_dn);
    EXPECT_EQ(cap.normalGains().k_p, 0.0);
  }
  // Before the touch F = 0, the target is at rest (a_c = 0) and v_ref = v_app:
  //   m_n δ̈ = −K_dn (δ̇ − v_app) + f_d  ⇒  δ̇ → v0 = v_app + f_d/K_dn with τ_a = m_n/K_dn.
  // m_n = 33.4 kg, ω = 173.03 rad/s, K_dn = 11 458.5 N s/m: v0 = 3e-4 + 8.727e-5 = 3.8727e-4 m/s, τ_a = 2.915 ms.
  const double v0 = D.v_app + D.f_d / D.K_dn, tau_a = D.m_n / D.K_dn;
  const FreeRun r = runFree(c, 0.12, kStep_s, 0);
  ASSERT_GT(r.t_touch, 0) << "no touch";
  // The approach starts at the first RK4 stage after t = 1e-9 s (t_a ∈ (0, h/2]); from rest,
  // δ(t) = −gap + v0 (t − t_a − τ_a (1 − e^{−(t−t_a)/τ_a})): the face is reached at t* = t_a + τ_a + gap/v0 = 54.56 ms
  // (+ t_a), ~18.7 τ_a after the start, where δ̇ = v0 (1 − 8e-9). The first step ending in contact ends in [t*, t* + h).
  const double t_star = tau_a + kGap / v0;
  RecordProperty("approach_speed_mps", num(r.v_before) + " derived " + num(v0));
  EXPECT_NEAR(r.v_before, v0, 1e-6 * v0);  // RK4 on a 343 1/s first-order mode: < 1e-9 relative
  EXPECT_GE(r.t_touch, t_star);
  EXPECT_LT(r.t_touch, t_star + 1.5 * kStep_s);

  // After the touch (K_pn = 0, a_c = F/m_t, v_ref = 0): m_n δ̈ + (K_dn + b_e) δ̇ + k_e δ = f_d, ζ = 1, ω = 173.03 rad/s.
  // From δ = 0, δ̇ = v0: δ(t) = δ_s (1 − (1 + ωt) e^{−ωt}) + v0 t e^{−ωt}, δ_s = f_d/k_e = 1 µm; δ > 0 for all t > 0
  // (no rebound); F = k_e δ + b_e δ̇ peaks at 1.2031 N, 10.3 ms after the touch, under the bound
  // f_d + k_e v0/(ω e) + b_e v0 = 1.862 N (each term at its own maximum).
  Loop L{D.m_n, D.K_dn + D.b_e, D.k_e, D.f_d};
  EXPECT_NEAR(L.zeta(), 1.0, 1e-12);
  double ideal_peak = 0;
  const Response ideal(L, 0, 0, v0);
  for (int i = 1; i <= 40000; ++i) ideal_peak = std::max(ideal_peak, ideal.force(D.k_e, D.b_e, i * 1e-6));
  const double bound = D.f_d + D.k_e * v0 / (L.omega() * std::exp(1.0)) + D.b_e * v0;
  // The simulated touch: the face is crossed, and v_ref switched, inside one RK4 step, so the state after it differs
  // from the event-located one by at most the step's share of K_dn v_app / m_n (0.103 m/s²) times h: 1e-5 m/s, 2.7 %
  // of v0, ~0.022 N of peak (∂F_peak/∂v0 ≤ k_e/(ω e)). From the state one step after the touch on, the loop is exact.
  const std::size_t i0 = r.i_touch + 1;
  const Response resp(L, r.t[i0], r.d[i0], r.dd[i0]);
  const Fit fit = compare(r, i0, resp, D.k_e, D.b_e);
  RecordProperty("touch_peak_N", num(r.peak) + " ideal " + num(ideal_peak) + " bound " + num(bound));
  RecordProperty("worst_vs_loop_N", num(fit.worst));
  EXPECT_LT(fit.worst, kForceTol_N);
  EXPECT_LT(r.peak, bound);
  EXPECT_NEAR(r.peak, ideal_peak, 0.022);
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
}

TEST(CaptureOnTheModel, WithTheTargetAccelerationTheRelativeLoopIsTheDesignedOneAndTheForceSettlesToFd) {
  // The law as configured by default in contact (release τ_r = 0.05 s), the target acceleration fed forward
  // (target_acceleration_mps2 = F/m_t in the readings, as the estimator would report it), k_i = 0 (see the top).
  // u_n − ẍ_c = F/m_t − F/m_t + (−K_dn (δ̇ − v_ref) − F + f_d)/m_n, so in contact
  //   m_n δ̈ + (K_dn + b_e) δ̇ + k_e δ = f_d + K_dn v_app e^{−(t − t_s)/τ_r},     ζ = 1, ω = 173.03 rad/s:
  // δ = δ_s + C e^{−(t−t_s)/τ_r} + (A + B t) e^{−ωt}, C = K_dn v_app / (m_n/τ_r² − (K_dn + b_e)/τ_r + k_e) = 4.395 µm.
  // The force settles to f_d: K_p = 0 and the target's acceleration cancelled, the steady state is F = f_d.
  const double tau_r = 0.05;
  const Case c = freeTargetCase("ccc_robust", robustKeys(num(tau_r), "0", "instantaneous"));
  const Design D = design(c);
  const FreeRun r = runFree(c, 0.66, kStep_s, 0);
  ASSERT_GT(r.t_touch, 0);
  ASSERT_GT(r.t_s, 0);
  // The law's touch time t_s is the first reading with a force (an RK4 stage's time, recorded by the plant).
  const Loop L{D.m_n, D.K_dn + D.b_e, D.k_e, D.f_d, D.K_dn * D.v_app, tau_r, r.t_s};
  const Response resp(L, r.t0, r.d0, r.dd0);
  const Fit fit = compare(r, r.i_touch, resp, D.k_e, D.b_e);
  RecordProperty("peak_N", num(r.peak) + " loop " + num(fit.peak));
  RecordProperty("release_excess_N", num(D.k_e * resp.forcedAmplitude()));
  RecordProperty("worst_vs_loop_N", num(fit.worst));
  RecordProperty("final_N", num(r.final_N));
  EXPECT_LT(fit.worst, kForceTol_N);
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
  // 0.6 s after the touch the release's term is k_e C e^{−12} = 2.7e-5 N, the critically damped part ~1e-40.
  EXPECT_NEAR(r.final_N, D.f_d, 1e-4);

  // Without an estimator the readings' target acceleration is exactly zero and the law takes F/m_t itself: the same
  // numbers, so the same run (to round-off) over the touch and its transient.
  const FreeRun bare = runFree(c, 0.15, kStep_s, 0, false);
  double diff = 0;
  for (std::size_t i = 0; i < bare.F.size(); ++i) diff = std::max(diff, std::fabs(bare.F[i] - r.F[i]));
  EXPECT_LT(diff, 1e-12);
}

TEST(CaptureOnTheModel, WithoutTheTargetAccelerationTheForceSettlesToFdOverOnePlusTheRatio) {
  // target_acceleration = none: a_c = 0 while the target accelerates at F/m_t, so
  //   m_n δ̈ + (K_dn + b_e (1 + m_n/m_t)) δ̇ + k_e (1 + m_n/m_t) δ = f_d + K_dn v_ref(t).
  // m_n/m_t = 2: ω = √(3 k_e/m_n) = 299.7 rad/s, ζ = (K_dn + 3 b_e)/(2 ω m_n) = 0.587 (underdamped, from the designed 1);
  // steady δ = f_d/(3 k_e), F = k_e δ = f_d/(1 + ratio) = 1/3 N. Contact holds: the loop's force stays positive.
  const double tau_r = 0.05;
  const Case c = freeTargetCase("ccc_robust", robustKeys(num(tau_r), "0", "instantaneous", "none"));
  const Design D = design(c);
  const FreeRun r = runFree(c, 0.66, kStep_s, 0, false);
  ASSERT_GT(r.t_touch, 0);
  const double g = 1 + D.m_n / D.m_t;
  const Loop L{D.m_n, D.K_dn + D.b_e * g, D.k_e * g, D.f_d, D.K_dn * D.v_app, tau_r, r.t_s};
  EXPECT_NEAR(L.omega(), 299.70, 0.01);
  EXPECT_NEAR(L.zeta(), 0.5873, 1e-4);
  const Response resp(L, r.t0, r.d0, r.dd0);
  const Fit fit = compare(r, r.i_touch, resp, D.k_e, D.b_e);
  RecordProperty("peak_N", num(r.peak) + " loop " + num(fit.peak));
  RecordProperty("min_after_touch_N", num(r.min_after) + " loop " + num(fit.min));
  RecordProperty("worst_vs_loop_N", num(fit.worst));
  RecordProperty("final_N", num(r.final_N));
  EXPECT_LT(fit.worst, kForceTol_N);
  EXPECT_GT(fit.min, 0.0) << "the derived loop itself loses contact";
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
  // 0.6 s after the touch the release's term is k_e C e^{−12} (C = 1.24 µm): 7.6e-6 N.
  EXPECT_NEAR(r.final_N, D.f_d / (1 + D.ratio), 1e-4);
}

namespace {
// The first-order account of the zero-order hold (docs/results.md) against the free target: during a hold the torques
// cancel the sampled force F_k while the contact spring acts between the EE (operational inertia Λ along the normal,
// 1/(J_e M_q⁻¹ J_eᵀ)_yy) and the target (m_t): the relative motion about the sampled state obeys ξ̈ = a_k − ω² ξ with
// ω = √(k_e/μ), μ = Λ m_t/(Λ + m_t), so each period multiplies the relative velocity by cos ωT: a damping
// γ = −ln(cos ωT)/T, which the virtual mass turns into m_n γ: m_n δ̈ + (K_dn + b_e + m_n γ) δ̇ + k_e δ = f_d, whose
// slow pole is, to first order, τ = (K_dn + m_n γ)/k_e (K_p = 0).
struct HoldAccount {
  double Lambda, mu, omega, gamma, tau;
};
HoldAccount holdAccount(const Case& c, const Design& D, double T) {
  ModelPlant p(c.s, c.target);
  model::Data d(p.model());
  model::computeDynamics(p.model(), d, p.state());
  const Eigen::MatrixXd mobility = d.J_e * d.M_q.ldlt().solve(d.J_e.transpose());
  HoldAccount h{};
  h.Lambda = 1 / mobility(1, 1);
  h.mu = h.Lambda * D.m_t / (h.Lambda + D.m_t);
  h.omega = std::sqrt(D.k_e / h.mu);
  h.gamma = -std::log(std::cos(h.omega * T)) / T;
  h.tau = (D.K_dn + D.m_n * h.gamma) / D.k_e;
  return h;
}
}  // namespace

TEST(CaptureOnTheModel, OneKilohertzHoldAddsOnlyATensOfMillisecondsMode) {
  // The law sampled at 1 kHz, its command held over 1 ms (plant steps of 0.1 ms), the wheel hold as by default
  // (average), k_i = 0 and the release a step, so that what is left of the transient is the hold's mode.
  const double T = 1e-3;
  const Case c = freeTargetCase("ccc_robust", robustKeys("1e-7", "0", "average"));
  const Design D = design(c);
  // Λ = 1.534 kg at the start (the touch is 55 ms later, 20 µm away), μ = 1.405 kg, ω = 843.7 rad/s, ωT = 0.84,
  // γ = 408 1/s, m_n γ = 13 640 N s/m: τ = (11 458 + 13 640)/10⁶ = 25 ms. (With Λ alone, as against a wall:
  // ω = 807 rad/s, τ = 24 ms.) For the paper's m_d = 35 556 kg the same account gives seconds (docs/results.md: 6.7 s);
  // with m_n = 2 m_t = 33.4 kg the mode is over 200 times faster.
  const HoldAccount h = holdAccount(c, D, T);
  RecordProperty("hold_account", "Lambda " + num(h.Lambda) + " mu " + num(h.mu) + " omega " + num(h.omega) +
                                     " gamma " + num(h.gamma) + " tau " + num(h.tau));
  const FreeRun r = runFree(c, 0.36, kStep_s, 10);
  ASSERT_GT(r.t_touch, 0);
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
  // The force starts at ~0 at the touch, a deficit of f_d; with this overdamped loop (c² = 4.75 · 4 m_n k_e) it rises
  // to f_d without overshoot, the deficit decaying as e^{−t/τ}: after 5τ it is e^{−5} f_d = 0.7 % of f_d. From then to
  // the end of the run (0.3 s after the touch) the force is within 1 % of f_d. (Measured: within 6e-4 N; later it
  // creeps up by ~0.35 %/s, the sampled law's small error in the realised acceleration of a configuration that
  // changes, times m_n.)
  double worst = 0;
  for (std::size_t i = r.i_touch; i < r.t.size(); ++i)
    if (r.t[i] >= r.t_touch + 5 * h.tau) worst = std::max(worst, std::fabs(r.F[i] - D.f_d));
  RecordProperty("worst_after_5tau_N", num(worst));
  EXPECT_LT(worst, 0.01 * D.f_d);
  // The time constant from the deficit's decay between 2τ and 4τ after the touch: the account leaves out b_e and the
  // factor sin(ωT)/(ωT) on the commanded acceleration and linearises cos ωT per period, a first-order estimate; the
  // assertion is its order (within a factor 2), tens of milliseconds, not the seconds of the paper's virtual mass.
  const double e2 = D.f_d - forceAt(r, r.t_touch + 2 * h.tau), e4 = D.f_d - forceAt(r, r.t_touch + 4 * h.tau);
  const double tau_measured = 2 * h.tau / std::log(e2 / e4);
  RecordProperty("tau_s", num(tau_measured) + " account " + num(h.tau));
  EXPECT_GT(tau_measured, 0.5 * h.tau);
  EXPECT_LT(tau_measured, 2.0 * h.tau);
}

TEST(CaptureOnTheModel, ForceIntegralAtOneKilohertzRecoversWithItsDerivedSlowPole) {
  // The law's contact keys at their schema defaults (release τ_r = 0.05 s, k_i = 5 1/s), sampled at 1 kHz as the
  // runner calls it (one call per tick: the integral I = Σ k_i (f_d − F) · 1 ms is a time integral here).
  const double T = 1e-3, k_i = 5;
  const Case c = freeTargetCase("ccc_robust", robustKeys("0.05", num(k_i), "average"));
  const Design D = design(c);
  const HoldAccount h = holdAccount(c, D, T);
  // With İ = k_i (f_d − F), F = k_e δ + b_e δ̇, in the hold-damped loop m_n δ̈ + c δ̇ + k_e δ = f_d + I + (release):
  //   m_n s³ + c s² + (k_e + k_i b_e) s + k_i k_e = 0,  c = K_dn + b_e + m_n γ = 25 200 N s/m.
  // Its slow root (Newton from −k_i): s = −5.86 1/s, τ_i = 0.171 s; the others are the ~20 ms hold-damped pair.
  // The release's extra push (the reference decays over τ_r while in contact, test above: up to f_d + 4.4 N) charges
  // I negative, so the force undershoots f_d before the integral's slow pole brings it back (measured: peak 2.70 N,
  // then down to 0.62 N 0.21 s after the touch) — a consequence of integrating the touch transient; F stays positive.
  const double c3 = D.m_n, c2 = D.K_dn + D.b_e + D.m_n * h.gamma, c1 = D.k_e + k_i * D.b_e, c0 = k_i * D.k_e;
  double s = -k_i;
  for (int i = 0; i < 50; ++i) s -= (((c3 * s + c2) * s + c1) * s + c0) / ((3 * c3 * s + 2 * c2) * s + c1);
  const double tau_i = -1 / s;
  const FreeRun r = runFree(c, 1.5, kStep_s, 10);
  ASSERT_GT(r.t_touch, 0);
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
  std::size_t i_peak = r.i_touch;
  for (std::size_t i = r.i_touch; i < r.t.size(); ++i)
    if (r.F[i] > r.F[i_peak]) i_peak = i;
  double lowest = 1e9, t_lowest = 0;
  for (std::size_t i = i_peak; i < r.t.size(); ++i)
    if (r.F[i] < lowest) {
      lowest = r.F[i];
      t_lowest = r.t[i] - r.t_touch;
    }
  RecordProperty("peak_N", num(r.peak));
  RecordProperty("undershoot_N", "lowest after the peak " + num(lowest) + " at +" + num(t_lowest) + " s");
  // The slow decay from 0.4 s to 0.7 s after the touch (the release, e^{−8}, and the fast pair, e^{−20}, are gone):
  // 5 %: the γ of the first-order account is uncertain by ~20 % (previous test: the hold mode measured 18 % faster),
  // which moves the slow root by ≤ 3.5 % (c s is 17 % of the root's denominator), and the ~0.35 %/s creep of the
  // realised acceleration leaves a ~7e-4 N offset (ρ/k_i) on excesses of 0.03–0.2 N.
  const double e1 = D.f_d - forceAt(r, r.t_touch + 0.4), e2 = D.f_d - forceAt(r, r.t_touch + 0.7);
  const double tau_measured = 0.3 / std::log(e1 / e2);
  RecordProperty("tau_i_s", num(tau_measured) + " derived " + num(tau_i));
  EXPECT_NEAR(tau_measured, tau_i, 0.05 * tau_i);
  // 1.4 s after the touch: e^{−(1.4−0.4)/τ_i} of the 0.2 N excess at 0.4 s, 6e-4 N, plus the offset: within 1 %.
  EXPECT_NEAR(forceAt(r, r.t_touch + 1.4), D.f_d, 0.01 * D.f_d);
}

TEST(CaptureOnTheModel, PaperCccLosesContactWithinTwentyFiveMillisecondsWhereCccRobustHolds) {
  // The same plant, start and path for both laws: the EE kGap before the free target's face, a 0.1 s quintic to 1 µm
  // beyond it (the paper's scenarios end 1 µm beyond the face), the touch at ~1.4e-4 m/s.
  const std::vector<scenario::Override> ccc_keys = {
      {"controller.ccc.target_acceleration=none"}, {"controller.ccc.force_compensation=cancel"},
      {"controller.ccc.exact_force=false"},        {"controller.ccc.contact_threshold_N=0"},
      {"controller.ccc.desired_force_N=1"}};
  const Case ccc = freeTargetCase("ccc", ccc_keys, false);
  const Design D = design(ccc);
  // The CCC as written (docs/results.md): m_d δ̈ + (K_d + b_e(1 + m_d/m_t)) δ̇ + (K_p + k_e(1 + m_d/m_t)) δ = f_d, with
  // m_d = 35 556 kg, K_d = 533 233 N s/m, K_p = 10⁶ N/m: ω = 244.8 rad/s, ζ = 0.043; the force k_e δ + b_e δ̇ reaches
  // zero about half a damped period, π/ω_d = 12.8 ms, after the touch.
  const auto& cs = ccc.s.controller.ccc.contact;
  const control::ImpedanceGains g = control::contactGains(cs.damping_ratio, cs.natural_frequency_radps, D.k_e, D.b_e,
                                                          ccc.s.controller.ccc.contact_mass_factor);
  const double q = 1 + g.m_d / D.m_t;
  const Loop L{g.m_d, g.k_d + D.b_e * q, g.k_p + D.k_e * q, ccc.s.controller.ccc.desired_force_N};
  EXPECT_NEAR(L.omega(), 244.8, 0.1);
  EXPECT_NEAR(L.zeta(), 0.043, 0.001);
  {
    // Continuous: from one step after the touch the loop is exact up to the loss (the blending's free-space share
    // w1 = (1 − F/a1)/(1 + a1 F) is < 1e-6 above F = 1e-6 N); the first step ending without force is within one step
    // after the loop's zero.
    const FreeRun r = runFree(ccc, 0.2, kStep_s, 0, false);
    ASSERT_GT(r.t_touch, 0);
    ASSERT_GT(r.t_lost, 0) << "the CCC as written held contact";
    const std::size_t i0 = r.i_touch + 1;
    const Response resp(L, r.t[i0], r.d[i0], r.dd[i0]);
    double t_zero = r.t[i0];
    while (resp.force(D.k_e, D.b_e, t_zero) > 0) t_zero += 1e-7;
    Fit fit;
    for (std::size_t i = i0; i < r.t.size() && r.t[i] < t_zero; ++i)
      fit.worst = std::max(fit.worst, std::fabs(r.F[i] - resp.force(D.k_e, D.b_e, r.t[i])));
    RecordProperty("ccc_continuous_contact_s", num(r.t_lost - r.t_touch) + " loop " + num(t_zero - r.t_touch));
    RecordProperty("ccc_continuous_worst_vs_loop_N", num(fit.worst));
    EXPECT_LT(fit.worst, kForceTol_N);
    EXPECT_GE(r.t_lost, t_zero - 1e-9);
    EXPECT_LE(r.t_lost, t_zero + kStep_s + 1e-9);
    EXPECT_LT(r.t_lost - r.t_touch, 0.025);
  }
  {
    // Sampled at 1 kHz (docs/results.md on Bullet: 15.9 ms): lost within 25 ms too.
    const FreeRun r = runFree(ccc, 0.2, kStep_s, 10, false);
    ASSERT_GT(r.t_touch, 0);
    ASSERT_GT(r.t_lost, 0) << "the CCC as written held contact at 1 kHz";
    RecordProperty("ccc_1kHz_contact_s", num(r.t_lost - r.t_touch));
    EXPECT_LT(r.t_lost - r.t_touch, 0.025);
  }
  // ccc_robust on the identical plant and path: continuous (k_i = 0, see the top) and at 1 kHz with its defaults.
  for (const int hold : {0, 10}) {
    const Case rob = freeTargetCase("ccc_robust", robustKeys("0.05", hold == 0 ? "0" : "5", hold == 0 ? "instantaneous" : "average"),
                                    false);
    const FreeRun r = runFree(rob, 0.3, kStep_s, hold);
    ASSERT_GT(r.t_touch, 0);
    RecordProperty(hold == 0 ? "robust_continuous_min_N" : "robust_1kHz_min_N", num(r.min_after));
    EXPECT_LT(r.t_touch, 0.1);
    EXPECT_GT(r.min_after, 0.0) << "ccc_robust lost contact (hold " << hold << ")";
  }
}

TEST(CaptureOnTheModel, ForceRateDampingAtOneKilohertzHoldsAndSettlesToFd) {
  // The law's default normal rate: δ̇ from the F/T's first difference over the 1 ms tick, Ḟ_n / k_e, instead of the
  // readings' exact δ̇ (F = k_e δ + b_e δ̇, so Ḟ/k_e = δ̇ + (b_e/k_e) δ̈ with b_e/k_e = 1e-4 s, and the difference is
  // centred half a tick back: 5° of phase at the loop's 173 rad/s). The loop and its derivations above stand with that
  // small change; what is asserted here is the outcome at the runner's rate with the law's defaults (release 1 ms,
  // k_i = 5 1/s): contact never lost, a touch peak under the critically damped bound of the first test
  // (f_d + k_e v0/(ω e) + b_e v0 with v0 = v_app + f_d/K_dn), and the force within 1 % of f_d 1.4 s after the touch
  // (the integral's slow pole, 0.17 s, previous test).
  std::vector<scenario::Override> keys = robustKeys("0.001", "5", "average");
  keys.push_back({"controller.ccc_robust.normal_rate=force"});
  const Case c = freeTargetCase("ccc_robust", keys);
  const Design D = design(c);
  const FreeRun r = runFree(c, 1.5, kStep_s, 10);
  ASSERT_GT(r.t_touch, 0);
  EXPECT_GT(r.min_after, 0.0) << "contact lost";
  const double v0 = D.v_app + D.f_d / D.K_dn, w = std::sqrt(D.k_e / D.m_n);
  RecordProperty("peak_N", num(r.peak));
  EXPECT_LT(r.peak, D.f_d + D.k_e * v0 / (w * std::exp(1.0)) + D.b_e * v0);
  EXPECT_NEAR(forceAt(r, r.t_touch + 1.4), D.f_d, 0.01 * D.f_d);
}
