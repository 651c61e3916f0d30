// ccsim-log-writer: the process that writes a run's log.h5 (process_writer.cpp spawns it). It reads the meta and one
// record a call from stdin and makes the same calls on the HDF5 writer, so that libhdf5 and its ~35 libraries are
// mapped in this process, not in the run's. Exit 0 when the log was closed complete; otherwise the error on stdout
// and exit 1. End of input without the close record: the file is left incomplete (the run failed), exit 2.
// `ccsim-log-writer --read PATH` reads a log instead and writes it to stdout (wire::putLog; process_reader.cpp), or
// 'E' and the reader's refusal; exit 0 either way. A crash of libhdf5 on a crafted file ends this process only.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "wire.hpp"

namespace {

struct EndOfInput {};

// A buffered stdin: records are small, reads are a 64 kB at a time.
class Input {
 public:
  void operator()(void* p, std::size_t n) {
    auto* out = static_cast<char*>(p);
    while (n > 0) {
      if (at_ == len_) {
        const ssize_t got = ::read(0, buf_, sizeof buf_);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) throw EndOfInput{};
        at_ = 0;
        len_ = static_cast<std::size_t>(got);
      }
      const std::size_t k = std::min(n, len_ - at_);
      std::memcpy(out, buf_ + at_, k);
      at_ += k;
      out += k;
      n -= k;
    }
  }

 private:
  char buf_[65536];
  std::size_t at_ = 0, len_ = 0;
};

}  // namespace

namespace {

int readToStdout(const char* path) {
  std::string out;
  try {
    ccsim::log::wire::putLog(out, ccsim::log::readLog(path));
  } catch (const std::exception& e) {
    out = 'E';
    ccsim::log::wire::putStr(out, e.what());
  }
  for (std::size_t at = 0; at < out.size();) {
    const ssize_t n = ::write(1, out.data() + at, out.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 1;
    at += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The process that started this one decides about interruptions (a run, or a render reading its log): this one
  // ends when its input does, or when its read is done.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  std::signal(SIGHUP, SIG_IGN);
  if (argc == 3 && std::strcmp(argv[1], "--read") == 0) return readToStdout(argv[2]);
  // Keep freed memory: zlib's state and HDF5's chunk buffers come and go a chunk at a time (app/main.cpp says why).
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  using namespace ccsim::log;
  static Input input;
  wire::Reader reader([](void* p, std::size_t n) { input(p, n); });
  try {
    std::string path;
    const LogMeta meta = reader.meta(path);
    const detail::Dims dims = detail::dims(meta);
    const auto fields = detail::stateFields(dims);
    const auto spatial_fields = detail::spatialStateFields(dims);
    auto writer = openLogWriter(path, meta);
    ccsim::plant::PlantState state;
    ccsim::plant::SpatialPlantState spatial_state;
    std::vector<double> scratch, row;
    // A state of the log's dimension read from the stream, handed on (to frame or tick) as its own type.
    auto withState = [&](auto&& use) {
      if (meta.spatial) {
        reader.state(spatial_fields, dims, spatial_state, scratch);
        use(spatial_state);
      } else {
        reader.state(fields, dims, state, scratch);
        use(state);
      }
    };
    for (;;) {
      switch (reader.byte()) {
        case wire::kFrame: {
          const std::int64_t index = reader.i64(), rows = reader.i64();
          const std::string phase = reader.str();
          withState([&](const auto& st) { writer->frame(static_cast<long>(index), rows, phase, st); });
          break;
        }
        case wire::kTick:
          withState([&](const auto& st) { writer->tick(st); });
          break;
        case wire::kRow:
          row.resize(reader.u64());
          reader.raw(row.data(), row.size() * sizeof(double));
          writer->row(row);
          break;
        case wire::kClose:
          writer->close();
          return 0;
        default:
          std::fputs("log stream: an unknown record", stdout);
          return 1;
      }
    }
  } catch (const EndOfInput&) {
    return 2;
  } catch (const std::exception& e) {
    std::fputs(e.what(), stdout);
    std::fflush(stdout);
    return 1;
  }
}
