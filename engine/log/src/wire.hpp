#pragma once
// The byte stream between a run and its log-writing process (process_writer.cpp, writer_main.cpp): the meta, then
// one record a call. Both ends are this build on this machine: native byte order, no versioning.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccsim/log/run_log.hpp"
#include "state_fields.hpp"

namespace ccsim::log::wire {

enum Record : char { kFrame = 'F', kTick = 'T', kRow = 'R', kClose = 'C' };

inline void put(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
inline void putU64(std::string& out, std::uint64_t v) { put(out, &v, sizeof v); }
inline void putI64(std::string& out, std::int64_t v) { put(out, &v, sizeof v); }
inline void putF64(std::string& out, double v) { put(out, &v, sizeof v); }
inline void putStr(std::string& out, const std::string& s) {
  putU64(out, s.size());
  out += s;
}

inline void putMeta(std::string& out, const std::string& path, const LogMeta& m) {
  putStr(out, path);
  putStr(out, m.ccsim_version);
  putStr(out, m.scenario_text);
  putStr(out, m.scenario_sha256);
  putStr(out, m.source_path);
  putStr(out, m.controller);
  putF64(out, m.fps);
  putU64(out, m.telemetry_columns.size());
  for (const auto& c : m.telemetry_columns) putStr(out, c);
  putU64(out, m.joints);
  putU64(out, m.wheels);
  putU64(out, m.panel_nodes);
  out += m.ticks ? '\1' : '\0';
  out += static_cast<char>((m.spatial ? 1 : 0) | (m.has_target ? 2 : 0) | (m.has_slosh ? 4 : 0));
}

// The state as the log stores it: every field of its table (state_fields.hpp), flattened (what the writer reads of
// a state).
template <typename State>
void putState(std::string& out, const std::vector<detail::StateFieldOf<State>>& fields, const State& s,
              std::vector<double>& scratch) {
  for (const auto& f : fields) {
    scratch.resize(f.cols);
    f.get(s, scratch.data());
    put(out, scratch.data(), f.cols * sizeof(double));
  }
}

// A whole log, as `ccsim-log-writer --read` answers (process_reader.cpp): 'O', the meta, the frames (index, rows,
// phase, state), the telemetry rows, the ticks; or 'E' and the reader's message.
inline void putLog(std::string& out, const RunLog& log) {
  out += 'O';
  putMeta(out, "", log.meta);
  const detail::Dims dims = detail::dims(log.meta);
  const auto fields = detail::stateFields(dims);
  const auto spatial_fields = detail::spatialStateFields(dims);
  std::vector<double> scratch;
  putU64(out, log.frames.size());
  for (const auto& f : log.frames) {
    putI64(out, f.index);
    putI64(out, f.telemetry_rows);
    putStr(out, f.phase);
    if (log.meta.spatial)
      putState(out, spatial_fields, f.spatial_state, scratch);
    else
      putState(out, fields, f.state, scratch);
  }
  putU64(out, log.telemetry.size());
  for (const auto& row : log.telemetry) {
    putU64(out, row.size());
    put(out, row.data(), row.size() * sizeof(double));
  }
  if (log.meta.spatial) {
    putU64(out, log.spatial_ticks.size());
    for (const auto& t : log.spatial_ticks) putState(out, spatial_fields, t, scratch);
  } else {
    putU64(out, log.ticks.size());
    for (const auto& t : log.ticks) putState(out, fields, t, scratch);
  }
}

// Reads what put* wrote from a byte source `next(void*, n)` that throws at the end of the stream.
template <typename Next>
class Reader {
 public:
  explicit Reader(Next next) : next_(std::move(next)) {}
  void raw(void* p, std::size_t n) { next_(p, n); }
  std::uint64_t u64() { std::uint64_t v; raw(&v, sizeof v); return v; }
  std::int64_t i64() { std::int64_t v; raw(&v, sizeof v); return v; }
  double f64() { double v; raw(&v, sizeof v); return v; }
  char byte() { char c; raw(&c, 1); return c; }
  std::string str() {
    const std::uint64_t n = u64();
    if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("log stream: a string of " + std::to_string(n) + " bytes");
    std::string s(n, '\0');
    if (n > 0) raw(s.data(), n);
    return s;
  }
  LogMeta meta(std::string& path) {
    LogMeta m;
    path = str();
    m.ccsim_version = str();
    m.scenario_text = str();
    m.scenario_sha256 = str();
    m.source_path = str();
    m.controller = str();
    m.fps = f64();
    const std::uint64_t cols = u64();
    for (std::uint64_t i = 0; i < cols; ++i) m.telemetry_columns.push_back(str());
    m.joints = u64();
    m.wheels = u64();
    m.panel_nodes = u64();
    m.ticks = byte() != 0;
    const char parts = byte();
    m.spatial = (parts & 1) != 0;
    m.has_target = (parts & 2) != 0;
    m.has_slosh = (parts & 4) != 0;
    return m;
  }
  template <typename State>
  void state(const std::vector<detail::StateFieldOf<State>>& fields, const detail::Dims& dims, State& s,
             std::vector<double>& scratch) {
    detail::initState(s, dims);
    for (const auto& f : fields) {
      scratch.resize(f.cols);
      raw(scratch.data(), f.cols * sizeof(double));
      f.set(s, scratch.data());
    }
  }
  // What putLog wrote after its 'O'.
  RunLog log() {
    RunLog l;
    std::string unused;
    l.meta = meta(unused);
    const detail::Dims dims = detail::dims(l.meta);
    const auto fields = detail::stateFields(dims);
    const auto spatial_fields = detail::spatialStateFields(dims);
    std::vector<double> scratch;
    l.frames.resize(count());
    for (auto& f : l.frames) {
      f.index = static_cast<long>(i64());
      f.telemetry_rows = i64();
      f.phase = str();
      if (l.meta.spatial) {
        state(spatial_fields, dims, f.spatial_state, scratch);
        f.state.t_s = f.spatial_state.t_s;
      } else {
        state(fields, dims, f.state, scratch);
      }
    }
    l.telemetry.resize(count());
    for (auto& row : l.telemetry) {
      row.resize(count());
      raw(row.data(), row.size() * sizeof(double));
    }
    if (l.meta.spatial) {
      l.spatial_ticks.resize(count());
      for (auto& t : l.spatial_ticks) state(spatial_fields, dims, t, scratch);
    } else {
      l.ticks.resize(count());
      for (auto& t : l.ticks) state(fields, dims, t, scratch);
    }
    return l;
  }

 private:
  // A count the stream declares: at most what a log may hold (run_log.hpp's reader bounds samples at 2^27).
  std::size_t count() {
    const std::uint64_t n = u64();
    if (n > (std::uint64_t{1} << 27)) throw std::runtime_error("log stream: a count of " + std::to_string(n));
    return static_cast<std::size_t>(n);
  }

  Next next_;
};

}  // namespace ccsim::log::wire
