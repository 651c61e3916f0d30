#pragma once
// Shared helpers for the test suite: temporary directories and file reading.
#include <filesystem>
#include <string>

namespace ccsim::test {

// A fresh, empty directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

std::string readFile(const std::filesystem::path& path);
// True when the directory holds no entries (or does not exist).
bool isEmptyOrMissing(const std::filesystem::path& path);

}  // namespace ccsim::test
