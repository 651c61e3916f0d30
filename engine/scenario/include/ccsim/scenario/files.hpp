#pragma once
// What is at a path, in words, for the messages that refuse it (a scenario, an extends, a render file, inspect's
// --state, the output directory). One description everywhere: "a directory", "a FIFO", "a dangling symbolic link
// (to …)", "no such file", …
#include <filesystem>
#include <string>

namespace ccsim::scenario {

// `st` as fs::status (following links) or fs::symlink_status (not following them) gave it for `p`.
std::string describeFile(const std::filesystem::path& p, const std::filesystem::file_status& st);

// ccsim's data directory: shaders, fonts, assets and the shipped scenarios. CCSIM_DATA_DIR when set and not
// empty, else the source tree this ccsim was built from.
std::filesystem::path dataDir();

}  // namespace ccsim::scenario
