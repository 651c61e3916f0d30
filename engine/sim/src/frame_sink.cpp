#include "ccsim/sim/frame_sink.hpp"

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <utility>

namespace ccsim::sim {
namespace fs = std::filesystem;
namespace {

using MakeBackend = FrameBackend* (*)(const scenario::Scenario&, std::vector<std::string>, const fs::path&);

// The renderer module (ccsim_frames, built next to this library: CCSIM_FRAMES_MODULE is its path in the build tree),
// loaded once per process and never unloaded (OSMesa's teardown is left to process exit: docs/render.md).
MakeBackend makeBackend() {
  static const MakeBackend make = [] {
    void* module = dlopen(CCSIM_FRAMES_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr)
      throw std::runtime_error(std::string("cannot load the renderer module ") + CCSIM_FRAMES_MODULE + ": " + dlerror());
    void* symbol = dlsym(module, "ccsim_make_frame_backend");
    if (symbol == nullptr)
      throw std::runtime_error(std::string("the renderer module ") + CCSIM_FRAMES_MODULE +
                               " has no ccsim_make_frame_backend: " + dlerror());
    MakeBackend f = nullptr;
    std::memcpy(&f, &symbol, sizeof f);  // POSIX: a data pointer from dlsym holds the function's address
    return f;
  }();
  return make;
}

}  // namespace

void drawMontage(const MontageJob& job) {
  static const auto draw = [] {
    makeBackend();  // loads the module, or throws
    void* module = dlopen(CCSIM_FRAMES_MODULE, RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
    void* symbol = module != nullptr ? dlsym(module, "ccsim_draw_montage") : nullptr;
    if (symbol == nullptr)
      throw std::runtime_error(std::string("the renderer module ") + CCSIM_FRAMES_MODULE + " has no ccsim_draw_montage");
    void (*f)(const MontageJob&) = nullptr;
    std::memcpy(&f, &symbol, sizeof f);
    return f;
  }();
  draw(job);
}

FrameSink::FrameSink(const scenario::Scenario& s, std::vector<std::string> telemetry_columns, fs::path data_dir,
                     bool render) {
  if (render) backend_.reset(makeBackend()(s, std::move(telemetry_columns), data_dir));
}

FrameSink::~FrameSink() = default;

void FrameSink::open(const fs::path& dir) {
  if (backend_) backend_->open(dir);
}

void FrameSink::record(const std::vector<double>& row) {
  if (backend_) backend_->record(row);
}

void FrameSink::frame(long k, const plant::PlantState& state, const FrameInfo& info) {
  if (backend_) backend_->frame(k, state, info);
}

void FrameSink::pass(const plant::PlantState& state) {
  if (backend_) backend_->pass(state);
}

void FrameSink::finish() {
  if (backend_) backend_->finish();
}

}  // namespace ccsim::sim
