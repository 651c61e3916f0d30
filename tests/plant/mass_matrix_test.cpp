// Bullet's joint-space mass matrix of the rigid chaser (articulated-body routines) against the
// controller's independent Eigen model (engine/model) at random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

TEST(MassMatrix, BulletMatchesTheEigenModelAtRandomStates) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle_deg(-180, 180), pos_m(-2, 2);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double x = pos_m(rng), y = pos_m(rng), th = angle_deg(rng);
    const double q[3] = {angle_deg(rng), angle_deg(rng), angle_deg(rng)};
    char buf[3][128];
    std::snprintf(buf[0], sizeof buf[0], "system.base.position_m=[%.17g, %.17g]", x, y);
    std::snprintf(buf[1], sizeof buf[1], "system.base.angle_deg=%.17g", th);
    std::snprintf(buf[2], sizeof buf[2], "system.arm.initial_angles_deg=[%.17g, %.17g, %.17g]", q[0], q[1], q[2]);
    // The target is moved out of reach so no contact can be in the way.
    const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml",
                                          {{buf[0]}, {buf[1]}, {buf[2]}, {"system.target.position_m=[50, 50]"}})
                       .scenario;
    plant::Plant p(plant::describe(s));
    const std::vector<double> m_bullet = p.massMatrix();

    const auto model = model::Model::build(model::describe(s.system));
    model::Data data(model);
    const auto& st = p.state();
    const Eigen::VectorXd q_rw = Eigen::VectorXd::Map(st.wheel_angle_rad.data(), static_cast<Eigen::Index>(st.wheel_angle_rad.size()));
    const Eigen::VectorXd q_j = Eigen::VectorXd::Map(st.joint_angle_rad.data(), static_cast<Eigen::Index>(st.joint_angle_rad.size()));
    const auto state = model::State::planar(st.base.position_m[0], st.base.position_m[1], st.base.angle_rad, 0, 0, 0,
                                            q_rw, Eigen::VectorXd::Zero(q_rw.size()), q_j,
                                            Eigen::VectorXd::Zero(q_j.size()));
    model::computeDynamics(model, data, state);
    const int nv = model.nv();
    ASSERT_EQ(m_bullet.size(), static_cast<std::size_t>(nv * nv));
    for (int r = 0; r < nv; ++r)
      for (int c = 0; c < nv; ++c) {
        const double diff = std::fabs(m_bullet[static_cast<std::size_t>(r * nv + c)] - data.M_q(r, c));
        worst = std::max(worst, diff);
        EXPECT_NEAR(m_bullet[static_cast<std::size_t>(r * nv + c)], data.M_q(r, c), 1e-10)
            << "trial " << trial << " entry (" << r << ", " << c << ")";
      }
  }
  std::printf("mass matrix: worst |M_bullet - M_model| = %.2e\n", worst);
  RecordProperty("worst_abs_diff", std::to_string(worst));
}

TEST(MassMatrix, RefusedWithSloshOrPanel) {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml",
                                        {{"system.slosh.enabled=true"}})
                     .scenario;
  plant::Plant p(plant::describe(s));
  EXPECT_THROW(p.massMatrix(), std::logic_error);
}
