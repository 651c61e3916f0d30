// The run's side of the log writer process (engine/log/src/process_writer.cpp, compiled here against a fake writer,
// CCSIM_LOG_WRITER, a script of tests/log/fake_writers): whatever the writer does, close() never reports a log that
// is not on disk.
#include <gtest/gtest.h>

#include <filesystem>

#include "ccsim/log/run_log.hpp"
#include "test_support.hpp"

using namespace ccsim;

namespace {

log::LogMeta meta() {
  log::LogMeta m;
  m.ccsim_version = "test";
  m.scenario_text = "name: x\n";
  m.scenario_sha256 = log::sha256Hex(m.scenario_text);
  m.controller = "joint_pd";
  m.fps = 30;
  m.telemetry_columns = {"t_s"};
  m.joints = 3;
  m.wheels = 1;
  return m;
}

}  // namespace

// A writer that exits 0 without the file: close() throws a LogError naming the file, so the run fails (exit 1)
// instead of finishing without log.h5.
TEST(LogWriterContract, AWriterThatExitsZeroWithoutTheFileIsAFailure) {
  test::TempDir dir;
  const auto p = dir.path() / "log.h5";
  auto w = log::openLogWriterProcess(p, meta());
  for (int k = 0; k < 100; ++k) w->row({0.01 * k});
  try {
    w->close();
    ADD_FAILURE() << "close() reported success without " << p;
  } catch (const log::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("exited 0 without writing " + p.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(p));
}
