#pragma once
// The readers of ccsim's own output files the fuzzer drives (tests/fuzz/json_fuzz.cpp, png_fuzz.cpp) and the replay
// test replays: JSON (summary.json, run.json, campaign.json, compare's reports: engine/json) and PNG (imgdiff's and
// compare's images: render::readPng, libpng's low-level reader). Every input must end in success or the reader's own
// refusal (json::ParseError, render::OutputError); anything else is a finding. No scenario headers here: these targets
// build in C++20 with clang (fuzz_paths.hpp's need C++17, see cxx17_prelude.hpp).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include "ccsim/json/json.hpp"
#include "ccsim/render/image_io.hpp"

namespace ccsim::fuzz {

struct ReadResult {
  bool ok = true;      // success or the reader's own refusal
  std::string what;    // the exception's message otherwise
};

template <class Refusal, class F>
ReadResult classifyRead(F&& f) {
  try {
    f();
    return {};
  } catch (const Refusal&) {
    return {};
  } catch (const std::exception& e) {
    return {false, std::string("std::exception: ") + e.what()};
  } catch (...) {
    return {false, "unknown exception"};
  }
}

inline ReadResult runJson(std::string_view bytes) {
  return classifyRead<json::ParseError>([&] { (void)json::parse(std::string(bytes)); });
}

// The PNG is read from a file (readPng opens its path), one per process, removed when the process ends.
inline ReadResult runPng(std::string_view bytes) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("ccsim-fuzz-png-" + std::to_string(::getpid()) + ".png");
  static const struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove(file, ec);
    }
  } cleanup;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  return classifyRead<render::OutputError>([&] { (void)render::readPng(file.string()); });
}

}  // namespace ccsim::fuzz
