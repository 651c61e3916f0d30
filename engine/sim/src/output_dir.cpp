#include "ccsim/sim/output_dir.hpp"

#include <unistd.h>

#include <string>

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

// ".name.tag-pid" beside the final directory (built with appends: GCC 12 warns falsely on "." + s).
fs::path sibling(const fs::path& final_dir, const char* tag) {
  std::string name(".");
  name += final_dir.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  return final_dir.parent_path() / name;
}

}  // namespace

StagedOutputDir::StagedOutputDir(fs::path final_dir, bool force) : final_(std::move(final_dir)), force_(force) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "out/" -> "out"
  std::error_code ec;
  if (fs::exists(final_, ec) && !force_)
    throw OutputDirError("output directory " + final_.string() + " already exists (use --force to replace it)");
  fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw OutputDirError("cannot create " + parent.string() + ": " + ec.message());
  staging_ = parent / sibling(final_, ".partial-").filename();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw OutputDirError("cannot create the output directory in " + parent.string() + ": " +
                         (ec ? ec.message() : std::string("unknown error")));
  if (::access(staging_.c_str(), W_OK) != 0) {
    fs::remove_all(staging_, ec);
    throw OutputDirError("output directory " + parent.string() + " is not writable");
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void StagedOutputDir::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_, ec)) {
    if (!force_) throw OutputDirError("output directory " + final_.string() + " appeared during the run");
    old = sibling(final_, ".old-");
    fs::rename(final_, old, ec);
    if (ec) throw OutputDirError("cannot move the old " + final_.string() + " aside: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec) throw OutputDirError("cannot rename " + staging_.string() + " to " + final_.string() + ": " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace ccsim::sim
