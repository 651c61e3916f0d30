// libFuzzer target for one of fuzz_readers.hpp's readers, CCSIM_FUZZ_RUN (runJson, runPng, runTelemetry,
// runTolerances, runLog), named CCSIM_FUZZ_NAME: anything but success or the reader's own refusal aborts (a finding).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto r = ccsim::fuzz::CCSIM_FUZZ_RUN(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!r.ok) {
    std::fprintf(stderr, "%s: not the reader's refusal: %s\n", CCSIM_FUZZ_NAME, r.what.c_str());
    std::abort();
  }
  return 0;
}
