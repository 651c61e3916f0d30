#pragma once
// Bullet's multibody defaults that break a free-floating system, for both plants (planar and spatial). Internal to
// engine/plant.
#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace ccsim::plant::detail {

// Bullet's defaults that break a space simulation (shared/bullet-facts.md, docs/plant.md): linear and angular damping
// (0.04), clamped coordinate velocities (100 rad/s: a wheel above ~955 rpm would be clipped), sleeping; the gyroscopic
// term on.
inline void configureForSpace(btMultiBody& mb) {
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(btScalar(1e6));
  mb.setCanSleep(false);
  mb.setHasSelfCollision(false);
  mb.setUseGyroTerm(true);
}

}  // namespace ccsim::plant::detail
