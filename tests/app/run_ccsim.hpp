#pragma once
// Runs the real ccsim executable and captures its exit code, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test_support.hpp"

namespace ccsim::test {

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline Result runCcsim(const std::string& args, const std::string& env = "") {
  TempDir capture;
  const auto out = capture.path() / "out.txt";
  const auto err = capture.path() / "err.txt";
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string("'") + CCSIM_EXE + "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

inline std::string sourcePath(const std::string& rel) { return std::string(CCSIM_SOURCE_DIR) + "/" + rel; }

}  // namespace ccsim::test
