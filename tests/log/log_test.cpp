// log.h5 (engine/log): the SHA-256 against FIPS 180-4's examples, the state round trip bit for bit, determinism,
// and the refusal of what is not a complete ccsim log of a version this ccsim reads.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "ccsim/log/run_log.hpp"
#include "test_support.hpp"

namespace ccsim::log {
namespace {

TEST(Sha256, MatchesThePublishedExamples) {
  // FIPS 180-4 / NIST CSRC examples: one block, two blocks (the padding spills), a million a's.
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// A state whose every field has a distinct value (from `seed`), so that a field written to the wrong place shows.
plant::PlantState makeState(double seed, std::size_t joints, std::size_t wheels, std::size_t nodes) {
  double v = seed;
  auto next = [&v] { return v += 0.0123456789; };
  plant::PlantState s;
  s.t_s = seed;
  s.base = {{next(), next()}, next()};
  s.base_velocity_mps = {next(), next()};
  s.base_rate_radps = next();
  for (std::size_t i = 0; i < wheels; ++i) {
    s.wheel_angle_rad.push_back(next());
    s.wheel_rate_radps.push_back(next());
  }
  for (std::size_t i = 0; i < joints; ++i) {
    s.joint_angle_rad.push_back(next());
    s.joint_rate_radps.push_back(next());
    s.link_com.push_back({{next(), next()}, next()});
  }
  s.ee = {{next(), next()}, next()};
  s.target = {{next(), next()}, next()};
  s.target_velocity_mps = {next(), next()};
  s.target_rate_radps = next();
  s.contact_force_N = next();
  s.contact_force_W_N = {next(), next()};
  s.contact_point_W_m = seed > 1 ? std::array<double, 2>{next(), next()} : std::array<double, 2>{NAN, NAN};
  for (std::size_t i = 0; i < nodes; ++i) s.panel_nodes_m.push_back({next(), next()});
  s.panel_tip_deflection_m = next();
  s.slosh_displacement_m = {next(), next()};
  s.slosh_velocity_mps = {next(), next()};
  s.gripper_state = static_cast<int>(seed) % 4;
  s.gripper_closure = next();
  s.grasp_time_s = next();
  s.grasp_force_W_N = {next(), next()};
  s.grasp_torque_Nm = next();
  s.momentum_Ns = {next(), next()};
  s.angular_momentum_z_Nms = next();
  s.momentum_scale_Ns = next();
  s.angular_momentum_scale_Nms = next();
  return s;
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }  // bit for bit (NaN included)

void expectSameState(const plant::PlantState& a, const plant::PlantState& b) {
  EXPECT_TRUE(same(a.t_s, b.t_s));
  EXPECT_TRUE(same(a.base.position_m[1], b.base.position_m[1]));
  EXPECT_TRUE(same(a.base.angle_rad, b.base.angle_rad));
  EXPECT_TRUE(same(a.base_velocity_mps[1], b.base_velocity_mps[1]));
  EXPECT_TRUE(same(a.base_rate_radps, b.base_rate_radps));
  EXPECT_EQ(a.wheel_angle_rad, b.wheel_angle_rad);
  EXPECT_EQ(a.wheel_rate_radps, b.wheel_rate_radps);
  EXPECT_EQ(a.joint_angle_rad, b.joint_angle_rad);
  EXPECT_EQ(a.joint_rate_radps, b.joint_rate_radps);
  ASSERT_EQ(a.link_com.size(), b.link_com.size());
  for (std::size_t i = 0; i < a.link_com.size(); ++i) {
    EXPECT_TRUE(same(a.link_com[i].position_m[0], b.link_com[i].position_m[0]));
    EXPECT_TRUE(same(a.link_com[i].angle_rad, b.link_com[i].angle_rad));
  }
  EXPECT_TRUE(same(a.ee.position_m[0], b.ee.position_m[0]));
  EXPECT_TRUE(same(a.target.angle_rad, b.target.angle_rad));
  EXPECT_TRUE(same(a.target_velocity_mps[0], b.target_velocity_mps[0]));
  EXPECT_TRUE(same(a.target_rate_radps, b.target_rate_radps));
  EXPECT_TRUE(same(a.contact_force_N, b.contact_force_N));
  EXPECT_TRUE(same(a.contact_force_W_N[1], b.contact_force_W_N[1]));
  EXPECT_TRUE(same(a.contact_point_W_m[0], b.contact_point_W_m[0]));
  EXPECT_TRUE(same(a.contact_point_W_m[1], b.contact_point_W_m[1]));
  EXPECT_EQ(a.panel_nodes_m, b.panel_nodes_m);
  EXPECT_TRUE(same(a.panel_tip_deflection_m, b.panel_tip_deflection_m));
  EXPECT_TRUE(same(a.slosh_displacement_m[1], b.slosh_displacement_m[1]));
  EXPECT_TRUE(same(a.slosh_velocity_mps[0], b.slosh_velocity_mps[0]));
  EXPECT_EQ(a.gripper_state, b.gripper_state);
  EXPECT_TRUE(same(a.gripper_closure, b.gripper_closure));
  EXPECT_TRUE(same(a.grasp_time_s, b.grasp_time_s));
  EXPECT_TRUE(same(a.grasp_force_W_N[1], b.grasp_force_W_N[1]));
  EXPECT_TRUE(same(a.grasp_torque_Nm, b.grasp_torque_Nm));
  EXPECT_TRUE(same(a.momentum_Ns[1], b.momentum_Ns[1]));
  EXPECT_TRUE(same(a.angular_momentum_z_Nms, b.angular_momentum_z_Nms));
  EXPECT_TRUE(same(a.momentum_scale_Ns, b.momentum_scale_Ns));
  EXPECT_TRUE(same(a.angular_momentum_scale_Nms, b.angular_momentum_scale_Nms));
}

LogMeta makeMeta(bool ticks) {
  LogMeta m;
  m.ccsim_version = "9.9.9";
  m.scenario_text = "name: x\n# ünïcode\n";
  m.scenario_sha256 = sha256Hex(m.scenario_text);
  m.source_path = "scenarios/x.yaml";
  m.controller = "ccc";
  m.fps = 30;
  m.telemetry_columns = {"t_s", "phase", "contact_force_N"};
  m.joints = 3;
  m.wheels = 1;
  m.panel_nodes = 22;
  m.ticks = ticks;
  return m;
}

// Writes `frames` frames (more than a chunk when large), 3 telemetry rows a frame, and a tick a telemetry row.
void writeLog(const std::filesystem::path& p, const LogMeta& m, int frames, bool process = false) {
  auto w = process ? openLogWriterProcess(p, m) : openLogWriter(p, m);
  for (int k = 0; k < frames; ++k) {
    for (int r = 0; r < 3; ++r) {
      w->row({k + r / 3.0, k % 2 == 0 ? 0.0 : 1.0, NAN});
      w->tick(makeState(k + r / 3.0 + 0.5, m.joints, m.wheels, m.panel_nodes));
    }
    w->frame(k, 3 * k, k < frames / 2 ? "free-space motion" : "holding", makeState(k, m.joints, m.wheels, m.panel_nodes));
  }
  w->close();
}

TEST(Log, RoundTripsEveryFieldBitForBit) {
  test::TempDir dir;
  const auto p = dir.path() / "log.h5";
  const LogMeta m = makeMeta(true);
  const int frames = 600;  // over several chunks (64 samples; telemetry: 512 rows)
  writeLog(p, m, frames);
  const RunLog log = readLog(p);
  EXPECT_EQ(log.meta.ccsim_version, m.ccsim_version);
  EXPECT_EQ(log.meta.scenario_text, m.scenario_text);
  EXPECT_EQ(log.meta.scenario_sha256, m.scenario_sha256);
  EXPECT_EQ(log.meta.source_path, m.source_path);
  EXPECT_EQ(log.meta.controller, "ccc");
  EXPECT_EQ(log.meta.fps, 30.0);
  EXPECT_EQ(log.meta.telemetry_columns, m.telemetry_columns);
  EXPECT_EQ(log.meta.panel_nodes, 22u);
  ASSERT_EQ(log.frames.size(), static_cast<std::size_t>(frames));
  ASSERT_EQ(log.telemetry.size(), static_cast<std::size_t>(3 * frames));
  ASSERT_EQ(log.ticks.size(), static_cast<std::size_t>(3 * frames));
  for (int k : {0, 1, 255, 256, 299, 300, 599}) {
    SCOPED_TRACE(k);
    const auto& f = log.frames[static_cast<std::size_t>(k)];
    EXPECT_EQ(f.index, k);
    EXPECT_EQ(f.telemetry_rows, 3 * k);
    EXPECT_EQ(f.phase, k < frames / 2 ? "free-space motion" : "holding");
    expectSameState(f.state, makeState(k, 3, 1, 22));
    expectSameState(log.ticks[static_cast<std::size_t>(3 * k + 2)], makeState(k + 2 / 3.0 + 0.5, 3, 1, 22));
    EXPECT_TRUE(same(log.telemetry[static_cast<std::size_t>(3 * k + 1)][0], k + 1 / 3.0));
    EXPECT_TRUE(std::isnan(log.telemetry[static_cast<std::size_t>(3 * k)][2]));
  }
}

// The log read in the reader process (`ccsim-log-writer --read`, what render and montage use) is the log read here,
// every field bit for bit; a refusal comes back as the reader's own message.
TEST(Log, TheReaderProcessGivesTheSameLog) {
  test::TempDir dir;
  const auto p = dir.path() / "log.h5";
  writeLog(p, makeMeta(true), 300);
  const RunLog here = readLog(p), there = readLogProcess(p);
  EXPECT_EQ(there.meta.ccsim_version, here.meta.ccsim_version);
  EXPECT_EQ(there.meta.scenario_text, here.meta.scenario_text);
  EXPECT_EQ(there.meta.scenario_sha256, here.meta.scenario_sha256);
  EXPECT_EQ(there.meta.source_path, here.meta.source_path);
  EXPECT_EQ(there.meta.controller, here.meta.controller);
  EXPECT_EQ(there.meta.wheels, here.meta.wheels);
  EXPECT_EQ(there.meta.telemetry_columns, here.meta.telemetry_columns);
  EXPECT_EQ(there.meta.fps, here.meta.fps);
  EXPECT_EQ(there.meta.joints, here.meta.joints);
  EXPECT_EQ(there.meta.panel_nodes, here.meta.panel_nodes);
  EXPECT_EQ(there.meta.ticks, here.meta.ticks);
  ASSERT_EQ(there.frames.size(), here.frames.size());
  for (std::size_t k = 0; k < here.frames.size(); ++k) {
    EXPECT_EQ(there.frames[k].index, here.frames[k].index);
    EXPECT_EQ(there.frames[k].telemetry_rows, here.frames[k].telemetry_rows);
    EXPECT_EQ(there.frames[k].phase, here.frames[k].phase);
    expectSameState(there.frames[k].state, here.frames[k].state);
  }
  ASSERT_EQ(there.telemetry.size(), here.telemetry.size());
  for (std::size_t r = 0; r < here.telemetry.size(); ++r)
    for (std::size_t c = 0; c < here.telemetry[r].size(); ++c)
      EXPECT_TRUE(same(there.telemetry[r][c], here.telemetry[r][c])) << r << " " << c;
  ASSERT_EQ(there.ticks.size(), here.ticks.size());
  for (std::size_t k = 0; k < here.ticks.size(); ++k) expectSameState(there.ticks[k], here.ticks[k]);
  const auto missing = dir.path() / "missing.h5";
  try {
    readLogProcess(missing);
    ADD_FAILURE() << "read " << missing;
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string() + ": no such file"), std::string::npos) << e.what();
  }
}

// log_fuzz's crafted log on which libhdf5 1.10.8 divides by zero inside H5Dopen2 (SIGFPE in H5D__chunk_set_info, a
// zero chunk dimension), before the reader can check anything: read as render reads it, it is a LogError naming
// the signal, and this process goes on.
TEST(Log, ACrashOfLibhdf5InTheReaderProcessIsALogError) {
  const std::filesystem::path p = std::string(CCSIM_SOURCE_DIR) + "/tests/fuzz/corpus/log/hdf5-open-sigfpe.h5";
  try {
    (void)readLogProcess(p);
    ADD_FAILURE() << "read " << p;
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ": the log reader was killed by signal 8"), std::string::npos)
        << e.what();
  }
}

TEST(Log, TheSameLogIsTheSameBytes) {
  test::TempDir dir;
  writeLog(dir.path() / "a.h5", makeMeta(false), 40);
  writeLog(dir.path() / "b.h5", makeMeta(false), 40);
  EXPECT_EQ(test::readFile(dir.path() / "a.h5"), test::readFile(dir.path() / "b.h5"));
}

void expectRefused(const std::filesystem::path& p, const std::string& why) {
  try {
    readLog(p);
    ADD_FAILURE() << "read " << p;
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

// A file the HDF5 library writes directly: `version` < 0 writes no format attribute at all.
void writeForeign(const std::filesystem::path& p, int version) {
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  if (version >= 0) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, 9);
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, "ccsim-log");
    H5Aclose(a);
    const hid_t v = H5Acreate2(f, "format_version", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(v, H5T_NATIVE_INT, &version);
    H5Aclose(v);
    H5Sclose(sp);
    H5Tclose(t);
  }
  H5Fclose(f);
}

TEST(Log, RefusesWhatIsNotACompleteLogItReads) {
  test::TempDir dir;
  const auto good = dir.path() / "good.h5";
  writeLog(good, makeMeta(false), 300);
  const std::string bytes = test::readFile(good);

  expectRefused(dir.path() / "missing.h5", "no such file");
  expectRefused(dir.path(), "not a regular file");
  const auto text = dir.write("text.h5", "name: not a log\n");
  expectRefused(text, "not an HDF5 file");
  for (const std::size_t keep : {bytes.size() / 2, bytes.size() - 100, std::size_t{600}}) {
    const auto cut = dir.path() / ("cut" + std::to_string(keep) + ".h5");
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    try {
      readLog(cut);
      ADD_FAILURE() << "read a truncated log of " << keep << " bytes";
    } catch (const LogError& e) {
      EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
  const auto foreign = dir.path() / "foreign.h5";
  writeForeign(foreign, -1);
  expectRefused(foreign, "not a ccsim log");
  const auto newer = dir.path() / "newer.h5";
  writeForeign(newer, kFormatVersion + 1);
  expectRefused(newer, "newer than this ccsim reads");
  // A writer never closed (its run failed): no `complete` mark.
  const auto open = dir.path() / "open.h5";
  {
    auto w = openLogWriter(open, makeMeta(false));
    w->row({0, 0, 0});
    w->frame(0, 0, "waiting", makeState(0, 3, 1, 22));
  }
  expectRefused(open, "incomplete log");
  // An edited scenario: the hash says so.
  LogMeta edited = makeMeta(false);
  edited.scenario_sha256 = sha256Hex("something else");
  writeLog(dir.path() / "edited.h5", edited, 2);
  expectRefused(dir.path() / "edited.h5", "hash does not match");
}

// Rewrites a numeric attribute of the file's root in place (as a crafted log would carry it).
void setRootAttribute(const std::filesystem::path& p, const char* name, double value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const hid_t t = H5Aget_type(a);
  if (H5Tget_class(t) == H5T_FLOAT) {
    H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  } else {
    const long long v = static_cast<long long>(value);
    H5Awrite(a, H5T_NATIVE_LLONG, &v);
  }
  H5Tclose(t);
  H5Aclose(a);
  H5Fclose(f);
}

// Every dataset of group `group` extended to `rows` samples, nothing written into the new rows.
void extendGroup(const std::filesystem::path& p, const char* group, hsize_t rows) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  hsize_t n = 0;
  H5Gget_num_objs(g, &n);
  for (hsize_t i = 0; i < n; ++i) {
    char name[256];
    H5Gget_objname_by_idx(g, i, name, sizeof name);
    const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
    const hid_t sp = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(sp, dims, nullptr);
    dims[0] = rows;
    H5Dset_extent(d, dims);
    (void)rank;
    H5Sclose(sp);
    H5Dclose(d);
  }
  H5Gclose(g);
  H5Fclose(f);
}

// What a crafted log may declare is bounded before it is believed: a frame rate of 0, NaN, −30 or inf, a negative
// or repeated frame index, and frame datasets declaring 2^24 rows with nothing written (a 217 KB file that would grow
// an unchecked reader to 5.9 GB) are each refused with what is wrong; 2^30 declared rows are past the documented limit.
TEST(Log, RefusesWhatACraftedLogDeclaresBeyondWhatItHolds) {
  test::TempDir dir;
  const auto good = dir.path() / "good.h5";
  writeLog(good, makeMeta(false), 30);
  ASSERT_NO_THROW(readLog(good));
  int k = 0;
  for (const double fps : {0.0, std::nan(""), -30.0, HUGE_VAL}) {
    const auto p = dir.path() / ("fps" + std::to_string(k++) + ".h5");
    std::filesystem::copy_file(good, p);
    setRootAttribute(p, "fps", fps);
    expectRefused(p, "attribute fps is not a frame rate");
  }
  {
    const auto p = dir.path() / "index.h5";
    std::filesystem::copy_file(good, p);
    const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "frames/frame", H5P_DEFAULT);
    std::vector<long long> index(30);
    H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, index.data());
    index[3] = -5;
    H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, index.data());
    H5Dclose(d);
    H5Fclose(f);
    expectRefused(p, "frames/frame -5 is not an index");
  }
  for (const hsize_t rows : {hsize_t{1} << 24, hsize_t{1} << 30}) {
    const auto p = dir.path() / ("rows" + std::to_string(rows) + ".h5");
    std::filesystem::copy_file(good, p);
    extendGroup(p, "frames", rows);
    expectRefused(p, rows > (hsize_t{1} << 27) ? "more than a log holds" : "but the file stores");
  }
}

// frames/t_s of `p` replaced by a dataset of the same values stored otherwise: `contiguous` (no chunks, no filters), or
// chunked and deflated but of `file_type`.
void replaceTimes(const std::filesystem::path& p, bool contiguous, hid_t file_type) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "frames/t_s", H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> t(n);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Dclose(d);
  H5Ldelete(f, "frames/t_s", H5P_DEFAULT);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (!contiguous) {
    const hsize_t chunk = 64;
    H5Pset_chunk(dcpl, 1, &chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, 1);
  }
  const hid_t fixed = H5Screate_simple(1, &n, nullptr);  // a contiguous dataset cannot grow: a fixed extent
  const hid_t nd = H5Dcreate2(f, "frames/t_s", file_type, contiguous ? fixed : space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Sclose(fixed);
  H5Dwrite(nd, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Dclose(nd);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);
}

// A dataset is read only as the writer stores it: chunks of at most 512 samples, shuffled and deflated, of the exact
// file type. libhdf5 1.10.8 crashed (SEGV in H5Dread) on a crafted type and allocated gigabytes for a crafted chunk
// (log_fuzz; the reproducers are in tests/fuzz/corpus/log/ and the replay test reads them); the same values stored
// contiguously, or as 32-bit floats, are refused before libhdf5 reads them.
TEST(Log, ReadsADatasetOnlyAsTheWriterStoresIt) {
  test::TempDir dir;
  const auto good = dir.path() / "good.h5";
  writeLog(good, makeMeta(false), 30);
  const auto contiguous = dir.path() / "contiguous.h5", single = dir.path() / "single.h5";
  std::filesystem::copy_file(good, contiguous);
  std::filesystem::copy_file(good, single);
  replaceTimes(contiguous, true, H5T_IEEE_F64LE);
  expectRefused(contiguous, "frames/t_s is not stored as ccsim writes it");
  replaceTimes(single, false, H5T_IEEE_F32LE);
  expectRefused(single, "frames/t_s has the wrong type");
  // The same replacement with the writer's storage and type reads back: the checks refuse the crafting, not the act.
  const auto same = dir.path() / "same.h5";
  std::filesystem::copy_file(good, same);
  replaceTimes(same, false, H5T_IEEE_F64LE);
  EXPECT_NO_THROW(readLog(same));
}

// The writer in a process of its own (what `ccsim run` uses: the calls streamed through a socket to ccsim-log-writer)
// writes the same bytes as the direct one.
TEST(Log, TheWriterProcessWritesTheSameBytes) {
  test::TempDir dir;
  writeLog(dir.path() / "direct.h5", makeMeta(true), 300);
  writeLog(dir.path() / "process.h5", makeMeta(true), 300, true);
  EXPECT_EQ(test::readFile(dir.path() / "direct.h5"), test::readFile(dir.path() / "process.h5"));
  // Closed at once: still a complete, empty log.
  {
    auto w = openLogWriterProcess(dir.path() / "empty.h5", makeMeta(false));
    w->close();
  }
  EXPECT_EQ(readLog(dir.path() / "empty.h5").frames.size(), 0u);
}

// An error in the writer process is thrown by close() as a LogError with its message; the file that was there is
// untouched. Without close() (the run failed), the writer ends with its input and leaves no complete log.
TEST(Log, TheWriterProcessesErrorIsThrownByClose) {
  test::TempDir dir;
  const auto p = dir.write("log.h5", "precious");
  auto w = openLogWriterProcess(p, makeMeta(false));
  try {
    w->row({0.0, 0.0, 0.0});
    w->close();
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::readFile(p), "precious");
  {
    auto unfinished = openLogWriterProcess(dir.path() / "unfinished.h5", makeMeta(false));
    unfinished->row({1.0, 0.0, 0.0});
  }
  EXPECT_THROW(readLog(dir.path() / "unfinished.h5"), LogError);  // absent, or refused as incomplete
}

TEST(Log, AWriterDoesNotReplaceAFile) {
  test::TempDir dir;
  const auto p = dir.write("log.h5", "precious");
  EXPECT_THROW(openLogWriter(p, makeMeta(false)), LogError);
  EXPECT_EQ(test::readFile(p), "precious");
}

}  // namespace
}  // namespace ccsim::log
