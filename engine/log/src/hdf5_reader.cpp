// log.h5 with the HDF5 C library, the reading side (the layout: hdf5_writer.cpp): every refusal of what the writer
// never makes is here, before libhdf5 reads a byte it should not (docs/outputs.md, "What a reader refuses").
#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "hdf5_common.hpp"
#include "state_fields.hpp"

namespace ccsim::log {
namespace {
using namespace hdf5;
using detail::Dims;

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

// The module's reading entry point (engine/log/src/loader.cpp looks it up by this name).
extern "C" __attribute__((visibility("default"))) void ccsim_log_read(const std::filesystem::path& path,
                                                                        ccsim::log::RunLog& out) {
  out = ccsim::log::Reader(path).read();
}
