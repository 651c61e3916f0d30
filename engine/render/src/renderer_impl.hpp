#pragma once
// The renderer's private parts (renderer.cpp: the context, targets, shaders and meshes; frame.cpp: one frame of the
// scene, draw list, light, shadow and main passes, lines; post.cpp: the plot-only frame, the anti-aliasing rectangle,
// resolve and read-back; strip_geometry.cpp: a strip's bodies and the solar array's ribbon).
#include "ccsim/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <optional>

#include "gl_context.hpp"
#include "gl_headers.hpp"
#include "math3d.hpp"
#include "mesh_cache.hpp"
#include "overlay.hpp"
#include "shader.hpp"


namespace ccsim::render {
namespace renderer_detail {

using detail::Mat3;
using detail::Mat4;
using detail::Vec3;


inline constexpr int kMaxMsaaSamples = 4;
inline constexpr int kShadowMapSize = 1024;
inline constexpr double kTableGap_m = 0.002;  // table sits this far below the lowest body
inline const Vec3 kToLight = detail::normalized({-0.45, 0.55, 1.0});  // key light from upper left, in front
inline constexpr std::array<float, 3> kLightRgb{0.85f, 0.84f, 0.80f};
inline constexpr std::array<float, 3> kAmbientRgb{0.30f, 0.31f, 0.34f};
// Studio lighting (the realistic look): the same key, a dimmer ambient and a cool fill from the lower right,
// opposite the key, unshadowed, so that the faces away from the key keep their shape instead of a flat grey.
inline const Vec3 kToFill = detail::normalized({0.65, -0.55, 0.55});
inline constexpr std::array<float, 3> kStudioFillRgb{0.20f, 0.22f, 0.26f};
inline constexpr std::array<float, 3> kStudioAmbientRgb{0.22f, 0.23f, 0.26f};
inline constexpr float kTableGrid_m = 0.25f;

inline std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

inline void checkFramebuffer(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string(what) + " framebuffer incomplete (status 0x" + [status] {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%04x", status);
      return std::string(buf);
    }() + ")");
  }
}

// A 2D texture with linear filtering and clamped edges (the shadow map, the FXAA copy); left unbound.
inline GLuint makeClampedTexture(GLint internal_format, GLsizei w, GLsizei h, GLenum format, GLenum type) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

struct DrawItem {
  const detail::GpuMesh* mesh = nullptr;
  std::array<float, 16> model{};
  std::array<float, 9> normal_matrix{};
  std::array<float, 4> color{};
  std::array<float, 2> pattern_size_m{};  // a patterned surface's length and width (the solar array's ribbon)
  double view_depth_m = 0.0;  // for back-to-front sorting of transparent bodies
};

// strip_geometry.cpp
void stripToBoxes(const SceneStrip& strip, std::vector<SceneBody>& out);
double stripToRibbon(const SceneStrip& strip, std::vector<detail::MeshVertex>& vertices, std::vector<GLuint>& indices);

}  // namespace renderer_detail

using namespace renderer_detail;

struct Renderer::Impl {
  RendererConfig config;
  ContextInfo info;
  std::unique_ptr<detail::GlContext> gl;  // first member: destroyed last, after every GL object

  // GL objects (owned; released in ~Impl with the context current).
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0, resolve_depth = 0;
  GLuint shadow_fbo = 0, shadow_tex = 0;
  GLuint aa_fbo = 0, aa_tex = 0;  // FXAA: a copy of the bodies' rectangle of the frame, read by the pass
  GLuint empty_vao = 0;           // core profile: a draw needs a VAO even when the vertex shader has no inputs
  GLuint line_vao = 0, line_vbo = 0;
  GLsizeiptr line_vbo_bytes = 0;

  // scene_prog: the plain program (bodies without materials in the key lighting); material_progs: the same files
  // compiled with MATERIALS (meshes with materials, every body in the studio lighting), [1] also with SOLAR_CELLS
  // (the solar array's ribbon: llvmpipe runs both sides of a branch, so the pattern is a variant of its own).
  std::optional<detail::ShaderProgram> scene_prog, shadow_prog, line_prog, fxaa_prog;
  std::array<std::optional<detail::ShaderProgram>, 2> material_progs;
  GLint fxaa_scene = -1, fxaa_texel = -1;
  std::array<std::optional<detail::ShaderProgram>, 2> table_progs;  // SHADOW_TAPS 1 and 4
  struct {
    GLint model, normal_matrix, view_proj, light_view_proj, color, to_light, eye, light_rgb, ambient_rgb, specular,
        shininess, shadow_map, shadow_texel, shadow_offset;
  } su{};
  struct MaterialUniforms {
    decltype(su) body;
    GLint fill_to_light, fill_rgb, pattern_size;
  };
  std::array<MaterialUniforms, 2> mus{};
  struct TableUniforms {
    GLint model, normal_matrix, view_proj, light_view_proj, unlit_rgb, lit_rgb, shadow_map, shadow_texel, grid,
        grid_strength;
  };
  std::array<TableUniforms, 2> tu{};
  GLint shadow_mvp = -1;
  GLint line_view_proj = -1, line_viewport = -1, line_width = -1, line_color = -1;

  std::optional<detail::MeshCache> meshes;
  std::vector<std::unique_ptr<detail::GpuMesh>> ribbons;  // one per SolarArray strip, rebuilt every frame
  std::vector<detail::MeshVertex> ribbon_vertices;
  std::vector<GLuint> ribbon_indices;
  const detail::GpuMesh* box = nullptr;
  const detail::GpuMesh* cylinder = nullptr;
  std::optional<detail::GpuMesh> sphere, quad;
  std::optional<detail::Overlay> overlay;

  // Per-frame buffers, reused across frames.
  std::vector<DrawItem> opaque, transparent;
  std::vector<SceneBody> strip_bodies;
  std::vector<float> line_points;
  std::vector<std::uint8_t> readback;
  Image image;
  StageTimes times;
  std::chrono::steady_clock::time_point stage_start;
  double lap() {  // ms since the last lap, after the GL work so far has finished (when profiling)
    if (config.profile_stages) glFinish();
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - stage_start).count();
    stage_start = now;
    return ms;
  }

  explicit Impl(const RendererConfig& c);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void checkContext();
  void createTargets();
  void loadShaders();
  void loadMeshes();
  const detail::GpuMesh& meshFor(const SceneBody& body);
  // One frame of the scene (frame.cpp): its plan, then the passes, then the post-processing (post.cpp).
  struct FramePlan {
    Vec3 eye{}, target{};
    double distance_m = 0, fov_y_deg = 0;
    Mat4 view_proj{}, light_view_proj{};
    double table_z_m = 0, shadow_texel_m = 0;  // the table's height; a shadow-map texel's world size
    bool has_bodies = false;
    std::array<int, 4> aa_rect{0, 0, 0, 0};  // edgeRect's rectangle for FXAA
  };
  void render(const SceneSnapshot& scene);
  FramePlan planFrame(const SceneSnapshot& scene);
  void addBody(const SceneBody& body, const Vec3& eye, Vec3& lo, Vec3& hi);
  void shadowPass(const FramePlan& plan);
  void mainPass(const FramePlan& plan, const SceneSnapshot& scene);
  void drawTable(const FramePlan& plan, const Camera& cam, const std::array<float, 16>& view_proj_f,
                 const std::array<float, 16>& light_vp_f);
  void linePass(const FramePlan& plan, const std::vector<ScenePolyline>& polylines);
  void renderPlots(const std::vector<plot::Panel>& panels, const std::array<float, 3>& background_rgb,
                   const std::vector<std::string>& caption_lines);
  // The frame's rectangle that holds geometry edges (bodies and polylines, projected, with a margin); the
  // table's grid is anti-aliased in its shader and needs no pass. Empty when there is nothing to filter.
  std::array<int, 4> edgeRect(const Mat4& view_proj, const Vec3& lo, const Vec3& hi,
                              const std::vector<ScenePolyline>& polylines) const;
  // MSAA target -> single-sampled target, then FXAA in place over aa_rect (x, y, width, height in GL's bottom-up
  // pixels; empty: none); the single-sampled target is then bound.
  void resolve(const std::array<int, 4>& aa_rect);
  void read(double t_s);     // single-sampled target -> image
};

}  // namespace ccsim::render
