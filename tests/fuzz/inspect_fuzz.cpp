// libFuzzer target: the input as the --state file of `ccsim inspect` for a shipped scenario (planar or
// spatial, by the first byte). Anything but success or ScenarioError aborts (a finding).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_paths.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto r = ccsim::fuzz::runInspect(
      std::string_view(reinterpret_cast<const char*>(data), size), CCSIM_SOURCE_DIR);
  if (r.outcome == ccsim::fuzz::Outcome::Other) {
    std::fprintf(stderr, "inspect_fuzz: not a ScenarioError: %s\n", r.what.c_str());
    std::abort();
  }
  return 0;
}
