// The spatial plant's flexible panel: the truss built as a soft body, anchored, excited, read out.
#include "spatial_panel.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
// The deformable solver's Krylov templates trip GCC's -Wmaybe-uninitialized through btAlignedObjectArray.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include "panel_truss.hpp"
#include "undamped_spring_force.hpp"
#pragma GCC diagnostic pop

#include <cmath>
#include <stdexcept>

#include "deformable_setup.hpp"
#include "divergence.hpp"
#include "spatial_conversions.hpp"
#include "spatial_truss.hpp"

namespace ccsim::plant::detail {

namespace {

using spatial::bt;
using spatial::eig;
using spatial::v3;

// The panel frame P in B: columns x (the axis), y = z × x, z (the normal). Refused unless both have a direction and
// are normal to each other (1e-9).
Eigen::Matrix3d panelAxes(const SpatialPanelDescription& d) {
  const Eigen::Vector3d x = v3(d.axis_B), z = v3(d.normal_B);
  if (!(x.norm() > 0) || !(z.norm() > 0) || !x.allFinite() || !z.allFinite())
    throw std::invalid_argument("spatial panel: its axis and its normal need a direction");
  if (std::fabs(x.normalized().dot(z.normalized())) > 1e-9)
    throw std::invalid_argument("spatial panel: its normal must be normal to its axis");
  Eigen::Matrix3d R;
  R.col(0) = x.normalized();
  R.col(2) = z.normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

}  // namespace

struct SpatialPanel::Parts {
  SpatialPanelDescription d;
  SpatialTruss truss;
  Eigen::Matrix3d R_BP;  // the panel frame in B
  btDeformableMultiBodyDynamicsWorld* world = nullptr;
  btMultiBody* chaser = nullptr;
  std::unique_ptr<btBoxShape> base_shape;
  std::unique_ptr<btMultiBodyLinkCollider> base_collider;
  std::unique_ptr<btSoftBody> body;
  std::unique_ptr<UndampedMassSpringForce> springs;
  std::unique_ptr<btDeformableGravityForce> gravity;
};

SpatialPanel::SpatialPanel(const SpatialPanelDescription& d, btDeformableMultiBodyDynamicsWorld& world,
                           btMultiBody& chaser, const Eigen::Matrix3d& R_BC)
    : parts_(std::make_unique<Parts>()) {
  Parts& p = *parts_;
  p.d = d;
  p.world = &world;
  p.chaser = &chaser;
  p.R_BP = panelAxes(d);
  p.truss = designSpatialTruss({d.youngs_modulus_Pa, d.poisson_ratio, d.density_kgpm3, d.length_m, d.thickness_m,
                                d.height_m, d.bays, d.chord_spacing_m});
  // The base's collider carries the anchors: in the world with an empty mask, so it never makes contacts.
  p.base_shape = std::make_unique<btBoxShape>(btVector3(0.1, 0.1, 0.1));
  p.base_collider = attachBaseCollider(world, chaser, *p.base_shape);

  // The undeformed truss in W at t = 0.
  const Eigen::Matrix3d R_WC = eig(chaser.getWorldToBaseRot()).transpose();  // the base's principal frame in W
  const Eigen::Matrix3d R_WB = R_WC * R_BC.transpose();
  const Eigen::Vector3d p_B = eig(chaser.getBasePos());
  const Eigen::Matrix3d R_WP = R_WB * p.R_BP;
  const Eigen::Vector3d root_W = p_B + R_WB * v3(d.mount_B_m);
  std::vector<btVector3> x;
  std::vector<btScalar> m;
  for (std::size_t k = 0; k < p.truss.nodes_P_m.size(); ++k) {
    x.push_back(bt(root_W + R_WP * Eigen::Vector3d(p.truss.nodes_P_m[k].data())));
    m.push_back(btScalar(p.truss.masses_kg[k]));
  }
  p.body = std::make_unique<btSoftBody>(&world.getWorldInfo(), static_cast<int>(x.size()), x.data(), m.data());
  std::vector<btScalar> stiffness;
  for (const auto& member : p.truss.members) {
    p.body->appendLink(member.a, member.b);
    stiffness.push_back(btScalar(member.stiffness_Npm));
  }
  fixTrussRestState(*p.body);
  world.addSoftBody(p.body.get(), btBroadphaseProxy::DefaultFilter, 0);
  // Never asleep: a slowly swinging panel must not be frozen (set after adding, which activates it).
  p.body->setActivationState(DISABLE_DEACTIVATION);
  // The initial velocity (after adding: the world resets it): the base's rigid motion plus the excitation.
  const Eigen::Vector3d v_base = eig(chaser.getBaseVel()), w_base = eig(chaser.getBaseOmega());
  for (int k = 0; k < p.body->m_nodes.size(); ++k) {
    auto& node = p.body->m_nodes[k];
    const Eigen::Vector3d node_P(p.truss.nodes_P_m[static_cast<std::size_t>(k)].data());
    const double xi = node_P.x() / d.length_m;
    const double shape = tipLoadShape(xi);
    const Eigen::Vector3d excitation_P(0, shape * d.initial_edgewise_tip_velocity_mps - xi * d.initial_tip_twist_rate_radps * node_P.z(),
                                       shape * d.initial_tip_velocity_mps + xi * d.initial_tip_twist_rate_radps * node_P.y());
    node.m_v = bt(v_base + w_base.cross(eig(node.m_x) - p_B) + R_WP * excitation_P);
    node.m_vn = node.m_v;
  }
  // One spring force, each member with its stiffness, no damping; a zero gravity force (the implicit mode needs one).
  p.springs = std::make_unique<UndampedMassSpringForce>(std::move(stiffness));
  world.addForce(p.body.get(), p.springs.get());
  p.gravity = std::make_unique<btDeformableGravityForce>(btVector3(0, 0, 0));
  world.addForce(p.body.get(), p.gravity.get());
  for (int k = 0; k < kNodesPerStation; ++k) p.body->appendDeformableAnchor(k, p.base_collider.get());
}

SpatialPanel::~SpatialPanel() {
  Parts& p = *parts_;
  p.world->removeSoftBodyForce(p.body.get());
  p.world->removeSoftBody(p.body.get());
  p.world->removeCollisionObject(p.base_collider.get());
  if (p.chaser->getBaseCollider() == p.base_collider.get()) p.chaser->setBaseCollider(nullptr);
}

void SpatialPanel::read(SpatialPlantState& s, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_B,
                        const std::function<void(double, const Eigen::Vector3d&, const Eigen::Vector3d&)>& add_point_mass) const {
  const Parts& p = *parts_;
  const btSoftBody& body = *p.body;
  s.has_panel = true;
  s.panel_nodes_m.resize(static_cast<std::size_t>(body.m_nodes.size()));
  for (int k = 0; k < body.m_nodes.size(); ++k) {
    const auto& node = body.m_nodes[k];
    s.panel_nodes_m[static_cast<std::size_t>(k)] = {node.m_x.x(), node.m_x.y(), node.m_x.z()};
    add_point_mass(1.0 / node.m_im, eig(node.m_x), eig(node.m_v));
  }
  // The tip station's centre against where the undeformed panel's tip is now, in P; its twist from its edge nodes.
  const int tip = kNodesPerStation * p.d.bays;
  Eigen::Vector3d tip_centre = Eigen::Vector3d::Zero();
  for (int r = 0; r < kNodesPerStation; ++r) tip_centre += eig(body.m_nodes[tip + r].m_x) / kNodesPerStation;
  const Eigen::Matrix3d R_PW = (R_WB * p.R_BP).transpose();
  const Eigen::Vector3d root_W = p_B + R_WB * v3(p.d.mount_B_m);
  const Eigen::Vector3d deflection = R_PW * (tip_centre - root_W) - Eigen::Vector3d(p.d.length_m, 0, 0);
  s.panel_tip_edgewise_m = deflection.y();
  s.panel_tip_deflection_m = deflection.z();
  const Eigen::Vector3d across = R_PW * (eig(body.m_nodes[tip + kEdgePlus].m_x) - eig(body.m_nodes[tip + kEdgeMinus].m_x));
  s.panel_tip_twist_rad = std::atan2(across.z(), across.y());
  s.panel_potential_J = 0;
  for (std::size_t j = 0; j < p.truss.members.size(); ++j) {
    const auto& link = body.m_links[static_cast<int>(j)];
    const double stretch = (link.m_n[0]->m_x - link.m_n[1]->m_x).norm() - link.m_rl;
    s.panel_potential_J += 0.5 * p.truss.members[j].stiffness_Npm * stretch * stretch;
  }
}

void SpatialPanel::checkFinite(double t_s) const {
  static const char* const kAxis[] = {"x", "y", "z"};
  const btSoftBody& body = *parts_->body;
  for (int k = 0; k < body.m_nodes.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      checkBound(t_s, "panel node", k, kAxis[a], body.m_nodes[k].m_x[a], kMaxPos_m);
      checkBound(t_s, "panel node velocity", k, kAxis[a], body.m_nodes[k].m_v[a], kMaxVel_mps);
    }
}

}  // namespace ccsim::plant::detail
