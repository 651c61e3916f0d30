#include "ccsim/scene/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ccsim/scene/camera.hpp"
#include "panel_strip.hpp"

namespace ccsim::scene {
namespace {

std::array<double, 4> quatZ(double angle_rad) {
  return {std::cos(angle_rad / 2), 0.0, 0.0, std::sin(angle_rad / 2)};
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }

render::SceneBody box(std::string name, const plant::Pose2& p, double sx, double sy, double sz, double z,
                      std::array<float, 4> color) {
  render::SceneBody b;
  b.name = std::move(name);
  b.shape = render::Shape::Box;
  b.position_m = {p.position_m[0], p.position_m[1], z};
  b.quaternion_wxyz = quatZ(p.angle_rad);
  b.size_m = {sx, sy, sz};
  b.color_rgba = color;
  return b;
}

render::SceneBody cylinder(std::string name, const std::array<double, 2>& xy, double angle, double diameter,
                           double height, double z, std::array<float, 4> color) {
  render::SceneBody b;
  b.name = std::move(name);
  b.shape = render::Shape::Cylinder;
  b.position_m = {xy[0], xy[1], z};
  b.quaternion_wxyz = quatZ(angle);
  b.size_m = {diameter, diameter, height};
  b.color_rgba = color;
  return b;
}

// The plant's EE tip sphere (plant.cpp, kTipRadius_m): the realistic look draws the EE as it.
constexpr double kTipRadius_m = 0.01;

// The uniform scale a generated mesh gets in a body of footprint `size_m` (the renderer's Shape::Mesh rule).
double fitScale(const GeneratedMesh& m, const std::array<double, 2>& size_m) {
  return std::min(size_m[0] / (m.hi_m[0] - m.lo_m[0]), size_m[1] / (m.hi_m[1] - m.lo_m[1]));
}

// A generated mesh scaled by `k` with its own origin at (pose, z_m): the renderer centres a mesh's bounds on the
// body's position, so the position is the origin plus the rotated, scaled centre of the bounds.
render::SceneBody generatedBody(std::string name, const GeneratedMesh& m, const plant::Pose2& pose, double z_m, double k) {
  render::SceneBody b;
  b.name = std::move(name);
  b.shape = render::Shape::Mesh;
  b.mesh = m.file;
  const double cx = k * (m.lo_m[0] + m.hi_m[0]) / 2, cy = k * (m.lo_m[1] + m.hi_m[1]) / 2,
               cz = k * (m.lo_m[2] + m.hi_m[2]) / 2;
  const double c = std::cos(pose.angle_rad), s = std::sin(pose.angle_rad);
  b.position_m = {pose.position_m[0] + c * cx - s * cy, pose.position_m[1] + s * cx + c * cy, z_m + cz};
  b.quaternion_wxyz = quatZ(pose.angle_rad);
  b.size_m = {k * (m.hi_m[0] - m.lo_m[0]), k * (m.hi_m[1] - m.lo_m[1]), k * (m.hi_m[2] - m.lo_m[2])};
  b.color_rgba = {1, 1, 1, 1};
  return b;
}

}  // namespace

render::Camera cameraFor(const scenario::Scenario& s) {
  render::Camera cam;
  cam.fov_y_deg = s.render.camera.fov_y_deg;
  if (s.render.camera.preset == "custom") {
    cam.eye_m = s.render.camera.eye_m;
    cam.target_m = s.render.camera.target_m;
    return cam;
  }
  // Frame the base and the target with a margin.
  const auto& b = s.system.base.position_m;
  const auto& t = s.system.target.position_m;
  const double cx = (b[0] + t[0]) / 2, cy = (b[1] + t[1]) / 2;
  const double aspect = static_cast<double>(s.render.width) / s.render.height;
  const double half_h = 0.5 * std::max(std::fabs(t[1] - b[1]), std::fabs(t[0] - b[0]) / aspect) + 0.9;
  const double dist = half_h / std::tan(cam.fov_y_deg * M_PI / 360.0);
  cam.target_m = {cx, cy, 0};
  if (s.render.camera.preset == "oblique") {
    cam.eye_m = {cx + 0.35 * dist, cy - 0.75 * dist, 0.75 * dist};
    cam.up = {0, 0, 1};
  } else {
    cam.eye_m = {cx, cy, dist};
    cam.up = {0, 1, 0};
  }
  return cam;
}

namespace {

constexpr std::array<float, 4> kBase{0.78f, 0.80f, 0.84f, 1}, kLink{0.93f, 0.55f, 0.16f, 1},
    kJoint{0.25f, 0.27f, 0.30f, 1}, kTarget{0.30f, 0.55f, 0.85f, 1}, kWheel{0.15f, 0.75f, 0.55f, 1},
    kEe{0.90f, 0.20f, 0.20f, 1};
// The realistic look: meshes in their materials' colours (white multiplies nothing), light steel booms on dark
// joints (they read on the grey and on the light table), the wheel dark inside the bus's adapter ring.
constexpr std::array<float, 4> kWhite{1, 1, 1, 1}, kBoom{0.70f, 0.72f, 0.76f, 1}, kJointDark{0.22f, 0.23f, 0.25f, 1},
    kWheelDark{0.13f, 0.14f, 0.16f, 1}, kTip{0.80f, 0.24f, 0.16f, 1};
// A body for the base or the target: the scenario's mesh (fitted into the box's extents), else in the realistic look
// the generated one, else the box.
render::SceneBody hull(bool realistic, std::string name, const plant::Pose2& pose, const std::array<double, 2>& size_m,
                       const GeneratedMesh& generated, const std::string& user_mesh, std::array<float, 4> rgba) {
  if (!realistic || !user_mesh.empty()) {
    render::SceneBody b = box(std::move(name), pose, size_m[0], size_m[1], kBodyHeight_m, kBodyHeight_m / 2, rgba);
    if (!user_mesh.empty()) {
      b.shape = render::Shape::Mesh;
      b.mesh = user_mesh;
      if (realistic) b.color_rgba = {1, 1, 1, 1};  // its own materials' colours
    }
    return b;
  }
  return generatedBody(std::move(name), generated, pose, 0.0, fitScale(generated, size_m));
}

// The wheels (the realistic look sinks them into the adapter ring, below its rim, as the ring's dark centre) and
// each link as a box between its two joints, with its joint.
void addWheelsAndArm(render::SceneSnapshot& scene, const scenario::System& sys, const plant::PlantState& st,
                     bool realistic) {
  for (std::size_t w = 0; w < sys.wheels.size(); ++w)
    scene.bodies.push_back(realistic ? cylinder("wheel", st.base.position_m, st.base.angle_rad + st.wheel_angle_rad[w],
                                                0.18, 0.012, kBodyHeight_m + 0.005, kWheelDark)
                                     : cylinder("wheel", st.base.position_m, st.base.angle_rad + st.wheel_angle_rad[w],
                                                0.18, 0.03, kBodyHeight_m + 0.015, kWheel));
  const std::array<float, 4> link_rgba = realistic ? kBoom : kLink, joint_rgba = realistic ? kJointDark : kJoint;
  double joint_angle = st.base.angle_rad;
  for (std::size_t j = 0; j < sys.arm.links.size(); ++j) {
    const auto& l = sys.arm.links[j];
    const plant::Pose2& com = st.link_com[j];
    joint_angle = com.angle_rad;
    // The link frame sits at its CoM with +y along the link; draw the box between its two joints. The realistic
    // look ends the last link where the tip sphere begins.
    const double tip_m = realistic && j + 1 == sys.arm.links.size() ? 2 * kTipRadius_m : 0.0;
    const double len = l.joint_to_com_m + l.com_to_next_m - tip_m;
    const double mid = (l.com_to_next_m - tip_m - l.joint_to_com_m) / 2;
    const double ax = -std::sin(joint_angle), ay = std::cos(joint_angle);
    plant::Pose2 centre{{com.position_m[0] + mid * ax, com.position_m[1] + mid * ay}, joint_angle};
    scene.bodies.push_back(box("link", centre, l.width_m, len, 0.05, kBodyHeight_m + 0.045, link_rgba));
    const std::array<double, 2> joint{com.position_m[0] - l.joint_to_com_m * ax,
                                      com.position_m[1] - l.joint_to_com_m * ay};
    scene.bodies.push_back(cylinder("joint", joint, joint_angle, l.width_m * 1.6, 0.07, kBodyHeight_m + 0.045, joint_rgba));
  }
}

// The EE; in the realistic look the plant's tip sphere, its radius short of the EE point along the EE axis, so it
// touches the fixture's tip.
render::SceneBody eeBody(const plant::PlantState& st, bool realistic) {
  const double c = std::cos(st.ee.angle_rad), sn = std::sin(st.ee.angle_rad);
  render::SceneBody ee;
  ee.name = "ee";
  ee.shape = render::Shape::Sphere;
  if (realistic) {
    ee.position_m = {st.ee.position_m[0] - kTipRadius_m * c, st.ee.position_m[1] - kTipRadius_m * sn, kArmHeight_m};
    ee.size_m = {2 * kTipRadius_m, 2 * kTipRadius_m, 2 * kTipRadius_m};
    ee.color_rgba = kTip;
  } else {
    ee.position_m = {st.ee.position_m[0], st.ee.position_m[1], kBodyHeight_m + 0.045};
    ee.size_m = {0.05, 0.05, 0.05};
    ee.color_rgba = kEe;
  }
  return ee;
}

// The gripper's two jaws astride the EE axis, from open (8 cm apart) to closed (on a 2.8 cm handle) with its
// closure, reaching 6 cm past the tip; green once they hold the target. In the realistic look their inner faces
// close on the grapple post's surface (1.4 cm radius) at the post's height.
void addGripper(render::SceneSnapshot& scene, const plant::PlantState& st, bool realistic) {
  const double c = std::cos(st.ee.angle_rad), sn = std::sin(st.ee.angle_rad);
  const double closure = std::clamp(st.gripper_closure, 0.0, 1.0);
  const double half_gap = realistic ? lerp(0.045, 0.014 + 0.006, closure) : lerp(0.04, 0.014, closure);
  const std::array<float, 4> color = st.gripper_state == 2 ? std::array<float, 4>{0.20f, 0.70f, 0.35f, 1}
                                                           : std::array<float, 4>{0.35f, 0.37f, 0.40f, 1};
  for (const double side : {-1.0, 1.0}) {
    const double along = 0.02, across = side * half_gap;  // jaw centre: 2 cm past the tip, beside the axis
    const plant::Pose2 finger{{st.ee.position_m[0] + along * c - across * sn, st.ee.position_m[1] + along * sn + across * c},
                              st.ee.angle_rad};
    scene.bodies.push_back(box("finger", finger, 0.08, 0.012, 0.03, realistic ? kArmHeight_m : kBodyHeight_m + 0.06, color));
  }
}

// The flexible panel, from its truss nodes every frame: a strip along the station midpoints. The realistic look
// draws it as a solar array lying in the plane, its height_m across (physically that side is out of the plane: the
// 2 mm thickness bends in the plane), so that the top-down views see its cells.
render::SceneStrip panelStrip(const plant::PlantState& st, const scenario::Panel& panel, bool realistic) {
  render::SceneStrip strip;
  double width = 0;
  for (std::size_t i = 0; i + 1 < st.panel_nodes_m.size(); i += 2) {
    const auto& p = st.panel_nodes_m[i];
    const auto& q = st.panel_nodes_m[i + 1];
    strip.nodes_m.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, kBodyHeight_m / 2});
    width = std::max(width, std::hypot(p[0] - q[0], p[1] - q[1]));
  }
  detail::stylePanelStrip(strip, panel.height_m, width, realistic);
  return strip;
}

// The grapple fixture: its tip on the target's contact point (target frame, system.target.contact_point_m) at the
// EE's height, its post along the contact normal into the target.
render::SceneBody grappleFixture(const plant::PlantState& st, const scenario::Target& tg) {
  const double ct = std::cos(st.target.angle_rad), stt = std::sin(st.target.angle_rad);
  const plant::Pose2 tip{{st.target.position_m[0] + ct * tg.contact_point_m[0] - stt * tg.contact_point_m[1],
                          st.target.position_m[1] + stt * tg.contact_point_m[0] + ct * tg.contact_point_m[1]},
                         st.target.angle_rad + std::atan2(tg.contact_normal[1], tg.contact_normal[0]) - std::numbers::pi / 2};
  return generatedBody("grapple_fixture", kGrappleFixtureMesh, tip, kArmHeight_m, 1.0);
}

}  // namespace

render::SceneSnapshot buildScene(const scenario::Scenario& s, const plant::PlantState& st,
                                 std::vector<std::string> caption) {
  render::SceneSnapshot scene;
  scene.t_s = st.t_s;
  scene.camera = cameraAt(s, st);
  scene.caption_lines = std::move(caption);
  const auto& sys = s.system;
  const bool realistic = s.render.look == "realistic";
  if (realistic) scene.lighting = render::Lighting::Studio;
  scene.bodies.push_back(hull(realistic, "base", st.base, sys.base.size_m, kChaserBusMesh, s.render.base_mesh.path, kBase));
  addWheelsAndArm(scene, sys, st, realistic);
  scene.bodies.push_back(eeBody(st, realistic));
  if (sys.gripper.enabled) addGripper(scene, st, realistic);
  if (st.panel_nodes_m.size() >= 4) scene.strips.push_back(panelStrip(st, sys.panel, realistic));
  scene.bodies.push_back(
      hull(realistic, "target", st.target, sys.target.size_m, kTargetBusMesh, s.render.target_mesh.path, kTarget));
  if (realistic) scene.bodies.push_back(grappleFixture(st, sys.target));
  return scene;
}

}  // namespace ccsim::scene
