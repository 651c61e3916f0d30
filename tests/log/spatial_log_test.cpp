// log.h5 of a spatial run (format version 2, docs/outputs.md "log.h5"): every field of plant::SpatialPlantState round
// trips bit for bit, through the writer process and the reader process as a run and `ccsim render` use them, with and
// without the optional parts (the target, the slosh mass); the file says what it is (format_version 2, dimension
// "spatial", target, slosh) while a planar log stays version 1 without them; a state of the other dimension is refused.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <string>

#include "ccsim/log/run_log.hpp"
#include "test_support.hpp"

namespace ccsim::log {
namespace {

// A state whose every value is distinct (from `seed`), so that a field written to the wrong place shows.
plant::SpatialPlantState makeState(double seed, std::size_t joints, std::size_t wheels, bool target, bool slosh,
                                   std::size_t panel_nodes = 0) {
  double v = seed;
  auto next = [&v] { return v += 0.0123456789; };
  auto pose = [&] {
    plant::SpatialPose p;
    p.position_m = {next(), next(), next()};
    p.orientation = {next(), next(), next(), next()};
    return p;
  };
  auto vec = [&] { return plant::Vec3{next(), next(), next()}; };
  plant::SpatialPlantState s;
  s.t_s = seed;
  s.base = pose();
  s.base_velocity_mps = vec();
  s.base_angular_velocity_W_radps = vec();
  for (std::size_t i = 0; i < wheels; ++i) {
    s.wheel_angle_rad.push_back(next());
    s.wheel_rate_radps.push_back(next());
    s.wheel_torque_applied_Nm.push_back(next());
    s.wheel_torque_saturated.push_back(i % 2 == 0);
    s.wheel_speed_saturated.push_back(i % 2 == 1);
  }
  for (std::size_t j = 0; j < joints; ++j) {
    s.joint_angle_rad.push_back(next());
    s.joint_rate_radps.push_back(next());
    s.link.push_back(pose());
    s.joint_torque_applied_Nm.push_back(next());
    s.joint_torque_saturated.push_back(j % 3 == 0);
  }
  s.ee = pose();
  s.has_target = target;
  if (target) {
    s.target = pose();
    s.target_velocity_mps = vec();
    s.target_angular_velocity_W_radps = vec();
    s.contact_force_N = next();
    s.contact_force_W_N = vec();
    s.contact_point_W_m = vec();
    s.contact_moment_W_Nm = vec();
    s.gripper_state = static_cast<int>(seed) % 4;
    s.gripper_closure = next();
    s.grasp_time_s = next();
    s.grasp_force_W_N = vec();
    s.grasp_torque_Nm = vec();
  }
  s.kinetic_energy_J = next();
  s.has_panel = panel_nodes > 0;
  for (std::size_t i = 0; i < panel_nodes; ++i) s.panel_nodes_m.push_back(vec());
  if (s.has_panel) {
    s.panel_tip_deflection_m = next();
    s.panel_tip_edgewise_m = next();
    s.panel_tip_twist_rad = next();
    s.panel_potential_J = next();
  }
  s.has_slosh = slosh;
  if (slosh) {
    s.slosh_displacement_m = vec();
    s.slosh_velocity_mps = vec();
    s.slosh_potential_J = next();
  }
  s.momentum_Ns = vec();
  s.angular_momentum_Nms = vec();
  s.momentum_scale_Ns = next();
  s.angular_momentum_scale_Nms = next();
  return s;
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
bool same(const std::array<double, N>& a, const std::array<double, N>& b) {
  return std::memcmp(a.data(), b.data(), sizeof a) == 0;
}
bool same(const plant::SpatialPose& a, const plant::SpatialPose& b) {
  return same(a.position_m, b.position_m) && same(a.orientation, b.orientation);
}

void expectSameState(const plant::SpatialPlantState& a, const plant::SpatialPlantState& b) {
  EXPECT_TRUE(same(a.t_s, b.t_s));
  EXPECT_TRUE(same(a.base, b.base));
  EXPECT_TRUE(same(a.base_velocity_mps, b.base_velocity_mps));
  EXPECT_TRUE(same(a.base_angular_velocity_W_radps, b.base_angular_velocity_W_radps));
  EXPECT_EQ(a.wheel_angle_rad, b.wheel_angle_rad);
  EXPECT_EQ(a.wheel_rate_radps, b.wheel_rate_radps);
  EXPECT_EQ(a.joint_angle_rad, b.joint_angle_rad);
  EXPECT_EQ(a.joint_rate_radps, b.joint_rate_radps);
  ASSERT_EQ(a.link.size(), b.link.size());
  for (std::size_t i = 0; i < a.link.size(); ++i) EXPECT_TRUE(same(a.link[i], b.link[i])) << i;
  EXPECT_TRUE(same(a.ee, b.ee));
  EXPECT_EQ(a.has_target, b.has_target);
  EXPECT_TRUE(same(a.target, b.target));
  EXPECT_TRUE(same(a.target_velocity_mps, b.target_velocity_mps));
  EXPECT_TRUE(same(a.target_angular_velocity_W_radps, b.target_angular_velocity_W_radps));
  EXPECT_TRUE(same(a.contact_force_N, b.contact_force_N));
  EXPECT_TRUE(same(a.contact_force_W_N, b.contact_force_W_N));
  EXPECT_TRUE(same(a.contact_point_W_m, b.contact_point_W_m));
  EXPECT_TRUE(same(a.contact_moment_W_Nm, b.contact_moment_W_Nm));
  EXPECT_TRUE(same(a.grasp_force_W_N, b.grasp_force_W_N));
  EXPECT_TRUE(same(a.grasp_torque_Nm, b.grasp_torque_Nm));
  EXPECT_EQ(a.gripper_state, b.gripper_state);
  EXPECT_TRUE(same(a.gripper_closure, b.gripper_closure));
  EXPECT_TRUE(same(a.grasp_time_s, b.grasp_time_s));
  EXPECT_TRUE(same(a.kinetic_energy_J, b.kinetic_energy_J));
  EXPECT_EQ(a.has_panel, b.has_panel);
  ASSERT_EQ(a.panel_nodes_m.size(), b.panel_nodes_m.size());
  for (std::size_t i = 0; i < a.panel_nodes_m.size(); ++i) EXPECT_TRUE(same(a.panel_nodes_m[i], b.panel_nodes_m[i])) << i;
  EXPECT_TRUE(same(a.panel_tip_deflection_m, b.panel_tip_deflection_m));
  EXPECT_TRUE(same(a.panel_tip_edgewise_m, b.panel_tip_edgewise_m));
  EXPECT_TRUE(same(a.panel_tip_twist_rad, b.panel_tip_twist_rad));
  EXPECT_TRUE(same(a.panel_potential_J, b.panel_potential_J));
  EXPECT_EQ(a.has_slosh, b.has_slosh);
  EXPECT_TRUE(same(a.slosh_displacement_m, b.slosh_displacement_m));
  EXPECT_TRUE(same(a.slosh_velocity_mps, b.slosh_velocity_mps));
  EXPECT_TRUE(same(a.slosh_potential_J, b.slosh_potential_J));
  EXPECT_EQ(a.wheel_torque_applied_Nm, b.wheel_torque_applied_Nm);
  EXPECT_EQ(a.joint_torque_applied_Nm, b.joint_torque_applied_Nm);
  EXPECT_EQ(a.wheel_torque_saturated, b.wheel_torque_saturated);
  EXPECT_EQ(a.wheel_speed_saturated, b.wheel_speed_saturated);
  EXPECT_EQ(a.joint_torque_saturated, b.joint_torque_saturated);
  EXPECT_TRUE(same(a.momentum_Ns, b.momentum_Ns));
  EXPECT_TRUE(same(a.angular_momentum_Nms, b.angular_momentum_Nms));
  EXPECT_TRUE(same(a.momentum_scale_Ns, b.momentum_scale_Ns));
  EXPECT_TRUE(same(a.angular_momentum_scale_Nms, b.angular_momentum_scale_Nms));
}

LogMeta spatialMeta(bool target, bool slosh, std::size_t panel_nodes = 0) {
  LogMeta m;
  m.ccsim_version = "9.9.9";
  m.scenario_text = "name: spatial\n";
  m.scenario_sha256 = sha256Hex(m.scenario_text);
  m.controller = "mbpd";
  m.fps = 25;
  m.telemetry_columns = {"t_s", "ee_x_m"};
  m.joints = 7;
  m.wheels = 4;
  m.ticks = true;
  m.spatial = true;
  m.has_target = target;
  m.has_slosh = slosh;
  m.panel_nodes = panel_nodes;
  return m;
}

// 150 frames (over two 64-sample chunks), 2 rows and 2 ticks a frame, through the writer process as a run writes.
void writeSpatialLog(const std::filesystem::path& p, const LogMeta& m) {
  auto w = openLogWriterProcess(p, m);
  for (int k = 0; k < 150; ++k) {
    for (int r = 0; r < 2; ++r) {
      w->row({k + r / 2.0, -k - r / 2.0});
      w->tick(makeState(k + r / 2.0 + 0.25, m.joints, m.wheels, m.has_target, m.has_slosh, m.panel_nodes));
    }
    w->frame(k, 2 * k, k < 75 ? "free space" : "contact",
             makeState(k, m.joints, m.wheels, m.has_target, m.has_slosh, m.panel_nodes));
  }
  w->close();
}

long intAttribute(const std::filesystem::path& p, const char* name) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  long long v = -1;
  if (H5Aexists(f, name) > 0) {
    const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_LLONG, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return static_cast<long>(v);
}
bool hasAttribute(const std::filesystem::path& p, const char* name) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool has = H5Aexists(f, name) > 0;
  H5Fclose(f);
  return has;
}
bool hasDataset(const std::filesystem::path& p, const char* path) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool has = H5Lexists(f, "frames", H5P_DEFAULT) > 0 && H5Lexists(f, path, H5P_DEFAULT) > 0;
  H5Fclose(f);
  return has;
}

TEST(SpatialLog, RoundTripsEveryFieldBitForBitWithAndWithoutItsOptionalParts) {
  for (const bool target : {true, false}) {
    for (const bool slosh : {true, false}) {
      // The panel (its 44 nodes: the spatial truss's 10 bays) with the slosh and without.
      const std::size_t nodes = slosh ? 44 : 0;
      SCOPED_TRACE(std::string(target ? "target" : "no target") + (slosh ? ", slosh, panel" : ", no slosh, no panel"));
      test::TempDir dir;
      const auto p = dir.path() / "log.h5";
      writeSpatialLog(p, spatialMeta(target, slosh, nodes));
      EXPECT_EQ(intAttribute(p, "format_version"), 2);
      EXPECT_EQ(intAttribute(p, "target"), target ? 1 : 0);
      EXPECT_EQ(intAttribute(p, "slosh"), slosh ? 1 : 0);
      // Only the parts the state has are datasets.
      EXPECT_EQ(hasDataset(p, "frames/target_pose"), target);
      EXPECT_EQ(hasDataset(p, "frames/slosh_displacement_m"), slosh);
      EXPECT_EQ(hasDataset(p, "frames/panel_nodes_m"), nodes > 0);
      EXPECT_EQ(intAttribute(p, "panel_nodes"), static_cast<long>(nodes));
      EXPECT_TRUE(hasDataset(p, "frames/link_pose"));
      for (const bool process : {false, true}) {
        SCOPED_TRACE(process ? "reader process" : "module");
        const RunLog log = process ? readLogProcess(p) : readLog(p);
        EXPECT_TRUE(log.meta.spatial);
        EXPECT_EQ(log.meta.has_target, target);
        EXPECT_EQ(log.meta.has_slosh, slosh);
        EXPECT_EQ(log.meta.panel_nodes, nodes);
        EXPECT_EQ(log.meta.joints, 7u);
        EXPECT_EQ(log.meta.wheels, 4u);
        ASSERT_EQ(log.frames.size(), 150u);
        ASSERT_EQ(log.spatial_ticks.size(), 300u);
        EXPECT_TRUE(log.ticks.empty());
        ASSERT_EQ(log.telemetry.size(), 300u);
        for (int k : {0, 63, 64, 128, 149}) {
          SCOPED_TRACE(k);
          const LoggedFrame& f = log.frames[static_cast<std::size_t>(k)];
          EXPECT_EQ(f.index, k);
          EXPECT_EQ(f.telemetry_rows, 2 * k);
          EXPECT_EQ(f.phase, k < 75 ? "free space" : "contact");
          EXPECT_EQ(f.t_s(), static_cast<double>(k));  // a spatial frame's time, as a planar one's
          expectSameState(f.spatial_state, makeState(k, 7, 4, target, slosh, nodes));
          expectSameState(log.spatial_ticks[static_cast<std::size_t>(2 * k + 1)],
                          makeState(k + 0.75, 7, 4, target, slosh, nodes));
          EXPECT_TRUE(same(log.telemetry[static_cast<std::size_t>(2 * k + 1)][1], -k - 0.5));
        }
      }
    }
  }
}

// A planar log is written as before this format existed: version 1, no dimension, target or slosh attributes.
TEST(SpatialLog, APlanarLogStaysVersionOne) {
  test::TempDir dir;
  const auto p = dir.path() / "log.h5";
  LogMeta m = spatialMeta(false, false);
  m.spatial = false;
  m.ticks = false;
  {
    auto w = openLogWriterProcess(p, m);
    plant::PlantState st;
    st.joint_angle_rad.assign(7, 0.0);
    st.joint_rate_radps.assign(7, 0.0);
    st.link_com.resize(7);
    st.wheel_angle_rad.assign(4, 0.0);
    st.wheel_rate_radps.assign(4, 0.0);
    w->frame(0, 0, "free space", st);
    w->close();
  }
  EXPECT_EQ(intAttribute(p, "format_version"), kPlanarFormatVersion);
  EXPECT_FALSE(hasAttribute(p, "dimension"));
  EXPECT_FALSE(hasAttribute(p, "target"));
  EXPECT_FALSE(readLog(p).meta.spatial);
}

// A state of the other dimension than the log's: refused as it is written (the writer would read it as garbage), in
// the run's process and in the module alike.
TEST(SpatialLog, AStateOfTheOtherDimensionIsRefused) {
  test::TempDir dir;
  plant::PlantState planar;
  const plant::SpatialPlantState spatial = makeState(0, 7, 4, false, false);
  for (const bool process : {false, true}) {
    SCOPED_TRACE(process ? "process" : "module");
    const auto p = dir.path() / (process ? "process.h5" : "module.h5");
    auto w = process ? openLogWriterProcess(p, spatialMeta(false, false)) : openLogWriter(p, spatialMeta(false, false));
    EXPECT_THROW(w->frame(0, 0, "free space", planar), LogError);
    EXPECT_THROW(w->tick(planar), LogError);
    LogMeta pm = spatialMeta(false, false);
    pm.spatial = false;
    const auto q = dir.path() / (process ? "process_planar.h5" : "module_planar.h5");
    auto pw = process ? openLogWriterProcess(q, pm) : openLogWriter(q, pm);
    EXPECT_THROW(pw->frame(0, 0, "free space", spatial), LogError);
    EXPECT_THROW(pw->tick(spatial), LogError);
  }
}

// Root attributes edited in place, as a crafted log would carry them.
void setIntAttribute(const std::filesystem::path& p, const char* name, int value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT, &value);
  H5Aclose(a);
  H5Sclose(sp);
  H5Fclose(f);
}
void setStringAttribute(const std::filesystem::path& p, const char* name, const char* value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  if (H5Aexists(f, name) > 0) H5Adelete(f, name);
  if (value != nullptr) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, std::strlen(value));
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, value);
    H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
  }
  H5Fclose(f);
}
void expectRefused(const std::filesystem::path& p, const std::string& why) {
  try {
    readLog(p);
    ADD_FAILURE() << "read " << p << " (expected: " << why << ")";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

// The reader takes exactly what the writer makes: version 1 planar without a dimension, version 2 with dimension
// "spatial". Every other combination of a log's version and dimension is refused, naming it.
TEST(SpatialLog, AVersionAndDimensionTheWriterNeverMakesAreRefused) {
  test::TempDir dir;
  auto fresh = [&](const char* name, bool spatial) {
    const auto p = dir.path() / name;
    if (spatial) {
      writeSpatialLog(p, spatialMeta(true, false));
    } else {
      LogMeta m = spatialMeta(false, false);
      m.spatial = false;
      m.ticks = false;
      m.joints = 0;
      m.wheels = 0;
      auto w = openLogWriter(p, m);
      w->frame(0, 0, "free space", plant::PlantState{});
      w->close();
    }
    return p;
  };
  const auto no_dimension = fresh("no_dimension.h5", true);
  setStringAttribute(no_dimension, "dimension", nullptr);
  expectRefused(no_dimension, "no attribute dimension in a log of format version 2");
  const auto planar_named = fresh("planar_named.h5", true);
  setStringAttribute(planar_named, "dimension", "planar");
  expectRefused(planar_named, "attribute dimension is \"planar\" in a log of format version 2");
  const auto spatial_v1 = fresh("spatial_v1.h5", true);
  setIntAttribute(spatial_v1, "format_version", 1);
  expectRefused(spatial_v1, "a log of format version 1 (planar) with a dimension attribute");
  const auto planar_v2 = fresh("planar_v2.h5", false);
  setIntAttribute(planar_v2, "format_version", 2);
  expectRefused(planar_v2, "no attribute dimension in a log of format version 2");
  // Panel nodes the attribute counts but no dataset holds: refused, naming the missing dataset.
  const auto with_panel = fresh("with_panel.h5", true);
  setIntAttribute(with_panel, "panel_nodes", 4);
  expectRefused(with_panel, "no dataset frames/panel_nodes_m");
  EXPECT_FALSE(readLog(fresh("good_planar.h5", false)).meta.spatial);
  EXPECT_TRUE(readLog(fresh("good_spatial.h5", true)).meta.spatial);
}

// A spatial chaser without wheels or joints (a bare tumbling body: the torque-free case): every field of width 0 has
// no dataset, and the state still round trips.
TEST(SpatialLog, RoundTripsAStateWithNoWheelsAndNoJoints) {
  test::TempDir dir;
  const auto p = dir.path() / "log.h5";
  LogMeta m = spatialMeta(true, false);
  m.joints = 0;
  m.wheels = 0;
  {
    auto w = openLogWriterProcess(p, m);
    for (int k = 0; k < 3; ++k) {
      w->row({static_cast<double>(k), 0.0});
      w->tick(makeState(k + 0.5, 0, 0, true, false));
      w->frame(k, k + 1, "free space", makeState(k, 0, 0, true, false));
    }
    w->close();
  }
  EXPECT_FALSE(hasDataset(p, "frames/joint_angle_rad"));
  EXPECT_FALSE(hasDataset(p, "frames/link_pose"));
  const RunLog log = readLogProcess(p);
  ASSERT_EQ(log.frames.size(), 3u);
  for (int k = 0; k < 3; ++k) expectSameState(log.frames[static_cast<std::size_t>(k)].spatial_state, makeState(k, 0, 0, true, false));
  ASSERT_EQ(log.spatial_ticks.size(), 3u);
  expectSameState(log.spatial_ticks[2], makeState(2.5, 0, 0, true, false));
}

}  // namespace
}  // namespace ccsim::log
