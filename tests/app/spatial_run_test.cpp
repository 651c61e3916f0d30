// `ccsim run` of a spatial system (engine/sim/src/spatial_run.cpp): the spatial plant with its actuators off, its
// state in telemetry.csv and its momentum's and energy's drift in summary.json; what it cannot do yet refused before
// any output exists.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ccsim/json/json.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/log/run_log.hpp"
#include "run_ccsim.hpp"

namespace ccsim::test {
namespace {

namespace fs = std::filesystem;

struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t r, const std::string& name) const { return rows.at(r).at(column.at(name)); }
};

const json::Json& get(const json::Json& j, const char* section, const char* key) {
  const json::Json* a = j.find(section);
  const json::Json* b = a ? a->find(key) : nullptr;
  static const json::Json null;
  return b ? *b : null;
}

Csv readCsv(const fs::path& p) {
  std::istringstream in(readFile(p));
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  for (std::size_t k = 0; std::getline(header, cell, ','); ++k) c.column[cell] = k;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    while (std::getline(fields, cell, ',')) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

// scenarios/spatial/torque_free.yaml (2 s of it): the first row is the state the scenario writes, the momentum and the
// energy stay constant to the plant's first-order drift, and summary.json's maxima are the telemetry's (every tick
// is a row): the summary's largest |Δp| is the largest over the rows, computed here again.
TEST(SpatialRun, TheTorqueFreeScenarioRunsAndItsSummaryIsItsTelemetrys) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const std::string args = "run '" + sourcePath("scenarios/spatial/torque_free.yaml") +
                           "' --quiet --set simulation.duration_s=2 --set outputs.telemetry_every_ticks=1 --out ";
  const auto r = runCcsim(args + "'" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv c = readCsv(out / "telemetry.csv");
  ASSERT_EQ(c.rows.size(), 2000u);  // a row a control tick (1 kHz), t = 0 ... 1.999 s
  EXPECT_NEAR(c.at(0, "base_x_m"), 0.2, 1e-15);
  EXPECT_NEAR(c.at(0, "base_z_m"), 0.3, 1e-15);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()));
  const double sign = c.at(0, "base_qw") * q.w() < 0 ? -1 : 1;  // q and -q are the same attitude
  EXPECT_NEAR(sign * c.at(0, "base_qw"), q.w(), 1e-12);
  EXPECT_NEAR(sign * c.at(0, "base_qz"), q.z(), 1e-12);
  EXPECT_NEAR(c.at(0, "wheel1_rate_radps"), 1146 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.at(0, "q4_rad"), 52 * M_PI / 180, 1e-15);
  EXPECT_NEAR(c.at(0, "target_y_m"), 1.6, 1e-15);
  double max_dp = 0, max_ke = 0;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    double d2 = 0;
    for (const char* a : {"x", "y", "z"}) {
      const std::string col = std::string("momentum_") + a + "_Ns";
      d2 += std::pow(c.at(k, col) - c.at(0, col), 2);
    }
    max_dp = std::max(max_dp, std::sqrt(d2));
    max_ke = std::max(max_ke, std::fabs(c.at(k, "kinetic_energy_J") - c.at(0, "kinetic_energy_J")));
  }
  const json::Json s = json::parse(readFile(out / "summary.json"));
  // The summary also observes the final state (t = 2 s, after the last row): its maximum is at least the rows'.
  EXPECT_GE(get(s, "momentum", "max_linear_drift_Ns").asNumber(), max_dp);
  EXPECT_LE(get(s, "momentum", "max_linear_drift_Ns").asNumber(), max_dp * 1.01 + 1e-12);
  // First order in the step at 1 ms: under 1e-4 of the scale over 2 s (tests/plant measures 1.2e-5 over 10 s).
  EXPECT_LT(get(s, "momentum", "max_rel_drift").asNumber(), 1e-4);
  EXPECT_LT(max_ke / c.at(0, "kinetic_energy_J"), 1e-4);
  EXPECT_EQ(get(s, "system", "dimension").asString(), "spatial");
  EXPECT_EQ(get(s, "controller", "law").asString(), "none");
  // The same scenario, the same bytes.
  const fs::path again = dir.path() / "again";
  ASSERT_EQ(runCcsim(args + "'" + again.string() + "'").exit_code, 0);
  EXPECT_EQ(readFile(out / "telemetry.csv"), readFile(again / "telemetry.csv"));
}

// A law, a sensor model or a plant option that a spatial run does not have yet: each is refused naming the key, exit 1, and
// nothing is written. `law: none` on a planar system is an invalid scenario (exit 3).
TEST(SpatialRun, WhatASpatialRunCannotDoYetIsRefusedBeforeAnyOutput) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const std::string base = "run '" + sourcePath("scenarios/spatial/torque_free.yaml") + "' --quiet --out '" +
                           out.string() + "' ";
  for (const auto& [set, message] : std::vector<std::pair<std::string, std::string>>{
           {"--set controller.law=ccc_robust", "controller.law: ccc_robust does not run a spatial system yet"},
           {"--set system.arm.brakes.enabled=true", "no spatial law commands the joint brakes yet"},
           {"--set controller.law=mbpd --set trajectory.ee_goal_xyz_m=[1,2,3] --set sensors.noise=true "
            "--set sensors.velocity_model=difference",
            "sensors.velocity_model: difference is not modelled for a spatial system yet"}}) {
    const auto r = runCcsim(base + set);
    EXPECT_EQ(r.exit_code, 1) << set << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  // A run's own directory as --out of a run of its scenario.yaml: refused (exit 4), the run left as it was, as for
  // a planar run (a forced run replaces its output directory, and this one holds its input).
  {
    const fs::path previous = dir.path() / "previous";
    ASSERT_EQ(runCcsim(base.substr(0, base.find(" --out ")) + " --set simulation.duration_s=0.01 --out '" +
                       previous.string() + "'").exit_code, 0);
    const std::string before = readFile(previous / "scenario.yaml");
    const auto r = runCcsim("run '" + (previous / "scenario.yaml").string() + "' --quiet --force --out '" +
                            previous.string() + "'");
    EXPECT_EQ(r.exit_code, 4) << r.err;
    EXPECT_EQ(readFile(previous / "scenario.yaml"), before);
  }
  const auto planar = runCcsim("validate '" + sourcePath("scenarios/tests/smoke.yaml") + "' --set controller.law=none");
  EXPECT_EQ(planar.exit_code, 3) << planar.err;
  EXPECT_NE(planar.err.find("controller.law: none (the actuators off) runs spatial systems only so far"),
            std::string::npos) << planar.err;
}

// scenarios/spatial/reach_7dof.yaml: SPART's 7-DoF chaser moves its EE 0.71 m and turns it by ~20° by the spatial
// MBPD, the wheels holding the base, through the spatial sensors (Table III's noise, 17-bit encoders). Measured: the EE
// 0.16 mm and 0.0027° from its goal, the base within 0.078° all run; under ideal sensors 1.7 µm and 0.0009°: what is
// left with noise is the sensors'. The bounds are about 10× those (a regression would cross them; the gripper's
// capture envelope, 1 cm and 10°, is far wider), and the base within a tenth of a degree.
TEST(SpatialRun, Reach7DofReachesItsPoseWithTheBaseAttitudeHeld) {
  TempDir dir;
  for (const char* noise : {"true", "false"}) {
    const fs::path out = dir.path() / (std::string("run_") + noise);
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                            "' --quiet --no-render --set sensors.noise=" + noise + " --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json::Json summary = json::parse(readFile(out / "summary.json"));
    const double position = get(summary, "reach", "final_position_error_m").asNumber();
    const double orientation = get(summary, "reach", "final_orientation_error_deg").asNumber();
    const double attitude = get(summary, "attitude", "max_error_deg").asNumber();
    std::printf("noise %s: EE %.3g m, %.3g deg from its goal; base attitude at most %.3g deg\n", noise, position,
                orientation, attitude);
    EXPECT_LT(position, std::string(noise) == "true" ? 2e-3 : 2e-5);
    EXPECT_LT(orientation, std::string(noise) == "true" ? 0.03 : 0.01);
    EXPECT_LT(attitude, 0.1);
    // The law moved the arm: the path's end is 0.71 m from its start, and the torques are those of a motion.
    const Csv t = readCsv(out / "telemetry.csv");
    EXPECT_GT(get(summary, "torque", "max_joint_Nm").asNumber(), 0.1);
    EXPECT_NEAR(t.at(t.rows.size() - 1, "ee_d_x_m"), 3.224, 1e-9);
    EXPECT_NEAR(t.at(t.rows.size() - 1, "ee_d_z_m"), 2.706, 1e-9);
  }
}

// scenarios/spatial/contact_ccc.yaml: the paper's CCC as written on the 7-joint chaser, its EE arriving square on the
// −z face of a free 16.7 kg cube at the end of a 10 s path. The contact force is the plant's spring-damper, checked
// here from the telemetry alone (every control tick a row): the tip sphere's depth into the face from the EE's and the
// target's poses, δ = r − (p_face − c)·n with c = p_E − r z_E the sphere's centre, its rate by central differences
// (1 ms apart over a 13 ms touch: their error ~(ωh)²/6 of b_e δ̇, 1e-3 of it), F = k_e δ + b_e δ̇ within
// 1e-3 N + 1 %; the force along the face's normal (frictionless: |F × n| ≤ 1e-6 |F|, the plant test's bound; measured
// 3e-8: Bullet's box normal through the target's principal frame and the telemetry's quaternion). As written (no target
// acceleration) the free target is pushed off and the touch ends within 0.1 s (measured 13 ms, 0.14 N at the peak;
// fig5a in the plane: 16 ms, 0.56 N); with target_acceleration: from_force the contact holds to the end of the run
// (0.49 N at the end, against the f_d / 2 = 0.5 N a wall would settle to, point 6). Measured |F − k_e δ − b_e δ̇|:
// 2.3e-5 N and 8.5e-5 N at most.
TEST(SpatialRun, ContactCccTouchesAndItsForceIsTheSpringDampersInThreeD) {
  TempDir dir;
  for (const char* accel : {"none", "from_force"}) {
    const fs::path out = dir.path() / (std::string("run_") + accel);
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/contact_ccc.yaml") +
                            "' --quiet --no-render --set controller.ccc.target_acceleration=" + accel + " --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv t = readCsv(out / "telemetry.csv");
    auto vec = [&](std::size_t i, const std::string& p, const char* unit) {
      return Eigen::Vector3d(t.at(i, p + "_x_" + unit), t.at(i, p + "_y_" + unit), t.at(i, p + "_z_" + unit));
    };
    auto quat = [&](std::size_t i, const std::string& p) {
      return Eigen::Quaterniond(t.at(i, p + "_qw"), t.at(i, p + "_qx"), t.at(i, p + "_qy"), t.at(i, p + "_qz"));
    };
    constexpr double r_tip = 0.01, half = 0.1895, k_e = 1e6, b_e = 100;
    auto depth = [&](std::size_t i) {
      const Eigen::Matrix3d R_T = quat(i, "target").toRotationMatrix(), R_E = quat(i, "ee").toRotationMatrix();
      const Eigen::Vector3d n = R_T.col(2), face = vec(i, "target", "m") - half * n;
      const Eigen::Vector3d c = vec(i, "ee", "m") - r_tip * R_E.col(2);
      return r_tip - (face - c).dot(n);
    };
    const double dt = 1e-3;
    std::size_t first = 0, last = 0, checked = 0;
    double worst = 0, peak = 0;
    for (std::size_t i = 1; i + 1 < t.rows.size(); ++i) {
      const double f = t.at(i, "contact_force_N");
      if (f <= 0) continue;
      if (first == 0) first = i;
      last = i;
      const double d = depth(i), d_dot = (depth(i + 1) - depth(i - 1)) / (2 * dt);
      if (t.at(i - 1, "contact_force_N") > 0 && t.at(i + 1, "contact_force_N") > 0) {  // inside the touch
        EXPECT_NEAR(f, k_e * d + b_e * d_dot, 1e-3 + 0.01 * f) << accel << " t = " << t.at(i, "t_s");
        worst = std::max(worst, std::fabs(f - k_e * d - b_e * d_dot));
        peak = std::max(peak, f);
        ++checked;
      }
      const Eigen::Vector3d F = vec(i, "contact_force", "N"), n = quat(i, "target").toRotationMatrix().col(2);
      EXPECT_LE(F.cross(n).norm(), 1e-6 * F.norm()) << t.at(i, "t_s");
      EXPECT_GT(F.dot(n), 0);  // pressing into the target
      EXPECT_NEAR(t.at(i, "contact_weight"), 1.0, 1e-6);  // the CCC's contact gains
    }
    ASSERT_GT(first, 0u) << accel << ": no touch";
    EXPECT_GT(checked, 5u);
    const double t_first = t.at(first, "t_s"), t_last = t.at(last, "t_s");
    std::printf("%s: touch at %.3f s, last contact %.3f s, peak %.3f N; |F - k_e d - b_e d'| at most %.2e N\n", accel,
                t_first, t_last, peak, worst);
    EXPECT_NEAR(t_first, 9.9, 0.2);  // at the path's end: 1 µm beyond the face
    if (std::string(accel) == "none") {
      EXPECT_LT(t_last - t_first, 0.1);
    } else {
      EXPECT_EQ(last, t.rows.size() - 2);  // in contact to the end
    }
  }
}

// The panel in 3-D through a run (contact_ccc_nonideal.yaml, its first 0.5 s): telemetry.csv carries the tip's
// flatwise and edgewise deflection and its twist, log.h5 the truss's 44 nodes (10 bays, four a station), and `ccsim
// render` of the log films the run's frame byte for byte; the frame shows the panel (it differs from the same run's
// without it). `ccsim validate` refuses (exit 3, naming the key) a normal along the axis, too few bays or too small a
// chord spacing for the truss (ccsim/scenario/panel_truss_limits.hpp), and the planar panel's placement.
TEST(SpatialRun, ThePanelIsRunLoggedAndFilmed) {
  TempDir dir;
  const std::string base = "run '" + sourcePath("scenarios/spatial/contact_ccc_nonideal.yaml") +
                           "' --quiet --set simulation.duration_s=0.5 --set render.fps=4 --set render.width=320 "
                           "--set render.height=180 --set outputs.snapshot_every_frames=1 --set outputs.log=true --out ";
  const fs::path run = dir.path() / "run", rigid = dir.path() / "rigid", again = dir.path() / "again";
  const auto r = runCcsim(base + "'" + run.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = readFile(run / "telemetry.csv").substr(0, readFile(run / "telemetry.csv").find('\n'));
  for (const char* column : {"panel_tip_deflection_m", "panel_tip_edgewise_m", "panel_tip_twist_rad"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  const log::RunLog logged = log::readLog(run / "log.h5");
  EXPECT_EQ(logged.meta.panel_nodes, 44u);
  ASSERT_FALSE(logged.frames.empty());
  EXPECT_EQ(logged.frames.back().spatial_state.panel_nodes_m.size(), 44u);
  ASSERT_EQ(runCcsim("render '" + run.string() + "' --quiet --out '" + again.string() + "'").exit_code, 0);
  ASSERT_EQ(runCcsim(base + "'" + rigid.string() + "' --set system.panel.enabled=false").exit_code, 0);
  for (const char* f : {"snapshots/frame_000000.png", "snapshots/frame_000001.png"}) {
    ASSERT_TRUE(fs::exists(run / f)) << f;
    EXPECT_EQ(readFile(run / f), readFile(again / f)) << f;
    EXPECT_NE(readFile(run / f), readFile(rigid / f)) << f;
  }
  for (const auto& [set, message] : std::vector<std::pair<std::string, std::string>>{
           {"system.spatial.panel.normal=[2,0,0]", "system.spatial.panel.normal: must be normal to system.spatial.panel.axis"},
           {"system.panel.bays=2", "system.panel.bays: a spatial panel of this plate needs more than"},
           {"system.panel.chord_spacing_m=0.002", "system.panel.chord_spacing_m: a spatial panel's chord spacing must lie"},
           {"system.panel.mount_m=[-0.3,0]", "system.panel.mount_m: a spatial panel is placed by system.spatial.panel"}}) {
    const auto bad = runCcsim("validate '" + sourcePath("scenarios/spatial/contact_ccc_nonideal.yaml") + "' --set " + set);
    EXPECT_EQ(bad.exit_code, 3) << set << ": " << bad.err;
    EXPECT_NE(bad.err.find(message), std::string::npos) << bad.err;
  }
}

// A spatial run's film (docs/render.md, "Spatial films"): reach_7dof for 1 s at 5 frames per second, 320 × 180, a
// snapshot every frame and the video; the frames show the stack (bodies over ≥ 2 % of the pixels, not the background
// alone), summary.json counts them, and a second run gives the same snapshot bytes. Fig. 8 is written; plots/ reads the
// planar telemetry's columns: asked for, it is not written, and said so on stderr.
TEST(SpatialRun, AFilmOfTheStackIsDeterministic) {
  TempDir dir;
  const std::string base = "run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                           "' --set simulation.duration_s=1 --set render.fps=5 "
                           "--set render.width=320 --set render.height=180 --set outputs.snapshot_every_frames=1 "
                           "--set outputs.video=true --set outputs.plots=true --out ";
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  const auto r = runCcsim(base + "'" + one.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("telemetry's columns): outputs.plots"), std::string::npos) << r.err;
  ASSERT_EQ(runCcsim(base + "'" + two.string() + "' --quiet").exit_code, 0);
  const json::Json summary = json::parse(readFile(one / "summary.json"));
  EXPECT_EQ(get(summary, "render", "frames").asNumber(), 5);
  EXPECT_GT(fs::file_size(one / "video.mp4"), 1000u);
  EXPECT_FALSE(fs::exists(one / "plots"));
  EXPECT_TRUE(fs::exists(one / "fig8.png"));
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    ASSERT_TRUE(fs::exists(one / "snapshots" / name)) << name;
    EXPECT_EQ(readFile(one / "snapshots" / name), readFile(two / "snapshots" / name)) << name;
    const render::Image img = render::readPng((one / "snapshots" / name).string());
    const std::uint8_t* bg = &img.rgba[img.rgba.size() - 4];  // the bottom-right corner: background
    long other = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
      other += std::abs(img.rgba[i] - bg[0]) + std::abs(img.rgba[i + 1] - bg[1]) + std::abs(img.rgba[i + 2] - bg[2]) > 30;
    EXPECT_GT(static_cast<double>(other), 0.02 * img.width * img.height) << name;
  }
}

// A URDF's mesh visual in the film: SPART's chaser with its base's box replaced by the realistic look's bus mesh
// (assets/meshes/chaser_bus.obj at 7× its size, in its own frame): the run starts (the mesh preloaded), and its frame
// differs from the box's while showing bodies.
TEST(SpatialRun, AUrdfMeshVisualIsFilmed) {
  TempDir dir;
  std::string urdf = readFile(sourcePath("scenarios/spatial/spart_7dof.urdf"));
  const std::string box = "<visual><geometry><box size=\"3.1083 1.6308 1.6308\"/></geometry><material name=\"bus\"/></visual>";
  ASSERT_NE(urdf.find(box), std::string::npos);
  urdf.replace(urdf.find(box), box.size(),
               "<visual><geometry><mesh filename=\"" + sourcePath("assets/meshes/chaser_bus.obj") +
                   "\" scale=\"7 7 7\"/></geometry></visual>");
  const fs::path file = dir.write("spart_mesh.urdf", urdf);
  std::map<std::string, render::Image> frame;
  for (const char* which : {"box", "mesh"}) {
    const fs::path out = dir.path() / which;
    std::string cmd = "run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                      "' --quiet --set simulation.duration_s=0.2 --set render.fps=5 --set render.width=320 "
                      "--set render.height=180 --set outputs.snapshot_every_frames=1 --set outputs.video=false --out '" +
                      out.string() + "'";
    if (std::string(which) == "mesh") cmd += " --set 'system.spatial.urdf.file=" + file.string() + "'";
    const auto r = runCcsim(cmd);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    frame[which] = render::readPng((out / "snapshots" / "frame_000000.png").string());
  }
  EXPECT_NE(frame["box"].rgba, frame["mesh"].rgba);
  const auto& img = frame["mesh"];
  const std::uint8_t* bg = &img.rgba[img.rgba.size() - 4];
  long other = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    other += std::abs(img.rgba[i] - bg[0]) + std::abs(img.rgba[i + 1] - bg[1]) + std::abs(img.rgba[i + 2] - bg[2]) > 30;
  EXPECT_GT(static_cast<double>(other), 0.02 * img.width * img.height);
}

// Drive limits on a spatial run (system.actuators.limits, a wheel's torque limit of 5 mN m on contact_ccc's chaser):
// the wheel saturates, its sat_rw1_torque column says so at every row it did, and summary.json's
// actuators.saturated_ticks.rw1_torque is that column's count (every control tick a row); an unlimited drive never.
TEST(SpatialRun, DriveLimitsAreCountedAsThePlanarRunCountsThem) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/contact_ccc.yaml") +
                          "' --quiet --no-render --set simulation.duration_s=3 --set system.actuators.limits=true "
                          "--set system.spatial.wheels.0.max_torque_Nm=0.005 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv t = readCsv(out / "telemetry.csv");
  double rows = 0, other = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    rows += t.at(i, "sat_rw1_torque");
    other += t.at(i, "sat_rw2_torque") + t.at(i, "sat_tau1");
  }
  const json::Json summary = json::parse(readFile(out / "summary.json"));
  const json::Json* counts = summary.find("actuators") ? summary.find("actuators")->find("saturated_ticks") : nullptr;
  ASSERT_NE(counts, nullptr);
  EXPECT_GT(rows, 100);
  EXPECT_EQ(counts->find("rw1_torque")->asNumber(), rows);
  EXPECT_EQ(other, 0);  // no limit set: never limiting
}

// The attitude rows on the quaternion (the default) and on the paper's ZYX Euler angles, reach_7dof with ideal sensors
// and a goal that turns the EE through −90° of pitch (from −30° to the flipped-over (178.4°, −70°, 5.8°)), where the
// Euler rates' E⁻¹ is singular: on the quaternion the reach is as clean as the regular one (measured: 0.0034° at the
// end, joint torques ≤ 6.8 N m); on the Euler angles the torques spike passing the singularity (82 N m, 100 N m on a
// wheel) and the EE ends ten times farther (0.036°). Asserted: the quaternion's EE within 0.01° and its torque peak at
// most a quarter of the Euler form's.
TEST(SpatialRun, TheQuaternionAttitudeErrorPassesThePitchSingularity) {
  TempDir dir;
  std::map<std::string, std::pair<double, double>> result;  // peak joint torque, final orientation error
  for (const char* mode : {"quaternion", "euler"}) {
    const fs::path out = dir.path() / mode;
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                            "' --quiet --no-render --set sensors.noise=false --set controller.spatial_attitude_error=" +
                            mode + " --set 'trajectory.ee_goal_rpy_deg=[178.4, -70, 5.82]' --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json::Json summary = json::parse(readFile(out / "summary.json"));
    result[mode] = {get(summary, "torque", "max_joint_Nm").asNumber(),
                    get(summary, "reach", "final_orientation_error_deg").asNumber()};
    std::printf("%s: peak joint torque %.3g N m, EE %.3g deg from its goal\n", mode, result[mode].first,
                result[mode].second);
  }
  EXPECT_LT(result["quaternion"].second, 0.01);
  EXPECT_LT(result["quaternion"].first, result["euler"].first / 4);
}

// The spatial impedance law (eqs. 85–90: the contact gains on every coordinate, the force fed back) on contact_ccc's
// approach: it touches the face at the path's end; it has no blending and no desired force (w2 and |F_des| stay 0).
TEST(SpatialRun, TheSpatialImpedanceLawTouchesTheTarget) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/contact_ccc.yaml") +
                          "' --quiet --no-render --set controller.law=impedance --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv t = readCsv(out / "telemetry.csv");
  double peak = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    peak = std::max(peak, t.at(i, "contact_force_N"));
    EXPECT_EQ(t.at(i, "contact_weight"), 0.0);
    EXPECT_EQ(t.at(i, "desired_force_N"), 0.0);
  }
  EXPECT_GT(peak, 0.0);
  std::printf("impedance: peak contact force %.3g N\n", peak);
}

// The spatial estimator (controller.estimator.type: kalman) on reach_7dof with Table III's own 500-count encoders
// (0.003 rad: 0.024 rad/s of first-difference noise on every joint rate): its joint filters take the rates from the
// encoders' angles and the model's predicted accelerations, so the torques carry less noise (median of the largest
// joint torque each tick: measured 10.1 → 1.8 N m; at least 3× less asserted) and the EE holds nearer its goal (the rms
// of its true distance over the last 5 s, 15–20 s: 6.6 → 1.0 mm; at least 3× nearer asserted; a single instant's is
// noise's draw). The estimator must be better than no estimator by a margin that noise of one seed cannot close.
TEST(SpatialRun, TheSpatialEstimatorTakesTheEncodersNoiseOutOfTheTorques) {
  TempDir dir;
  std::map<std::string, std::pair<double, double>> result;  // median joint torque, rms EE error over the last 5 s
  for (const char* est : {"none", "kalman"}) {
    const fs::path out = dir.path() / est;
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                            "' --quiet --no-render --set sensors.encoder_resolution_rad=0.003 "
                            "--set outputs.telemetry_every_ticks=1 --set controller.estimator.type=" + est + " --out '" +
                            out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv t = readCsv(out / "telemetry.csv");
    std::vector<double> peak;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      double m = 0;
      for (int j = 1; j <= 7; ++j) m = std::max(m, std::fabs(t.at(i, "tau" + std::to_string(j) + "_Nm")));
      peak.push_back(m);
    }
    std::nth_element(peak.begin(), peak.begin() + static_cast<long>(peak.size() / 2), peak.end());
    double sum = 0;
    int late = 0;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      if (t.at(i, "t_s") < 15) continue;
      sum += std::pow(t.at(i, "ee_x_m") - 3.224, 2) + std::pow(t.at(i, "ee_y_m") - 0.473, 2) +
             std::pow(t.at(i, "ee_z_m") - 2.706, 2);
      ++late;
    }
    result[est] = {peak[peak.size() / 2], std::sqrt(sum / late)};
    std::printf("estimator %s: median joint torque %.3g N m, EE %.3g m from its goal (rms, 15-20 s)\n", est,
                result[est].first, result[est].second);
  }
  EXPECT_LT(result["kalman"].first, result["none"].first / 3);
  EXPECT_LT(result["kalman"].second, result["none"].second / 3);
}

}  // namespace
}  // namespace ccsim::test

namespace ccsim::test {
namespace {

// joint_pd on the spatial 7-joint chaser (docs/control.md, "Spatial joint PD"), ideal sensors. The joints held where
// they start (all 0) and the base set turning at ω0 = (0.2, −0.3, 0.4) °/s (world axes): the attitude loop (ω_n =
// 0.6 rad/s, ζ = 1) on the inertia the base shows to its wheels (the arm locked, the wheels free) is the critically
// damped e(t) = ω0 t e^{−ω_n t} about the world axes, peaking at 1/ω_n. The arm is held by its joint PD, not rigid:
// the response departs from the locked body's by 2.6 % of the peak at the joints' ω_n = 4 rad/s and 0.23 % at 20
// (measured; 0.30 % at 20 when the gains took the wheels' spin inertia as the base's), so the test stiffens the joints
// to 20 rad/s and bounds the departure at 1 %.
TEST(SpatialRun, JointPdHoldsTheAttitudeAsTheCriticallyDampedLoopItIs) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/spatial_7joint.yaml") +
                          "' --quiet --no-render --set controller.law=joint_pd --set 'trajectory.joint_goal_deg=[0,0,0,0,0,0,0]' "
                          "--set simulation.duration_s=10 --set outputs.log=false --set conditions.ideal=true "
                          "--set 'system.spatial.initial.base_angular_velocity_dps=[0.2,-0.3,0.4]' "
                          "--set outputs.telemetry_every_ticks=10 --set controller.joint_pd.natural_frequency_radps=20 "
                          "--out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv t = readCsv(out / "telemetry.csv");
  const double kDeg = M_PI / 180, wn = 0.6;
  const Eigen::Vector3d w0 = Eigen::Vector3d(0.2, -0.3, 0.4) * kDeg;
  const double peak = w0.norm() / (wn * std::exp(1.0));
  double worst = 0, q_max = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double time = t.at(i, "t_s");
    const Eigen::Vector3d e(t.at(i, "e_base_x_rad"), t.at(i, "e_base_y_rad"), t.at(i, "e_base_z_rad"));
    worst = std::max(worst, (e - w0 * time * std::exp(-wn * time)).norm());
    for (int j = 1; j <= 7; ++j) q_max = std::max(q_max, std::fabs(t.at(i, "q" + std::to_string(j) + "_rad")));
  }
  EXPECT_LT(worst, 0.01 * peak) << "departure " << worst / peak << " of the peak " << peak;
  RecordProperty("departure_of_the_peak", std::to_string(worst / peak));
  EXPECT_LT(q_max, 1e-3);  // the joints stay where they are held
}

// The joints driven 20° to 60° along a 5 s quintic and held 15 s more: each ends within 0.01° of its goal (measured
// 0.0009°); the arm's swing turns the base (its attitude loop at the paper's 0.6 rad/s is slow against a 5 s swing:
// 4.98° at worst, measured), which the loop takes back to within 0.6° by the end (measured 0.063°). A goal of the
// planar arm's size, or wheels that cannot hold a 3-D attitude, make an invalid scenario.
TEST(SpatialRun, JointPdTakesTheJointsToTheirGoal) {
  TempDir dir;
  const fs::path out = dir.path() / "run";
  const std::string base = "run '" + sourcePath("scenarios/tests/spatial_7joint.yaml") +
                           "' --quiet --no-render --set controller.law=joint_pd --set trajectory.duration_s=5 "
                           "--set simulation.duration_s=20 --set outputs.log=false --set conditions.ideal=true ";
  const auto r = runCcsim(base + "--set 'trajectory.joint_goal_deg=[30,40,-20,60,10,-30,20]' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Json summary = json::parse(readFile(out / "summary.json"));
  EXPECT_LT(get(summary, "joints", "final_error_deg").asNumber(), 0.01);
  EXPECT_LT(get(summary, "attitude", "final_error_deg").asNumber(), 0.6);
  RecordProperty("attitude_max_error_deg", std::to_string(get(summary, "attitude", "max_error_deg").asNumber()));
  RecordProperty("joints_final_error_deg", std::to_string(get(summary, "joints", "final_error_deg").asNumber()));
  const auto bad = runCcsim(base + "--set 'trajectory.joint_goal_deg=[30,40,-20]' --out '" + (dir.path() / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
  EXPECT_NE(bad.err.find("trajectory.joint_goal_deg: expected one angle per joint of system.spatial (7), got 3"),
            std::string::npos)
      << bad.err;
  // One wheel (Table I as spatial) cannot hold a 3-D attitude: joint_pd there is an invalid scenario too.
  const auto one_wheel = runCcsim("validate '" + sourcePath("scenarios/tests/table1_spatial.yaml") +
                                  "' --set controller.law=joint_pd");
  EXPECT_EQ(one_wheel.exit_code, 3) << one_wheel.err;
  EXPECT_NE(one_wheel.err.find("whose axes must span three directions (system.spatial.wheels: 1 wheel does not)"),
            std::string::npos)
      << one_wheel.err;
}

}  // namespace
}  // namespace ccsim::test
