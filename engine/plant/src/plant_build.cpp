// The chaser (base, wheels, arm, slosh) and the target as Bullet multibodies.
#include "plant_impl.hpp"

namespace ccsim::plant {

void Plant::Impl::buildChaser() {
  n_wheels = static_cast<int>(desc.wheels.size());
  n_joints = static_cast<int>(desc.arm.links.size());
  const auto& b = desc.base;
  const SloshDescription sl = desc.slosh.value_or(SloshDescription{});
  if (slosh_on) slosh_x = n_wheels + n_joints;
  // The rigid base carries what the wheel and slosh placeholders and (when included) m_s do not.
  int n_placeholders = slosh_on ? 1 : 0;
  for (const auto& wh : desc.wheels) n_placeholders += wh.mass_kg > 0 ? 0 : 1;
  const double base_mass_kg = b.mass_kg - (slosh_on && sl.included_in_base_mass ? sl.mass_kg : 0.0) -
                              n_placeholders * kPlaceholderMass_kg;
  chaser = std::make_unique<btMultiBody>(n_wheels + n_joints + (slosh_on ? 2 : 0), btScalar(base_mass_kg),
                                         btVector3(btScalar(b.inertia_kgm2), btScalar(b.inertia_kgm2),
                                                   btScalar(b.inertia_kgm2)),
                                         false, false);
  // Wheels: links 0..n_wheels-1, spinning about z at the base CoM. A massless wheel gets a
  // negligible mass (Bullet needs a positive link mass); its spin inertia is what matters.
  for (int w = 0; w < n_wheels; ++w) {
    const auto& wh = desc.wheels[w];
    const double mass = wh.mass_kg > 0 ? wh.mass_kg : kPlaceholderMass_kg;
    const btScalar i_spin = btScalar(wh.spin_inertia_kgm2);
    chaser->setupRevolute(w, btScalar(mass), btVector3(i_spin / 2, i_spin / 2, i_spin), -1, btQuaternion::getIdentity(),
                          kZ, btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  }
  // Arm: each link's frame sits at its CoM with +y along the link (q = 0: along the base's +y).
  for (int j = 0; j < n_joints; ++j) {
    const auto& l = desc.arm.links[j];
    const int link = n_wheels + j;
    const int parent = j == 0 ? -1 : link - 1;
    const btVector3 pivot_from_parent_com =
        j == 0 ? btVector3(btScalar(desc.arm.mount_m[0]), btScalar(desc.arm.mount_m[1]), 0)
               : btVector3(0, btScalar(desc.arm.links[j - 1].com_to_next_m), 0);
    const btScalar inertia = btScalar(l.inertia_kgm2);
    chaser->setupRevolute(link, btScalar(l.mass_kg), btVector3(inertia, inertia, inertia), parent,
                          btQuaternion::getIdentity(), kZ, pivot_from_parent_com,
                          btVector3(0, btScalar(l.joint_to_com_m), 0), true);
  }
  // Slosh: two prismatic links at the base CoM (after the arm, so wheel and joint indices do not move):
  // a placeholder carriage along base x, then the point mass m_s along y on it. Spring and damper are
  // applied by us every step (Bullet's joint damping is not implemented).
  if (slosh_on) {
    chaser->setupPrismatic(slosh_x, btScalar(kPlaceholderMass_kg), btVector3(0, 0, 0), -1,
                           btQuaternion::getIdentity(), btVector3(1, 0, 0), btVector3(0, 0, 0),
                           btVector3(0, 0, 0), true);
    chaser->setupPrismatic(slosh_x + 1, btScalar(sl.mass_kg), btVector3(0, 0, 0), slosh_x,
                           btQuaternion::getIdentity(), btVector3(0, 1, 0), btVector3(0, 0, 0),
                           btVector3(0, 0, 0), true);
  }
  chaser->finalizeMultiDof();
  configureForSpace(*chaser);
  chaser->setBasePos(btVector3(btScalar(b.position_m[0]), btScalar(b.position_m[1]), 0));
  chaser->setWorldToBaseRot(worldToBody(b.angle_rad));
  chaser->setBaseVel(btVector3(btScalar(b.velocity_mps[0]), btScalar(b.velocity_mps[1]), 0));
  chaser->setBaseOmega(btVector3(0, 0, btScalar(b.rate_radps)));
  for (int w = 0; w < n_wheels; ++w) chaser->setJointVel(w, btScalar(desc.wheels[w].initial_rate_radps));
  for (int j = 0; j < n_joints; ++j) chaser->setJointPos(n_wheels + j, btScalar(desc.arm.initial_angles_rad[j]));
  if (slosh_on) {
    chaser->setJointPos(slosh_x, btScalar(sl.initial_displacement_m[0]));
    chaser->setJointPos(slosh_x + 1, btScalar(sl.initial_displacement_m[1]));
  }
  world->addMultiBody(chaser.get());
}

// The direct step (stepMultiBodies) equals the world's only while the world has nothing else to do for the
// multibodies (direct_step.hpp). A change to the plant that breaks one of these must step through the world instead.
void Plant::Impl::checkDirectSteppingApplies() const {
  if (!detail::directSteppingApplies(*world, {chaser.get(), target.get()}))
    throw std::logic_error("plant: the direct multibody step does not apply to this world (docs/plant.md)");
}

void Plant::Impl::buildTarget() {
  const auto& t = desc.target.body;
  const btScalar i = btScalar(t.inertia_kgm2);
  target = std::make_unique<btMultiBody>(0, btScalar(t.mass_kg), btVector3(i, i, i), false, false);
  target->finalizeMultiDof();
  configureForSpace(*target);
  target->setBasePos(btVector3(btScalar(t.position_m[0]), btScalar(t.position_m[1]), 0));
  target->setWorldToBaseRot(worldToBody(t.angle_rad));
  target->setBaseVel(btVector3(btScalar(t.velocity_mps[0]), btScalar(t.velocity_mps[1]), 0));
  target->setBaseOmega(btVector3(0, 0, btScalar(t.rate_radps)));
  world->addMultiBody(target.get());
}

}  // namespace ccsim::plant
