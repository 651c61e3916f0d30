#pragma once
// The panel truss's spring force: Bullet's btDeformableMassSpringForce with less work (see below) and a stiffness of
// its own for every link (the spatial panel's truss, spatial_truss.hpp; the planar truss's two, link by link).
// Internal to the plant; tests/plant/spring_force_test.cpp checks it against Bullet's own, bit for bit.
#include <stdexcept>
#include <utility>
#include <vector>

#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btSoftBody.h>

namespace ccsim::plant {

// Bullet's mass-spring force, for the panel's undamped truss, doing the same arithmetic with less work:
// - its damping terms add exact zeros when the damping is zero (the truss's damping is not modelled:
//   docs/plant.md), yet run over every link: the damping force once a step and its differential in every
//   conjugate-gradient iteration of the implicit solve. They are skipped.
// - the elastic force differential (the CG's matrix-vector product) recomputes each link's direction and
//   stretch ratio from the nodes' predicted positions m_q in every iteration, although m_q stays put during a
//   step's solve (Bullet 3.24, implicit, no line search: one Newton iteration, so one linear solve a step, after
//   m_q is set). They are computed at the first product after reinitialize(), which the deformable solver calls
//   at the start of every step, and reused; the products are formed in Bullet's order from the same values, so
//   the results are the same bits (tests/plant/spring_force_test.cpp; fig5b's telemetry is byte-identical).
// - each link pulls with its own k; Bullet's force has two (its elastic and its "bending" stiffness, chosen by the
//   link's bending flag). The elastic force is Bullet's arithmetic with the link's k, so with the two stiffnesses
//   given link by link (byBendingFlag) it is Bullet's force bit for bit.
static_assert(BT_BULLET_VERSION == 324, "UndampedMassSpringForce relies on Bullet 3.24's one linear solve a step");

class UndampedMassSpringForce final : public btDeformableMassSpringForce {
 public:
  // One stiffness a link, in the order of the (one) soft body's m_links.
  explicit UndampedMassSpringForce(std::vector<btScalar> link_stiffness)
      : btDeformableMassSpringForce(btScalar(0), btScalar(0), true, btScalar(0)),
        link_k_(std::move(link_stiffness)) {}
  // Bullet's two stiffnesses as one a link: bending_k for a link with its bending flag set, k for the others.
  static std::vector<btScalar> byBendingFlag(const btSoftBody& body, btScalar k, btScalar bending_k) {
    std::vector<btScalar> out;
    for (int j = 0; j < body.m_links.size(); ++j) out.push_back(body.m_links[j].m_bbending ? bending_k : k);
    return out;
  }
  void addScaledDampingForce(btScalar, TVStack&) override {}
  void addScaledDampingForceDifferential(btScalar, const TVStack&, TVStack&) override {}
  void buildDampingForceDifferentialDiagonal(btScalar, TVStack&) override {}

  // Bullet's elastic force, k (|q2 − q1| − r) along the link, with each link's stiffness.
  void addScaledElasticForce(btScalar scale, TVStack& force) override {
    for (int i = 0; i < m_softBodies.size(); ++i) {
      const btSoftBody* psb = m_softBodies[i];
      if (!psb->isActive()) continue;
      checkLinkCount(*psb);
      for (int j = 0; j < psb->m_links.size(); ++j) {
        const btSoftBody::Link& link = psb->m_links[j];
        const btScalar r = link.m_rl;
        const int id1 = link.m_n[0]->index, id2 = link.m_n[1]->index;
        const btVector3 dir = (link.m_n[1]->m_q - link.m_n[0]->m_q);
        const btVector3 dir_normalized = (dir.norm() > SIMD_EPSILON) ? dir.normalized() : btVector3(0, 0, 0);
        const btScalar scaled_stiffness = scale * link_k_[static_cast<std::size_t>(j)];
        const btVector3 scaled_force = scaled_stiffness * (dir - dir_normalized * r);
        force[id1] += scaled_force;
        force[id2] -= scaled_force;
      }
    }
  }

  void reinitialize(bool node_updated) override {
    btDeformableMassSpringForce::reinitialize(node_updated);
    stale_ = true;
  }

  void addScaledElasticForceDifferential(btScalar scale, const TVStack& dx, TVStack& df) override {
    if (stale_) refresh();
    for (const LinkGeometry& g : links_) {
      const btVector3 dx_diff = dx[g.id1] - dx[g.id2];
      btVector3 scaled_df = btVector3(0, 0, 0);
      const btScalar scaled_k = scale * g.k;
      if (g.stretched) {
        scaled_df -= scaled_k * g.n.dot(dx_diff) * g.n;
        scaled_df += scaled_k * g.n.dot(dx_diff) * g.ratio * g.n;
        scaled_df -= scaled_k * g.ratio * dx_diff;
      }
      df[g.id1] += scaled_df;
      df[g.id2] -= scaled_df;
    }
  }

 private:
  struct LinkGeometry {
    int id1 = 0, id2 = 0;
    btScalar k = 0;
    bool stretched = false;  // |q1 - q2| > SIMD_EPSILON
    btVector3 n;            // (q1 - q2) normalised
    btScalar ratio = 0;     // (|q1 - q2| - rest) / |q1 - q2|
  };

  void refresh() {
    std::size_t count = 0;
    for (int i = 0; i < m_softBodies.size(); ++i)
      if (m_softBodies[i]->isActive()) count += static_cast<std::size_t>(m_softBodies[i]->m_links.size());
    if (links_.size() != count) links_.assign(count, LinkGeometry{});
    std::size_t at = 0;
    for (int i = 0; i < m_softBodies.size(); ++i) {
      const btSoftBody* psb = m_softBodies[i];
      if (!psb->isActive()) continue;
      checkLinkCount(*psb);
      for (int j = 0; j < psb->m_links.size(); ++j, ++at) {
        const btSoftBody::Link& link = psb->m_links[j];
        LinkGeometry& g = links_[at];
        g.id1 = link.m_n[0]->index;
        g.id2 = link.m_n[1]->index;
        g.k = link_k_[static_cast<std::size_t>(j)];
        const btVector3 dir = link.m_n[0]->m_q - link.m_n[1]->m_q;
        const btScalar dir_norm = dir.norm();
        g.stretched = dir_norm > SIMD_EPSILON;
        g.n = g.stretched ? dir.normalized() : btVector3(0, 0, 0);
        g.ratio = g.stretched ? (dir_norm - link.m_rl) / dir_norm : btScalar(0);
      }
    }
    stale_ = false;
  }

  // A stiffness a link is for one soft body of exactly that many links.
  void checkLinkCount(const btSoftBody& body) const {
    if (m_softBodies.size() != 1 || static_cast<std::size_t>(body.m_links.size()) != link_k_.size())
      throw std::logic_error("UndampedMassSpringForce: one stiffness a link of its one soft body");
  }

  std::vector<btScalar> link_k_;
  std::vector<LinkGeometry> links_;
  bool stale_ = true;
};

}  // namespace ccsim::plant
