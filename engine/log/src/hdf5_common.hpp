#pragma once
// What the HDF5 side of log.h5 (the ccsim_log_hdf5 module) shares between its writer (hdf5_writer.cpp) and its reader
// (hdf5_reader.cpp): the layout's bounds, an identifier that closes itself, the error helpers. The layout itself is
// described in hdf5_writer.cpp and docs/outputs.md, "log.h5". Internal to the module.
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>

#include "ccsim/log/run_log.hpp"

namespace ccsim::log::hdf5 {
namespace fs = std::filesystem;
// Small chunks: the log is written beside the run (openLogWriterProcess), and chunks deflated as they fill overlap
// the simulation where big ones were left to close(), which the run waits for (the file 1 % larger).
inline constexpr hsize_t kStateChunk = 64;        // samples per chunk of a state dataset
inline constexpr hsize_t kTelemetryChunk = 512;   // rows per chunk of a telemetry column
// The reader's bounds on what a log may declare (docs/outputs.md, "log.h5"): samples per dataset (2^27: a 37 h run
// logged at every 1 ms tick), the frame rate, the frame index; and the most a stored byte may stand for (deflate's
// limit is ~1032:1) with a slack for the smallest datasets.
inline constexpr hsize_t kMaxSamples = hsize_t{1} << 27;
inline constexpr double kMaxFps = 10000;
inline constexpr std::int64_t kMaxFrameIndex = 1000000000;
inline constexpr double kMaxCompression = 1100;
inline constexpr double kStorageSlack_bytes = 65536;
inline constexpr unsigned kDeflateLevel = 4;

inline void quietErrors() {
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

[[noreturn]] inline void fail(const fs::path& path, const std::string& what) {
  throw LogError(path.string() + ": " + what);
}
inline void check(herr_t rc, const fs::path& path, const std::string& what) {
  if (rc < 0) fail(path, "cannot " + what);
}

inline Id stringType(std::size_t size) {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), std::max<std::size_t>(1, size));
  H5Tset_strpad(t.get(), H5T_STR_NULLPAD);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

}  // namespace ccsim::log::hdf5
