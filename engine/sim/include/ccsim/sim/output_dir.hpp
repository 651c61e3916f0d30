#pragma once
// An output directory that appears only when complete: everything is written into a temporary
// sibling directory, renamed to the final name by commit(). Destroyed without commit(), it leaves nothing.
#include <filesystem>
#include <stdexcept>

namespace ccsim::sim {

class OutputDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StagedOutputDir {
 public:
  // Throws OutputDirError if `final_dir` exists and !force, or if the staging dir cannot be created.
  StagedOutputDir(std::filesystem::path final_dir, bool force);
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final() const { return final_; }
  // Moves the staging dir into place (replacing an existing one when forced). Throws OutputDirError.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool force_ = false;
  bool committed_ = false;
};

}  // namespace ccsim::sim
