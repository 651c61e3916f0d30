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
namespace {

using detail::Mat3;
using detail::Mat4;
using detail::Vec3;

constexpr int kMaxMsaaSamples = 4;
constexpr int kShadowMapSize = 1024;
constexpr double kTableGap_m = 0.002;  // table sits this far below the lowest body
const Vec3 kToLight = detail::normalized({-0.45, 0.55, 1.0});  // key light from upper left, in front
constexpr std::array<float, 3> kLightRgb{0.85f, 0.84f, 0.80f};
constexpr std::array<float, 3> kAmbientRgb{0.30f, 0.31f, 0.34f};
// Studio lighting (the realistic look): the same key, a dimmer ambient and a cool fill from the lower right,
// opposite the key, unshadowed, so that the faces away from the key keep their shape instead of a flat grey.
const Vec3 kToFill = detail::normalized({0.65, -0.55, 0.55});
constexpr std::array<float, 3> kStudioFillRgb{0.20f, 0.22f, 0.26f};
constexpr std::array<float, 3> kStudioAmbientRgb{0.22f, 0.23f, 0.26f};
constexpr float kTableGrid_m = 0.25f;

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

void checkFramebuffer(const char* what) {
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
GLuint makeClampedTexture(GLint internal_format, GLsizei w, GLsizei h, GLenum format, GLenum type) {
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

}  // namespace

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
  void render(const SceneSnapshot& scene);
  void renderPlots(const std::vector<PlotPanel>& panels, const std::array<float, 3>& background_rgb,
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

namespace {

// A strip's segments as boxes: local +y along the segment, x across (width), z up (thickness).
void stripToBoxes(const SceneStrip& strip, std::vector<SceneBody>& out) {
  for (std::size_t i = 1; i < strip.nodes_m.size(); ++i) {
    const Vec3 a = strip.nodes_m[i - 1], b = strip.nodes_m[i];
    const Vec3 d = detail::sub(b, a);
    const double len = detail::norm(d);
    if (!(len > 1e-9) || !std::isfinite(len)) continue;
    const Vec3 u = detail::scale(d, 1.0 / len);
    // Rotation taking +y onto u: axis y x u, angle acos(y . u).
    const Vec3 axis{u[2], 0.0, -u[0]};
    const double s_len = detail::norm(axis);
    const double angle = std::atan2(s_len, u[1]);
    std::array<double, 4> q{1, 0, 0, 0};
    if (s_len > 1e-12) {
      const double h = std::sin(angle / 2) / s_len;
      q = {std::cos(angle / 2), axis[0] * h, axis[1] * h, axis[2] * h};
    } else if (u[1] < 0) {
      q = {0, 0, 0, 1};  // half turn about z
    }
    SceneBody body;
    body.name = strip.name;
    body.shape = Shape::Box;
    body.position_m = detail::scale(detail::add(a, b), 0.5);
    body.quaternion_wxyz = q;
    body.size_m = {strip.width_m, len + strip.width_m, strip.thickness_m};  // overlap: no gaps at bends
    body.color_rgba = strip.color_rgba;
    out.push_back(body);
  }
}

// A SolarArray strip as one ribbon through its nodes: at each node a cross-section `width_m` across (horizontal,
// square to the mean direction of the neighbouring segments) and `thickness_m` high, so bends are smooth and the
// ends lie exactly at the first and last node. The top face carries the solar-cell pattern with its coordinates
// (u from the first node along the centreline, v across from it, metres); edges silver, the back grey. Returns
// the ribbon's length; no geometry for fewer than two distinct nodes.
double stripToRibbon(const SceneStrip& strip, std::vector<detail::MeshVertex>& vertices, std::vector<GLuint>& indices) {
  vertices.clear();
  indices.clear();
  std::vector<Vec3> nodes;
  for (const auto& p : strip.nodes_m) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (nodes.empty() || detail::norm(detail::sub(p, nodes.back())) > 1e-9) nodes.push_back(p);
  }
  if (nodes.size() < 2) return 0.0;
  const std::size_t n = nodes.size();
  std::vector<Vec3> tangent(n), across(n), up(n);
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = detail::sub(nodes[std::min(i + 1, n - 1)], nodes[i == 0 ? 0 : i - 1]);
    tangent[i] = detail::scale(d, 1.0 / detail::norm(d));
    // Across: horizontal and square to the tangent (z x t); for a vertical tangent, world x.
    Vec3 a{-tangent[i][1], tangent[i][0], 0.0};
    const double a_len = detail::norm(a);
    a = a_len > 1e-9 ? detail::scale(a, 1.0 / a_len) : Vec3{1, 0, 0};
    across[i] = a;
    up[i] = {tangent[i][1] * a[2] - tangent[i][2] * a[1], tangent[i][2] * a[0] - tangent[i][0] * a[2],
             tangent[i][0] * a[1] - tangent[i][1] * a[0]};  // t x a: +z for a strip in the plane
    if (i > 0) u[i] = u[i - 1] + detail::norm(detail::sub(nodes[i], nodes[i - 1]));
  }
  const double half_w = 0.5 * strip.width_m, half_t = 0.5 * strip.thickness_m;
  const auto f3 = [](const Vec3& v) {
    return std::array<float, 3>{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  };
  const auto corner = [&](std::size_t i, double side, double height) {
    return detail::add(nodes[i], detail::add(detail::scale(across[i], side * half_w), detail::scale(up[i], height * half_t)));
  };
  const std::array<float, 4> edge_rgba{0.72f, 0.73f, 0.76f, 1.0f}, back_rgba{0.52f, 0.53f, 0.56f, 1.0f};
  const std::array<float, 4> edge_spec{0.60f, 0.60f, 0.62f, 40.0f}, back_spec{0.15f, 0.15f, 0.15f, 12.0f};
  // A quad a-b-c-d, wound counter-clockwise seen along `outward`.
  const auto quad = [&](const std::array<Vec3, 4>& p, const std::array<Vec3, 4>& normals, const Vec3& outward,
                        const std::array<float, 4>& rgba, const std::array<float, 4>& spec,
                        const std::array<std::array<float, 2>, 4>& uv, float pattern) {
    const auto base = static_cast<GLuint>(vertices.size());
    for (std::size_t k = 0; k < 4; ++k) {
      detail::MeshVertex v{f3(p[k]), f3(normals[k])};
      v.color = rgba;
      v.specular = spec;
      v.pattern = {uv[k][0], uv[k][1], pattern};
      vertices.push_back(v);
    }
    const Vec3 e1 = detail::sub(p[1], p[0]), e2 = detail::sub(p[2], p[0]);
    const Vec3 c{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const bool ccw = c[0] * outward[0] + c[1] * outward[1] + c[2] * outward[2] >= 0;
    if (ccw) indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else indices.insert(indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  };
  const auto neg = [](const Vec3& v) { return Vec3{-v[0], -v[1], -v[2]}; };
  const float solar = static_cast<float>(detail::SurfacePattern::SolarCells);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t j = i + 1;
    const auto ui = static_cast<float>(u[i]), uj = static_cast<float>(u[j]);
    const auto hw = static_cast<float>(half_w);
    const Vec3 mid_up = detail::add(up[i], up[j]), mid_across = detail::add(across[i], across[j]);
    quad({corner(i, -1, 1), corner(i, 1, 1), corner(j, 1, 1), corner(j, -1, 1)}, {up[i], up[i], up[j], up[j]}, mid_up,
         {1, 1, 1, 1}, edge_spec, {{{ui, -hw}, {ui, hw}, {uj, hw}, {uj, -hw}}}, solar);
    quad({corner(i, -1, -1), corner(i, 1, -1), corner(j, 1, -1), corner(j, -1, -1)},
         {neg(up[i]), neg(up[i]), neg(up[j]), neg(up[j])}, neg(mid_up), back_rgba, back_spec, {}, 0.0f);
    quad({corner(i, 1, -1), corner(i, 1, 1), corner(j, 1, 1), corner(j, 1, -1)}, {across[i], across[i], across[j], across[j]},
         mid_across, edge_rgba, edge_spec, {}, 0.0f);
    quad({corner(i, -1, -1), corner(i, -1, 1), corner(j, -1, 1), corner(j, -1, -1)},
         {neg(across[i]), neg(across[i]), neg(across[j]), neg(across[j])}, neg(mid_across), edge_rgba, edge_spec, {},
         0.0f);
  }
  for (const std::size_t i : {std::size_t{0}, n - 1}) {
    const Vec3 out = i == 0 ? neg(tangent[0]) : tangent[n - 1];
    quad({corner(i, -1, -1), corner(i, 1, -1), corner(i, 1, 1), corner(i, -1, 1)}, {out, out, out, out}, out, edge_rgba,
         edge_spec, {}, 0.0f);
  }
  return u[n - 1];
}

}  // namespace

Renderer::Impl::Impl(const RendererConfig& c) : config(c) {
  if (config.width <= 0 || config.height <= 0) {
    throw RenderError("renderer size must be positive, got " + std::to_string(config.width) + "x" +
                      std::to_string(config.height));
  }
  if (config.msaa_samples < 0 || config.msaa_samples > kMaxMsaaSamples) {
    throw RenderError("msaa_samples must be 0..4, got " + std::to_string(config.msaa_samples));
  }
  if (!(config.fps > 0.0)) throw RenderError("renderer fps must be > 0");
  if (config.fxaa && config.msaa_samples > 1) throw RenderError("choose FXAA or MSAA, not both");
  gl = detail::createOsMesaContext();
  gl->makeCurrent();
  checkContext();
  createTargets();
  loadShaders();
  loadMeshes();
  overlay.emplace(config.width, config.height, config.fps, config.font_path, config.font_size_px);
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", err);
    throw RenderError(std::string("GL error ") + buf + " while setting up the renderer on " + info.renderer);
  }
  image.width = config.width;
  image.height = config.height;
  image.rgba.assign(static_cast<std::size_t>(config.width) * static_cast<std::size_t>(config.height) * 4, 0);
  readback.assign(image.rgba.size(), 0);
}

Renderer::Impl::~Impl() {
  try {
    gl->makeCurrent();
  } catch (...) {
    return;  // nothing sensible to release into
  }
  overlay.reset();
  sphere.reset();
  quad.reset();
  meshes.reset();
  ribbons.clear();
  scene_prog.reset();
  for (auto& p : material_progs) p.reset();
  for (auto& p : table_progs) p.reset();
  shadow_prog.reset();
  line_prog.reset();
  fxaa_prog.reset();
  glDeleteTextures(1, &aa_tex);
  glDeleteFramebuffers(1, &aa_fbo);
  glDeleteVertexArrays(1, &empty_vao);
  glDeleteBuffers(1, &line_vbo);
  glDeleteVertexArrays(1, &line_vao);
  glDeleteTextures(1, &shadow_tex);
  glDeleteFramebuffers(1, &shadow_fbo);
  const std::array<GLuint, 4> rbs{msaa_color, msaa_depth, resolve_color, resolve_depth};
  glDeleteRenderbuffers(static_cast<GLsizei>(rbs.size()), rbs.data());
  glDeleteFramebuffers(1, &msaa_fbo);
  glDeleteFramebuffers(1, &resolve_fbo);
  glFinish();
}

void Renderer::Impl::checkContext() {
  info.renderer = glString(GL_RENDERER);
  info.version = glString(GL_VERSION);
  if (info.renderer.find("llvmpipe") == std::string::npos && info.renderer.find("softpipe") == std::string::npos) {
    throw RenderError("GL_RENDERER is '" + info.renderer +
                      "', expected Mesa llvmpipe or softpipe (is -lGL linked before -lOSMesa?)");
  }
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw RenderError("GL version " + info.version + " is below the required 3.3 core profile");
  }
}

void Renderer::Impl::createTargets() {
  const GLsizei w = config.width, h = config.height;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (w > max_size || h > max_size) {
    throw RenderError("renderer size " + std::to_string(w) + "x" + std::to_string(h) + " exceeds GL's maximum " +
                      std::to_string(max_size));
  }
  // Single-sample target: the readback source (and the draw target when MSAA is off).
  glGenFramebuffers(1, &resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glGenRenderbuffers(1, &resolve_color);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color);
  const bool msaa = config.msaa_samples > 1;
  if (!msaa) {
    glGenRenderbuffers(1, &resolve_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, resolve_depth);
  }
  checkFramebuffer("single-sample");

  if (msaa) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (config.msaa_samples > max_samples) {
      throw RenderError("msaa_samples " + std::to_string(config.msaa_samples) + " exceeds GL_MAX_SAMPLES " +
                        std::to_string(max_samples) + " of " + info.renderer);
    }
    glGenFramebuffers(1, &msaa_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    glGenRenderbuffers(1, &msaa_color);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, config.msaa_samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
    glGenRenderbuffers(1, &msaa_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, config.msaa_samples, GL_DEPTH24_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    checkFramebuffer("multisampled");
  }
  // Effective sample count of the draw target: a silent fallback would change every golden image.
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  info.samples = samples;
  const int expected = msaa ? config.msaa_samples : 0;
  if (samples != expected) {
    throw RenderError("requested " + std::to_string(expected) + " MSAA samples but the framebuffer has " +
                      std::to_string(samples) + " on " + info.renderer);
  }

  // Shadow map: depth texture compared in the shader (sampler2DShadow, hardware 2x2 PCF).
  shadow_tex = makeClampedTexture(GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, GL_DEPTH_COMPONENT,
                                  GL_UNSIGNED_INT);
  glBindTexture(GL_TEXTURE_2D, shadow_tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  checkFramebuffer("shadow map");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  if (config.fxaa) {
    aa_tex = makeClampedTexture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE);
    glGenFramebuffers(1, &aa_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, aa_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, aa_tex, 0);
    checkFramebuffer("FXAA copy");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glGenVertexArrays(1, &empty_vao);
  glGenVertexArrays(1, &line_vao);
  glGenBuffers(1, &line_vbo);
  glBindVertexArray(line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

void Renderer::Impl::loadShaders() {
  auto path = [&](const char* name) { return detail::resolvePath(config.shader_dir, name); };
  scene_prog.emplace(path("scene.vert"), "", path("scene.frag"));
  shadow_prog.emplace(path("shadow.vert"), "", path("shadow.frag"));
  line_prog.emplace(path("line.vert"), path("line.geom"), path("line.frag"));
  if (config.fxaa) {
    fxaa_prog.emplace(path("fxaa.vert"), "", path("fxaa.frag"));
    fxaa_scene = fxaa_prog->uniform("u_scene");
    fxaa_texel = fxaa_prog->uniform("u_texel");
  }
  const auto bodyUniforms = [](const detail::ShaderProgram& s) {
    return decltype(su){s.uniform("u_model"),      s.uniform("u_normal_matrix"), s.uniform("u_view_proj"),
                        s.uniform("u_light_view_proj"), s.uniform("u_color"),  s.uniform("u_to_light_w"),
                        s.uniform("u_eye_w"),      s.uniform("u_light_rgb"),     s.uniform("u_ambient_rgb"),
                        s.uniform("u_specular"),   s.uniform("u_shininess"),     s.uniform("u_shadow_map"),
                        s.uniform("u_shadow_texel"), s.uniform("u_shadow_offset_m")};
  };
  su = bodyUniforms(*scene_prog);
  for (std::size_t i = 0; i < material_progs.size(); ++i) {
    const auto& m = material_progs[i].emplace(path("scene.vert"), "", path("scene.frag"),
                                              i == 0 ? "#define MATERIALS 1\n" : "#define MATERIALS 1\n#define SOLAR_CELLS 1\n",
                                              "#define MATERIALS 1\n");
    mus[i] = {bodyUniforms(m), m.uniform("u_fill_to_light_w"), m.uniform("u_fill_rgb"), m.uniform("u_pattern_size_m")};
  }
  for (std::size_t i = 0; i < table_progs.size(); ++i) {
    const auto& t = table_progs[i].emplace(path("scene.vert"), "", path("table.frag"),
                                           i == 0 ? "#define SHADOW_TAPS 1\n" : "#define SHADOW_TAPS 4\n");
    tu[i] = {t.uniform("u_model"),     t.uniform("u_normal_matrix"), t.uniform("u_view_proj"),
             t.uniform("u_light_view_proj"), t.uniform("u_unlit_rgb"), t.uniform("u_lit_rgb"),
             t.uniform("u_shadow_map"), t.uniform("u_shadow_texel"), t.uniform("u_grid_m"),
             t.uniform("u_grid_strength")};
  }
  shadow_mvp = shadow_prog->uniform("u_light_mvp");
  line_view_proj = line_prog->uniform("u_view_proj");
  line_viewport = line_prog->uniform("u_viewport_px");
  line_width = line_prog->uniform("u_width_px");
  line_color = line_prog->uniform("u_color");
}

void Renderer::Impl::loadMeshes() {
  const std::string dir = config.mesh_dir.empty()
                              ? (std::filesystem::path(config.shader_dir) / ".." / "assets" / "meshes").string()
                              : config.mesh_dir;
  meshes.emplace(dir);
  box = &meshes->get(detail::resolvePath(dir, "unit_box.obj"));
  cylinder = &meshes->get(detail::resolvePath(dir, "unit_cylinder.obj"));
  for (const auto& [label, path] : config.preload_meshes) {
    try {
      meshes->get(path);
    } catch (const RenderError& e) {
      throw RenderError(label + ": " + e.what());
    }
  }
  std::vector<detail::MeshVertex> vertices;
  std::vector<GLuint> indices;
  detail::makeSphere(48, 24, vertices, indices);
  sphere.emplace(vertices, indices);
  detail::makeQuad(vertices, indices);
  quad.emplace(vertices, indices);
}

const detail::GpuMesh& Renderer::Impl::meshFor(const SceneBody& body) {
  switch (body.shape) {
    case Shape::Box: return *box;
    case Shape::Cylinder: return *cylinder;
    case Shape::Sphere: return *sphere;
    case Shape::Mesh:
      if (body.mesh.empty()) throw RenderError("body '" + body.name + "' has Shape::Mesh but no mesh path");
      return meshes->get(body.mesh);
  }
  throw RenderError("body '" + body.name + "' has an unknown shape");
}

void Renderer::Impl::render(const SceneSnapshot& scene) {
  gl->makeCurrent();
  stage_start = std::chrono::steady_clock::now();
  while (glGetError() != GL_NO_ERROR) {
  }  // report only this frame's errors
  const Camera& cam = scene.camera;
  const Vec3 eye = cam.eye_m;
  const Vec3 target = cam.target_m;
  const double distance_m = detail::norm(detail::sub(target, eye));
  if (!(distance_m > 1e-9) || !std::isfinite(distance_m)) {
    throw RenderError("camera eye and target must be distinct and finite");
  }
  if (!(cam.fov_y_deg > 0.0 && cam.fov_y_deg < 179.0)) throw RenderError("camera fov_y_deg must be in (0, 179)");
  const double aspect = static_cast<double>(config.width) / static_cast<double>(config.height);
  const Mat4 view = detail::lookAt(eye, target, cam.up);
  const Mat4 proj =
      detail::perspective(cam.fov_y_deg * std::numbers::pi / 180.0, aspect, distance_m * 0.02, distance_m * 60.0);
  const Mat4 view_proj = detail::mul(proj, view);

  // Draw list: model = T * R * S; world bounds from each mesh's local box.
  opaque.clear();
  transparent.clear();
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  strip_bodies.clear();
  for (const SceneStrip& strip : scene.strips)
    if (strip.style == StripStyle::Boxes) stripToBoxes(strip, strip_bodies);
  auto addBody = [&](const SceneBody& body) {
    const detail::GpuMesh& mesh = meshFor(body);
    const Mat3 r = detail::rotationFromQuaternion(body.quaternion_wxyz);
    Vec3 s = body.shape == Shape::Sphere ? Vec3{body.size_m[0], body.size_m[0], body.size_m[0]} : body.size_m;
    Vec3 centre{0, 0, 0};  // of the mesh's bounds, in its own frame
    if (body.shape == Shape::Mesh) {
      double k = INFINITY;
      for (int c = 0; c < 3; ++c) {
        const double extent = mesh.boundsMax()[c] - mesh.boundsMin()[c];
        centre[c] = 0.5 * (mesh.boundsMax()[c] + mesh.boundsMin()[c]);
        if (c < 2 && extent > 1e-12) k = std::min(k, body.size_m[c] / extent);  // the footprint decides
      }
      if (!std::isfinite(k)) throw RenderError("mesh " + body.mesh + " of body '" + body.name + "' has no extent");
      s = {k, k, k};
    }
    Mat4 model = detail::identity4();
    Mat3 normal{};
    for (int c = 0; c < 3; ++c) {
      const double inv = std::abs(s[c]) > 1e-12 ? 1.0 / s[c] : 0.0;
      for (int row = 0; row < 3; ++row) {
        model[c * 4 + row] = r[c * 3 + row] * s[c];
        normal[c * 3 + row] = r[c * 3 + row] * inv;
      }
    }
    // Origin: the body's position, less the rotated, scaled centre of a mesh's bounds.
    for (int row = 0; row < 3; ++row) {
      double offset = 0;
      for (int c = 0; c < 3; ++c) offset += model[c * 4 + row] * centre[c];
      model[12 + row] = body.position_m[static_cast<std::size_t>(row)] - offset;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 local{(corner & 1) ? mesh.boundsMax()[0] : mesh.boundsMin()[0],
                       (corner & 2) ? mesh.boundsMax()[1] : mesh.boundsMin()[1],
                       (corner & 4) ? mesh.boundsMax()[2] : mesh.boundsMin()[2]};
      const Vec3 w = detail::transformPoint(model, local);
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], w[i]);
        hi[i] = std::max(hi[i], w[i]);
      }
    }
    DrawItem item;
    item.mesh = &mesh;
    item.model = detail::toFloat(model);
    item.normal_matrix = detail::toFloat(normal);
    item.color = body.color_rgba;
    item.view_depth_m = detail::norm(detail::sub(body.position_m, eye));
    (body.color_rgba[3] < 1.0f ? transparent : opaque).push_back(item);
  };
  for (const SceneBody& body : scene.bodies) addBody(body);
  for (const SceneBody& body : strip_bodies) addBody(body);
  bool has_ribbons = false;
  std::size_t ribbon_count = 0;
  for (const SceneStrip& strip : scene.strips) {
    if (strip.style != StripStyle::SolarArray) continue;
    const double length_m = stripToRibbon(strip, ribbon_vertices, ribbon_indices);
    if (ribbon_indices.empty()) continue;
    if (ribbons.size() <= ribbon_count)
      ribbons.push_back(std::make_unique<detail::GpuMesh>(ribbon_vertices, ribbon_indices, true));
    else
      ribbons[ribbon_count]->update(ribbon_vertices, ribbon_indices);
    const detail::GpuMesh& mesh = *ribbons[ribbon_count++];
    for (std::size_t i = 0; i < 3; ++i) {  // world coordinates already
      lo[i] = std::min(lo[i], static_cast<double>(mesh.boundsMin()[i]));
      hi[i] = std::max(hi[i], static_cast<double>(mesh.boundsMax()[i]));
    }
    DrawItem item;
    item.mesh = &mesh;
    item.model = detail::toFloat(detail::identity4());
    item.normal_matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    item.color = strip.color_rgba;
    item.pattern_size_m = {static_cast<float>(length_m), static_cast<float>(strip.width_m)};
    const Vec3 centre = detail::scale(detail::add(strip.nodes_m.front(), strip.nodes_m.back()), 0.5);
    item.view_depth_m = detail::norm(detail::sub(centre, eye));
    (strip.color_rgba[3] < 1.0f ? transparent : opaque).push_back(item);
    has_ribbons = true;
  }
  const bool has_bodies = !scene.bodies.empty() || !strip_bodies.empty() || has_ribbons;
  std::array<int, 4> aa_rect{0, 0, 0, 0};
  if (config.fxaa) {
    aa_rect = edgeRect(view_proj, lo, hi, scene.polylines);
    // A tilted camera may see the table's far edge (the quad reaches 20 camera distances from the target):
    // then the whole frame is filtered. Straight-down views (top_down, follow_ee) keep the rectangle.
    const Vec3 dir = detail::scale(detail::sub(target, eye), 1.0 / distance_m);
    const double tilt = std::acos(std::clamp(-dir[2], -1.0, 1.0));
    const double half_diag =
        std::atan(std::tan(cam.fov_y_deg * std::numbers::pi / 360.0) * std::sqrt(1.0 + aspect * aspect));
    if (tilt + half_diag > std::atan(20.0)) aa_rect = {0, 0, config.width, config.height};
  }
  const double table_z_m = has_bodies ? lo[2] - kTableGap_m : 0.0;

  // Light: orthographic, fitted to the bodies' bounds extended down to the table.
  Mat4 light_view_proj = detail::identity4();
  double shadow_texel_m = 0.0;  // world size of one shadow-map texel
  if (has_bodies) {
    const Vec3 centre = detail::scale(detail::add(lo, Vec3{hi[0], hi[1], table_z_m}), 0.5);
    const Vec3 light_eye = detail::add(centre, kToLight);
    const Mat4 light_view = detail::lookAt(light_eye, centre, {0, 1, 0});
    Vec3 llo{INFINITY, INFINITY, INFINITY}, lhi{-INFINITY, -INFINITY, -INFINITY};
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 w{(corner & 1) ? hi[0] : lo[0], (corner & 2) ? hi[1] : lo[1], (corner & 4) ? hi[2] : table_z_m};
      const Vec3 l = detail::transformPoint(light_view, w);
      for (int i = 0; i < 3; ++i) {
        llo[i] = std::min(llo[i], l[i]);
        lhi[i] = std::max(lhi[i], l[i]);
      }
    }
    const double margin_m = 0.02 + 0.02 * detail::norm(detail::sub(hi, lo));
    // Light looks down -z in its view space: near/far are negated z.
    const double far_m = -llo[2] + margin_m + detail::norm(detail::sub(hi, lo));
    shadow_texel_m = (std::max(lhi[0] - llo[0], lhi[1] - llo[1]) + 2 * margin_m) / kShadowMapSize;
    light_view_proj = detail::mul(detail::ortho(llo[0] - margin_m, lhi[0] + margin_m, llo[1] - margin_m,
                                                lhi[1] + margin_m, -lhi[2] - margin_m, far_m),
                                  light_view);
  }
  const auto light_vp_f = detail::toFloat(light_view_proj);

  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);

  // Shadow pass (bodies only; the table receives but never casts).
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  if (has_bodies) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glUseProgram(shadow_prog->id());
    auto cast = [&](const DrawItem& item) {
      Mat4 model{};
      for (std::size_t i = 0; i < 16; ++i) model[i] = item.model[i];
      const auto mvp = detail::toFloat(detail::mul(light_view_proj, model));
      glUniformMatrix4fv(shadow_mvp, 1, GL_FALSE, mvp.data());
      item.mesh->draw();
    };
    for (const auto& item : opaque) cast(item);
    for (const auto& item : transparent) cast(item);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // Main pass.
  const bool msaa = config.msaa_samples > 1;
  glBindFramebuffer(GL_FRAMEBUFFER, msaa ? msaa_fbo : resolve_fbo);
  glViewport(0, 0, config.width, config.height);
  glClearColor(config.background_rgb[0], config.background_rgb[1], config.background_rgb[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDepthFunc(GL_LEQUAL);

  glUseProgram(scene_prog->id());
  const auto view_proj_f = detail::toFloat(view_proj);
  const auto to_light_f = detail::toFloat(kToLight);
  const auto eye_f = detail::toFloat(eye);
  glUniformMatrix4fv(su.view_proj, 1, GL_FALSE, view_proj_f.data());
  glUniformMatrix4fv(su.light_view_proj, 1, GL_FALSE, light_vp_f.data());
  glUniform3fv(su.to_light, 1, to_light_f.data());
  glUniform3fv(su.eye, 1, eye_f.data());
  glUniform3fv(su.light_rgb, 1, kLightRgb.data());
  glUniform3fv(su.ambient_rgb, 1, kAmbientRgb.data());
  glUniform1f(su.shadow_texel, 1.0f / static_cast<float>(kShadowMapSize));
  glUniform1f(su.shadow_offset, static_cast<float>(2.0 * shadow_texel_m));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_tex);
  glUniform1i(su.shadow_map, 0);

  // The materials program draws meshes with materials (and everything in the studio lighting); it gets the
  // frame's uniforms only when some item needs it, so a plain scene issues the same GL calls as before it existed.
  const bool studio = scene.lighting == Lighting::Studio;
  // 0: the plain program, 1: materials, 2: materials with the solar cells.
  const auto programOf = [&](const DrawItem& item) {
    if (item.pattern_size_m[0] > 0.0f) return 2;
    return studio || item.mesh->hasMaterials() ? 1 : 0;
  };
  std::array<bool, 2> used{false, false};
  for (const auto* list : {&opaque, &transparent})
    for (const auto& item : *list)
      if (const int p = programOf(item); p > 0) used[static_cast<std::size_t>(p - 1)] = true;
  for (std::size_t i = 0; i < material_progs.size(); ++i) {
    if (!used[i]) continue;
    const std::array<float, 3> no_fill{0, 0, 0};
    const auto fill_f = detail::toFloat(kToFill);
    const MaterialUniforms& m = mus[i];
    glUseProgram(material_progs[i]->id());
    glUniformMatrix4fv(m.body.view_proj, 1, GL_FALSE, view_proj_f.data());
    glUniformMatrix4fv(m.body.light_view_proj, 1, GL_FALSE, light_vp_f.data());
    glUniform3fv(m.body.to_light, 1, to_light_f.data());
    glUniform3fv(m.body.eye, 1, eye_f.data());
    glUniform3fv(m.body.light_rgb, 1, kLightRgb.data());
    glUniform3fv(m.body.ambient_rgb, 1, (studio ? kStudioAmbientRgb : kAmbientRgb).data());
    glUniform3fv(m.fill_to_light, 1, fill_f.data());
    glUniform3fv(m.fill_rgb, 1, (studio ? kStudioFillRgb : no_fill).data());
    glUniform1f(m.body.shadow_texel, 1.0f / static_cast<float>(kShadowMapSize));
    glUniform1f(m.body.shadow_offset, static_cast<float>(2.0 * shadow_texel_m));
    glUniform1i(m.body.shadow_map, 0);
    glUseProgram(scene_prog->id());
  }
  int bound = 0;  // which body program is in use
  auto drawItem = [&](const DrawItem& item) {
    const int p = programOf(item);
    if (p != bound) {
      glUseProgram(p == 0 ? scene_prog->id() : material_progs[static_cast<std::size_t>(p - 1)]->id());
      bound = p;
    }
    const auto& u = p == 0 ? su : mus[static_cast<std::size_t>(p - 1)].body;
    glUniformMatrix4fv(u.model, 1, GL_FALSE, item.model.data());
    glUniformMatrix3fv(u.normal_matrix, 1, GL_FALSE, item.normal_matrix.data());
    glUniform4fv(u.color, 1, item.color.data());
    if (p == 2) glUniform2fv(mus[1].pattern_size, 1, item.pattern_size_m.data());
    item.mesh->draw();
  };

  // Table: a large quad centred under the camera target, with a faint grid for scale and motion; its own
  // program (shaders/table.frag). One shadow tap where a shadow-map texel is no larger than a pixel at the
  // camera's target distance, four where it is larger (close-up cameras).
  {
    const double pixel_m = 2.0 * distance_m * std::tan(cam.fov_y_deg * std::numbers::pi / 360.0) / config.height;
    const std::size_t variant = shadow_texel_m <= pixel_m ? 0 : 1;
    const TableUniforms& t = tu[variant];
    const double side_m = distance_m * 40.0;
    Mat4 model = detail::identity4();
    model[0] = side_m;
    model[5] = side_m;
    model[12] = target[0];
    model[13] = target[1];
    model[14] = table_z_m;
    const auto model_f = detail::toFloat(model);
    const std::array<float, 9> normal_f{1, 0, 0, 0, 1, 0, 0, 0, 1};
    // Matte: ambient + Lambert with the fixed normal (seen from below, the lit side faces away).
    const float diffuse = eye[2] >= table_z_m ? static_cast<float>(std::max(kToLight[2], 0.0)) : 0.0f;
    std::array<float, 3> unlit{}, lit{};
    for (int c = 0; c < 3; ++c) {
      lit[c] = config.table_rgb[c] * (kAmbientRgb[c] + diffuse * kLightRgb[c]);
      unlit[c] = config.table_rgb[c] * kAmbientRgb[c];
      if (config.table_shadow_strength < 1.0f) unlit[c] = lit[c] + config.table_shadow_strength * (unlit[c] - lit[c]);
    }
    glUseProgram(table_progs[variant]->id());
    glUniformMatrix4fv(t.view_proj, 1, GL_FALSE, view_proj_f.data());
    glUniformMatrix4fv(t.light_view_proj, 1, GL_FALSE, light_vp_f.data());
    glUniformMatrix4fv(t.model, 1, GL_FALSE, model_f.data());
    glUniformMatrix3fv(t.normal_matrix, 1, GL_FALSE, normal_f.data());
    glUniform3fv(t.unlit_rgb, 1, unlit.data());
    glUniform3fv(t.lit_rgb, 1, lit.data());
    glUniform1i(t.shadow_map, 0);
    glUniform1f(t.shadow_texel, 1.0f / static_cast<float>(kShadowMapSize));
    glUniform1f(t.grid, kTableGrid_m);
    glUniform1f(t.grid_strength, config.grid_strength);
    quad->draw();
    glUseProgram(scene_prog->id());
  }
  glUniform1f(su.specular, 0.30f);
  glUniform1f(su.shininess, 40.0f);
  for (const auto& item : opaque) drawItem(item);
  if (!transparent.empty()) {
    std::stable_sort(transparent.begin(), transparent.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.view_depth_m > b.view_depth_m; });
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (const auto& item : transparent) drawItem(item);
  }

  // Polylines as screen-space quads (geometry shader).
  if (!scene.polylines.empty()) {
    line_points.clear();
    for (const auto& line : scene.polylines) {
      for (const auto& p : line.points_m) {
        line_points.insert(line_points.end(),
                           {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
      }
    }
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    const auto bytes = static_cast<GLsizeiptr>(line_points.size() * sizeof(float));
    if (bytes > line_vbo_bytes) {
      line_vbo_bytes = std::max<GLsizeiptr>(bytes, 2 * line_vbo_bytes);
      glBufferData(GL_ARRAY_BUFFER, line_vbo_bytes, nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, line_points.data());
    glUseProgram(line_prog->id());
    glUniformMatrix4fv(line_view_proj, 1, GL_FALSE, view_proj_f.data());
    glUniform2f(line_viewport, static_cast<float>(config.width), static_cast<float>(config.height));
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    GLint first = 0;
    for (const auto& line : scene.polylines) {
      const auto count = static_cast<GLint>(line.points_m.size());
      if (count >= 2) {
        glUniform1f(line_width, std::max(line.width_px, 0.5f));
        glUniform4fv(line_color, 1, line.color_rgba.data());
        glDrawArrays(GL_LINE_STRIP, first, count);
      }
      first += count;
    }
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);

  // The overlay goes on after the resolve, into the single-sampled target: ImGui anti-aliases its own lines,
  // text and fills, and drawing its large translucent panels at 4 samples cost ~4x the fill (23 ms a frame
  // for three panels at 720p).
  glDisable(GL_DEPTH_TEST);
  times.scene_ms = lap();
  resolve(aa_rect);
  overlay->draw(scene.caption_lines, scene.panels);
  times.overlay_ms = lap();
  read(scene.t_s);
  times.readback_ms = lap();
}

void Renderer::Impl::renderPlots(const std::vector<PlotPanel>& panels, const std::array<float, 3>& background_rgb,
                                 const std::vector<std::string>& caption_lines) {
  gl->makeCurrent();
  while (glGetError() != GL_NO_ERROR) {
  }
  // Plots only, straight into the single-sampled target: a plain background needs no multisampling, and ImGui
  // anti-aliases its own drawing.
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glViewport(0, 0, config.width, config.height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background_rgb[0], background_rgb[1], background_rgb[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  overlay->draw(caption_lines, panels, true);
  read(0.0);
}

std::array<int, 4> Renderer::Impl::edgeRect(const Mat4& view_proj, const Vec3& lo, const Vec3& hi,
                                            const std::vector<ScenePolyline>& polylines) const {
  Vec3 blo = lo, bhi = hi;
  for (const auto& line : polylines) {
    for (const auto& p : line.points_m) {
      for (int i = 0; i < 3; ++i) {
        blo[i] = std::min(blo[i], p[i]);
        bhi[i] = std::max(bhi[i], p[i]);
      }
    }
  }
  if (!(blo[0] <= bhi[0])) return {0, 0, 0, 0};  // nothing drawn but the table
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const double p[4] = {(corner & 1) ? bhi[0] : blo[0], (corner & 2) ? bhi[1] : blo[1], (corner & 4) ? bhi[2] : blo[2], 1.0};
    double c[4] = {0, 0, 0, 0};
    for (int row = 0; row < 4; ++row) {
      for (int k = 0; k < 4; ++k) c[row] += view_proj[k * 4 + row] * p[k];
    }
    if (!(c[3] > 1e-9)) return {0, 0, config.width, config.height};  // a corner behind the eye: filter all
    const double px = (c[0] / c[3] * 0.5 + 0.5) * config.width, py = (c[1] / c[3] * 0.5 + 0.5) * config.height;
    x0 = std::min(x0, px);
    y0 = std::min(y0, py);
    x1 = std::max(x1, px);
    y1 = std::max(y1, py);
  }
  constexpr double kMarginPx = 8.0;  // wide lines, and the filter's reach of a few pixels
  const int ix0 = static_cast<int>(std::clamp(std::floor(x0 - kMarginPx), 0.0, static_cast<double>(config.width)));
  const int iy0 = static_cast<int>(std::clamp(std::floor(y0 - kMarginPx), 0.0, static_cast<double>(config.height)));
  const int ix1 = static_cast<int>(std::clamp(std::ceil(x1 + kMarginPx), 0.0, static_cast<double>(config.width)));
  const int iy1 = static_cast<int>(std::clamp(std::ceil(y1 + kMarginPx), 0.0, static_cast<double>(config.height)));
  return {ix0, iy0, std::max(0, ix1 - ix0), std::max(0, iy1 - iy0)};
}

void Renderer::Impl::resolve(const std::array<int, 4>& aa_rect) {
  if (config.msaa_samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    glBlitFramebuffer(0, 0, config.width, config.height, 0, 0, config.width, config.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glViewport(0, 0, config.width, config.height);
  if (config.fxaa && aa_rect[2] > 0 && aa_rect[3] > 0) {
    // Copy the rectangle, then filter it back in place: the pass reads the copy, writes the frame. The copy
    // reaches further than the filter's reach (4.5 px) so the pass never reads what was not copied.
    const auto [x, y, w, h] = aa_rect;
    constexpr int kReachPx = 6;
    const int cx0 = std::max(0, x - kReachPx), cy0 = std::max(0, y - kReachPx);
    const int cx1 = std::min(config.width, x + w + kReachPx), cy1 = std::min(config.height, y + h + kReachPx);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, aa_fbo);
    glBlitFramebuffer(cx0, cy0, cx1, cy1, cx0, cy0, cx1, cy1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glUseProgram(fxaa_prog->id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, aa_tex);
    glUniform1i(fxaa_scene, 0);
    glUniform2f(fxaa_texel, 1.0f / static_cast<float>(config.width), 1.0f / static_cast<float>(config.height));
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_SCISSOR_TEST);
  }
}

void Renderer::Impl::read(double t_s) {
  // Alpha is 1 everywhere without a fix-up pass: targets are cleared opaque, opaque draws write 1, and every
  // blended draw (transparent bodies, polylines, ImGui) keeps the destination's 1 (alpha blend ONE,
  // ONE_MINUS_SRC_ALPHA: a + 1 (1 - a) = 1). A masked full-frame clear cost 1.2 ms a 720p frame on llvmpipe.
  // tests/render (every pixel of the test scene) and the smoke test (snapshots, fig8) check it.
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glDisable(GL_SCISSOR_TEST);

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, config.width, config.height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", err);
    throw RenderError(std::string("GL error ") + buf + " while rendering frame at t=" + std::to_string(t_s));
  }
  // glReadPixels is bottom-up; Image is top-down.
  const std::size_t row_bytes = static_cast<std::size_t>(config.width) * 4;
  for (int y = 0; y < config.height; ++y) {
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row_bytes,
                readback.data() + static_cast<std::size_t>(config.height - 1 - y) * row_bytes, row_bytes);
  }
}

Renderer::Renderer(const RendererConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Renderer::~Renderer() = default;

const ContextInfo& Renderer::info() const { return impl_->info; }
void Renderer::release() { impl_->gl->release(); }
const StageTimes& Renderer::stageTimes() const { return impl_->times; }

const Image& Renderer::render(const SceneSnapshot& scene) {
  impl_->render(scene);
  return impl_->image;
}

const Image& Renderer::renderPlots(const std::vector<PlotPanel>& panels, const std::array<float, 3>& background_rgb,
                                   const std::vector<std::string>& caption_lines) {
  impl_->renderPlots(panels, background_rgb, caption_lines);
  return impl_->image;
}

}  // namespace ccsim::render
