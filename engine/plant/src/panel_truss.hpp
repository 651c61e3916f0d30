#pragma once
// The panel's two-chord truss: its links and the soft-body settings the plant gives it (docs/plant.md). Internal to
// the plant; tests/plant/spring_force_test.cpp builds its truss with the same calls, so it is the plant's truss.
#include <BulletSoftBody/btSoftBody.h>

namespace ccsim::plant {

// Nodes 2i and 2i + 1 are station i's pair (i = 0 … bays), one on each chord. Per bay: both chords, then both
// diagonals (the bay is symmetric in ±deflection); then every station's vertical. Chords are plain links; diagonals
// and verticals are "bending" links (m_bbending set), which the mass-spring force gives its second stiffness.
inline void appendTrussLinks(btSoftBody& body, int bays) {
  auto link = [&](int a, int b, bool web) {
    body.appendLink(a, b);
    body.m_links[body.m_links.size() - 1].m_bbending = web ? -1 : 0;  // 1-bit signed: -1 is "set"
  };
  for (int i = 0; i < bays; ++i) {
    link(2 * i, 2 * i + 2, false);
    link(2 * i + 1, 2 * i + 3, false);
    link(2 * i, 2 * i + 3, true);
    link(2 * i + 1, 2 * i + 2, true);
  }
  for (int i = 0; i <= bays; ++i) link(2 * i, 2 * i + 1, true);
}

// Rest lengths from the undeformed geometry now, not at the first step (a facts-file pitfall), and none of the
// soft body's collisions, pressure or drag.
inline void fixTrussRestState(btSoftBody& body) {
  body.updateConstants();
  body.m_bUpdateRtCst = false;
  body.m_cfg.collisions = 0;
  body.m_cfg.kDP = 0;
  body.m_cfg.drag = 0;
}

}  // namespace ccsim::plant
