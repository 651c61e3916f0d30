// log.h5 with the HDF5 C library, the writing side: the ccsim_log_hdf5 module (run_log.hpp says why a module).
// Layout, version 1 for a planar run, 2 for a spatial one (docs/outputs.md "log.h5"):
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
#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "hdf5_common.hpp"
#include "state_fields.hpp"

namespace ccsim::log {
namespace {
using namespace hdf5;
using detail::Dims;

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

}  // namespace
}  // namespace ccsim::log

// The module's writing entry point (engine/log/src/loader.cpp looks it up by this name).
extern "C" __attribute__((visibility("default"))) ccsim::log::LogWriter* ccsim_log_open_writer(
    const std::filesystem::path& path, const ccsim::log::LogMeta& meta) {
  return new ccsim::log::Hdf5Writer(path, meta);
}
