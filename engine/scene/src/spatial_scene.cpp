#include "ccsim/scene/spatial_scene.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ccsim/model/arrays.hpp"
#include "ccsim/model/model.hpp"
#include "ccsim/scene/camera.hpp"
#include "panel_strip.hpp"

namespace ccsim::scene {
namespace {

std::array<double, 3> arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
std::array<double, 4> arr(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }


render::SceneBody body(std::string name, render::Shape shape, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                       const std::array<double, 3>& size, std::array<float, 4> rgba) {
  render::SceneBody b;
  b.name = std::move(name);
  b.shape = shape;
  b.position_m = arr(p);
  b.quaternion_wxyz = arr(q.normalized());
  b.size_m = size;
  b.color_rgba = rgba;
  return b;
}

// The colours: the plain look's (one per kind), or the realistic look's gold bus, dark target and light arm.
struct Palette {
  std::array<float, 4> base, wheel, link, ee, target, fixture;
};
Palette palette(const scenario::Scenario& s) {
  if (s.render.look == "plain")
    return {{0.55f, 0.62f, 0.75f, 1}, {0.30f, 0.30f, 0.32f, 1}, {0.80f, 0.80f, 0.82f, 1}, {0.90f, 0.35f, 0.25f, 1},
            {0.75f, 0.55f, 0.30f, 1}, {0.95f, 0.85f, 0.25f, 1}};
  return {{0.83f, 0.66f, 0.30f, 1}, {0.25f, 0.25f, 0.28f, 1}, {0.88f, 0.89f, 0.91f, 1}, {0.80f, 0.30f, 0.22f, 1},
          {0.16f, 0.16f, 0.18f, 1}, {0.85f, 0.85f, 0.88f, 1}};
}

Eigen::Quaterniond fromRpy(const std::array<double, 3>& rpy) {
  return Eigen::Quaterniond(model::rotationZyx(model::toVector(rpy)));
}

// The URDF's visuals of body `index` (−1 the base) at the body's pose (p, q); false when it has none.
bool addVisuals(const scenario::Scenario& s, int index, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                std::array<float, 4> fallback, std::vector<render::SceneBody>& out) {
  bool any = false;
  for (const auto& v : s.system.spatial.visuals) {
    if (v.body != index) continue;
    any = true;
    const render::Shape shape = v.shape == "box"        ? render::Shape::Box
                                : v.shape == "cylinder" ? render::Shape::Cylinder
                                : v.shape == "mesh"     ? render::Shape::Mesh
                                                        : render::Shape::Sphere;
    std::array<float, 4> rgba = fallback;
    if (s.render.look == "realistic" && v.rgba[3] > 0)
      rgba = {static_cast<float>(v.rgba[0]), static_cast<float>(v.rgba[1]), static_cast<float>(v.rgba[2]),
              static_cast<float>(v.rgba[3])};
    out.push_back(body((index < 0 ? std::string("base") : "link" + std::to_string(index + 1)) + "_visual", shape,
                       p + q * model::toVector(v.position_m), q * fromRpy(v.rpy_rad), v.size_m, rgba));
    if (shape == render::Shape::Mesh) {  // in its own frame, at the URDF's scale
      out.back().mesh = v.mesh_file;
      out.back().mesh_own_frame = true;
    }
  }
  return any;
}

}  // namespace

SpatialGeometry spatialGeometry(const scenario::Scenario& s) {
  const auto& sp = s.system.spatial;
  SpatialGeometry g;
  // The base: the uniform box of its mass and principal moments.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(model::toTensor(sp.base_inertia_kgm2));
  const Eigen::Vector3d I = es.eigenvalues();
  Eigen::Matrix3d Q = es.eigenvectors();
  if (Q.determinant() < 0) Q.col(2) = -Q.col(2);
  const double m = s.system.base.mass_kg;
  for (int a = 0; a < 3; ++a) {
    const double sq = 6 * (I((a + 1) % 3) + I((a + 2) % 3) - I(a)) / m;
    g.base_size_m[static_cast<std::size_t>(a)] = std::sqrt(std::max(sq, 1e-4));
  }
  g.base_principal_wxyz = arr(Eigen::Quaterniond(Q));
  for (const auto& w : sp.wheels) {
    SpatialGeometry::Wheel gw;
    gw.position_B_m = w.position_m;
    gw.axis_B = arr(model::toVector(w.axis).normalized());
    const double mass = w.mass_kg > 0 ? w.mass_kg : 1.0;  // a massless wheel: the disk of a 1 kg rotor
    const double r = std::sqrt(2 * w.spin_inertia_kgm2 / mass);
    gw.diameter_m = 2 * r;
    const double h2 = 12 * (w.transverse_inertia_kgm2 - mass * r * r / 4) / mass;
    gw.thickness_m = h2 > 0 ? std::min(std::sqrt(h2), 2 * r) : 0.2 * r;
    g.wheels.push_back(gw);
  }
  // Links: a rod of the link's smallest principal moment, at most a quarter of its length (the next joint's distance).
  for (std::size_t i = 0; i < sp.links.size(); ++i) {
    const auto& l = sp.links[i];
    const Eigen::Vector3d next = i + 1 < sp.links.size() ? model::toVector(sp.links[i + 1].joint_position_m) : model::toVector(sp.ee_position_m);
    const double length = std::max(next.norm(), 1e-3);
    const double I_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(model::toTensor(l.inertia_kgm2)).eigenvalues()(0);
    g.link_radius_m.push_back(std::clamp(std::sqrt(2 * I_min / l.mass_kg), 0.005, 0.25 * length));
  }
  const double r_last = g.link_radius_m.empty() ? 0.02 : g.link_radius_m.back();
  g.ee_radius_m = std::max(plant::kSpatialTipRadius_m, 1.2 * r_last);
  g.has_target = sp.target.enabled;
  g.target_size_m = sp.target.size_m;
  g.fixture_point_m = sp.target.fixture_point_m;
  return g;
}

namespace {

// oblique's and top_down's camera on `states`: it looks at their centre (the mean of every state's base, EE and
// target) from a fixed direction, at the distance that holds, in the vertical field of view, the sphere around the
// centre that holds every base (its box's half diagonal), EE and target (its box's).
render::Camera framing(const scenario::Scenario& s, const SpatialGeometry& g,
                       const std::vector<const plant::SpatialPlantState*>& states) {
  const auto& spec = s.render.camera;
  render::Camera cam;
  cam.fov_y_deg = spec.fov_y_deg;
  const double base_half = 0.5 * model::toVector(g.base_size_m).norm(), ee_margin = 4 * g.ee_radius_m;
  const double target_half = 0.5 * model::toVector(g.target_size_m).norm();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double n = 0;
  for (const auto* st : states) {
    c += model::toVector(st->base.position_m) + model::toVector(st->ee.position_m);
    n += 2;
    if (st->has_target) {
      c += model::toVector(st->target.position_m);
      n += 1;
    }
  }
  c /= n;
  double radius = 0;
  for (const auto* st : states) {
    radius = std::max(radius, (model::toVector(st->base.position_m) - c).norm() + base_half);
    radius = std::max(radius, (model::toVector(st->ee.position_m) - c).norm() + ee_margin);
    if (st->has_target) radius = std::max(radius, (model::toVector(st->target.position_m) - c).norm() + target_half);
  }
  const double half_fov = 0.5 * cam.fov_y_deg * M_PI / 180;
  const double distance = 1.05 * radius / std::sin(half_fov);
  const Eigen::Vector3d dir = spec.preset == "top_down" ? Eigen::Vector3d(0, 0, 1)
                                                        : Eigen::Vector3d(0.7, 1.6, 1.0).normalized();
  cam.eye_m = arr(Eigen::Vector3d(c + distance * dir));
  cam.target_m = arr(c);
  cam.up = spec.preset == "top_down" ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{0, 0, 1};
  return cam;
}

}  // namespace

render::Camera spatialCamera(const scenario::Scenario& s, const SpatialGeometry& g, const plant::SpatialPlantState& st) {
  const auto& spec = s.render.camera;
  if (!spec.keyframes.empty()) return cameraFromKeyframes(spec.keyframes, st.t_s);
  render::Camera cam;
  cam.fov_y_deg = spec.fov_y_deg;
  if (spec.preset == "custom") {
    cam.eye_m = spec.eye_m;
    cam.target_m = spec.target_m;
    cam.up = {0, 0, 1};
    return cam;
  }
  if (spec.preset == "follow_ee") {
    const Eigen::Vector3d p_e = model::toVector(st.ee.position_m);
    cam.eye_m = arr(Eigen::Vector3d(p_e + Eigen::Vector3d(0, 0, spec.follow_height_m)));
    cam.target_m = arr(p_e);
    cam.up = {0, 1, 0};
    return cam;
  }
  return framing(s, g, {&st});
}

render::Camera spatialOverviewCamera(const scenario::Scenario& s, const SpatialGeometry& g,
                                     const std::vector<const plant::SpatialPlantState*>& states) {
  const auto& spec = s.render.camera;
  if (!spec.keyframes.empty() || spec.preset == "custom" || spec.preset == "follow_ee" || states.empty())
    return spatialCamera(s, g, states.empty() ? plant::SpatialPlantState{} : *states.front());
  return framing(s, g, states);
}

render::SceneSnapshot buildSpatialScene(const scenario::Scenario& s, const SpatialGeometry& g,
                                        const plant::SpatialPlantState& st, std::vector<std::string> caption) {
  render::SceneSnapshot scene;
  scene.t_s = st.t_s;
  scene.table = false;
  scene.lighting = s.render.look == "realistic" ? render::Lighting::Studio : render::Lighting::Key;
  scene.caption_lines = std::move(caption);
  scene.camera = spatialCamera(s, g, st);
  const Palette c = palette(s);
  const Eigen::Quaterniond q_B = model::toQuaternion(st.base.orientation);
  const Eigen::Vector3d p_B = model::toVector(st.base.position_m);
  if (!addVisuals(s, -1, p_B, q_B, c.base, scene.bodies))
    scene.bodies.push_back(body("base", render::Shape::Box, p_B, q_B * model::toQuaternion(g.base_principal_wxyz), g.base_size_m, c.base));
  for (std::size_t k = 0; k < g.wheels.size(); ++k) {
    const auto& w = g.wheels[k];
    // A cylinder's local z along the spin axis, turned by the wheel's angle (its spokes would show it: none yet).
    const Eigen::Quaterniond q_axis = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), model::toVector(w.axis_B));
    scene.bodies.push_back(body("wheel" + std::to_string(k + 1), render::Shape::Cylinder, p_B + q_B * model::toVector(w.position_B_m),
                                q_B * q_axis, {w.diameter_m, w.diameter_m, w.thickness_m}, c.wheel));
  }
  for (std::size_t i = 0; i < st.link.size(); ++i) {
    const Eigen::Vector3d a = model::toVector(st.link[i].position_m);
    if (addVisuals(s, static_cast<int>(i), a, model::toQuaternion(st.link[i].orientation), c.link, scene.bodies)) continue;
    const Eigen::Vector3d b = i + 1 < st.link.size() ? model::toVector(st.link[i + 1].position_m) : model::toVector(st.ee.position_m);
    const double length = (b - a).norm(), r = g.link_radius_m[i];
    if (length > 1e-6) {
      const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a) / length);
      scene.bodies.push_back(body("link" + std::to_string(i + 1), render::Shape::Cylinder, 0.5 * (a + b), q,
                                  {2 * r, 2 * r, length}, c.link));
    }
    // The joint: a short, slightly wider drum on its axis would need the axis; a sphere marks it.
    scene.bodies.push_back(body("joint" + std::to_string(i + 1), render::Shape::Sphere, a, model::toQuaternion(st.link[i].orientation),
                                {2.4 * r, 2.4 * r, 2.4 * r}, c.link));
  }
  scene.bodies.push_back(body("ee", render::Shape::Sphere, model::toVector(st.ee.position_m), model::toQuaternion(st.ee.orientation),
                              {2 * g.ee_radius_m, 2 * g.ee_radius_m, 2 * g.ee_radius_m}, c.ee));
  constexpr std::size_t kStation = plant::kPanelNodesPerStation;
  if (st.has_panel && st.panel_nodes_m.size() >= 2 * kStation && st.panel_nodes_m.size() % kStation == 0) {
    // The panel through its stations' centres (the mean of each rhombus), its width along each station's edge nodes
    // (E+ − E−: the twist shows), the plain look's band its height across too.
    render::SceneStrip strip;
    for (std::size_t i = 0; i < st.panel_nodes_m.size(); i += kStation) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (std::size_t r = 0; r < kStation; ++r) centre += model::toVector(st.panel_nodes_m[i + r]) / kStation;
      strip.nodes_m.push_back(arr(centre));
      strip.across.push_back(arr(Eigen::Vector3d(model::toVector(st.panel_nodes_m[i + plant::kPanelEdgePlus]) -
                                                 model::toVector(st.panel_nodes_m[i + plant::kPanelEdgeMinus]))));
    }
    detail::stylePanelStrip(strip, s.system.panel.height_m, s.system.panel.height_m, s.render.look == "realistic");
    scene.strips.push_back(std::move(strip));
  }
  if (st.has_target) {
    const Eigen::Quaterniond q_T = model::toQuaternion(st.target.orientation);
    const Eigen::Vector3d p_T = model::toVector(st.target.position_m);
    scene.bodies.push_back(body("target", render::Shape::Box, p_T, q_T, g.target_size_m, c.target));
    const double marker = 0.12 * *std::min_element(g.target_size_m.begin(), g.target_size_m.end());
    scene.bodies.push_back(body("fixture", render::Shape::Sphere, p_T + q_T * model::toVector(g.fixture_point_m), q_T,
                                {marker, marker, marker}, c.fixture));
  }
  return scene;
}

}  // namespace ccsim::scene
