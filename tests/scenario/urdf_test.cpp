// system.spatial.urdf: the spatial chaser read from a URDF file (engine/scenario/src/urdf.cpp). The expected numbers
// are worked out by hand in each test from the URDF's own: frames composed, the base moved to its CoM, fixed links
// merged with the parallel-axis theorem, inertials turned into their link's axes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/scenario/load.hpp"
#include "scenario_fixture.hpp"
#include "test_support.hpp"

namespace ccsim::test {
namespace {

constexpr double kTol = 1e-12;  // the conversion is a few products and sums of O(1) numbers

std::string inertial(const std::string& xyz, const std::string& rpy, double m, const std::string& diag) {
  std::vector<std::string> d;
  std::size_t a = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t b = diag.find(' ', a);
    d.push_back(diag.substr(a, b - a));
    a = b + 1;
  }
  return "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><mass value=\"" + std::to_string(m) +
         "\"/><inertia ixx=\"" + d[0] + "\" iyy=\"" + d[1] + "\" izz=\"" + d[2] +
         "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

// A chaser: a base with its CoM off the root frame, a wheel turned onto base x, two arm links (the second on a turned
// joint about y), and a massless tool frame fixed to the second.
std::string chaserUrdf() {
  return "<robot name=\"chaser\">\n"
         "  <link name=\"base_link\">" + inertial("0.01 -0.02 0.03", "0 0 0", 20, "1.0 1.2 1.4") + "</link>\n"
         "  <link name=\"rw_link\">" + inertial("0 0 0", "0 0 0", 0.5, "0.002 0.002 0.004") + "</link>\n"
         "  <joint name=\"rw\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"rw_link\"/>"
         "<origin xyz=\"0.1 0 0\" rpy=\"0 1.5707963267948966 0\"/><axis xyz=\"0 0 1\"/></joint>\n"
         "  <link name=\"l1\">" + inertial("0 0.185 0", "0 0 0", 0.23, "0.028 0.028 0.028") + "</link>\n"
         "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"l1\"/>"
         "<origin xyz=\"0 0.16 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"3\" velocity=\"1\"/>"
         "</joint>\n"
         "  <link name=\"l2\">" + inertial("0 0.143 0", "0 0 0", 0.38, "0.018 0.018 0.018") + "</link>\n"
         "  <joint name=\"j2\" type=\"continuous\"><parent link=\"l1\"/><child link=\"l2\"/>"
         "<origin xyz=\"0 0.37 0\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"0 2 0\"/></joint>\n"
         "  <link name=\"tool0\"/>\n"
         "  <joint name=\"tool\" type=\"fixed\"><parent link=\"l2\"/><child link=\"tool0\"/>"
         "<origin xyz=\"0 0.3 0\" rpy=\"0 0 1.5707963267948966\"/></joint>\n"
         "</robot>\n";
}

std::vector<scenario::Override> urdfSets(const std::string& file, const std::string& wheels = "[rw]",
                                         const std::string& ee = "tool0") {
  return {{"system.dimension=spatial"},
          {"system.spatial.urdf.file=" + file},
          {"system.spatial.urdf.wheels=" + wheels},
          {"system.spatial.urdf.ee_link=" + ee},
          {"system.spatial.ee_position_m=[0.01, 0, 0]"},
          {"controller.law=none"}};  // last: the URDF's chain alone (joint_pd would need one goal angle a joint)
}

scenario::Scenario loadWith(const TempDir& dir, const std::string& urdf, std::vector<scenario::Override> sets) {
  dir.write("chaser.urdf", urdf);
  const auto path = dir.write("s.yaml", joinLines(minimalLines()));
  return scenario::loadScenario(path.string(), sets).scenario;
}

std::vector<std::string> errorsWith(const TempDir& dir, const std::string& urdf,
                                    const std::vector<scenario::Override>& sets) {
  dir.write("chaser.urdf", urdf);
  return loadErrors(dir, joinLines(minimalLines()), sets);
}

void expectVec(const std::array<double, 3>& got, const std::array<double, 3>& want, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], kTol) << what << "[" << i << "]";
}

TEST(Urdf, TheChainBecomesTheSpatialDescription) {
  TempDir dir;
  const std::string file = (dir.path() / "chaser.urdf").string();
  const scenario::Scenario s = loadWith(dir, chaserUrdf(), urdfSets(file));
  const auto& sp = s.system.spatial;
  // The base: the root link alone (the wheel is its own body), its frame at its CoM c = (0.01, -0.02, 0.03).
  EXPECT_NEAR(s.system.base.mass_kg, 20, kTol);
  const std::array<double, 6> Ib{1.0, 1.2, 1.4, 0, 0, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sp.base_inertia_kgm2[i], Ib[i], kTol) << i;
  // The wheel: its joint turned +90° about y puts its z axis on base x; its CoM at (0.1, 0, 0) - c.
  ASSERT_EQ(sp.wheels.size(), 1u);
  expectVec(sp.wheels[0].axis, {1, 0, 0}, "wheel axis");
  expectVec(sp.wheels[0].position_m, {0.09, 0.02, -0.03}, "wheel position");
  EXPECT_NEAR(sp.wheels[0].mass_kg, 0.5, kTol);
  EXPECT_NEAR(sp.wheels[0].spin_inertia_kgm2, 0.004, kTol);
  EXPECT_NEAR(sp.wheels[0].transverse_inertia_kgm2, 0.002, kTol);
  // Joint 1 in the base frame (from the CoM), joint 2 in link 1's frame with its turn; axes normalised.
  ASSERT_EQ(sp.links.size(), 2u);
  expectVec(sp.links[0].joint_position_m, {-0.01, 0.18, -0.03}, "joint 1");
  expectVec(sp.links[0].joint_rpy_rad, {0, 0, 0}, "joint 1 rpy");
  expectVec(sp.links[0].com_m, {0, 0.185, 0}, "link 1 CoM");
  EXPECT_NEAR(sp.links[0].mass_kg, 0.23, kTol);
  expectVec(sp.links[1].joint_position_m, {0, 0.37, 0}, "joint 2");
  expectVec(sp.links[1].joint_rpy_rad, {0.1, 0.2, 0.3}, "joint 2 rpy");
  expectVec(sp.links[1].axis, {0, 1, 0}, "joint 2 axis");
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sp.links[1].inertia_kgm2[i], i < 3 ? 0.018 : 0.0, kTol) << i;
  // The EE: tool0 at (0, 0.3, 0) turned 90° about z in link 2, and the scenario's offset (0.01, 0, 0) in tool0's
  // axes, which is +y in link 2's.
  expectVec(sp.ee_position_m, {0, 0.31, 0}, "EE position");
  expectVec(sp.ee_rpy_rad, {0, 0, M_PI / 2}, "EE rpy");
}

// A fixed link with mass is merged into its parent: masses add, the CoM is their mean, and the inertia about the new
// CoM is each body's own plus m d² (parallel axes). An inertial turned 90° about z swaps its xx and yy.
TEST(Urdf, FixedLinksAreMergedAndInertialsTurnedIntoTheirLinksAxes) {
  const std::string urdf =
      "<robot name=\"r\">\n"
      "  <link name=\"base\">" + inertial("0 0 0", "0 0 0", 10, "1 1 1") + "</link>\n"
      "  <link name=\"bus\">" + inertial("0 0 0", "0 0 0", 2, "0.01 0.01 0.01") + "</link>\n"
      "  <joint name=\"bus_mount\" type=\"fixed\"><parent link=\"base\"/><child link=\"bus\"/>"
      "<origin xyz=\"0.5 0 0\"/></joint>\n"
      "  <link name=\"l1\">" + inertial("0 0.1 0", "0 0 1.5707963267948966", 1, "0.01 0.02 0.03") + "</link>\n"
      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><origin xyz=\"0 0.16 0\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <link name=\"tip\">" + inertial("0 0 0", "0 0 0", 0.5, "0.001 0.001 0.001") + "</link>\n"
      "  <joint name=\"tip_mount\" type=\"fixed\"><parent link=\"l1\"/><child link=\"tip\"/>"
      "<origin xyz=\"0 0.2 0\"/></joint>\n"
      "</robot>\n";
  TempDir dir;
  const scenario::Scenario s = loadWith(dir, urdf, urdfSets((dir.path() / "chaser.urdf").string(), "[]", "tip"));
  const auto& sp = s.system.spatial;
  // Base + bus: 12 kg, CoM at x = 2 · 0.5 / 12 = 1/12; about it, y and z gain 10 (1/12)² + 2 (5/12)² = 60/144.
  EXPECT_NEAR(s.system.base.mass_kg, 12, kTol);
  const double gain = 60.0 / 144.0;
  const std::array<double, 6> Ib{1.01, 1.01 + gain, 1.01 + gain, 0, 0, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sp.base_inertia_kgm2[i], Ib[i], kTol) << i;
  EXPECT_TRUE(sp.wheels.empty());
  ASSERT_EQ(sp.links.size(), 1u);
  expectVec(sp.links[0].joint_position_m, {-1.0 / 12, 0.16, 0}, "joint 1 from the merged CoM");
  // Link + tip: 1.5 kg, CoM at y = (0.1 + 0.5 · 0.2) / 1.5 = 2/15; link's own inertia turned: xx 0.02, yy 0.01;
  // about the merged CoM x and z gain 1 (2/15 - 0.1)² + 0.5 (0.2 - 2/15)² = 1/300.
  EXPECT_NEAR(sp.links[0].mass_kg, 1.5, kTol);
  expectVec(sp.links[0].com_m, {0, 2.0 / 15, 0}, "merged CoM");
  const double g = 1.0 / 300;
  const std::array<double, 6> Il{0.02 + 0.001 + g, 0.01 + 0.001, 0.03 + 0.001 + g, 0, 0, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sp.links[0].inertia_kgm2[i], Il[i], kTol) << i;
  expectVec(sp.ee_position_m, {0.01, 0.2, 0}, "EE on the merged tip");
}

// A full inertia tensor on an inertial turned about all three axes lands in the link's axes as R I Rᵀ (Eigen's
// rotation here, an independent construction; with R and Rᵀ swapped the tensor differs by up to 9.7e-3 kg m²).
// A URDF named by a planar system is not read: the planar chaser keeps its own keys.
TEST(Urdf, AFullTensorIsTurnedIntoItsLinksAxesAndAPlanarSystemIgnoresTheUrdf) {
  const std::string urdf =
      "<robot name=\"r\">\n"
      "  <link name=\"base\">" + inertial("0 0 0", "0 0 0", 10, "1 1 1") + "</link>\n"
      "  <link name=\"l1\"><inertial><origin xyz=\"0.02 0.1 -0.01\" rpy=\"0.3 -0.2 0.5\"/><mass value=\"2\"/>"
      "<inertia ixx=\"0.05\" iyy=\"0.04\" izz=\"0.03\" ixy=\"0.005\" ixz=\"-0.002\" iyz=\"0.001\"/></inertial></link>\n"
      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "</robot>\n";
  TempDir dir;
  const std::string file = (dir.path() / "chaser.urdf").string();
  const scenario::Scenario s = loadWith(dir, urdf, urdfSets(file, "[]", "l1"));
  Eigen::Matrix3d I;
  I << 0.05, 0.005, -0.002, 0.005, 0.04, 0.001, -0.002, 0.001, 0.03;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d J = R * I * R.transpose();
  const auto& l = s.system.spatial.links.at(0);
  const std::array<double, 6> want{J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(l.inertia_kgm2[k], want[k], kTol) << k;
  expectVec(l.com_m, {0.02, 0.1, -0.01}, "CoM");
  // The same file under a planar system: the scenario's own base mass (19.7 kg) and no spatial chaser.
  auto planar = urdfSets(file, "[]", "l1");
  planar.front() = {"system.dimension=planar"};
  planar.pop_back();  // the planar system's own law
  const scenario::Scenario p = loadWith(dir, urdf, planar);
  EXPECT_EQ(p.system.base.mass_kg, 19.7);
  EXPECT_TRUE(p.system.spatial.links.empty());
}

// Each problem is reported at the URDF's line of the element at fault, named in the scenario's key.
struct BadCase {
  const char* what;
  std::string urdf;
  std::string wheels, ee;
  int line;                 // expected line in chaser.urdf (0: reported in the scenario, at the key that names it)
  const char* message;      // a part of the message
};

std::string twoLinkRobot(const std::string& j1_type, const std::string& l1_inertial, const std::string& extra = "") {
  return "<robot name=\"r\">\n"                                                                           // 1
         "  <link name=\"base\">" + inertial("0 0 0", "0 0 0", 10, "1 1 1") + "</link>\n"                   // 2
         "  <link name=\"l1\">" + l1_inertial + "</link>\n"                                                 // 3
         "  <joint name=\"j1\" type=\"" + j1_type + "\"><parent link=\"base\"/><child link=\"l1\"/>"        // 4
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n" +
         extra + "</robot>\n";
}

TEST(Urdf, ProblemsNameTheUrdfLine) {
  const std::string good = inertial("0 0.1 0", "0 0 0", 1, "0.01 0.01 0.01");
  const std::string l2 =
      "  <link name=\"l2\">" + good + "</link>\n"                                                         // 5
      "  <joint name=\"j2\" type=\"revolute\"><parent link=\"base\"/><child link=\"l2\"/><axis xyz=\"0 0 1\"/>"  // 6
      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  const std::vector<BadCase> cases = {
      {"not XML", "<robot name=\"r\">\n  <link name=\"base\">\n</robot>\n", "[]", "base", 3, "not XML"},
      {"prismatic", twoLinkRobot("prismatic", good), "[]", "l1", 4, "not prismatic"},
      {"no inertial", twoLinkRobot("revolute", ""), "[]", "l1", 4, "its link has no inertial"},
      {"not positive definite", twoLinkRobot("revolute", inertial("0 0 0", "0 0 0", 1, "1 1 -0.5")), "[]", "l1", 3,
       "positive definite"},
      {"no body's inertia", twoLinkRobot("revolute", inertial("0 0 0", "0 0 0", 1, "1 1 3")), "[]", "l1", 3,
       "exceeds the sum of the other two"},
      {"a branch", twoLinkRobot("revolute", good, l2), "[]", "l1", 6, "the arm branches"},
      {"a wheel that is not continuous", twoLinkRobot("revolute", good, l2), "[j2]", "l1", 6, "must be continuous"},
      {"an unknown wheel", twoLinkRobot("revolute", good), "[rw]", "l1", 0, "no joint 'rw'"},
      {"an EE off the last link", twoLinkRobot("revolute", good), "[]", "base", 2, "not on the arm's last link"},
      {"a wheel joint that is fixed", twoLinkRobot("revolute", good,
                                                   "  <link name=\"rotor\">" + good + "</link>\n"
                                                   "  <joint name=\"rw\" type=\"fixed\"><parent link=\"base\"/>"
                                                   "<child link=\"rotor\"/></joint>\n"),
       "[rw]", "l1", 6, "a wheel's joint must be continuous"},
      {"a rotor off its axis", twoLinkRobot("revolute", good,
                                            "  <link name=\"rotor\">" + inertial("0.01 0 0", "0 0 0", 1, "0.01 0.01 0.02") +
                                            "</link>\n"
                                            "  <joint name=\"rw\" type=\"continuous\"><parent link=\"base\"/>"
                                            "<child link=\"rotor\"/><axis xyz=\"0 0 1\"/></joint>\n"),
       "[rw]", "l1", 6, "off its spin axis"},
      {"a rotor not symmetric about its axis",
       twoLinkRobot("revolute", good,
                    "  <link name=\"rotor\">" + inertial("0 0 0", "0 0 0", 1, "0.01 0.012 0.02") + "</link>\n"
                    "  <joint name=\"rw\" type=\"continuous\"><parent link=\"base\"/>"
                    "<child link=\"rotor\"/><axis xyz=\"0 0 1\"/></joint>\n"),
       "[rw]", "l1", 6, "not symmetric about its spin axis"},
      {"a wheel off the base",
       twoLinkRobot("revolute", good,
                    "  <link name=\"rotor\">" + inertial("0 0 0", "0 0 0", 1, "0.01 0.01 0.02") + "</link>\n"
                    "  <joint name=\"rw\" type=\"continuous\"><parent link=\"l1\"/>"
                    "<child link=\"rotor\"/><axis xyz=\"0 0 1\"/></joint>\n"),
       "[rw]", "l1", 6, "a wheel must be on the base"},
      {"a floating joint", twoLinkRobot("floating", good), "[]", "l1", 4, "not floating"},
      {"a massless link", twoLinkRobot("revolute", inertial("0 0 0", "0 0 0", 0, "1 1 1")), "[]", "l1", 3,
       "mass must be > 0"},
      {"a mimic joint", twoLinkRobot("revolute", good,
                                     "  <link name=\"l2\">" + good + "</link>\n"
                                     "  <joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/>"
                                     "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
                                     "<mimic joint=\"j1\"/></joint>\n"),
       "[]", "l2", 6, "a mimic joint cannot be built"},
      {"a joint to no link (liburdfdom's own check)",
       twoLinkRobot("revolute", good,
                    "  <joint name=\"j3\" type=\"fixed\"><parent link=\"base\"/><child link=\"ghost\"/></joint>\n"),
       "[]", "l1", 5, "liburdfdom: "},
      {"two roots (liburdfdom's own check: at the first link it names)",
       twoLinkRobot("revolute", good, "  <link name=\"loose\"/>\n"), "[]", "l1", 2, "liburdfdom: "},
  };
  for (const BadCase& c : cases) {
    TempDir dir;
    const std::string file = (dir.path() / "chaser.urdf").string();
    const auto errors = errorsWith(dir, c.urdf, urdfSets(file, c.wheels, c.ee));
    ASSERT_FALSE(errors.empty()) << c.what;
    const std::string& e = errors.front();
    EXPECT_NE(e.find("system.spatial.urdf"), std::string::npos) << c.what << ": " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.what << ": " << e;
    if (c.line > 0)
      EXPECT_EQ(e.rfind(file + ":" + std::to_string(c.line) + ":", 0), 0u) << c.what << ": " << e;
    else
      EXPECT_EQ(e.rfind("<command line --set", 0), 0u) << c.what << ": " << e;
  }
}

TEST(Urdf, TheChaserIsListedInOnePlace) {
  TempDir dir;
  const std::string file = (dir.path() / "chaser.urdf").string();
  auto sets = urdfSets(file);
  sets.push_back({"system.spatial.links=[{joint_position_m: [0, 0, 0], com_m: [0, 0.1, 0], mass_kg: 1, "
                  "inertia_kgm2: [1, 1, 1, 0, 0, 0]}]"});
  auto errors = errorsWith(dir, chaserUrdf(), sets);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("system.spatial.links: given by system.spatial.urdf.file"), std::string::npos) << errors[0];
  // ee_link is required with a URDF.
  sets = urdfSets(file);
  sets.erase(sets.begin() + 3);
  errors = errorsWith(dir, chaserUrdf(), sets);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("system.spatial.urdf.ee_link: missing required key"), std::string::npos) << errors[0];
}

// A run's scenario.yaml lists every key with its value, the default base_inertia_kgm2 of a URDF chaser among them: it
// loads again, as the same chaser (what `ccsim run RUN/scenario.yaml` and `ccsim render RUN` read). A base inertia
// other than the default beside the URDF is still a second source.
TEST(Urdf, ARunsEffectiveScenarioLoadsAgain) {
  const std::string path = std::string(CCSIM_SOURCE_DIR) + "/scenarios/spatial/reach_7dof.yaml";
  const scenario::LoadedScenario first = scenario::loadScenario(path);
  const std::string text = scenario::emitYaml(first.effective);
  ASSERT_NE(text.find("base_inertia_kgm2: [1, 1, 1, 0, 0, 0]"), std::string::npos) << "the default is emitted";
  const scenario::LoadedScenario again = scenario::loadScenarioText(text, "scenario.yaml", path, {});
  const auto &a = first.scenario.system.spatial, &b = again.scenario.system.spatial;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.base_inertia_kgm2[i], b.base_inertia_kgm2[i]) << i;
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t j = 0; j < a.links.size(); ++j) EXPECT_EQ(a.links[j].mass_kg, b.links[j].mass_kg) << j;
  EXPECT_EQ(a.wheels.size(), b.wheels.size());
  try {
    scenario::loadScenario(path, {{"system.spatial.base_inertia_kgm2=[2, 1, 1, 0, 0, 0]"}});
    ADD_FAILURE() << "a second base inertia was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("system.spatial.base_inertia_kgm2: given by system.spatial.urdf.file"),
              std::string::npos)
        << e.what();
  }
}

// The shipped URDF example is scenarios/tests/spatial_7joint.yaml written as a URDF: read, it is that description,
// number for number (the wheels' axes normalised, as the model normalises the YAML's; the wheel tensors, written
// in the base's axes with 17 digits, give back the rotor's spin and transverse inertia to rounding).
TEST(Urdf, TheShippedUrdfIsTheYamlDescription) {
  const std::string dir = std::string(CCSIM_SOURCE_DIR) + "/scenarios/";
  const scenario::Scenario u = scenario::loadScenario(dir + "spatial/urdf_7joint.yaml").scenario;
  const scenario::Scenario y = scenario::loadScenario(dir + "tests/spatial_7joint.yaml").scenario;
  const auto &a = u.system.spatial, &b = y.system.spatial;
  EXPECT_NEAR(u.system.base.mass_kg, y.system.base.mass_kg, kTol);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.base_inertia_kgm2[i], b.base_inertia_kgm2[i], kTol) << i;
  ASSERT_EQ(a.wheels.size(), b.wheels.size());
  for (std::size_t w = 0; w < a.wheels.size(); ++w) {
    const auto& bw = b.wheels[w];
    const double n = std::sqrt(bw.axis[0] * bw.axis[0] + bw.axis[1] * bw.axis[1] + bw.axis[2] * bw.axis[2]);
    expectVec(a.wheels[w].axis, {bw.axis[0] / n, bw.axis[1] / n, bw.axis[2] / n}, "wheel axis");
    expectVec(a.wheels[w].position_m, bw.position_m, "wheel position");
    EXPECT_NEAR(a.wheels[w].mass_kg, bw.mass_kg, kTol);
    EXPECT_NEAR(a.wheels[w].spin_inertia_kgm2, bw.spin_inertia_kgm2, kTol);
    EXPECT_NEAR(a.wheels[w].transverse_inertia_kgm2, bw.transverse_inertia_kgm2, kTol);
  }
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    expectVec(a.links[l].joint_position_m, b.links[l].joint_position_m, "joint position");
    expectVec(a.links[l].joint_rpy_rad, b.links[l].joint_rpy_rad, "joint rpy");
    expectVec(a.links[l].axis, b.links[l].axis, "joint axis");
    expectVec(a.links[l].com_m, b.links[l].com_m, "link CoM");
    EXPECT_NEAR(a.links[l].mass_kg, b.links[l].mass_kg, kTol);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.links[l].inertia_kgm2[i], b.links[l].inertia_kgm2[i], kTol) << l;
  }
  expectVec(a.ee_position_m, b.ee_position_m, "EE position");
  expectVec(a.ee_rpy_rad, b.ee_rpy_rad, "EE rpy");
}

// The URDF's visuals, for the film: boxes, cylinders and spheres on the base (into B, at the base's CoM: the root's
// visual at 0.1 m on x sits 0.09, 0.02, −0.03 from a CoM at 0.01, −0.02, 0.03) and on each link (in the link's frame,
// a fixed child's through its joint), with their materials' colours; a package:// mesh found nowhere and a wheel's
// visual are not taken.
TEST(Urdf, VisualsAreTakenIntoTheirBodiesFrames) {
  TempDir dir;
  std::string urdf = chaserUrdf();
  auto insert = [&](const std::string& link, const std::string& visual) {
    const std::string tag = "<link name=\"" + link + "\">";
    const std::size_t at = urdf.find(tag);
    ASSERT_NE(at, std::string::npos) << link;
    urdf.insert(at + tag.size(), visual);
  };
  insert("base_link", "<visual><origin xyz=\"0.1 0 0\"/><geometry><box size=\"0.4 0.3 0.2\"/></geometry>"
                      "<material name=\"gold\"><color rgba=\"0.8 0.6 0.2 1\"/></material></visual>");
  insert("rw_link", "<visual><geometry><cylinder radius=\"0.05\" length=\"0.02\"/></geometry></visual>");
  insert("l1", "<visual><origin xyz=\"0 0.185 0\" rpy=\"1.5707963267948966 0 0\"/><geometry><cylinder "
               "radius=\"0.02\" length=\"0.37\"/></geometry></visual>"
               "<visual><geometry><mesh filename=\"package://arm/meshes/elbow.stl\"/></geometry></visual>");
  urdf.replace(urdf.find("<link name=\"tool0\"/>"), std::string("<link name=\"tool0\"/>").size(),
               "<link name=\"tool0\"><visual><origin xyz=\"0 0 0.05\"/><geometry><sphere radius=\"0.03\"/>"
               "</geometry></visual></link>");
  const auto s = loadWith(dir, urdf, urdfSets((dir.path() / "chaser.urdf").string()));
  const auto& v = s.system.spatial.visuals;
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].body, -1);
  EXPECT_EQ(v[0].shape, "box");
  expectVec(v[0].position_m, {0.09, 0.02, -0.03}, "base visual");
  expectVec(v[0].size_m, {0.4, 0.3, 0.2}, "box size");
  EXPECT_NEAR(v[0].rgba[0], 0.8, 1e-6);
  EXPECT_NEAR(v[0].rgba[3], 1.0, 1e-6);
  EXPECT_EQ(v[1].body, 0);
  EXPECT_EQ(v[1].shape, "cylinder");
  expectVec(v[1].size_m, {0.04, 0.04, 0.37}, "cylinder size");
  expectVec(v[1].position_m, {0, 0.185, 0}, "link 1 visual");
  expectVec(v[1].rpy_rad, {M_PI / 2, 0, 0}, "link 1 visual rpy");
  EXPECT_EQ(v[1].rgba[3], 0.0);  // no material
  // tool0 is fixed to l2 at (0, 0.3, 0) turned 90° about z: its sphere's (0, 0, 0.05) stays on z.
  EXPECT_EQ(v[2].body, 1);
  EXPECT_EQ(v[2].shape, "sphere");
  expectVec(v[2].position_m, {0, 0.3, 0.05}, "tool visual");
  expectVec(v[2].rpy_rad, {0, 0, M_PI / 2}, "tool visual rpy");
  expectVec(v[2].size_m, {0.06, 0.06, 0.06}, "sphere size");
  // A chaser written in the scenario has none.
  EXPECT_TRUE(scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/spatial_7joint.yaml")
                  .scenario.system.spatial.visuals.empty());
}

// Mesh visuals: a file relative to the URDF's folder is taken (absolute, with the URDF's scale in size_m); a
// package:// mesh found beside the URDF (the ROS layout, its package's folder dropped) too, one found nowhere is skipped
// (the body drawn from its mass properties); a path that names no file is an error at the link's line.
TEST(Urdf, MeshVisualsAreResolvedBesideTheUrdf) {
  TempDir dir;
  dir.write("meshes/bus.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string urdf = chaserUrdf();
  const std::string tag = "<link name=\"base_link\">";
  urdf.insert(urdf.find(tag) + tag.size(),
              "<visual><geometry><mesh filename=\"meshes/bus.obj\" scale=\"2 3 4\"/></geometry></visual>"
              "<visual><geometry><mesh filename=\"package://chaser_description/meshes/bus.obj\"/></geometry></visual>"
              "<visual><geometry><mesh filename=\"package://chaser_description/meshes/gone.stl\"/></geometry></visual>");
  const auto s = loadWith(dir, urdf, urdfSets((dir.path() / "chaser.urdf").string()));
  const auto& v = s.system.spatial.visuals;
  ASSERT_EQ(v.size(), 2u);
  const std::string bus = std::filesystem::weakly_canonical(dir.path() / "meshes/bus.obj").string();
  EXPECT_EQ(v[0].shape, "mesh");
  EXPECT_EQ(v[0].mesh_file, bus);
  expectVec(v[0].size_m, {2, 3, 4}, "mesh scale");
  EXPECT_EQ(v[1].mesh_file, bus);
  std::string broken = chaserUrdf();
  broken.insert(broken.find(tag) + tag.size(),
                "<visual><geometry><mesh filename=\"meshes/none.obj\"/></geometry></visual>");
  const auto errors = errorsWith(dir, broken, urdfSets((dir.path() / "chaser.urdf").string()));
  bool found = false;
  for (const auto& e : errors)
    found = found || (e.find("chaser.urdf:2:") != std::string::npos &&
                      e.find("its visual mesh 'meshes/none.obj' is not a file") != std::string::npos);
  EXPECT_TRUE(found) << ::testing::PrintToString(errors);
}

}  // namespace
}  // namespace ccsim::test
