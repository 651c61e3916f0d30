// A LogWriter opened on a thread of its own (openLogWriterAsync, run_log.hpp).
#include <chrono>
#include <functional>
#include <future>
#include <vector>

#include "ccsim/log/run_log.hpp"

namespace ccsim::log {
namespace {

// Opening is the expensive part of a log: loading the HDF5 module and its ~35 libraries and creating the file take
// tens of ms, a fixed cost that dominates a short run. It runs on a thread beside the run; what the run logs before
// it is done waits in a list, and from then on every call writes directly, in the run's thread (measured: writing on
// a second thread throughout was slower for longer runs, from the copies and the cores' contention).
class DeferredLogWriter final : public LogWriter {
 public:
  DeferredLogWriter(const std::filesystem::path& path, const LogMeta& meta)
      : opening_(std::async(std::launch::async, [path, meta] { return openLogWriter(path, meta); })) {}
  ~DeferredLogWriter() override {
    if (opening_.valid()) opening_.wait();  // without close(): the file, if opened, is left incomplete
  }

  void frame(long index, std::int64_t telemetry_rows, const std::string& phase, const plant::PlantState& s) override {
    if (LogWriter* w = ready()) return w->frame(index, telemetry_rows, phase, s);
    pending_.push_back([index, telemetry_rows, phase, s](LogWriter& w) { w.frame(index, telemetry_rows, phase, s); });
  }
  void tick(const plant::PlantState& s) override {
    if (LogWriter* w = ready()) return w->tick(s);
    pending_.push_back([s](LogWriter& w) { w.tick(s); });
  }
  void row(const std::vector<double>& values) override {
    if (LogWriter* w = ready()) return w->row(values);
    pending_.push_back([values](LogWriter& w) { w.row(values); });
  }
  void close() override {
    if (!writer_) take();  // rethrows the opening's LogError
    writer_->close();
  }

 private:
  // The writer once it is open (the pending calls written first), else nullptr; an opening that failed throws here.
  LogWriter* ready() {
    if (writer_) return writer_.get();
    if (opening_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return nullptr;
    take();
    return writer_.get();
  }
  void take() {
    writer_ = opening_.get();
    for (auto& call : pending_) call(*writer_);
    pending_.clear();
    pending_.shrink_to_fit();
  }

  std::future<std::unique_ptr<LogWriter>> opening_;
  std::unique_ptr<LogWriter> writer_;
  std::vector<std::function<void(LogWriter&)>> pending_;
};

}  // namespace

std::unique_ptr<LogWriter> openLogWriterAsync(const std::filesystem::path& path, const LogMeta& meta) {
  return std::make_unique<DeferredLogWriter>(path, meta);
}

}  // namespace ccsim::log
