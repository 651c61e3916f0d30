// The renderer (renderer.hpp): the OSMesa context, its targets, shaders and meshes, and the public calls.
#include "renderer_impl.hpp"

namespace ccsim::render {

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


Renderer::Renderer(const RendererConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Renderer::~Renderer() = default;

const ContextInfo& Renderer::info() const { return impl_->info; }
void Renderer::release() { impl_->gl->release(); }
const StageTimes& Renderer::stageTimes() const { return impl_->times; }

const Image& Renderer::render(const SceneSnapshot& scene) {
  impl_->render(scene);
  return impl_->image;
}

const Image& Renderer::renderPlots(const std::vector<plot::Panel>& panels, const std::array<float, 3>& background_rgb,
                                   const std::vector<std::string>& caption_lines) {
  impl_->renderPlots(panels, background_rgb, caption_lines);
  return impl_->image;
}

}  // namespace ccsim::render
