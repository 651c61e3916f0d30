// libFuzzer target: the JSON reader (fuzz_readers.hpp). Anything but success or the reader's own refusal aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto r = ccsim::fuzz::runJson(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!r.ok) {
    std::fprintf(stderr, "json_fuzz: not the reader's refusal: %s\n", r.what.c_str());
    std::abort();
  }
  return 0;
}
