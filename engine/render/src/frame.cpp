// One frame of the scene: the draw list and its bounds, the light fitted to them, the shadow pass, the main pass, the lines.
#include "renderer_impl.hpp"

namespace ccsim::render {

namespace {

// The light's orthographic view-projection fitted to the bounds [lo, hi] extended down to the table, and the world size
// of one shadow-map texel.
void fitLight(const Vec3& lo, const Vec3& hi, double table_z_m, Mat4& light_view_proj, double& shadow_texel_m) {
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

}  // namespace

// A body into the draw list (opaque or transparent by its alpha): model = T * R * S, a mesh scaled by its footprint
// and placed by the centre of its bounds; its world bounds widen [lo, hi].
void Renderer::Impl::addBody(const SceneBody& body, const Vec3& eye, Vec3& lo, Vec3& hi) {
  const detail::GpuMesh& mesh = meshFor(body);
  const Mat3 r = detail::rotationFromQuaternion(body.quaternion_wxyz);
  Vec3 s = body.shape == Shape::Sphere ? Vec3{body.size_m[0], body.size_m[0], body.size_m[0]} : body.size_m;
  Vec3 centre{0, 0, 0};  // of the mesh's bounds, in its own frame
  if (body.shape == Shape::Mesh && body.mesh_own_frame) {
    s = body.size_m;  // the mesh's own frame, scaled: centre stays 0
  } else if (body.shape == Shape::Mesh) {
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
}

// The frame's plan from the scene: the camera (checked), the draw lists (opaque, transparent: members, reused) with
// their world bounds, the solar arrays' ribbons (uploaded), the anti-aliasing rectangle, the table's height, and the
// light's orthographic frustum fitted to the bodies.
Renderer::Impl::FramePlan Renderer::Impl::planFrame(const SceneSnapshot& scene) {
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
  for (const SceneBody& body : scene.bodies) addBody(body, eye, lo, hi);
  for (const SceneBody& body : strip_bodies) addBody(body, eye, lo, hi);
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
    if (scene.table && tilt + half_diag > std::atan(20.0)) aa_rect = {0, 0, config.width, config.height};
  }
  const double table_z_m = has_bodies ? lo[2] - kTableGap_m : 0.0;

  // Light: orthographic, fitted to the bodies' bounds extended down to the table.
  Mat4 light_view_proj = detail::identity4();
  double shadow_texel_m = 0.0;  // world size of one shadow-map texel
  if (has_bodies) fitLight(lo, hi, table_z_m, light_view_proj, shadow_texel_m);

  FramePlan planned;
  planned.eye = eye;
  planned.target = target;
  planned.distance_m = distance_m;
  planned.fov_y_deg = cam.fov_y_deg;
  planned.view_proj = view_proj;
  planned.light_view_proj = light_view_proj;
  planned.table_z_m = table_z_m;
  planned.shadow_texel_m = shadow_texel_m;
  planned.has_bodies = has_bodies;
  planned.aa_rect = aa_rect;
  return planned;
}

// The shadow pass: the bodies' depth from the light (the table receives but never casts).
void Renderer::Impl::shadowPass(const FramePlan& plan) {
  const bool has_bodies = plan.has_bodies;
  const Mat4& light_view_proj = plan.light_view_proj;
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);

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
}

// Table: a large quad centred under the camera target, with a faint grid for scale and motion; its own
// program (shaders/table.frag). One shadow tap where a shadow-map texel is no larger than a pixel at the
// camera's target distance, four where it is larger (close-up cameras).
void Renderer::Impl::drawTable(const FramePlan& plan, const Camera& cam, const std::array<float, 16>& view_proj_f,
                               const std::array<float, 16>& light_vp_f) {
  const Vec3 eye = plan.eye;
  const Vec3 target = plan.target;
  const double distance_m = plan.distance_m;
  const double shadow_texel_m = plan.shadow_texel_m;
  const double table_z_m = plan.table_z_m;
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

// The main pass: the frame's uniforms, the table, the opaque bodies, then the transparent ones back to front.
void Renderer::Impl::mainPass(const FramePlan& plan, const SceneSnapshot& scene) {
  const Vec3 eye = plan.eye;
  const Mat4& view_proj = plan.view_proj;
  const auto light_vp_f = detail::toFloat(plan.light_view_proj);
  const double shadow_texel_m = plan.shadow_texel_m;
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
  // frame's uniforms only when some item needs it, so a plain scene issues no GL calls for it.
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

  if (scene.table) drawTable(plan, scene.camera, view_proj_f, light_vp_f);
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
}

// Polylines as screen-space quads (geometry shader).
void Renderer::Impl::linePass(const FramePlan& plan, const std::vector<ScenePolyline>& polylines) {
  const auto view_proj_f = detail::toFloat(plan.view_proj);
  if (!polylines.empty()) {
    line_points.clear();
    for (const auto& line : polylines) {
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
    for (const auto& line : polylines) {
      const auto count = static_cast<GLint>(line.points_m.size());
      if (count >= 2) {
        glUniform1f(line_width, std::max(line.width_px, 0.5f));
        glUniform4fv(line_color, 1, line.color_rgba.data());
        glDrawArrays(GL_LINE_STRIP, first, count);
      }
      first += count;
    }
  }
}

// One frame: a list of stages, as the plan, the passes and the post-processing (post.cpp) are.
void Renderer::Impl::render(const SceneSnapshot& scene) {
  gl->makeCurrent();
  stage_start = std::chrono::steady_clock::now();
  while (glGetError() != GL_NO_ERROR) {
  }  // report only this frame's errors
  const FramePlan plan = planFrame(scene);
  shadowPass(plan);
  mainPass(plan, scene);
  linePass(plan, scene.polylines);
  glBindVertexArray(0);
  glDisable(GL_BLEND);

  // The overlay goes on after the resolve, into the single-sampled target: ImGui anti-aliases its own lines,
  // text and fills, and drawing its large translucent panels at 4 samples cost ~4x the fill (23 ms a frame
  // for three panels at 720p).
  glDisable(GL_DEPTH_TEST);
  times.scene_ms = lap();
  resolve(plan.aa_rect);
  overlay->draw(scene.caption_lines, scene.panels);
  times.overlay_ms = lap();
  read(scene.t_s);
  times.readback_ms = lap();
}

}  // namespace ccsim::render
