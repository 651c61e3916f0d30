// The task-space laws with the controller's own rigid-body model as the plant (no Bullet, no
// sampling): the CCC must produce exactly the designed error dynamics of eq. 50.
// The law is evaluated at every RK4 stage (continuous feedback), so what is left is RK4's error.
// The plant (RK4 on the model, the wall) is model_plant.hpp, shared with capture_model_plant_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ccsim/control/task_law.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "model_plant.hpp"

using namespace ccsim;

namespace {

scenario::Scenario paperCase(const std::vector<scenario::Override>& extra) {
  std::vector<scenario::Override> o = {{"controller.law=ccc"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

using modelplant::ModelPlant;
using modelplant::Wall;

}  // namespace

TEST(CccOnTheModel, FreeSpaceErrorsFollowTheDesignedCriticallyDampedResponse) {
  // Initial joint and base rates while the path starts at rest: e(0) = 0, ė(0) = ż(0), so eq. 50 with
  // ζ = 1 gives e(t) = ė(0) t exp(−ω_n t) for each of θ_b (ω_n,b = 0.6) and x_e (ω_n,e^f = 0.6).
  const auto s = paperCase({{"trajectory.start_s=0"}, {"trajectory.duration_s=6"}});
  ModelPlant plant(s, Wall{});
  plant.state().qd << 0.05, -0.03, 0.02;
  plant.state().omega_W.z() = 0.01;
  plant.state().v_WB = Eigen::Vector3d(0.002, -0.001, 0);
  auto law = control::makeTaskSpaceController(s);
  auto& ccc = dynamic_cast<control::TaskSpaceController&>(*law);

  // ż(0) from the model (the controller's own route to it is different: camera pose, J_e v_q).
  model::Data d(plant.model());
  model::computeDynamics(plant.model(), d, plant.state());
  const Eigen::VectorXd ee_rate0 = d.J_e * plant.state().velocity(plant.model());
  const Eigen::Vector4d edot0(0.01, ee_rate0(0), ee_rate0(1), ee_rate0(2));

  const double dt = 1e-3, wn = 0.6;
  double worst = 0;
  for (int k = 0; k < 10000; ++k) {  // 10 s
    plant.step(*law, k * dt, dt);
    if ((k + 1) % 500 != 0) continue;
    const double t = (k + 1) * dt;
    ports::SensorReadings r = plant.read(plant.state(), t);
    ports::ActuatorCommand cmd;
    ccc.update(r, true, cmd);
    const auto& e_ee = ccc.targets().ee_error;
    const Eigen::Vector4d e(std::remainder(r.base_angle_rad - s.system.base.angle_rad, 2 * M_PI), e_ee[0], e_ee[1],
                            e_ee[2]);
    for (int i = 0; i < 4; ++i) {
      const double expected = edot0(i) * t * std::exp(-wn * t);
      const double scale = std::fabs(edot0(i)) / (wn * std::exp(1.0));  // the response's peak
      worst = std::max(worst, std::fabs(e(i) - expected) / scale);
    }
  }
  // RK4 at dt = 1e-3 against dynamics at 0.6 rad/s: local error ~(ω dt)^5, far below 1e-6 of the peak.
  EXPECT_LT(worst, 1e-6);
}

namespace {

struct WallRun {
  double first_contact_s = -1, arrival_speed_mps = 0, peak_N = 0, min_after_N = 1e9, final_N = 0;
};

// The CCC drives the EE onto a fixed wall at y = 0.9 m along a quintic that ends `overshoot_m` beyond it.
// `hold_steps` > 0: the law is sampled every hold_steps plant steps and its command held in between (ZOH).
WallRun runWall(double overshoot_m, double t_end_s, double base_scale = 1.0,
               const std::string& compensation = "cancel", int hold_steps = 0, double dt = 2e-4,
               std::vector<std::pair<double, double>>* force_log = nullptr, bool hold_contact_force = false) {
  const auto s = paperCase({{"trajectory.start_s=0"}, {"trajectory.duration_s=5"},
                            {"controller.ccc.force_compensation=" + compensation},
                            {"system.base.mass_kg=" + std::to_string(19.7 * base_scale)},
                            {"system.base.inertia_kgm2=" + std::to_string(0.616 * base_scale)},
                            {"trajectory.ee_goal_m=[0, " + std::to_string(0.9 + overshoot_m) + "]"},
                            {"trajectory.ee_goal_angle_deg=90"}, {"system.target.contact_point_m=[0, 0]"}});
  Wall wall;
  wall.present = true;
  wall.y_m = 0.9;
  ModelPlant plant(s, wall);
  auto law = control::makeTaskSpaceController(s);
  WallRun out;
  ports::ActuatorCommand held;
  double held_force_N = 0;
  double y_prev = plant.read(plant.state(), 0).ee_position_m[1];
  const int n = static_cast<int>(std::lround(t_end_s / dt));
  for (int k = 0; k < n; ++k) {
    if (hold_steps > 0) {
      if (k % hold_steps == 0) {
        const ports::SensorReadings sampled = plant.read(plant.state(), k * dt);
        held_force_N = sampled.contact_force_W_N[1];
        law->update(sampled, true, held);
      }
      plant.step(*law, k * dt, dt, &held, hold_contact_force ? &held_force_N : nullptr);
    } else {
      plant.step(*law, k * dt, dt);
    }
    if (force_log != nullptr && (k + 1) % 100 == 0) force_log->emplace_back((k + 1) * dt, plant.force());
    const double y = plant.read(plant.state(), (k + 1) * dt).ee_position_m[1];
    if (plant.force() > 0 && out.first_contact_s < 0) {
      out.first_contact_s = (k + 1) * dt;
      out.arrival_speed_mps = (y - y_prev) / dt;
    }
    if (out.first_contact_s > 0) {
      out.min_after_N = std::min(out.min_after_N, plant.force());
      out.peak_N = std::max(out.peak_N, plant.force());
    }
    y_prev = y;
  }
  out.final_N = plant.force();
  return out;
}

}  // namespace

TEST(CccOnTheModel, ContactForceAgainstAWallSettlesToTheDerivedValue) {
  // The path ends 1 µm beyond the wall, so the EE touches it with a very small speed (point 15).
  // In contact the designed loop m_d δ̈ + (K_d + b_e) δ̇ + (K_p + k_e) δ = f_d gives the steady force
  // f_d k_e / (K_p + k_e) = f_d / 2 with m_d = 2 m_d,min (docs/control.md, point 6).
  // The base is made 1000x heavier, so that it does not recede: with the paper's 19.7 kg the first touch's
  // impulse (~5 N peak) sends it back at ~0.1 m/s and the arm reaches its singularity ~1.6 s later, while the
  // force is at 0.5016 N (the contact-window limit of paper-notes point 17). The contact loop itself does not
  // depend on the base's mass.
  const WallRun r = runWall(1e-6, 9.0, 1000.0);
  ASSERT_GT(r.first_contact_s, 0) << "the EE never reached the wall";
  EXPECT_LT(r.first_contact_s, 5.0);
  EXPECT_GT(r.min_after_N, 0.0) << "contact was lost";
  // ~4 s after contact the critically damped 7.5 rad/s transient, (1 + ωt) e^{−ωt}, is below 1e-11 of its
  // size (the first touch peaks at ~5 N); what is left is RK4's error and the heavy base's slow recoil.
  EXPECT_NEAR(r.final_N, 0.5, 1e-6 * 0.5);
}

// docs/results.md: on the Bullet plant at the paper's 1 kHz the wall force approaches f_d/2 with a time constant of
// ~5 s instead of the designed loop's 0.13 s. The model plant reproduces it with nothing but the sampling: the same
// law and wall, the command computed every 1 ms and held (zero-order hold) instead of at every RK4 stage. So the
// slow mode belongs to the sampled law, not to Bullet. Measured: excess 3.06 N at +2 s and 1.58 N at +6 s after
// the touch (τ = 6.1 s); the bounds say "seconds, not the designed tenth of a second".
TEST(CccOnTheModel, OneMillisecondHoldAddsASlowModeAgainstAWall) {
  std::vector<std::pair<double, double>> log;
  const WallRun r = runWall(1e-6, 11.5, 1000.0, "cancel", 5, 2e-4, &log);  // 5 steps of 0.2 ms: a 1 kHz loop
  ASSERT_GT(r.first_contact_s, 0);
  EXPECT_GT(r.min_after_N, 0.0) << "contact was lost";
  auto excessAt = [&](double after_s) {
    const auto it = std::lower_bound(log.begin(), log.end(), std::make_pair(r.first_contact_s + after_s, -1e300));
    return it == log.end() ? std::nan("") : it->second - 0.5;
  };
  const double e2 = excessAt(2.0), e6 = excessAt(6.0);
  RecordProperty("excess_N_at_2s", std::to_string(e2));
  RecordProperty("excess_N_at_6s", std::to_string(e6));
  const double tau_s = 4.0 / std::log(e2 / e6);
  RecordProperty("tau_s", std::to_string(tau_s));
  // Continuous control has settled to 1e-4 N two seconds after the touch (ContactForceAgainstAWall...).
  EXPECT_GT(e2, 0.1);
  EXPECT_GT(tau_s, 2.0);
  EXPECT_LT(tau_s, 20.0);

  // The mechanism (docs/results.md): the wall's force follows the EE during the hold while the held torques
  // cancel the sampled one. Hold the contact force over the interval too (the cancelled force is then exactly
  // the acting one) and the slow mode goes: measured excess 0.011 N two seconds after the touch (the designed
  // loop's transient has decayed; what is left is the held computed torque's own small error) against 3.06 N.
  std::vector<std::pair<double, double>> log_held;
  const WallRun h = runWall(1e-6, 11.5, 1000.0, "cancel", 5, 2e-4, &log_held, true);
  ASSERT_GT(h.first_contact_s, 0);
  const auto it = std::lower_bound(log_held.begin(), log_held.end(), std::make_pair(h.first_contact_s + 2.0, -1e300));
  ASSERT_NE(it, log_held.end());
  RecordProperty("excess_N_at_2s_force_held", std::to_string(it->second - 0.5));
  EXPECT_LT(std::fabs(it->second - 0.5), 0.05);
}

TEST(CccOnTheModel, ImpactPeakIsSetByTheArrivalSpeedAndTheVirtualMass) {
  // With m_d = 35 556 kg the contact loop barely decelerates the EE at first touch: from δ = 0, δ̇ = v
  // it gives δ(t) ≈ v t e^{−ω t} (+ the f_d step), whose peak v / (ω e) makes F ≈ k_e v / (ω e) —
  // 490 N for 1 cm/s. (docs/control.md: the approach speed sets the impact.) f_d's share is ~f_d/2.
  const WallRun r = runWall(1e-3, 5.2);
  ASSERT_GT(r.first_contact_s, 0);
  const double predicted = 1e6 * r.arrival_speed_mps / (7.5 * std::exp(1.0));
  RecordProperty("arrival_speed_mps", std::to_string(r.arrival_speed_mps));
  RecordProperty("peak_N", std::to_string(r.peak_N) + " predicted " + std::to_string(predicted));
  // 5 %: the arrival speed is read from one step's displacement, and b_e δ̇ adds to k_e δ near the peak.
  EXPECT_NEAR(r.peak_N, predicted, 0.05 * predicted);
}

TEST(CccOnTheModel, LiteralSignOfEq38CountsTheContactForceTwice) {
  // paper-notes point 16: with F_ext the force on the target, eq. 38's printed "−J̄e*ᵀ F_ext" adds the contact
  // force to the EE instead of cancelling it. The same run as the settling test, with the printed sign:
  // the designed loop no longer holds — the force does not settle to f_d / 2 (or contact is lost).
  const WallRun r = runWall(1e-6, 9.0, 1000.0, "literal");
  ASSERT_GT(r.first_contact_s, 0);
  const bool settled = std::fabs(r.final_N - 0.5) < 0.01 && r.min_after_N > 0;
  EXPECT_FALSE(settled) << "final " << r.final_N << " N, min after contact " << r.min_after_N << " N";
  RecordProperty("literal_final_N", std::to_string(r.final_N));
  RecordProperty("literal_min_after_N", std::to_string(r.min_after_N));
}
