// log.h5 with the HDF5 C library: the ccsim_log_hdf5 module (run_log.hpp says why a module). Layout, version 1 for a
// planar run, 2 for a spatial one (docs/outputs.md "log.h5"):
//   /                 attributes format = "ccsim-log", format_version, ccsim_version, scenario_sha256, source_path,
//                     controller, fps, joints, wheels, panel_nodes, ticks, complete (1 once closed); version 2 adds
//                     dimension ("spatial"), target and slosh (1: the state has that part)
//   /scenario         the effective scenario text (string)
//   /frames/<field>   the state at every frame (render.fps), [frames] or [frames, width] doubles (state_fields.hpp),
//                     with frame, telemetry_rows (int64) and phase (int8, labels in its attribute)
//   /ticks/<field>    the same at every control tick (outputs.log_ticks)
//   /telemetry/<col>  every telemetry.csv column, [rows] doubles; attribute `columns` gives their order
// Every dataset is chunked, shuffled and deflated; no object records a time, so a run's log is the same bytes
// every time.
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>

#include "ccsim/log/run_log.hpp"
#include "state_fields.hpp"

namespace ccsim::log {
namespace {
namespace fs = std::filesystem;
using detail::Dims;

// Small chunks: the log is written beside the run (openLogWriterProcess), and chunks deflated as they fill overlap
// the simulation where big ones were left to close(), which the run waits for (the file 1 % larger).
constexpr hsize_t kStateChunk = 64;        // samples per chunk of a state dataset
constexpr hsize_t kTelemetryChunk = 512;   // rows per chunk of a telemetry column
// The reader's bounds on what a log may declare (docs/outputs.md, "log.h5"): samples per dataset (2^27: a 37 h run
// logged at every 1 ms tick), the frame rate, the frame index; and the most a stored byte may stand for (deflate's
// limit is ~1032:1) with a slack for the smallest datasets.
constexpr hsize_t kMaxSamples = hsize_t{1} << 27;
constexpr double kMaxFps = 10000;
constexpr std::int64_t kMaxFrameIndex = 1000000000;
constexpr double kMaxCompression = 1100;
constexpr double kStorageSlack_bytes = 65536;
constexpr unsigned kDeflateLevel = 4;

void quietErrors() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as LogError, not printed by the library
    return true;
  }();
  (void)once;
}

// An HDF5 identifier closed with its own close function.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  ~Id() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw LogError(path.string() + ": " + what);
}
void check(herr_t rc, const fs::path& path, const std::string& what) {
  if (rc < 0) fail(path, "cannot " + what);
}

Id stringType(std::size_t size) {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), std::max<std::size_t>(1, size));
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

// ---- writing ----------------------------------------------------------------------------------------------------

void writeStringAttribute(hid_t obj, const char* name, const std::string& value, const fs::path& path) {
  const Id type = stringType(value.size());
  const Id space(H5Screate(H5S_SCALAR), H5Sclose);
  const Id attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) fail(path, std::string("cannot create attribute ") + name);
  std::string padded = value;
  if (padded.empty()) padded.push_back('\0');
  check(H5Awrite(attr.get(), type.get(), padded.data()), path, std::string("write attribute ") + name);
}

template <typename T>
void writeNumberAttribute(hid_t obj, const char* name, T value, hid_t file_type, hid_t mem_type, const fs::path& path) {
  const Id space(H5Screate(H5S_SCALAR), H5Sclose);
  const Id attr(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) fail(path, std::string("cannot create attribute ") + name);
  check(H5Awrite(attr.get(), mem_type, &value), path, std::string("write attribute ") + name);
}

Id objectCreation(hid_t cls) {
  Id p(H5Pcreate(cls), H5Pclose);
  H5Pset_obj_track_times(p.get(), false);
  return p;
}

Id makeGroup(hid_t parent, const char* name, const fs::path& path) {
  const Id gcpl = objectCreation(H5P_GROUP_CREATE);
  Id g(H5Gcreate2(parent, name, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(path, std::string("cannot create group ") + name);
  return g;
}

// A dataset of `width` values a sample (width 1: one dimension) that grows by appended samples, buffered a chunk
// at a time.
class Appender {
 public:
  Appender(hid_t group, const std::string& name, hsize_t width, hid_t file_type, hid_t mem_type, std::size_t elem,
           hsize_t chunk, const std::string& unit, const fs::path& path)
      : width_(width), mem_type_(mem_type), elem_(elem), chunk_(chunk), path_(path), name_(name) {
    const int rank = width == 1 ? 1 : 2;
    const hsize_t dims[2] = {0, width}, max[2] = {H5S_UNLIMITED, width}, chunks[2] = {chunk, width};
    const Id space(H5Screate_simple(rank, dims, max), H5Sclose);
    const Id dcpl = objectCreation(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl.get(), rank, chunks);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), kDeflateLevel);
    // No chunk cache: whole chunks are written at once from the buffer below (HDF5's default 1 MiB a dataset cost
    // ~15 MB over a run's ~90 datasets).
    const Id dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
    H5Pset_chunk_cache(dapl.get(), 0, 0, 1.0);
    dset_ = Id(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()), H5Dclose);
    if (!dset_.ok()) fail(path, "cannot create dataset " + name);
    if (!unit.empty()) writeStringAttribute(dset_.get(), "unit", unit, path);
    buffer_.reserve(static_cast<std::size_t>(chunk * width) * elem);
  }
  // One sample: `width` values of the dataset's memory type.
  void add(const void* values) {
    const auto* p = static_cast<const unsigned char*>(values);
    buffer_.insert(buffer_.end(), p, p + static_cast<std::size_t>(width_) * elem_);
    if (++buffered_ == chunk_) flush();
  }
  void flush() {
    if (buffered_ == 0) return;
    const int rank = width_ == 1 ? 1 : 2;
    const hsize_t extent[2] = {written_ + buffered_, width_};
    check(H5Dset_extent(dset_.get(), extent), path_, "extend " + name_);
    const Id file_space(H5Dget_space(dset_.get()), H5Sclose);
    const hsize_t start[2] = {written_, 0}, count[2] = {buffered_, width_};
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    const Id mem_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
    check(H5Dwrite(dset_.get(), mem_type_, mem_space.get(), file_space.get(), H5P_DEFAULT, buffer_.data()), path_,
          "write " + name_);
    written_ += buffered_;
    buffered_ = 0;
    buffer_.clear();
  }
  hid_t id() const { return dset_.get(); }

 private:
  hsize_t width_;
  hid_t mem_type_;
  std::size_t elem_;
  hsize_t chunk_;
  fs::path path_;
  std::string name_;
  Id dset_;
  std::vector<unsigned char> buffer_;
  hsize_t buffered_ = 0, written_ = 0;
};

// The state fields of one group (frames or ticks), of a planar or a spatial state.
template <typename State>
class StateTable {
 public:
  StateTable(hid_t file, const char* name, const Dims& dims, const fs::path& path)
      : group_(makeGroup(file, name, path)), fields_(detail::fieldsOf<State>(dims)) {
    for (const auto& f : fields_) {
      if (f.cols == 0) continue;  // no panel, no wheels: no dataset
      columns_.emplace_back(group_.get(), f.name, f.cols, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, sizeof(double), kStateChunk,
                            f.unit, path);
      widest_ = std::max(widest_, f.cols);
    }
    scratch_.resize(widest_);
  }
  void add(const State& s) {
    std::size_t c = 0;
    for (const auto& f : fields_) {
      if (f.cols == 0) continue;
      f.get(s, scratch_.data());
      columns_[c++].add(scratch_.data());
    }
  }
  void flush() {
    for (auto& c : columns_) c.flush();
  }
  hid_t group() const { return group_.get(); }

 private:
  Id group_;
  std::vector<detail::StateFieldOf<State>> fields_;
  std::vector<Appender> columns_;
  std::size_t widest_ = 1;
  std::vector<double> scratch_;
};

class Hdf5Writer final : public LogWriter {
 public:
  Hdf5Writer(const fs::path& path, const LogMeta& meta) : path_(path), meta_(meta) {
    quietErrors();
    const Id fcpl = objectCreation(H5P_FILE_CREATE);
    file_ = Id(H5Fcreate(path.c_str(), H5F_ACC_EXCL, fcpl.get(), H5P_DEFAULT), H5Fclose);
    if (!file_.ok()) fail(path, "cannot create the log");
    const hid_t f = file_.get();
    writeStringAttribute(f, "format", kFormatName, path);
    writeNumberAttribute(f, "format_version", meta.spatial ? kFormatVersion : kPlanarFormatVersion, H5T_STD_I32LE,
                         H5T_NATIVE_INT, path);
    writeStringAttribute(f, "ccsim_version", meta.ccsim_version, path);
    writeStringAttribute(f, "scenario_sha256", meta.scenario_sha256, path);
    writeStringAttribute(f, "source_path", meta.source_path, path);
    writeStringAttribute(f, "controller", meta.controller, path);
    writeNumberAttribute(f, "fps", meta.fps, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, path);
    writeNumberAttribute(f, "joints", static_cast<std::int64_t>(meta.joints), H5T_STD_I64LE, H5T_NATIVE_INT64, path);
    writeNumberAttribute(f, "wheels", static_cast<std::int64_t>(meta.wheels), H5T_STD_I64LE, H5T_NATIVE_INT64, path);
    writeNumberAttribute(f, "panel_nodes", static_cast<std::int64_t>(meta.panel_nodes), H5T_STD_I64LE,
                         H5T_NATIVE_INT64, path);
    writeNumberAttribute(f, "ticks", meta.ticks ? 1 : 0, H5T_STD_I32LE, H5T_NATIVE_INT, path);
    if (meta.spatial) {  // a planar log stays version 1, without these
      writeStringAttribute(f, "dimension", "spatial", path);
      writeNumberAttribute(f, "target", meta.has_target ? 1 : 0, H5T_STD_I32LE, H5T_NATIVE_INT, path);
      writeNumberAttribute(f, "slosh", meta.has_slosh ? 1 : 0, H5T_STD_I32LE, H5T_NATIVE_INT, path);
    }
    {
      const Id type = stringType(meta.scenario_text.size());
      const Id space(H5Screate(H5S_SCALAR), H5Sclose);
      const Id dcpl = objectCreation(H5P_DATASET_CREATE);
      const Id d(H5Dcreate2(f, "scenario", type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
      if (!d.ok()) fail(path, "cannot create dataset scenario");
      std::string text = meta.scenario_text;
      if (text.empty()) text.push_back('\0');
      check(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), path, "write the scenario");
    }
    const Dims dims = detail::dims(meta);
    hid_t frames_group = -1;
    if (meta.spatial) {
      spatial_frames_ = std::make_unique<StateTable<plant::SpatialPlantState>>(f, "frames", dims, path);
      frames_group = spatial_frames_->group();
    } else {
      frames_ = std::make_unique<StateTable<plant::PlantState>>(f, "frames", dims, path);
      frames_group = frames_->group();
    }
    frame_index_ = std::make_unique<Appender>(frames_group, "frame", 1, H5T_STD_I64LE, H5T_NATIVE_INT64,
                                              sizeof(std::int64_t), kStateChunk, "", path);
    frame_rows_ = std::make_unique<Appender>(frames_group, "telemetry_rows", 1, H5T_STD_I64LE, H5T_NATIVE_INT64,
                                             sizeof(std::int64_t), kStateChunk, "", path);
    frame_phase_ = std::make_unique<Appender>(frames_group, "phase", 1, H5T_STD_I8LE, H5T_NATIVE_INT8,
                                              sizeof(std::int8_t), kStateChunk, "", path);
    if (meta.ticks && meta.spatial)
      spatial_ticks_ = std::make_unique<StateTable<plant::SpatialPlantState>>(f, "ticks", dims, path);
    else if (meta.ticks)
      ticks_ = std::make_unique<StateTable<plant::PlantState>>(f, "ticks", dims, path);
    telemetry_group_ = makeGroup(f, "telemetry", path);
    std::string order;
    for (const auto& c : meta.telemetry_columns) {
      telemetry_.emplace_back(telemetry_group_.get(), c, 1, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, sizeof(double),
                              kTelemetryChunk, "", path);
      order += (order.empty() ? "" : "\n") + c;
    }
    writeStringAttribute(telemetry_group_.get(), "columns", order, path);
  }

  void frame(long index, std::int64_t telemetry_rows, const std::string& phase, const plant::PlantState& s) override {
    if (!frames_) fail(path_, "a planar state written to a spatial run's log");
    frames_->add(s);
    frameRecord(index, telemetry_rows, phase);
  }
  void frame(long index, std::int64_t telemetry_rows, const std::string& phase,
             const plant::SpatialPlantState& s) override {
    if (!spatial_frames_) fail(path_, "a spatial state written to a planar run's log");
    spatial_frames_->add(s);
    frameRecord(index, telemetry_rows, phase);
  }
  void tick(const plant::PlantState& s) override {
    if (spatial_frames_) fail(path_, "a planar state written to a spatial run's log");
    if (ticks_) ticks_->add(s);
  }
  void tick(const plant::SpatialPlantState& s) override {
    if (frames_) fail(path_, "a spatial state written to a planar run's log");
    if (spatial_ticks_) spatial_ticks_->add(s);
  }
  // A frame's index, telemetry rows and phase, whichever its state.
  void frameRecord(long index, std::int64_t telemetry_rows, const std::string& phase) {
    const std::int64_t k = index;
    frame_index_->add(&k);
    frame_rows_->add(&telemetry_rows);
    auto it = std::find(phases_.begin(), phases_.end(), phase);
    if (it == phases_.end()) {
      if (phases_.size() >= 127) fail(path_, "more than 127 distinct phase labels");
      phases_.push_back(phase);
      it = phases_.end() - 1;
    }
    const auto code = static_cast<std::int8_t>(it - phases_.begin());
    frame_phase_->add(&code);
  }
  void row(const std::vector<double>& values) override {
    for (std::size_t i = 0; i < telemetry_.size(); ++i) {
      const double v = i < values.size() ? values[i] : NAN;
      telemetry_[i].add(&v);
    }
  }
  void close() override {
    if (frames_) frames_->flush();
    if (spatial_frames_) spatial_frames_->flush();
    if (spatial_ticks_) spatial_ticks_->flush();
    frame_index_->flush();
    frame_rows_->flush();
    frame_phase_->flush();
    if (ticks_) ticks_->flush();
    for (auto& c : telemetry_) c.flush();
    std::string labels;
    for (const auto& p : phases_) labels += (labels.empty() ? "" : "\n") + p;
    writeStringAttribute(frame_phase_->id(), "labels", labels, path_);
    writeNumberAttribute(file_.get(), "complete", 1, H5T_STD_I32LE, H5T_NATIVE_INT, path_);
    frame_index_.reset();
    frame_rows_.reset();
    frame_phase_.reset();
    frames_.reset();
    ticks_.reset();
    spatial_frames_.reset();
    spatial_ticks_.reset();
    telemetry_.clear();
    telemetry_group_ = Id();
    check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), path_, "flush the log");
    check(H5Fclose(file_.release()), path_, "close the log");
  }

 private:
  fs::path path_;
  LogMeta meta_;
  Id file_;
  std::unique_ptr<StateTable<plant::PlantState>> frames_, ticks_;                   // a planar run's
  std::unique_ptr<StateTable<plant::SpatialPlantState>> spatial_frames_, spatial_ticks_;  // a spatial run's
  std::unique_ptr<Appender> frame_index_, frame_rows_, frame_phase_;
  Id telemetry_group_;
  std::vector<Appender> telemetry_;
  std::vector<std::string> phases_;
};

// ---- reading ----------------------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const fs::path& path) : path_(path) {
    quietErrors();
    std::error_code ec;
    const auto st = fs::status(path, ec);
    if (ec || !fs::exists(st)) fail(path, "no such file");
    if (!fs::is_regular_file(st)) fail(path, "not a regular file");
    if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file (a ccsim log is log.h5 in a run's directory)");
    file_ = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_.ok()) fail(path, "cannot open: a truncated or damaged HDF5 file");
  }

  RunLog read() {
    const hid_t f = file_.get();
    if (stringAttribute(f, "format", "the file's format attribute (not a ccsim log)") != kFormatName)
      fail(path_, "not a ccsim log (its format attribute is not \"ccsim-log\")");
    const long version = intAttribute(f, "format_version");
    if (version > kFormatVersion)
      fail(path_, "log format version " + std::to_string(version) + " is newer than this ccsim reads (" +
                      std::to_string(kFormatVersion) + "): use a newer ccsim");
    if (version < 1) fail(path_, "bad log format version " + std::to_string(version));
    if (H5Aexists(f, "complete") <= 0 || intAttribute(f, "complete") != 1)
      fail(path_, "incomplete log: the run that wrote it did not finish");
    RunLog log;
    LogMeta& m = log.meta;
    m.ccsim_version = stringAttribute(f, "ccsim_version", "ccsim_version");
    m.scenario_sha256 = stringAttribute(f, "scenario_sha256", "scenario_sha256");
    m.source_path = stringAttribute(f, "source_path", "source_path");
    m.controller = stringAttribute(f, "controller", "controller");
    m.fps = doubleAttribute(f, "fps");
    if (!(m.fps > 0) || m.fps > kMaxFps) fail(path_, "attribute fps is not a frame rate in (0, 10000]");
    m.joints = dimension(f, "joints");
    m.wheels = dimension(f, "wheels");
    m.panel_nodes = dimension(f, "panel_nodes");
    m.ticks = intAttribute(f, "ticks") != 0;
    // Exactly what the writer makes: version 1 is a planar log without a dimension, version 2 a spatial one with
    // dimension "spatial".
    const bool has_dimension = H5Aexists(f, "dimension") > 0;
    if (version == kPlanarFormatVersion && has_dimension)
      fail(path_, "a log of format version 1 (planar) with a dimension attribute: a damaged or crafted log");
    if (version >= 2) {
      if (!has_dimension) fail(path_, "no attribute dimension in a log of format version 2 (spatial)");
      const std::string dimension = stringAttribute(f, "dimension", "dimension");
      if (dimension != "spatial")
        fail(path_, "attribute dimension is \"" + dimension + "\" in a log of format version 2 (only \"spatial\")");
      m.spatial = true;
    }
    if (m.spatial) {
      m.has_target = intAttribute(f, "target") != 0;
      m.has_slosh = intAttribute(f, "slosh") != 0;
      if (m.panel_nodes != 0) fail(path_, "a spatial log with panel nodes (a spatial run has no panel)");
    }
    m.scenario_text = stringDataset(f, "scenario");
    if (sha256Hex(m.scenario_text) != m.scenario_sha256)
      fail(path_, "the scenario's hash does not match its text: a damaged or edited log");
    const Dims dims = detail::dims(m);

    const Id frames = openGroup(f, "frames");
    std::vector<plant::PlantState> states;
    std::vector<plant::SpatialPlantState> spatial_states;
    if (m.spatial) {
      spatial_states = readStates<plant::SpatialPlantState>(frames.get(), "frames", dims);
      states.resize(spatial_states.size());
      for (std::size_t i = 0; i < states.size(); ++i) states[i].t_s = spatial_states[i].t_s;  // LoggedFrame::t_s()
    } else {
      states = readStates<plant::PlantState>(frames.get(), "frames", dims);
    }
    const auto index = readInts(frames.get(), "frame", states.size());
    const auto rows = readInts(frames.get(), "telemetry_rows", states.size());
    const auto phase = readInts(frames.get(), "phase", states.size());
    std::vector<std::string> labels;
    {
      const Id d(H5Dopen2(frames.get(), "phase", H5P_DEFAULT), H5Dclose);
      std::istringstream in(stringAttribute(d.get(), "labels", "frames/phase labels"));
      for (std::string l; std::getline(in, l);) labels.push_back(l);
    }
    log.frames.resize(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) {
      // Frame indices name the snapshots (frame_00042.png): from 0, increasing, below a billion.
      if (index[i] < 0 || index[i] >= kMaxFrameIndex || (i > 0 && index[i] <= index[i - 1]))
        fail(path_, "frames/frame " + std::to_string(index[i]) + " is not an index a run writes (from 0, increasing)");
      if (phase[i] < 0 || static_cast<std::size_t>(phase[i]) >= labels.size())
        fail(path_, "frames/phase " + std::to_string(phase[i]) + " has no label");
      log.frames[i] = LoggedFrame{static_cast<long>(index[i]), rows[i], labels[static_cast<std::size_t>(phase[i])],
                                  states[i], m.spatial ? spatial_states[i] : plant::SpatialPlantState{}};
    }
    if (m.ticks) {
      const Id ticks = openGroup(f, "ticks");
      if (m.spatial)
        log.spatial_ticks = readStates<plant::SpatialPlantState>(ticks.get(), "ticks", dims);
      else
        log.ticks = readStates<plant::PlantState>(ticks.get(), "ticks", dims);
    }

    const Id tel = openGroup(f, "telemetry");
    {
      std::istringstream in(stringAttribute(tel.get(), "columns", "telemetry columns"));
      for (std::string c; std::getline(in, c);) m.telemetry_columns.push_back(c);
    }
    std::vector<std::vector<double>> cols;
    std::size_t n_rows = 0;
    for (std::size_t c = 0; c < m.telemetry_columns.size(); ++c) {
      cols.push_back(readDoubles(tel.get(), m.telemetry_columns[c], 1, c == 0 ? nullptr : &n_rows, "telemetry/"));
      if (c == 0) n_rows = cols[0].size();
    }
    log.telemetry.assign(n_rows, std::vector<double>(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c)
      for (std::size_t r = 0; r < n_rows; ++r) log.telemetry[r][c] = cols[c][r];
    for (const auto& fr : log.frames)
      if (fr.telemetry_rows < 0 || static_cast<std::size_t>(fr.telemetry_rows) > n_rows)
        fail(path_, "frames/telemetry_rows is out of range");
    return log;
  }

 private:
  Id openGroup(hid_t f, const char* name) {
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) fail(path_, std::string("no group /") + name + ": not a complete ccsim log");
    Id g(H5Gopen2(f, name, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(path_, std::string("cannot open group /") + name);
    return g;
  }

  Id openAttribute(hid_t obj, const char* name, const std::string& what) {
    if (H5Aexists(obj, name) <= 0) fail(path_, "no attribute " + what);
    Id a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) fail(path_, "cannot open attribute " + what);
    return a;
  }

  std::string stringAttribute(hid_t obj, const char* name, const std::string& what) {
    const Id a = openAttribute(obj, name, what);
    const Id type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      fail(path_, "attribute " + what + " is not a fixed-length string");
    const std::size_t n = H5Tget_size(type.get());
    if (n == 0 || n > (std::size_t{1} << 26)) fail(path_, "attribute " + what + " has a bad size");
    std::string s(n, '\0');
    check(H5Aread(a.get(), type.get(), s.data()), path_, "read attribute " + what);
    s.resize(std::strlen(s.c_str()));
    return s;
  }

  long intAttribute(hid_t obj, const char* name) {
    const Id a = openAttribute(obj, name, name);
    const Id type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_INTEGER) fail(path_, std::string("attribute ") + name + " is not an integer");
    std::int64_t v = 0;
    check(H5Aread(a.get(), H5T_NATIVE_INT64, &v), path_, std::string("read attribute ") + name);
    return static_cast<long>(v);
  }

  double doubleAttribute(hid_t obj, const char* name) {
    const Id a = openAttribute(obj, name, name);
    const Id type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_FLOAT) fail(path_, std::string("attribute ") + name + " is not a number");
    double v = 0;
    check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v), path_, std::string("read attribute ") + name);
    return v;
  }

  std::size_t dimension(hid_t f, const char* name) {
    const long v = intAttribute(f, name);
    if (v < 0 || v > 100000) fail(path_, std::string("attribute ") + name + " is out of range");
    return static_cast<std::size_t>(v);
  }

  std::string stringDataset(hid_t f, const char* name) {
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) fail(path_, std::string("no dataset /") + name);
    const Id d(H5Dopen2(f, name, H5P_DEFAULT), H5Dclose);
    const Id type(H5Dget_type(d.get()), H5Tclose);
    if (!d.ok() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      fail(path_, std::string("/") + name + " is not a fixed-length string");
    const std::size_t n = H5Tget_size(type.get());
    if (n == 0 || n > (std::size_t{1} << 26)) fail(path_, std::string("/") + name + " has a bad size");
    std::string s(n, '\0');
    check(H5Dread(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()), path_, std::string("read /") + name);
    s.resize(std::strlen(s.c_str()));
    return s;
  }

  // A dataset's storage as the writer makes it (Appender): chunked, at most kTelemetryChunk samples a chunk across its
  // whole width, shuffled then deflated, nothing else. libhdf5 1.10.8 is read only through that path: a crafted
  // layout crashed it inside H5Dread (log_fuzz: a SEGV in H5VM_memcpyvv, and multi-GB chunk buffers from a chunk's
  // declared size), so any other layout is refused before a byte is read.
  void checkStorage(hid_t d, int rank, std::size_t width, const std::string& what) {
    const Id dcpl(H5Dget_create_plist(d), H5Pclose);
    hsize_t chunk[2] = {0, 0};
    bool ok = dcpl.ok() && H5Pget_layout(dcpl.get()) == H5D_CHUNKED && H5Pget_chunk(dcpl.get(), 2, chunk) == rank &&
              chunk[0] >= 1 && chunk[0] <= kTelemetryChunk && (rank == 1 || chunk[1] == width);
    ok = ok && H5Pget_nfilters(dcpl.get()) == 2;
    for (unsigned k = 0; ok && k < 2; ++k) {
      unsigned flags = 0, config = 0;
      std::size_t values = 0;
      const H5Z_filter_t filter = H5Pget_filter2(dcpl.get(), k, &flags, &values, nullptr, 0, nullptr, &config);
      ok = filter == (k == 0 ? H5Z_FILTER_SHUFFLE : H5Z_FILTER_DEFLATE);
    }
    if (!ok)
      fail(path_, what + " is not stored as ccsim writes it (chunks of at most " + std::to_string(kTelemetryChunk) +
                      " samples, shuffled and deflated): a damaged or crafted log");
  }

  // A dataset of shape [samples] (width 1) or [samples, width]; `expect` (if given) its sample count.
  template <typename T>
  std::vector<T> readArray(hid_t group, const std::string& name, std::size_t width, const std::size_t* expect,
                           const std::string& where, hid_t mem_type, H5T_class_t cls) {
    if (H5Lexists(group, name.c_str(), H5P_DEFAULT) <= 0) fail(path_, "no dataset " + where + name);
    const Id d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail(path_, "cannot open dataset " + where + name);
    const Id type(H5Dget_type(d.get()), H5Tclose);
    // Exactly a type the writer uses (IEEE double, 64- or 8-bit signed integers, little endian): libhdf5's
    // conversion of a crafted one (its size or layout edited) crashed inside H5Dread (log_fuzz).
    const bool written = cls == H5T_FLOAT
                             ? H5Tequal(type.get(), H5T_IEEE_F64LE) > 0
                             : H5Tequal(type.get(), H5T_STD_I64LE) > 0 || H5Tequal(type.get(), H5T_STD_I8LE) > 0;
    if (H5Tget_class(type.get()) != cls || !written) fail(path_, where + name + " has the wrong type");
    const Id space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1};
    if (rank != (width == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        (rank == 2 && dims[1] != width))
      fail(path_, where + name + " has the wrong shape (expected [samples" +
                      (width == 1 ? std::string("]") : ", " + std::to_string(width) + "]") + ")");
    checkStorage(d.get(), rank, width, where + name);
    if (expect != nullptr && dims[0] != *expect)
      fail(path_, where + name + " has " + std::to_string(dims[0]) + " samples where the others have " +
                      std::to_string(*expect));
    // What a dataset declares is bounded before anything is allocated: at most kMaxSamples samples, and no more than
    // the file stores (unwritten chunks read as fill values; deflate shrinks a sample at most ~1000-fold).
    if (dims[0] > kMaxSamples)
      fail(path_, where + name + " declares " + std::to_string(dims[0]) + " samples, more than a log holds (" +
                      std::to_string(kMaxSamples) + ")");
    const double declared = static_cast<double>(dims[0]) * static_cast<double>(width) * sizeof(T);
    const double stored = static_cast<double>(H5Dget_storage_size(d.get()));
    if (declared > kMaxCompression * stored + kStorageSlack_bytes)
      fail(path_, where + name + " declares " + std::to_string(dims[0]) + " samples (" +
                      std::to_string(static_cast<long long>(declared)) + " bytes) but the file stores " +
                      std::to_string(static_cast<long long>(stored)) + " bytes of it: a damaged or crafted log");
    std::vector<T> out(static_cast<std::size_t>(dims[0]) * width);
    if (!out.empty())
      check(H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), path_, "read " + where + name);
    return out;
  }
  std::vector<double> readDoubles(hid_t g, const std::string& name, std::size_t width, const std::size_t* expect,
                                  const std::string& where) {
    return readArray<double>(g, name, width, expect, where, H5T_NATIVE_DOUBLE, H5T_FLOAT);
  }
  std::vector<std::int64_t> readInts(hid_t g, const std::string& name, std::size_t n) {
    return readArray<std::int64_t>(g, name, 1, &n, "frames/", H5T_NATIVE_INT64, H5T_INTEGER);
  }

  template <typename State>
  std::vector<State> readStates(hid_t group, const std::string& where, const Dims& dims) {
    const auto fields = detail::fieldsOf<State>(dims);
    std::vector<std::vector<double>> data;
    std::size_t n = 0;
    bool first = true;
    for (const auto& fd : fields) {
      if (fd.cols == 0) {
        data.emplace_back();
        continue;
      }
      data.push_back(readDoubles(group, fd.name, fd.cols, first ? nullptr : &n, where + "/"));
      if (first) n = data.back().size() / fd.cols;
      first = false;
    }
    std::vector<State> states(n);
    for (std::size_t i = 0; i < n; ++i) {
      State& s = states[i];
      detail::initState(s, dims);
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (fields[k].cols > 0) fields[k].set(s, data[k].data() + i * fields[k].cols);
    }
    return states;
  }

  fs::path path_;
  Id file_;
};

}  // namespace
}  // namespace ccsim::log

// The module's entry points (engine/log/src/loader.cpp looks them up by these names).
extern "C" __attribute__((visibility("default"))) ccsim::log::LogWriter* ccsim_log_open_writer(
    const std::filesystem::path& path, const ccsim::log::LogMeta& meta) {
  return new ccsim::log::Hdf5Writer(path, meta);
}

extern "C" __attribute__((visibility("default"))) void ccsim_log_read(const std::filesystem::path& path,
                                                                        ccsim::log::RunLog& out) {
  out = ccsim::log::Reader(path).read();
}
