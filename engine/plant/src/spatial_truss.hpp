#pragma once
// The spatial panel's truss (docs/plant.md, "The panel in 3-D"): where its nodes are, what they weigh and how stiff
// each member is, derived from the plate's E, ν, ρ, L, W, H so that the truss bends flatwise and edgewise and twists as
// the plate does. Pure arithmetic, no Bullet: the spatial plant builds its soft body from it, and the tests check it
// statically (tests/plant/spatial_truss_test.cpp) and dynamically (tests/plant/spatial_panel_test.cpp).
//
// The cross-section is a rhombus of four nodes per station: E± on the plate's mid-plane at its edges (y = ±H/2, z = 0)
// and C± on its centre line, d apart through the thickness (y = 0, z = ±d/2). Each pair lies on the other bending's
// neutral plane, so the E chords carry the edgewise bending alone and the C chords the flatwise bending alone: a box
// of four corner chords cannot give both (its edgewise stiffness would be (d/W)² too small against its flatwise).
#include <array>
#include <vector>

#include "ccsim/plant/spatial.hpp"

namespace ccsim::plant::detail {

struct SpatialTrussParameters {
  double youngs_modulus_Pa = 0, poisson_ratio = 0, density_kgpm3 = 0;
  double length_m = 0, thickness_m = 0, height_m = 0;  // L (root to tip), W (flatwise bending), H (width)
  int bays = 1;
  double chord_spacing_m = 0;                           // d: the C nodes' spacing through the thickness
};

// Node roles within a station: node 4 i + role is station i's (i = 0 … bays, station 0 at the root), as the state
// carries them (ccsim/plant/spatial.hpp).
inline constexpr int kEdgePlus = kPanelEdgePlus, kEdgeMinus = kPanelEdgeMinus, kCentrePlus = kPanelCentrePlus,
                     kCentreMinus = kPanelCentreMinus, kNodesPerStation = kPanelNodesPerStation;

struct TrussMember {
  int a = 0, b = 0;
  double stiffness_Npm = 0;
};

// Everything in the panel frame P: x along the axis from the root's midpoint, y across the width, z the flatwise
// bending normal (the thickness direction).
struct SpatialTruss {
  std::vector<std::array<double, 3>> nodes_P_m;
  std::vector<double> masses_kg;
  std::vector<TrussMember> members;
  // The plate's section properties the truss reproduces, and the members' stiffnesses that do it.
  double flatwise_EI_Nm2 = 0, edgewise_EI_Nm2 = 0, torsion_GJ_Nm2 = 0, shear_GA_N = 0;  // shear: κ G W H
  double centre_chord_EA_N = 0, edge_chord_EA_N = 0;
  double face_diagonal_Npm = 0, edge_diagonal_Npm = 0, centre_diagonal_Npm = 0, web_Npm = 0;  // web: the stations'
};

// Throws std::invalid_argument for parameters no truss can be built from (named; the scenario refuses them first,
// ccsim/scenario/panel_truss_limits.hpp).
SpatialTruss designSpatialTruss(const SpatialTrussParameters& p);


}  // namespace ccsim::plant::detail
