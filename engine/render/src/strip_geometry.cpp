// A strip's geometry: its segments as bodies (boxes), or the solar array's ribbon mesh.
#include "renderer_impl.hpp"

namespace ccsim::render {

// A strip's segments as boxes: local +y along the segment, x across (width), z up (thickness).
void renderer_detail::stripToBoxes(const SceneStrip& strip, std::vector<SceneBody>& out) {
  for (std::size_t i = 1; i < strip.nodes_m.size(); ++i) {
    const Vec3 a = strip.nodes_m[i - 1], b = strip.nodes_m[i];
    const Vec3 d = detail::sub(b, a);
    const double len = detail::norm(d);
    if (!(len > 1e-9) || !std::isfinite(len)) continue;
    const Vec3 u = detail::scale(d, 1.0 / len);
    // Rotation taking +y onto u: axis y x u, angle acos(y . u).
    const Vec3 axis{u[2], 0.0, -u[0]};
    const double s_len = detail::norm(axis);
    const double angle = std::atan2(s_len, u[1]);
    std::array<double, 4> q{1, 0, 0, 0};
    if (s_len > 1e-12) {
      const double h = std::sin(angle / 2) / s_len;
      q = {std::cos(angle / 2), axis[0] * h, axis[1] * h, axis[2] * h};
    } else if (u[1] < 0) {
      q = {0, 0, 0, 1};  // half turn about z
    }
    if (strip.across.size() == strip.nodes_m.size()) {  // the width along the nodes' own directions
      const Vec3 x = detail::normalized(detail::cross(u, detail::cross(detail::add(strip.across[i - 1], strip.across[i]), u)));
      if (detail::norm(x) > 0.5) q = detail::quaternionFromAxes(x, u, detail::cross(x, u));
    }
    SceneBody body;
    body.name = strip.name;
    body.shape = Shape::Box;
    body.position_m = detail::scale(detail::add(a, b), 0.5);
    body.quaternion_wxyz = q;
    body.size_m = {strip.width_m, len + strip.width_m, strip.thickness_m};  // overlap: no gaps at bends
    body.color_rgba = strip.color_rgba;
    out.push_back(body);
  }
}

// A SolarArray strip as one ribbon through its nodes: at each node a cross-section `width_m` across (horizontal,
// square to the mean direction of the neighbouring segments) and `thickness_m` high, so bends are smooth and the
// ends lie exactly at the first and last node. The top face carries the solar-cell pattern with its coordinates
// (u from the first node along the centreline, v across from it, metres); edges silver, the back grey. Returns
// the ribbon's length; no geometry for fewer than two distinct nodes.
double renderer_detail::stripToRibbon(const SceneStrip& strip, std::vector<detail::MeshVertex>& vertices, std::vector<GLuint>& indices) {
  vertices.clear();
  indices.clear();
  std::vector<Vec3> nodes, given_across;
  const bool has_across = strip.across.size() == strip.nodes_m.size();
  for (std::size_t k = 0; k < strip.nodes_m.size(); ++k) {
    const auto& p = strip.nodes_m[k];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (nodes.empty() || detail::norm(detail::sub(p, nodes.back())) > 1e-9) {
      nodes.push_back(p);
      if (has_across) given_across.push_back(strip.across[k]);
    }
  }
  if (nodes.size() < 2) return 0.0;
  const std::size_t n = nodes.size();
  std::vector<Vec3> tangent(n), across(n), up(n);
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = detail::sub(nodes[std::min(i + 1, n - 1)], nodes[i == 0 ? 0 : i - 1]);
    tangent[i] = detail::scale(d, 1.0 / detail::norm(d));
    // Across: the node's own direction made square to the tangent, or horizontal and square to it (z x t); for a
    // vertical tangent, world x.
    Vec3 a{-tangent[i][1], tangent[i][0], 0.0};
    if (has_across) a = detail::sub(given_across[i], detail::scale(tangent[i], detail::dot(given_across[i], tangent[i])));
    const double a_len = detail::norm(a);
    a = a_len > 1e-9 ? detail::scale(a, 1.0 / a_len) : Vec3{1, 0, 0};
    across[i] = a;
    up[i] = {tangent[i][1] * a[2] - tangent[i][2] * a[1], tangent[i][2] * a[0] - tangent[i][0] * a[2],
             tangent[i][0] * a[1] - tangent[i][1] * a[0]};  // t x a: +z for a strip in the plane
    if (i > 0) u[i] = u[i - 1] + detail::norm(detail::sub(nodes[i], nodes[i - 1]));
  }
  const double half_w = 0.5 * strip.width_m, half_t = 0.5 * strip.thickness_m;
  const auto f3 = [](const Vec3& v) {
    return std::array<float, 3>{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  };
  const auto corner = [&](std::size_t i, double side, double height) {
    return detail::add(nodes[i], detail::add(detail::scale(across[i], side * half_w), detail::scale(up[i], height * half_t)));
  };
  const std::array<float, 4> edge_rgba{0.72f, 0.73f, 0.76f, 1.0f}, back_rgba{0.52f, 0.53f, 0.56f, 1.0f};
  const std::array<float, 4> edge_spec{0.60f, 0.60f, 0.62f, 40.0f}, back_spec{0.15f, 0.15f, 0.15f, 12.0f};
  // A quad a-b-c-d, wound counter-clockwise seen along `outward`.
  const auto quad = [&](const std::array<Vec3, 4>& p, const std::array<Vec3, 4>& normals, const Vec3& outward,
                        const std::array<float, 4>& rgba, const std::array<float, 4>& spec,
                        const std::array<std::array<float, 2>, 4>& uv, float pattern) {
    const auto base = static_cast<GLuint>(vertices.size());
    for (std::size_t k = 0; k < 4; ++k) {
      detail::MeshVertex v{f3(p[k]), f3(normals[k])};
      v.color = rgba;
      v.specular = spec;
      v.pattern = {uv[k][0], uv[k][1], pattern};
      vertices.push_back(v);
    }
    const Vec3 e1 = detail::sub(p[1], p[0]), e2 = detail::sub(p[2], p[0]);
    const Vec3 c{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const bool ccw = c[0] * outward[0] + c[1] * outward[1] + c[2] * outward[2] >= 0;
    if (ccw) indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else indices.insert(indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  };
  const auto neg = [](const Vec3& v) { return Vec3{-v[0], -v[1], -v[2]}; };
  const float solar = static_cast<float>(detail::SurfacePattern::SolarCells);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t j = i + 1;
    const auto ui = static_cast<float>(u[i]), uj = static_cast<float>(u[j]);
    const auto hw = static_cast<float>(half_w);
    const Vec3 mid_up = detail::add(up[i], up[j]), mid_across = detail::add(across[i], across[j]);
    quad({corner(i, -1, 1), corner(i, 1, 1), corner(j, 1, 1), corner(j, -1, 1)}, {up[i], up[i], up[j], up[j]}, mid_up,
         {1, 1, 1, 1}, edge_spec, {{{ui, -hw}, {ui, hw}, {uj, hw}, {uj, -hw}}}, solar);
    quad({corner(i, -1, -1), corner(i, 1, -1), corner(j, 1, -1), corner(j, -1, -1)},
         {neg(up[i]), neg(up[i]), neg(up[j]), neg(up[j])}, neg(mid_up), back_rgba, back_spec, {}, 0.0f);
    quad({corner(i, 1, -1), corner(i, 1, 1), corner(j, 1, 1), corner(j, 1, -1)}, {across[i], across[i], across[j], across[j]},
         mid_across, edge_rgba, edge_spec, {}, 0.0f);
    quad({corner(i, -1, -1), corner(i, -1, 1), corner(j, -1, 1), corner(j, -1, -1)},
         {neg(across[i]), neg(across[i]), neg(across[j]), neg(across[j])}, neg(mid_across), edge_rgba, edge_spec, {},
         0.0f);
  }
  for (const std::size_t i : {std::size_t{0}, n - 1}) {
    const Vec3 out = i == 0 ? neg(tangent[0]) : tangent[n - 1];
    quad({corner(i, -1, -1), corner(i, 1, -1), corner(i, 1, 1), corner(i, -1, 1)}, {out, out, out, out}, out, edge_rgba,
         edge_spec, {}, 0.0f);
  }
  return u[n - 1];
}

}  // namespace ccsim::render
