// The plant (docs/plant.md): the worlds and bodies built, the public calls.
#include "plant_impl.hpp"

namespace ccsim::plant {

Plant::Impl::Impl(const Description& d, const PlantOptions& options) : desc(d) {
  // Bullet's built-in profiler (BT_PROFILE zones in every step) records into a global tree nobody reads
  // here: about 2.5 % of a step, measured. Process-wide; ccsim never reads Bullet's profile.
  btSetCustomEnterProfileZoneFunc([](const char*) {});
  btSetCustomLeaveProfileZoneFunc([] {});
  if (desc.panel) {
    deformable_constraint_solver.setDeformableSolver(&deformable_solver);
    auto w = std::make_unique<btDeformableMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &deformable_constraint_solver,
                                                                 &collision_config, &deformable_solver);
    deformable = w.get();
    deformable->getWorldInfo().m_gravity.setValue(0, 0, 0);
    world = std::move(w);
  } else {
    world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &rigid_solver, &collision_config);
  }
  world->setGravity(btVector3(0, 0, 0));
  slosh_on = desc.slosh.has_value();
  step_directly = !desc.panel && !options.step_through_world;
  buildChaser();
  if (desc.panel) buildPanel();
  buildTarget();
  if (step_directly) checkDirectSteppingApplies();
  if (desc.gripper)
    gripper = std::make_unique<Gripper>(
        *desc.gripper,
        btVector3(btScalar(desc.target.fixture_point_m[0]), btScalar(desc.target.fixture_point_m[1]), 0),
        btVector3(btScalar(desc.target.fixture_normal[0]), btScalar(desc.target.fixture_normal[1]), 0), desc.step_s,
        *world, *chaser, n_wheels + n_joints - 1, *target);
  if (desc.brakes)
    brakes = std::make_unique<JointBrakes>(*desc.brakes, desc.step_s, *world, *chaser, n_wheels, n_joints);
  tip_object.setCollisionShape(&tip_shape);
  const auto& ts = desc.target.body.size_m;
  target_shape = std::make_unique<btBoxShape>(btVector3(btScalar(ts[0] / 2), btScalar(ts[1] / 2), btScalar(0.1)));
  target_object.setCollisionShape(target_shape.get());
  target_half_extents_m = target_shape->getHalfExtentsWithMargin();
  command.wheel_torque_Nm.assign(n_wheels, 0.0);
  command.joint_torque_Nm.assign(n_joints, 0.0);
}

Plant::Impl::~Impl() {
  if (panel) {
    deformable->removeSoftBodyForce(panel.get());
    deformable->removeSoftBody(panel.get());
  }
  if (base_collider) world->removeCollisionObject(base_collider.get());
  if (target) world->removeMultiBody(target.get());
  if (chaser) world->removeMultiBody(chaser.get());
}


Plant::Plant(const Description& description, const PlantOptions& options)
    : impl_(std::make_unique<Impl>(description, options)) {
  impl_->kinematicsAndContact();
}

const PlantState& Plant::state() const {
  if (state_steps_ != impl_->steps) {
    impl_->readState(state_);
    state_steps_ = impl_->steps;
  }
  return state_;
}

double Plant::time_s() const { return static_cast<double>(impl_->steps) * impl_->desc.step_s; }

double Plant::contactForce_N() const { return impl_->contact_force_N; }

bool Plant::gripperHolding() const { return impl_->gripper && impl_->gripper->holding(); }

Plant::~Plant() = default;

std::vector<double> Plant::massMatrix() const { return impl_->massMatrix(); }

void Plant::setCommand(const ports::ActuatorCommand& command) {
  if (command.wheel_torque_Nm.size() != static_cast<std::size_t>(impl_->n_wheels) ||
      command.joint_torque_Nm.size() != static_cast<std::size_t>(impl_->n_joints))
    throw std::invalid_argument("plant: actuator command has the wrong number of wheel or joint torques");
  for (std::size_t i = 0; i < command.wheel_torque_Nm.size(); ++i)
    if (!std::isfinite(command.wheel_torque_Nm[i]))
      throw DivergenceError("controller output is not finite at t = " + std::to_string(time_s()) +
                            " s: wheel " + std::to_string(i) + " torque");
  for (std::size_t i = 0; i < command.joint_torque_Nm.size(); ++i)
    if (!std::isfinite(command.joint_torque_Nm[i]))
      throw DivergenceError("controller output is not finite at t = " + std::to_string(time_s()) +
                            " s: joint " + std::to_string(i + 1) + " torque");
  impl_->command = command;
  if (impl_->gripper && impl_->gripper->command(command.gripper_close, impl_->steps)) state_steps_ = -1;
  if (impl_->brakes && impl_->brakes->command(command.brake_joints, impl_->steps)) state_steps_ = -1;
}

void Plant::step() {
  impl_->applyCommand();
  if (impl_->gripper) impl_->gripper->beforeStep();
  const btScalar dt = btScalar(impl_->desc.step_s);
  if (impl_->step_directly)
    impl_->stepMultiBodies(dt);
  else
    impl_->world->stepSimulation(dt, 0, dt);  // maxSubSteps = 0: exactly one step of dt
  if (impl_->panel) impl_->keepPanelInPlane();
  ++impl_->steps;
  impl_->checkFinite();  // first: a non-finite state must not reach the contact query
  impl_->kinematicsAndContact();
  if (impl_->gripper) impl_->updateGripper();
  if (impl_->brakes && impl_->brakes->afterStep(impl_->steps)) impl_->step_directly = false;  // motors need the solver
}

}  // namespace ccsim::plant
