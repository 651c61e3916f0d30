// The spatial panel's truss, derived member by member (docs/plant.md, "The panel in 3-D", has the derivation).
#include "spatial_truss.hpp"

#include "ccsim/scenario/panel_truss_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ccsim::plant::detail {

namespace {

// Every station's six members (the rhombus's diagonals and sides) are this much stiffer than the stiffest member of a
// bay, so that the section keeps its shape: the static tip deflections and twist are then the plate's to 1.5e-5
// (tests/plant/spatial_truss_test.cpp); 100 times gives 1.5e-6 for a step 20 % dearer (more conjugate-gradient
// iterations in the implicit solve, docs/benchmarks.md).
constexpr double kWebFactor = 10;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("spatial panel: " + what);
}

}  // namespace

SpatialTruss designSpatialTruss(const SpatialTrussParameters& p) {
  require(p.youngs_modulus_Pa > 0 && p.density_kgpm3 > 0, "E and rho must be > 0");
  require(p.poisson_ratio >= 0 && p.poisson_ratio < 0.5, "the Poisson ratio must be in [0, 0.5)");
  require(p.length_m > 0 && p.thickness_m > 0 && p.height_m > 0, "L, W and H must be > 0");
  require(p.thickness_m <= p.height_m, "the thickness W must not exceed the height H (a plate bending across W)");
  require(p.bays >= 1, "at least one bay");
  require(p.chord_spacing_m > 0 && p.chord_spacing_m < p.height_m / 2,
          "the chord spacing d must be > 0 and below H / 2 (the rhombus's centre nodes inside its width)");
  const int n = p.bays;
  const double l = p.length_m / n, H = p.height_m, W = p.thickness_m, d = p.chord_spacing_m;
  const double G = p.youngs_modulus_Pa / (2.0 * (1.0 + p.poisson_ratio));

  SpatialTruss t;
  t.flatwise_EI_Nm2 = p.youngs_modulus_Pa * H * W * W * W / 12.0;
  t.edgewise_EI_Nm2 = p.youngs_modulus_Pa * W * H * H * H / 12.0;
  t.torsion_GJ_Nm2 = G * scenario::plateTorsionConstant_m4(H, W);
  // Torsion: only the face diagonals (E to C between neighbouring stations, two crossed in each of the four faces)
  // resist a twist; each stretches by (H d / 4) φ' l / L_f, so eight a bay store ½ GJ φ'² l with
  // GJ = k_f H² d² l / (2 L_f²).
  const double face_sq = l * l + H * H / 4 + d * d / 4;  // L_f²
  t.face_diagonal_Npm = 2.0 * t.torsion_GJ_Nm2 * face_sq / (H * H * d * d * l);
  // Bending: a face diagonal joins a node on the neutral plane to one c/2 off it (c = d flatwise, H edgewise) and
  // stretches by (c/2) l (κ l / 2) / L_f, so the eight of a bay add k_f c² l³ / (2 L_f²) to the bending stiffness.
  // The chords take the rest: a pair c apart of axial stiffness EA each bends with EA c² / 2.
  const double flat_by_faces = t.face_diagonal_Npm * d * d * l * l * l / (2.0 * face_sq);
  const double edge_by_faces = t.face_diagonal_Npm * H * H * l * l * l / (2.0 * face_sq);
  require(flat_by_faces < t.flatwise_EI_Nm2 && edge_by_faces < t.edgewise_EI_Nm2,
          "too few bays: the torsion diagonals alone would bend the panel more stiffly than the plate (" +
              std::to_string(n) + " bays)");
  t.centre_chord_EA_N = 2.0 * (t.flatwise_EI_Nm2 - flat_by_faces) / (d * d);
  t.edge_chord_EA_N = 2.0 * (t.edgewise_EI_Nm2 - edge_by_faces) / (H * H);
  const double k_centre = t.centre_chord_EA_N / l, k_edge = t.edge_chord_EA_N / l;
  // Shear: the crossed diagonals of the edge plane (across H) and of the centre plane (across d) carry the plate's
  // shear force, κ G W H with Timoshenko's κ = 5/6 for a rectangle: a shear v between neighbouring stations stretches
  // a diagonal spanning c across by v c / L_c, so a pair gives 2 k c² / L_c² per bay; the face diagonals add
  // 8 k_f (c/2)² / L_f² (the twist's members resist the shear too).
  t.shear_GA_N = scenario::kRectangleShearCoefficient * G * W * H;
  auto shearDiagonal = [&](double c) {
    const double diagonal_sq = l * l + c * c;
    const double by_faces = 8.0 * t.face_diagonal_Npm * (c / 2) * (c / 2) / face_sq;
    require(by_faces < t.shear_GA_N / l, "the chord spacing d is too small for the thickness W: the torsion diagonals "
                                         "alone would be stiffer in shear than the plate (d > ~1.26 W)");
    return (t.shear_GA_N / l - by_faces) * diagonal_sq / (2.0 * c * c);
  };
  t.edge_diagonal_Npm = shearDiagonal(H);
  t.centre_diagonal_Npm = shearDiagonal(d);
  t.web_Npm = kWebFactor * std::max({k_centre, k_edge, t.face_diagonal_Npm, t.edge_diagonal_Npm, t.centre_diagonal_Npm});

  // Nodes and masses: each station carries ρ W H l (half at the ends), shared so that the section's moment of inertia
  // about the axis is the plate's, m (H² + W²) / 12: 2 m_E (H/2)² + 2 m_C (d/2)² with 2 m_E + 2 m_C = m.
  const double edge_share = ((H * H + W * W) / 3.0 - d * d) / (H * H - d * d);  // 2 m_E / m
  const double bay_mass_kg = p.density_kgpm3 * W * H * l;
  for (int i = 0; i <= n; ++i) {
    const double x = i * l;
    const double m = bay_mass_kg * ((i == 0 || i == n) ? 0.5 : 1.0);
    t.nodes_P_m.push_back({x, H / 2, 0});
    t.nodes_P_m.push_back({x, -H / 2, 0});
    t.nodes_P_m.push_back({x, 0, d / 2});
    t.nodes_P_m.push_back({x, 0, -d / 2});
    t.masses_kg.insert(t.masses_kg.end(), {m * edge_share / 2, m * edge_share / 2, m * (1 - edge_share) / 2,
                                           m * (1 - edge_share) / 2});
  }
  auto node = [](int station, int role) { return kNodesPerStation * station + role; };
  auto add = [&](int a, int b, double k) { t.members.push_back({a, b, k}); };
  for (int i = 0; i < n; ++i) {
    for (const int r : {kEdgePlus, kEdgeMinus}) add(node(i, r), node(i + 1, r), k_edge);
    for (const int r : {kCentrePlus, kCentreMinus}) add(node(i, r), node(i + 1, r), k_centre);
    add(node(i, kEdgePlus), node(i + 1, kEdgeMinus), t.edge_diagonal_Npm);  // the edge plane's crossed diagonals
    add(node(i, kEdgeMinus), node(i + 1, kEdgePlus), t.edge_diagonal_Npm);
    add(node(i, kCentrePlus), node(i + 1, kCentreMinus), t.centre_diagonal_Npm);  // the centre plane's
    add(node(i, kCentreMinus), node(i + 1, kCentrePlus), t.centre_diagonal_Npm);
    for (const int e : {kEdgePlus, kEdgeMinus})  // the four faces' crossed diagonals
      for (const int c : {kCentrePlus, kCentreMinus}) {
        add(node(i, e), node(i + 1, c), t.face_diagonal_Npm);
        add(node(i, c), node(i + 1, e), t.face_diagonal_Npm);
      }
  }
  for (int i = 0; i <= n; ++i) {  // each station's rhombus: its two diagonals and four sides, keeping its shape
    add(node(i, kEdgePlus), node(i, kEdgeMinus), t.web_Npm);
    add(node(i, kCentrePlus), node(i, kCentreMinus), t.web_Npm);
    for (const int e : {kEdgePlus, kEdgeMinus})
      for (const int c : {kCentrePlus, kCentreMinus}) add(node(i, e), node(i, c), t.web_Npm);
  }
  return t;
}

}  // namespace ccsim::plant::detail
