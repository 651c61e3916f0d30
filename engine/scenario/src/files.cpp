#include "ccsim/scenario/files.hpp"

#include <cstdlib>

#include "ccsim/version.hpp"

namespace ccsim::scenario {

std::string describeFile(const std::filesystem::path& p, const std::filesystem::file_status& st) {
  namespace fs = std::filesystem;
  switch (st.type()) {
    case fs::file_type::not_found: return "no such file";
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::directory: return "a directory";
    case fs::file_type::symlink: {
      std::error_code ec;
      const fs::path target = fs::read_symlink(p, ec);
      const bool dangling = !fs::exists(p, ec);
      return std::string(dangling ? "a dangling symbolic link" : "a symbolic link") +
             (target.empty() ? std::string() : " (to " + target.string() + ")");
    }
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "a file of unknown type";
  }
}

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("CCSIM_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return kSourceDir;
}

}  // namespace ccsim::scenario
