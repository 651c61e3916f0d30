// The realistic look (render.look): the generated spacecraft meshes are closed, face outwards and have the bounds
// the scene builder places them by; the files are what scripts/gen_meshes.py writes; the grapple fixture's tip lies
// on the target's contact point at the EE's height; the paper's cases keep the plain look. GL-free: the meshes are
// read as OBJ text here, so this checks the files themselves, not what the renderer made of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scene/scene_builder.hpp"
#include "test_support.hpp"

namespace ccsim::sim {
using scene::GeneratedMesh;
using scene::buildScene;
using scene::kArmHeight_m;
using scene::kBodyHeight_m;
using scene::kChaserBusMesh;
using scene::kGrappleFixtureMesh;
using scene::kTargetBusMesh;
namespace {

namespace fs = std::filesystem;
using V3 = std::array<double, 3>;

const fs::path kMeshDir = fs::path(CCSIM_SOURCE_DIR) / "assets" / "meshes";

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// An OBJ as the generator writes it: `o` parts, `usemtl`, `v`, `vn`, triangles `f v//vn`.
struct Obj {
  struct Corner {
    int v, n;
  };
  struct Tri {
    std::array<Corner, 3> c;
    int part;
    std::string material;
  };
  std::vector<V3> v, vn;
  std::vector<Tri> tris;
  std::vector<std::string> parts;
  std::string mtllib;
};

Obj readObj(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  Obj obj;
  std::string line, material;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v" || tag == "vn") {
      V3 p{};
      ls >> p[0] >> p[1] >> p[2];
      (tag == "v" ? obj.v : obj.vn).push_back(p);
    } else if (tag == "o") {
      std::string name;
      ls >> name;
      obj.parts.push_back(name);
    } else if (tag == "usemtl") {
      ls >> material;
    } else if (tag == "mtllib") {
      ls >> obj.mtllib;
    } else if (tag == "f") {
      Obj::Tri t{};
      std::string ref;
      int k = 0;
      while (ls >> ref) {
        EXPECT_LT(k, 3) << "not a triangle: " << line;
        if (k >= 3) break;
        const auto slash = ref.find("//");
        t.c[static_cast<std::size_t>(k++)] = {std::stoi(ref.substr(0, slash)) - 1, std::stoi(ref.substr(slash + 2)) - 1};
      }
      EXPECT_EQ(k, 3) << line;
      t.part = static_cast<int>(obj.parts.size()) - 1;
      t.material = material;
      obj.tris.push_back(t);
    }
  }
  return obj;
}

struct Bounds {
  V3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
};
Bounds bounds(const Obj& obj) {
  Bounds b;
  for (const auto& p : obj.v)
    for (std::size_t i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], p[i]);
      b.hi[i] = std::max(b.hi[i], p[i]);
    }
  return b;
}

const std::array<GeneratedMesh, 3> kMeshes{kChaserBusMesh, kTargetBusMesh, kGrappleFixtureMesh};

TEST(SpacecraftMeshes, EveryPartIsClosedOrientedAndEnclosesPositiveVolume) {
  for (const auto& m : kMeshes) {
    SCOPED_TRACE(m.file);
    const Obj obj = readObj(kMeshDir / m.file);
    ASSERT_FALSE(obj.tris.empty());
    EXPECT_EQ(obj.mtllib, "spacecraft.mtl");
    // Closed and consistently wound: every directed edge once, and its reverse once, within each part.
    std::map<std::array<int, 3>, int> edges;  // (part, from, to)
    std::vector<double> volume(obj.parts.size(), 0.0);
    for (const auto& t : obj.tris) {
      for (std::size_t k = 0; k < 3; ++k) ++edges[{t.part, t.c[k].v, t.c[(k + 1) % 3].v}];
      const V3 &a = obj.v[static_cast<std::size_t>(t.c[0].v)], &b = obj.v[static_cast<std::size_t>(t.c[1].v)],
               &c = obj.v[static_cast<std::size_t>(t.c[2].v)];
      volume[static_cast<std::size_t>(t.part)] += dot(a, cross(b, c)) / 6.0;  // divergence theorem
      // Outward normals: each corner's normal on the side the winding says is outside.
      const V3 face = cross(sub(b, a), sub(c, a));
      for (const auto& corner : t.c)
        EXPECT_GT(dot(face, obj.vn[static_cast<std::size_t>(corner.n)]), 0.0) << "part " << obj.parts[static_cast<std::size_t>(t.part)];
    }
    int open = 0;
    for (const auto& [e, count] : edges) {
      const auto back = edges.find({e[0], e[2], e[1]});
      if (count != 1 || back == edges.end() || back->second != 1) ++open;
    }
    EXPECT_EQ(open, 0) << "edges not shared once each way";
    for (std::size_t p = 0; p < obj.parts.size(); ++p) EXPECT_GT(volume[p], 1e-9) << "part " << obj.parts[p];
  }
}

TEST(SpacecraftMeshes, BoundsAreTheSceneBuildersAndTheBusesThePapersBodies) {
  for (const auto& m : kMeshes) {
    SCOPED_TRACE(m.file);
    const Bounds b = bounds(readObj(kMeshDir / m.file));
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(b.lo[i], m.lo_m[i], 1e-6);
      EXPECT_NEAR(b.hi[i], m.hi_m[i], 1e-6);
    }
  }
  // The buses are modelled at the paper's sizes (scenarios/paper/system.yaml), bottom on the table (z = 0) and
  // top deck at the drawn body height (the deck hardware above it).
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml").scenario;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(kChaserBusMesh.hi_m[i] - kChaserBusMesh.lo_m[i], s.system.base.size_m[i], 1e-9);
    EXPECT_NEAR(kTargetBusMesh.hi_m[i] - kTargetBusMesh.lo_m[i], s.system.target.size_m[i], 1e-9);
  }
  for (const auto& m : {kChaserBusMesh, kTargetBusMesh}) {
    EXPECT_EQ(m.lo_m[2], 0.0);
    EXPECT_GT(m.hi_m[2], kBodyHeight_m);
    // The deck: the highest vertex of the bus part itself.
    const Obj obj = readObj(kMeshDir / m.file);
    double deck = -INFINITY;
    for (const auto& t : obj.tris)
      if (t.part == 0)
        for (const auto& c : t.c) deck = std::max(deck, obj.v[static_cast<std::size_t>(c.v)][2]);
    EXPECT_NEAR(deck, kBodyHeight_m, 1e-9) << m.file;
  }
}

TEST(SpacecraftMeshes, FilesAreWhatTheGeneratorWritesByteForByte) {
  const test::TempDir dir;
  const std::string cmd = "python3 '" + std::string(CCSIM_SOURCE_DIR) + "/scripts/gen_meshes.py' --out '" +
                          dir.path().string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    ++files;
    const fs::path shipped = kMeshDir / entry.path().filename();
    ASSERT_TRUE(fs::exists(shipped)) << shipped << " is generated but not in the repository";
    EXPECT_EQ(test::readFile(entry.path()), test::readFile(shipped))
        << shipped << " differs from what scripts/gen_meshes.py writes: run it and commit the result";
  }
  EXPECT_EQ(files, 6);  // two unit meshes, three spacecraft meshes, their materials
}

TEST(SpacecraftMeshes, MaterialsAreDefinedAndDistinctPerPart) {
  const std::string mtl = test::readFile(kMeshDir / "spacecraft.mtl");
  for (const auto& m : kMeshes) {
    const Obj obj = readObj(kMeshDir / m.file);
    std::vector<std::string> used;
    for (const auto& t : obj.tris)
      if (std::find(used.begin(), used.end(), t.material) == used.end()) used.push_back(t.material);
    EXPECT_GE(used.size(), 2u) << m.file << ": several colours per mesh";
    for (const auto& name : used) EXPECT_NE(mtl.find("newmtl " + name + "\n"), std::string::npos) << name;
  }
}

// The fixture's tip in the world as the renderer places a Shape::Mesh: scaled uniformly by the smaller footprint
// ratio, the centre of its bounds on the body's position (docs/render.md), here for the mesh's local point `p`.
V3 worldPoint(const render::SceneBody& body, const GeneratedMesh& m, const V3& p) {
  const double k = std::min(body.size_m[0] / (m.hi_m[0] - m.lo_m[0]), body.size_m[1] / (m.hi_m[1] - m.lo_m[1]));
  const auto& q = body.quaternion_wxyz;  // about z only in this scene
  const double angle = 2 * std::atan2(q[3], q[0]);
  V3 local{};
  for (std::size_t i = 0; i < 3; ++i) local[i] = k * (p[i] - (m.lo_m[i] + m.hi_m[i]) / 2);
  const double c = std::cos(angle), s = std::sin(angle);
  return {body.position_m[0] + c * local[0] - s * local[1], body.position_m[1] + s * local[0] + c * local[1],
          body.position_m[2] + local[2]};
}

const render::SceneBody& named(const render::SceneSnapshot& scene, const std::string& name) {
  const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(), [&](const auto& b) { return b.name == name; });
  if (it == scene.bodies.end()) throw std::runtime_error("no body " + name);
  return *it;
}

TEST(RealisticLook, GrappleFixturesTipLiesOnTheContactPointAtTheEesHeight) {
  // The tip: the generated fixture's frontmost vertex (the knob's pole), the mesh's origin.
  const Obj fixture = readObj(kMeshDir / kGrappleFixtureMesh.file);
  V3 tip{0, INFINITY, 0};
  for (const auto& p : fixture.v)
    if (p[1] < tip[1]) tip = p;
  EXPECT_NEAR(tip[0], 0.0, 1e-9);
  EXPECT_NEAR(tip[1], 0.0, 1e-9);
  EXPECT_NEAR(tip[2], 0.0, 1e-9);

  const std::string path = std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml";
  struct Case {
    const char* label;
    std::vector<scenario::Override> overrides;
    double target_angle_rad;
  };
  const std::vector<Case> cases{
      {"the scenario's target, default contact point", {}, 0.0},
      {"the target turned and moved", {}, 0.4},
      {"another contact point and normal",
       {{"system.target.contact_point_m=[0.1895, 0.05]"}, {"system.target.contact_normal=[-1, 0]"}}, -0.2},
  };
  constexpr double kTolerance_m = 1e-4;  // float vertices and the renderer's float transform are far finer
  for (const auto& c : cases) {
    SCOPED_TRACE(c.label);
    const auto s = scenario::loadScenario(path, c.overrides).scenario;
    ASSERT_EQ(s.render.look, "realistic");
    plant::Plant plant(plant::describe(s));
    plant::PlantState st = plant.state();
    if (c.target_angle_rad != 0.0) {
      st.target.angle_rad = c.target_angle_rad;
      st.target.position_m[0] += 0.07;
    }
    const auto scene = buildScene(s, st, {});
    EXPECT_EQ(scene.lighting, render::Lighting::Studio);
    const V3 tip_W = worldPoint(named(scene, "grapple_fixture"), kGrappleFixtureMesh, tip);
    const auto& tg = s.system.target;
    const double ct = std::cos(st.target.angle_rad), sn = std::sin(st.target.angle_rad);
    const V3 contact_W{st.target.position_m[0] + ct * tg.contact_point_m[0] - sn * tg.contact_point_m[1],
                       st.target.position_m[1] + sn * tg.contact_point_m[0] + ct * tg.contact_point_m[1], kArmHeight_m};
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(tip_W[i], contact_W[i], kTolerance_m) << "axis " << i;
    EXPECT_NEAR(named(scene, "ee").position_m[2], kArmHeight_m, 1e-12);
    // The post points along the contact normal, into the target: a point 5 cm along the post.
    const V3 along_W = worldPoint(named(scene, "grapple_fixture"), kGrappleFixtureMesh, {0, 0.05, 0});
    const double nx = ct * tg.contact_normal[0] - sn * tg.contact_normal[1];
    const double ny = sn * tg.contact_normal[0] + ct * tg.contact_normal[1];
    EXPECT_NEAR(along_W[0] - tip_W[0], 0.05 * nx, kTolerance_m);
    EXPECT_NEAR(along_W[1] - tip_W[1], 0.05 * ny, kTolerance_m);
  }
}

TEST(RealisticLook, EeIsThePlantsTipSphereTouchingTheEePoint) {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml").scenario;
  plant::Plant plant(plant::describe(s));
  const plant::PlantState st = plant.state();
  const auto& ee = named(buildScene(s, st, {}), "ee");
  const double r = ee.size_m[0] / 2;
  EXPECT_NEAR(r, 0.01, 1e-12);  // plant.cpp's kTipRadius_m
  // The sphere's front point, one radius along the EE axis, is the EE point (where the contact is taken).
  EXPECT_NEAR(ee.position_m[0] + r * std::cos(st.ee.angle_rad), st.ee.position_m[0], 1e-12);
  EXPECT_NEAR(ee.position_m[1] + r * std::sin(st.ee.angle_rad), st.ee.position_m[1], 1e-12);
}

TEST(RealisticLook, BusesStandOnTheTableInTheBodiesFootprints) {
  const auto s = scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/capture/robust_nonideal.yaml").scenario;
  plant::Plant plant(plant::describe(s));
  const plant::PlantState st = plant.state();
  const auto scene = buildScene(s, st, {});
  for (const auto& [name, mesh, pose, size] :
       {std::tuple{"base", kChaserBusMesh, st.base, s.system.base.size_m},
        std::tuple{"target", kTargetBusMesh, st.target, s.system.target.size_m}}) {
    SCOPED_TRACE(name);
    const auto& body = named(scene, name);
    EXPECT_EQ(body.shape, render::Shape::Mesh);
    EXPECT_EQ(body.mesh, mesh.file);
    EXPECT_EQ(body.color_rgba, (std::array<float, 4>{1, 1, 1, 1}));  // the materials' own colours
    // The mesh's origin (footprint centre, bottom) at the body's pose on the table.
    const V3 origin = worldPoint(body, mesh, {0, 0, 0});
    EXPECT_NEAR(origin[0], pose.position_m[0], 1e-12);
    EXPECT_NEAR(origin[1], pose.position_m[1], 1e-12);
    EXPECT_NEAR(origin[2], 0.0, 1e-12);
    // Its footprint is the body's.
    EXPECT_NEAR(body.size_m[0], size[0], 1e-12);
    EXPECT_NEAR(body.size_m[1], size[1], 1e-12);
  }
  ASSERT_EQ(scene.strips.size(), 1u);
  EXPECT_EQ(scene.strips[0].style, render::StripStyle::SolarArray);
  EXPECT_DOUBLE_EQ(scene.strips[0].width_m, s.system.panel.height_m);
}

TEST(RealisticLook, ThePapersCasesArePlainAndTheCaptureFilmsRealistic) {
  const std::string dir = std::string(CCSIM_SOURCE_DIR) + "/scenarios/";
  for (const char* name : {"paper/fig4a_mbpd.yaml", "paper/fig4b_impedance.yaml", "paper/fig5a_ccc_ideal.yaml",
                           "paper/fig5b_ccc_nonideal.yaml"}) {
    SCOPED_TRACE(name);
    const auto s = scenario::loadScenario(dir + name).scenario;
    EXPECT_EQ(s.render.look, "plain");
    plant::Plant plant(plant::describe(s));
    const auto scene = buildScene(s, plant.state(), {});
    EXPECT_EQ(scene.lighting, render::Lighting::Key);
    for (const auto& b : scene.bodies) EXPECT_NE(b.shape, render::Shape::Mesh) << b.name;
    for (const auto& strip : scene.strips) EXPECT_EQ(strip.style, render::StripStyle::Boxes);
  }
  for (const char* name : {"capture/robust_nonideal.yaml", "capture/robust_ideal.yaml"})
    EXPECT_EQ(scenario::loadScenario(dir + name).scenario.render.look, "realistic") << name;
}

}  // namespace
}  // namespace ccsim::sim
