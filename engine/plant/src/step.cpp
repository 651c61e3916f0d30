// One plant step: the command applied through the drives, the multibodies stepped, the gripper, the divergence check.
#include "divergence.hpp"
#include "plant_impl.hpp"

namespace ccsim::plant {

void Plant::Impl::applyCommand() {
  actuators.apply(command, *chaser);
  if (slosh_on) {  // spring-damper on the relative displacement (a force on a prismatic joint)
    const auto& sl = *desc.slosh;
    for (int a = 0; a < 2; ++a)
      chaser->addJointTorque(slosh_x + a, btScalar(-sl.stiffness_Npm * chaser->getJointPos(slosh_x + a) -
                                                   sl.damping_Nspm * chaser->getJointVel(slosh_x + a)));
  }
  if (in_contact) {  // equal and opposite, each with its moment about the body's CoM
    const int last = n_wheels + n_joints - 1;
    const btVector3 r_ee = contact_point_W - local_origin[last + 1];
    chaser->addLinkForce(last, contact_force_on_ee);
    chaser->addLinkTorque(last, r_ee.cross(contact_force_on_ee));
    const btVector3 r_t = contact_point_W - target->getBasePos();
    target->addBaseForce(-contact_force_on_ee);
    target->addBaseTorque(r_t.cross(-contact_force_on_ee));
  }
}

// One step of every multibody as the world would step them (direct_step.hpp).
void Plant::Impl::stepMultiBodies(btScalar dt) {
  for (btMultiBody* mb : {chaser.get(), target.get()}) direct_step(*mb, dt);
}

// After every step's kinematics: the gripper's closure, envelope test and grasp. Once it holds, every step goes
// through the world, whose solver enforces the constraint (the direct path has no constraint solve).
void Plant::Impl::updateGripper() {
  const int link = n_wheels + n_joints - 1;
  if (gripper->afterStep(steps, eePoint(), eeAxis(), world_to_local[link + 1], local_origin[link + 1]))
    step_directly = false;
}

// Every step, on Bullet's own coordinates (no derived state, no strings unless it fails): a value that is not
// finite or absurd (far outside any emulator table, or spinning faster than any real hardware) stops the run.
void Plant::Impl::checkFinite() const {
  const double t_s = static_cast<double>(steps) * desc.step_s;
  auto check = [t_s](const char* body, int index, const char* coord, double v, double limit) {
    checkBound(t_s, body, index, coord, v, limit);
  };
  const btVector3 pb = chaser->getBasePos(), vb = chaser->getBaseVel();
  check("base", -1, "x_m", pb.x(), kMaxPos_m);
  check("base", -1, "y_m", pb.y(), kMaxPos_m);
  check("base", -1, "vx_mps", vb.x(), kMaxVel_mps);
  check("base", -1, "vy_mps", vb.y(), kMaxVel_mps);
  check("base", -1, "rate_radps", chaser->getBaseOmega().z(), kMaxRate_radps);
  for (int w = 0; w < n_wheels; ++w) check("wheel", w, "rate_radps", chaser->getJointVel(w), kMaxRate_radps);
  for (int j = 0; j < n_joints; ++j) {
    check("joint", j + 1, "angle_rad", chaser->getJointPos(n_wheels + j), kMaxJointAngle_rad);
    check("joint", j + 1, "rate_radps", chaser->getJointVel(n_wheels + j), kMaxRate_radps);
  }
  if (panel) {
    for (int k = 0; k < panel->m_nodes.size(); ++k) {
      check("panel node", k, "x_m", panel->m_nodes[k].m_x.x(), kMaxPos_m);
      check("panel node", k, "y_m", panel->m_nodes[k].m_x.y(), kMaxPos_m);
    }
  }
  if (slosh_on) {
    check("slosh", -1, "x_m", chaser->getJointPos(slosh_x), kMaxPos_m);
    check("slosh", -1, "y_m", chaser->getJointPos(slosh_x + 1), kMaxPos_m);
  }
  const btVector3 pt = target->getBasePos();
  check("target", -1, "x_m", pt.x(), kMaxPos_m);
  check("target", -1, "y_m", pt.y(), kMaxPos_m);
}

}  // namespace ccsim::plant
