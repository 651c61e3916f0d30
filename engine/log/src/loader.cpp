// Finds the HDF5 side of log.h5 (the ccsim_log_hdf5 module, CCSIM_LOG_MODULE: its build-tree path) on first use.
#include "ccsim/log/run_log.hpp"
#include "ccsim/modules/module.hpp"

namespace ccsim::log {
namespace {

using OpenWriter = LogWriter* (*)(const std::filesystem::path&, const LogMeta&);
using Read = void (*)(const std::filesystem::path&, RunLog&);

const modules::Module<LogError>& module() {
  static const modules::Module<LogError> m(CCSIM_LOG_MODULE, "log module");
  return m;
}

}  // namespace

std::unique_ptr<LogWriter> openLogWriter(const std::filesystem::path& path, const LogMeta& meta) {
  static const OpenWriter open = module().entry<OpenWriter>("ccsim_log_open_writer");
  return std::unique_ptr<LogWriter>(open(path, meta));
}

RunLog readLog(const std::filesystem::path& path) {
  static const Read read = module().entry<Read>("ccsim_log_read");
  RunLog log;
  read(path, log);
  return log;
}

}  // namespace ccsim::log
