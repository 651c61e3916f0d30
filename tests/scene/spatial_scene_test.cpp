// The spatial film's scene (engine/scene/src/spatial_scene.cpp): the bodies' sizes from their mass properties, the
// bodies at the state's poses, the follow camera holding the stack.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scene/spatial_scene.hpp"

using namespace ccsim;

namespace {

scenario::Scenario load(const std::string& path, const std::vector<scenario::Override>& o = {}) {
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/" + path, o).scenario;
}

const render::SceneBody& named(const render::SceneSnapshot& s, const std::string& name) {
  for (const auto& b : s.bodies)
    if (b.name == name) return b;
  throw std::runtime_error("no body " + name);
}

}  // namespace

// SPART's inertia is its URDF's visual box's (3.1083 × 1.6308 × 1.6308 m, 1579.2 kg): the equivalent uniform box of
// the mass and the principal moments is that box (to the URDF's five digits: 1e-4 m); a wheel is the disk of its mass
// and spin inertia (0.1 kg m², 8 kg: r = 0.158 m); each link's rod radius is √(2 I_min / m) (link 2: 17 kg,
// I_min = 0.0337 kg m²: 0.063 m, the URDF's visual cylinder's).
TEST(SpatialScene, BodiesAreSizedByTheirMassProperties) {
  const auto s = load("scenarios/spatial/reach_7dof.yaml");
  const scene::SpatialGeometry g = scene::spatialGeometry(s);
  std::array<double, 3> size = g.base_size_m;
  std::sort(size.begin(), size.end());
  EXPECT_NEAR(size[0], 1.6308, 1e-4);
  EXPECT_NEAR(size[1], 1.6308, 1e-4);
  EXPECT_NEAR(size[2], 3.1083, 1e-4);
  ASSERT_EQ(g.wheels.size(), 4u);
  EXPECT_NEAR(g.wheels[0].diameter_m, 2 * std::sqrt(2 * 0.1 / 8), 1e-9);  // the URDF tensor's 12 digits
  ASSERT_EQ(g.link_radius_m.size(), 7u);
  EXPECT_NEAR(g.link_radius_m[1], 0.063, 1e-4);
}

// The scene of a bent, turned state: each link a cylinder from its joint to the next (to the EE for the last), its axis
// along that segment; the base at its CoM; the target and its fixture where the state puts them; no table; the camera
// looks at the stack's centre from a distance that holds it in the vertical field of view.
TEST(SpatialScene, LinksSpanTheirJointsAndTheCameraHoldsTheStack) {
  const auto s = load("scenarios/spatial/contact_ccc.yaml");
  plant::SpatialDescription d = plant::describeSpatial(s);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()));
  d.initial.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  const plant::SpatialPlant p(d);
  const plant::SpatialPlantState st = p.state();
  const scene::SpatialGeometry g = scene::spatialGeometry(s);
  const render::SceneSnapshot sc = scene::buildSpatialScene(s, g, st, {"caption"});
  EXPECT_FALSE(sc.table);
  for (std::size_t i = 0; i < st.link.size(); ++i) {
    const Eigen::Vector3d a(st.link[i].position_m.data());
    const Eigen::Vector3d b(i + 1 < st.link.size() ? st.link[i + 1].position_m.data() : st.ee.position_m.data());
    const render::SceneBody& l = named(sc, "link" + std::to_string(i + 1));
    EXPECT_LT((Eigen::Vector3d(l.position_m.data()) - 0.5 * (a + b)).norm(), 1e-12) << i;
    EXPECT_NEAR(l.size_m[2], (b - a).norm(), 1e-12) << i;
    const Eigen::Quaterniond ql(l.quaternion_wxyz[0], l.quaternion_wxyz[1], l.quaternion_wxyz[2], l.quaternion_wxyz[3]);
    EXPECT_LT((ql * Eigen::Vector3d::UnitZ() - (b - a).normalized()).norm(), 1e-12) << i;
  }
  EXPECT_EQ(named(sc, "base").position_m, st.base.position_m);
  EXPECT_EQ(named(sc, "target").position_m, st.target.position_m);
  // The camera: every body's centre inside the vertical field of view's cone.
  const Eigen::Vector3d eye(sc.camera.eye_m.data()), look(sc.camera.target_m.data());
  const Eigen::Vector3d axis = (look - eye).normalized();
  const double half_fov = 0.5 * sc.camera.fov_y_deg * M_PI / 180;
  for (const auto& b : sc.bodies) {
    const Eigen::Vector3d to = Eigen::Vector3d(b.position_m.data()) - eye;
    EXPECT_LT(std::acos(to.normalized().dot(axis)), half_fov) << b.name;
  }
}

// A chaser read from a URDF is drawn with the URDF's visuals (scenarios/spatial/spart_7dof.urdf: the base's box, one
// cylinder a link, the EE body's sphere merged into link 7): the base's box at the base's pose in the URDF's size, and
// link 2's boom cylinder at link 2's frame composed with the visual's origin (0, −0.887, 0.084), turned 90° about x.
TEST(SpatialScene, AUrdfChaserIsDrawnWithItsVisuals) {
  const auto s = load("scenarios/spatial/reach_7dof.yaml");
  const plant::SpatialPlant p(plant::describeSpatial(s));
  const plant::SpatialPlantState st = p.state();
  const render::SceneSnapshot sc = scene::buildSpatialScene(s, scene::spatialGeometry(s), st, {});
  const render::SceneBody& base = named(sc, "base_visual");
  EXPECT_EQ(base.shape, render::Shape::Box);
  EXPECT_NEAR(base.size_m[0], 3.1083, 1e-12);
  EXPECT_LT((Eigen::Vector3d(base.position_m.data()) - Eigen::Vector3d(st.base.position_m.data())).norm(), 1e-12);
  std::size_t boom_count = 0;
  for (const auto& b : sc.bodies) boom_count += b.name == "link2_visual";
  ASSERT_EQ(boom_count, 1u);
  const render::SceneBody& boom = named(sc, "link2_visual");
  EXPECT_NEAR(boom.size_m[2], 1.774, 1e-12);
  const Eigen::Quaterniond q_L(st.link[1].orientation[0], st.link[1].orientation[1], st.link[1].orientation[2],
                               st.link[1].orientation[3]);
  const Eigen::Vector3d expected = Eigen::Vector3d(st.link[1].position_m.data()) + q_L * Eigen::Vector3d(0, -0.887, 0.084);
  EXPECT_LT((Eigen::Vector3d(boom.position_m.data()) - expected).norm(), 1e-9);
  // The boom's axis (the cylinder's z, turned 90° about the link's x) is the link's −y, along the boom.
  const Eigen::Quaterniond q_b(boom.quaternion_wxyz[0], boom.quaternion_wxyz[1], boom.quaternion_wxyz[2],
                               boom.quaternion_wxyz[3]);
  EXPECT_LT(((q_b * Eigen::Vector3d::UnitZ()).cross(q_L * Eigen::Vector3d::UnitY())).norm(), 1e-5);
  EXPECT_THROW(named(sc, "base"), std::runtime_error);  // not the mass-property box as well
}
