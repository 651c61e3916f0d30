// The task-space laws with the controller's own rigid-body model as the plant (no Bullet, no
// sampling): the CCC must produce exactly the designed error dynamics of eq. 50.
// The law is evaluated at every RK4 stage (continuous feedback), so what is left is RK4's error.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "ccsim/control/task_law.hpp"
#include "ccsim/model/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

scenario::Scenario paperCase(const std::vector<scenario::Override>& extra) {
  std::vector<scenario::Override> o = {{"controller.law=ccc"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

// A fixed wall y = y_wall (normal +y) with the paper's spring-damper contact, never pulling.
struct Wall {
  bool present = false;
  double y_m = 0, k_e = 1e6, b_e = 100;
};

// Integrates the model's own forward dynamics (planar) with RK4, the controller evaluated at each stage.
class ModelPlant {
 public:
  ModelPlant(const scenario::Scenario& s, Wall wall)
      : model_(model::Model::build(model::describe(s.system))), data_(model_), wall_(wall) {
    const int nw = model_.nWheels(), nj = model_.nJoints();
    Eigen::VectorXd q(nj), qd = Eigen::VectorXd::Zero(nj), z = Eigen::VectorXd::Zero(nw);
    for (int j = 0; j < nj; ++j) q[j] = s.system.arm.initial_angles_rad[j];
    state_ = model::State::planar(s.system.base.position_m[0], s.system.base.position_m[1], s.system.base.angle_rad,
                                  0, 0, 0, z, z, q, qd);
  }

  model::State& state() { return state_; }
  const model::Model& model() const { return model_; }
  double force() const { return force_N_; }

  // Readings of the exact state (ideal sensors) and the contact force for this state.
  ports::SensorReadings read(const model::State& s, double t) {
    model::computeDynamics(model_, data_, s);
    ports::SensorReadings r;
    r.t_s = t;
    r.base_position_m = {s.p_WB.x(), s.p_WB.y()};
    r.base_angle_rad = 2 * std::atan2(s.q_WB.z(), s.q_WB.w());
    r.base_velocity_mps = {s.v_WB.x(), s.v_WB.y()};
    r.base_rate_radps = s.omega_W.z();
    r.wheel_rate_radps.assign(s.qd_rw.data(), s.qd_rw.data() + s.qd_rw.size());
    r.joint_angle_rad.assign(s.q.data(), s.q.data() + s.q.size());
    r.joint_rate_radps.assign(s.qd.data(), s.qd.data() + s.qd.size());
    r.ee_position_m = {data_.p_WE.x(), data_.p_WE.y()};
    r.ee_angle_rad = data_.ee_angle_rad;
    r.target_position_m = {0.0, wall_.y_m};
    r.target_angle_rad = 0;
    const Eigen::VectorXd twist = data_.J_e * s.velocity(model_);
    const double depth = data_.p_WE.y() - wall_.y_m;
    double f = 0;
    if (wall_.present && depth > 0) f = std::max(0.0, wall_.k_e * depth + wall_.b_e * twist(1));
    r.contact_force_W_N = {0.0, f};
    r.contact_force_N = f;
    return r;
  }

  // One RK4 step of the closed loop.
  void step(control::Controller& c, double t, double dt) {
    const int nv = model_.nv();
    auto deriv = [&](const model::State& s, double ts) {
      const ports::SensorReadings r = read(s, ts);
      ports::ActuatorCommand cmd;
      c.update(r, true, cmd);
      Eigen::VectorXd tau_rw = Eigen::Map<const Eigen::VectorXd>(cmd.wheel_torque_Nm.data(),
                                                                 static_cast<Eigen::Index>(cmd.wheel_torque_Nm.size()));
      Eigen::VectorXd tau = Eigen::Map<const Eigen::VectorXd>(cmd.joint_torque_Nm.data(),
                                                              static_cast<Eigen::Index>(cmd.joint_torque_Nm.size()));
      Eigen::VectorXd F_on_ee = Eigen::VectorXd::Zero(3);
      F_on_ee(1) = -r.contact_force_W_N[1];  // the wall pushes the EE back
      model::computeDynamics(model_, data_, s);
      Eigen::VectorXd acc = model::forwardDynamics(model_, data_, s, tau_rw, tau, F_on_ee);
      Eigen::VectorXd dy(2 * nv);
      dy << s.velocity(model_), acc;
      return dy;
    };
    auto pack = [&](const model::State& s) {
      Eigen::VectorXd y(2 * nv);
      y << s.p_WB.x(), s.p_WB.y(), 2 * std::atan2(s.q_WB.z(), s.q_WB.w()), s.q_rw, s.q, s.velocity(model_);
      return y;
    };
    auto unpack = [&](const Eigen::VectorXd& y) {
      model::State s = state_;
      const int nw = model_.nWheels(), nj = model_.nJoints();
      s.p_WB = Eigen::Vector3d(y(0), y(1), 0);
      s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(y(2), Eigen::Vector3d::UnitZ()));
      s.q_rw = y.segment(3, nw);
      s.q = y.segment(3 + nw, nj);
      s.setVelocity(model_, y.tail(nv));
      return s;
    };
    const Eigen::VectorXd y0 = pack(state_);
    const Eigen::VectorXd k1 = deriv(state_, t);
    const Eigen::VectorXd k2 = deriv(unpack(y0 + 0.5 * dt * k1), t + 0.5 * dt);
    const Eigen::VectorXd k3 = deriv(unpack(y0 + 0.5 * dt * k2), t + 0.5 * dt);
    const Eigen::VectorXd k4 = deriv(unpack(y0 + dt * k3), t + dt);
    state_ = unpack(y0 + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    force_N_ = read(state_, t + dt).contact_force_N;
  }

 private:
  model::Model model_;
  model::Data data_;
  model::State state_;
  Wall wall_;
  double force_N_ = 0;
};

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

TEST(CccOnTheModel, ContactForceAgainstAWallSettlesToTheDerivedValue) {
  // The path ends 1 mm beyond a fixed wall at y = 1.0 m, so the EE touches it with a small speed
  // (paper-notes point 15). In contact the designed loop m_d δ̈ + (K_d + b_e) δ̇ + (K_p + k_e) δ = f_d gives
  // the steady force f_d k_e / (K_p + k_e) = f_d / 2 with m_d = 2 m_d,min (docs/control.md, point 6).
  const auto s = paperCase({{"trajectory.start_s=0"}, {"trajectory.duration_s=5"},
                            {"trajectory.ee_goal_m=[0, 1.001]"}, {"trajectory.ee_goal_angle_deg=90"},
                            {"system.target.contact_point_m=[0, 0]"}});
  Wall wall;
  wall.present = true;
  wall.y_m = 1.0;
  ModelPlant plant(s, wall);
  auto law = control::makeTaskSpaceController(s);
  const double dt = 2e-4;
  double first_contact = -1, min_after = 1e9;
  const int n = static_cast<int>(std::lround(9.0 / dt));
  for (int k = 0; k < n; ++k) {
    plant.step(*law, k * dt, dt);
    if (plant.force() > 0 && first_contact < 0) first_contact = (k + 1) * dt;
    if (first_contact > 0) min_after = std::min(min_after, plant.force());
  }
  ASSERT_GT(first_contact, 0) << "the EE never reached the wall";
  EXPECT_LT(first_contact, 5.0);
  EXPECT_GT(min_after, 0.0) << "contact was lost";
  // ~4 s after contact the critically damped 7.5 rad/s transient is below e^-30; what is left is the
  // chaser recoiling (its base is free), which the exact linearization absorbs.
  const double expected = 0.5;
  EXPECT_NEAR(plant.force(), expected, 1e-6 * expected);
}
