// libFuzzer target for one of fuzz_paths.hpp's scenario paths, CCSIM_FUZZ_RUN (runScenario, runInspect,
// runCampaign, runUrdf), named CCSIM_FUZZ_NAME: anything but success or a ScenarioError aborts (a finding).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_paths.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto r = ccsim::fuzz::CCSIM_FUZZ_RUN(std::string_view(reinterpret_cast<const char*>(data), size),
                                             CCSIM_SOURCE_DIR);
  if (r.outcome == ccsim::fuzz::Outcome::Other) {
    std::fprintf(stderr, "%s: not a ScenarioError: %s\n", CCSIM_FUZZ_NAME, r.what.c_str());
    std::abort();
  }
  return 0;
}
