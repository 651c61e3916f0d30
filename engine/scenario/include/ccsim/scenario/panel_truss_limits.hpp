#pragma once
// What the spatial panel's truss (docs/plant.md, "The panel in 3-D") needs of its plate: the scenario checks it when it
// is read, and the plant's truss (engine/plant/src/spatial_truss.cpp) is derived with the same torsion constant and
// shear coefficient. Closed forms from the truss's members (the derivation is in docs/plant.md).
#include <algorithm>
#include <cmath>

namespace ccsim::scenario {

// St Venant's torsion constant of a thin rectangle H × W (W ≤ H), Roark's K = a b³ (16/3 − 3.36 (b/a)(1 − b⁴/(12 a⁴)))
// for sides 2a × 2b: H W³/3 (1 − 0.63 (W/H)(1 − (W/H)⁴/12)).
inline double plateTorsionConstant_m4(double height_m, double thickness_m) {
  const double r = thickness_m / height_m;
  return height_m * std::pow(thickness_m, 3) / 3.0 * (1.0 - 0.63 * r * (1.0 - std::pow(r, 4) / 12.0));
}

// Timoshenko's shear coefficient of a rectangular section.
inline constexpr double kRectangleShearCoefficient = 5.0 / 6.0;

// The truss's face diagonals, which give it its twist, also bend it: by G J l² / H² flatwise and G J l² / d² edgewise
// (l the bay's length). The longest bay that leaves the chords a share of each bending: l² < min(EI_f H², EI_e d²) / GJ.
inline double longestSpatialTrussBay_m(double youngs_modulus_Pa, double poisson_ratio, double thickness_m,
                                       double height_m, double chord_spacing_m) {
  const double E = youngs_modulus_Pa, W = thickness_m, H = height_m, d = chord_spacing_m;
  const double gj = E / (2.0 * (1.0 + poisson_ratio)) * plateTorsionConstant_m4(H, W);
  const double flatwise = E * H * W * W * W / 12.0 * H * H, edgewise = E * W * H * H * H / 12.0 * d * d;
  return std::sqrt(std::min(flatwise, edgewise) / gj);
}

// They shear it too, across the width by 4 G J / d² (per unit length, whatever the bay): the chord spacing must leave
// the edge plane's diagonals a share of the plate's shear κ G W H, d² > 4 J / (κ W H) (d above about 1.26 W).
inline double smallestSpatialTrussSpacing_m(double thickness_m, double height_m) {
  return std::sqrt(4.0 * plateTorsionConstant_m4(height_m, thickness_m) /
                   (kRectangleShearCoefficient * thickness_m * height_m));
}

}  // namespace ccsim::scenario
