#include "bullet_mass_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace ccsim::plant::detail {

std::vector<double> bulletMassMatrix(btMultiBody& mb) {
  const int n = 6 + mb.getNumDofs();
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, scratch_r, scratch_v, scratch_m, false, false, false);
  // Augmented [M⁻¹ | I]; the right half becomes M.
  std::vector<double> a(static_cast<std::size_t>(n * 2 * n), 0.0);
  auto at = [&](int r, int col) -> double& { return a[static_cast<std::size_t>(r * 2 * n + col)]; };
  std::vector<btScalar> force(static_cast<std::size_t>(n)), response(static_cast<std::size_t>(n));
  for (int col = 0; col < n; ++col) {
    std::fill(force.begin(), force.end(), btScalar(0));
    force[static_cast<std::size_t>(col)] = 1;
    mb.calcAccelerationDeltasMultiDof(force.data(), response.data(), scratch_r, scratch_v);
    for (int r = 0; r < n; ++r) at(r, col) = response[static_cast<std::size_t>(r)];
    at(col, n + col) = 1;
  }
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (std::fabs(at(r, col)) > std::fabs(at(pivot, col))) pivot = r;
    for (int k = 0; k < 2 * n; ++k) std::swap(at(col, k), at(pivot, k));
    const double inv = 1.0 / at(col, col);
    for (int k = 0; k < 2 * n; ++k) at(col, k) *= inv;
    for (int r = 0; r < n; ++r) {
      if (r == col || at(r, col) == 0) continue;
      const double f = at(r, col);
      for (int k = 0; k < 2 * n; ++k) at(r, k) -= f * at(col, k);
    }
  }
  std::vector<double> m(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col) m[static_cast<std::size_t>(r * n + col)] = at(r, n + col);
  return m;
}

std::vector<double> reorder(const std::vector<double>& m, int n, const std::vector<int>& index) {
  const auto k = static_cast<int>(index.size());
  std::vector<double> out(static_cast<std::size_t>(k * k));
  for (int r = 0; r < k; ++r)
    for (int col = 0; col < k; ++col)
      out[static_cast<std::size_t>(r * k + col)] =
          m[static_cast<std::size_t>(index[static_cast<std::size_t>(r)] * n + index[static_cast<std::size_t>(col)])];
  return out;
}

}  // namespace ccsim::plant::detail
