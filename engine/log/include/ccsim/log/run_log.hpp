#pragma once
// log.h5: the state log every run writes (docs/outputs.md "log.h5"), so that a finished run can be filmed again
// (`ccsim render`) or analysed (h5py, MATLAB) without simulating. HDF5 itself lives in a module (ccsim_log_hdf5,
// loaded with dlopen on first use, like the renderer's) so that commands that never touch a log do not map libhdf5
// and its ~35 libraries (+13 ms and +5.5 MiB a process start here); a run writes its log through a process of its
// own (openLogWriterProcess), so that not even a run maps them.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/spatial.hpp"

namespace ccsim::log {

// The newest format this ccsim reads, and what it writes for a spatial run: version 2 adds the spatial state (the
// `dimension` attribute). A planar run's log is written as version 1, as before, the same bytes.
inline constexpr int kFormatVersion = 2;
inline constexpr int kPlanarFormatVersion = 1;
inline constexpr const char* kFormatName = "ccsim-log";

// A log that cannot be read: missing, truncated, not HDF5, not a ccsim log, a newer format, inconsistent.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a log says about its run.
struct LogMeta {
  std::string ccsim_version;
  std::string scenario_text;     // the effective scenario, as the run's scenario.yaml
  std::string scenario_sha256;   // of scenario_text (hex): `sha256sum scenario.yaml` gives the same
  std::string source_path;       // the scenario file the run was started with
  std::string controller;        // the law's name
  double fps = 0;                // render.fps of the run: the frames' rate
  std::vector<std::string> telemetry_columns;
  std::size_t joints = 0, wheels = 0, panel_nodes = 0;  // the state's dimensions
  // A spatial run's log (the `dimension` attribute "spatial"): its states are plant::SpatialPlantState, with the
  // target's fields when it has a target and the slosh mass's when it has slosh.
  bool spatial = false, has_target = false, has_slosh = false;
  bool ticks = false;            // the log also has the state at every control tick (outputs.log_ticks)
};

// One logged frame: frame k of the run at t = k / fps, the telemetry rows recorded before it (so that a replay feeds
// the live panels exactly what the run did), the caption's phase, the state.
struct LoggedFrame {
  long index = 0;
  std::int64_t telemetry_rows = 0;
  std::string phase;
  plant::PlantState state;                  // a planar run's; of a spatial run's frame, only t_s (its time)
  plant::SpatialPlantState spatial_state;   // a spatial run's (meta.spatial)
  double t_s() const { return state.t_s; }  // the frame's time, whichever the run's dimension
};

struct RunLog {
  LogMeta meta;
  std::vector<LoggedFrame> frames;
  std::vector<std::vector<double>> telemetry;  // rows, in meta.telemetry_columns order
  std::vector<plant::PlantState> ticks;        // empty unless meta.ticks (and a planar run)
  std::vector<plant::SpatialPlantState> spatial_ticks;  // a spatial run's, empty unless meta.ticks
};

class LogWriter {
 public:
  virtual ~LogWriter() = default;
  virtual void frame(long index, std::int64_t telemetry_rows, const std::string& phase, const plant::PlantState& s) = 0;
  virtual void tick(const plant::PlantState& s) = 0;   // ignored unless meta.ticks
  // A spatial run's (meta.spatial): the same calls with its states.
  virtual void frame(long index, std::int64_t telemetry_rows, const std::string& phase,
                     const plant::SpatialPlantState& s) = 0;
  virtual void tick(const plant::SpatialPlantState& s) = 0;
  virtual void row(const std::vector<double>& values) = 0;
  // Flushes what is buffered, marks the log complete and closes it; throws LogError. Without close() (the run
  // failed) the file is left incomplete, and the run's staging directory goes with it.
  virtual void close() = 0;
};

// Throws LogError (also when the module cannot be loaded). `meta` gives the dimensions of every state to come.
std::unique_ptr<LogWriter> openLogWriter(const std::filesystem::path& path, const LogMeta& meta);
// The same writer in a process of its own (ccsim-log-writer): libhdf5 and its ~35 libraries are mapped, and the
// file deflated and written, there, beside the run, which only streams each call into a socket. An error (the module
// missing, the file not creatable, a full disk) is thrown by close() as LogError with the writer's message.
std::unique_ptr<LogWriter> openLogWriterProcess(const std::filesystem::path& path, const LogMeta& meta);
// Reads a whole log; throws LogError naming the file and what is wrong with it.
RunLog readLog(const std::filesystem::path& path);
// The same read in a process of its own (`ccsim-log-writer --read`), the log streamed back: libhdf5 1.10 has bugs
// of its own on crafted files (docs/architecture.md, "Fuzzing"), and a crash of it there is a LogError here ("the
// log reader was killed by signal N") instead of the end of `ccsim render`. What `render` and `montage` use.
RunLog readLogProcess(const std::filesystem::path& path);

// SHA-256 of `data`, as 64 lowercase hex digits (FIPS 180-4).
std::string sha256Hex(const std::string& data);

}  // namespace ccsim::log
