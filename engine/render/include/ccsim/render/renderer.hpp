#pragma once
// Offscreen renderer (OSMesa, GL 3.3+ core profile, GLSL shaders, Dear ImGui overlay).
// Only this library includes GL headers; its public headers do not.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ccsim/render/scene.hpp"

namespace ccsim::render {

// Any failure to set up or draw: bad context, wrong GL renderer, missing shader/font/mesh.
// The message names the resolved path or the GL condition that failed.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RendererConfig {
  int width = 640;                 // pixels, > 0
  int height = 360;
  int msaa_samples = 4;            // 0 or 1: off; at most 4 on llvmpipe
  bool fxaa = false;               // post-process anti-aliasing over the bodies' rectangle (msaa_samples <= 1)
  double fps = 30.0;               // used for ImGui's DeltaTime (1 / fps)
  std::string shader_dir;          // folder with the GLSL files
  std::string mesh_dir;            // folder with unit_box.obj, unit_cylinder.obj; empty: <shader_dir>/../assets/meshes
  std::string font_path;           // TTF used by the overlay
  // Meshes loaded at start-up, so a missing or corrupt file fails before any output exists: (label for the
  // message, e.g. the scenario key, and the path). Bodies naming them later find them loaded.
  std::vector<std::pair<std::string, std::string>> preload_meshes;
  float font_size_px = 16.0f;
  std::array<float, 3> background_rgb{0.06f, 0.07f, 0.10f};
  // The table under the bodies: its colour, how dark its grid lines are (0: none), and how dark a shadow on it is
  // (1: the light fully blocked, lit by the ambient term only; less: softer).
  std::array<float, 3> table_rgb{0.50f, 0.52f, 0.55f};
  float grid_strength = 0.18f;
  float table_shadow_strength = 1.0f;
  bool profile_stages = false;     // glFinish between stages so stageTimes() is meaningful (benchmarks only)
};

// Wall time of the last render()'s stages (ms); only meaningful with profile_stages.
struct StageTimes {
  double scene_ms = 0, overlay_ms = 0, readback_ms = 0;
};

// Facts about the GL context, checked at start-up.
struct ContextInfo {
  std::string renderer;   // GL_RENDERER
  std::string version;    // GL_VERSION
  int samples = 0;        // effective MSAA samples of the offscreen target
};

class Renderer {
 public:
  explicit Renderer(const RendererConfig& config);  // throws RenderError
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const ContextInfo& info() const;
  // A Renderer may move between threads, one at a time: call release() on the thread that used it last,
  // then the next call on another thread binds its context there.
  void release();
  const StageTimes& stageTimes() const;
  // Draws the snapshot and reads it back. The returned image stays valid until the next call.
  const Image& render(const SceneSnapshot& scene);  // throws RenderError
  // Draws only plot panels (and caption lines, top-left) on a plain background of the frame's size:
  // the standalone figures (plots/*.png). Same plotting code as the overlay panels.
  const Image& renderPlots(const std::vector<plot::Panel>& panels, const std::array<float, 3>& background_rgb,
                           const std::vector<std::string>& caption_lines = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ccsim::render
