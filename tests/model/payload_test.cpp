// A payload held by the last link in 3-D (model::withSpatialPayload, the grasped target the spatial estimator carries):
// the merged model's kinetic energy at random states is the chaser's plus the payload's moving rigidly with the last
// link, ½ m |v|² + ½ ωᵀ I_W ω, its v and ω taken from the last link's frames by central differences along the state's
// velocity (independent of the merge's parallel-axis sums; the differences' error is O(h²), 1e-12 of the energy at
// h = 1e-6 s, under round-off's ~1e-9).
#include <gtest/gtest.h>

#include <random>

#include "ccsim/model/payload.hpp"
#include "model_fixtures.hpp"

namespace ccsim::model {
namespace {

TEST(SpatialPayload, TheMergedKineticEnergyIsTheChasersPlusTheRigidPayloads) {
  const Model m = Model::build(test::spatialArm(7));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    SCOPED_TRACE(trial);
    const State s = test::randomState(m, rng);
    Data d(m);
    forwardKinematics(m, d, s);
    const Eigen::Isometry3d T_WL = d.T_WL.back();
    // The payload fixed in the last link's frame: its CoM 0.3 m out, its axes turned, a full tensor.
    const Eigen::Vector3d p_L(0.05, -0.02, 0.3);
    const Eigen::Matrix3d R_L_body = test::randomRotation(rng);
    const Eigen::Matrix3d I_body = test::randomInertia(rng, 0.5);
    const double mass = 16.7;
    const Model merged = Model::build(withSpatialPayload(m, d, T_WL * p_L, T_WL.linear() * R_L_body, mass, I_body));
    Data dm(merged);
    const double ke_merged = kineticEnergy(merged, dm, s);
    const double ke_chaser = kineticEnergy(m, d, s);
    // The payload's motion from the link's frames a moment before and after.
    const double h = 1e-6;
    const Eigen::VectorXd v_q = s.velocity(m);
    Data dp(m), dn(m);
    forwardKinematics(m, dp, test::advance(m, s, v_q, h));
    forwardKinematics(m, dn, test::advance(m, s, v_q, -h));
    const Eigen::Vector3d v = (dp.T_WL.back() * p_L - dn.T_WL.back() * p_L) / (2 * h);
    const Eigen::Matrix3d Rp = dp.T_WL.back().linear(), Rn = dn.T_WL.back().linear();
    const Eigen::Vector3d w = test::rotationVector(Rp * Rn.transpose()) / (2 * h);
    const Eigen::Matrix3d R_W_body = T_WL.linear() * R_L_body;
    const double ke_payload = 0.5 * mass * v.squaredNorm() + 0.5 * w.dot(R_W_body * I_body * R_W_body.transpose() * w);
    EXPECT_NEAR(ke_merged, ke_chaser + ke_payload, 1e-8 * (ke_chaser + ke_payload));
    EXPECT_NEAR(merged.totalMass(), m.totalMass() + mass, 1e-12);
  }
  EXPECT_THROW(withPayload(m, Data(m), Eigen::Vector3d::Zero(), 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ccsim::model
