// The flexible solar panel: a truss soft body anchored to the base, kept in the plane, read out.
#include "plant_impl.hpp"
#include "deformable_setup.hpp"

namespace ccsim::plant {

// The panel as a two-chord mass-spring truss in the bending plane (docs/plant.md): chords d apart with
// axial stiffness 2EI/d² (so the pair bends like EI), stiff verticals and diagonals, node masses lumped
// per bay (summing to ρLWH), root pair anchored to the base's collider.
void Plant::Impl::buildPanel() {
  const auto& pn = *desc.panel;
  const auto& b = desc.base;
  const int n = pn.bays;
  const double d_m = pn.chord_spacing_m;
  const double bay_m = pn.length_m / n;
  const double second_moment_m4 = pn.height_m * std::pow(pn.thickness_m, 3) / 12.0;
  const double k_chord_Npm = 2.0 * pn.youngs_modulus_Pa * second_moment_m4 / (d_m * d_m) / bay_m;
  const double mass_kg = pn.density_kgpm3 * pn.length_m * pn.thickness_m * pn.height_m;

  // The base's collider: the anchors follow it. It is in the world only to carry the anchors, with an
  // empty collision mask, so it never generates contacts.
  base_shape = std::make_unique<btBoxShape>(
      btVector3(btScalar(b.size_m[0] / 2), btScalar(b.size_m[1] / 2), btScalar(0.1)));
  base_collider = attachBaseCollider(*world, *chaser, *base_shape);

  // Undeformed geometry in W at t = 0.
  const double c = std::cos(b.angle_rad), s = std::sin(b.angle_rad);
  const double phi = b.angle_rad + pn.direction_rad;
  const btVector3 axis(btScalar(std::cos(phi)), btScalar(std::sin(phi)), 0);
  const btVector3 normal(-axis.y(), axis.x(), 0);
  const btVector3 base_W = chaser->getBasePos();
  const btVector3 root = base_W + btVector3(btScalar(c * pn.mount_m[0] - s * pn.mount_m[1]),
                                            btScalar(s * pn.mount_m[0] + c * pn.mount_m[1]), 0);
  std::vector<btVector3> x;
  std::vector<btScalar> m;
  for (int i = 0; i <= n; ++i) {
    // Each bay's mass split over its four nodes: interior stations get two quarters per chord.
    const double node_mass = mass_kg / (2.0 * n) * ((i == 0 || i == n) ? 0.5 : 1.0);
    for (const double side : {0.5, -0.5}) {
      x.push_back(root + btScalar(i * bay_m) * axis + btScalar(side * d_m) * normal);
      m.push_back(btScalar(node_mass));
    }
  }
  panel = std::make_unique<btSoftBody>(&deformable->getWorldInfo(), static_cast<int>(x.size()), x.data(), m.data());
  appendTrussLinks(*panel, n);
  fixTrussRestState(*panel);
  deformable->addSoftBody(panel.get(), btBroadphaseProxy::DefaultFilter, 0);
  // Never asleep: a slowly swinging panel must not be frozen (set after adding, which activates it).
  panel->setActivationState(DISABLE_DEACTIVATION);
  // Initial velocity (after adding: the world resets it): the base's rigid motion plus the excitation
  // along the static deflection shape.
  const btVector3 v_base = chaser->getBaseVel(), w_base = chaser->getBaseOmega();
  for (int k = 0; k < panel->m_nodes.size(); ++k) {
    auto& node = panel->m_nodes[k];
    const double xi = (k / 2) * bay_m / pn.length_m;
    const double shape = tipLoadShape(xi);
    node.m_v = v_base + w_base.cross(node.m_x - base_W) + btScalar(pn.initial_tip_velocity_mps * shape) * normal;
    node.m_vn = node.m_v;
  }
  // One mass-spring force: chords elastic, webs "bending" (its second stiffness); no spring damping.
  panel_springs = std::make_unique<UndampedMassSpringForce>(UndampedMassSpringForce::byBendingFlag(
      *panel, btScalar(k_chord_Npm), btScalar(kWebStiffnessFactor * k_chord_Npm)));
  deformable->addForce(panel.get(), panel_springs.get());
  panel_gravity = std::make_unique<btDeformableGravityForce>(btVector3(0, 0, 0));  // implicit mode needs one
  deformable->addForce(panel.get(), panel_gravity.get());
  useImplicitProjection(*deformable, deformable_solver);
  panel->appendDeformableAnchor(0, base_collider.get());
  panel->appendDeformableAnchor(1, base_collider.get());
}

// The truss is planar: no out-of-plane stiffness, and a chord in compression has a negative geometric stiffness
// out of plane (-C/l per segment). Round-off z (~1e-40 m) then grows exponentially (~18 /s for the stiff panel)
// until, after ~80 e-foldings, the panel buckles out of the plane and its in-plane tip drifts (docs/plant.md).
// The plant is planar, z is no degree of freedom: every node goes back onto z = 0 after each step. The in-plane
// state and momentum are untouched.
void Plant::Impl::keepPanelInPlane() {
  for (int k = 0; k < panel->m_nodes.size(); ++k) {
    auto& node = panel->m_nodes[k];
    node.m_x.setZ(0);
    node.m_q.setZ(0);
    node.m_v.setZ(0);
    node.m_vn.setZ(0);
  }
}

// Panel nodes (positions, momentum as point masses) and the tip deflection in the base frame.
void Plant::Impl::readPanel(PlantState& s, const btVector3& pb, double base_angle_rad) const {
  const auto& pn = *desc.panel;
  const int n_nodes = panel->m_nodes.size();
  s.panel_nodes_m.resize(static_cast<std::size_t>(n_nodes));
  for (int k = 0; k < n_nodes; ++k) {
    const auto& node = panel->m_nodes[k];
    s.panel_nodes_m[static_cast<std::size_t>(k)] = {node.m_x.x(), node.m_x.y()};
    addMomentum(s, 1.0 / node.m_im, 0.0, node.m_x, node.m_v, 0.0);
  }
  const double c = std::cos(base_angle_rad), sn = std::sin(base_angle_rad);
  const double root_x = pb.x() + c * pn.mount_m[0] - sn * pn.mount_m[1];
  const double root_y = pb.y() + sn * pn.mount_m[0] + c * pn.mount_m[1];
  const double phi = base_angle_rad + pn.direction_rad;
  const auto& tip_a = s.panel_nodes_m[static_cast<std::size_t>(n_nodes - 2)];
  const auto& tip_b = s.panel_nodes_m[static_cast<std::size_t>(n_nodes - 1)];
  const double tx = 0.5 * (tip_a[0] + tip_b[0]) - root_x, ty = 0.5 * (tip_a[1] + tip_b[1]) - root_y;
  s.panel_tip_deflection_m = -std::sin(phi) * tx + std::cos(phi) * ty;
}

}  // namespace ccsim::plant
