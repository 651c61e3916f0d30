#version 330 core
// Post-process anti-aliasing in the manner of FXAA's "console" variant (T. Lottes, 2011): the luma of four
// bilinear samples at the pixel's corners gives the direction along which the edge runs; the colour is then
// averaged along that direction, two or four samples, keeping the wider average unless it leaves the local
// luma range (which would blur across a thin feature). Nine texture reads a pixel, no branches that
// llvmpipe could skip anyway.
uniform sampler2D u_scene;     // the frame, linear filtering
uniform vec2 u_texel;          // 1 / frame size in pixels

out vec4 frag_color;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main() {
  vec2 uv = gl_FragCoord.xy * u_texel;
  vec3 c_m = texture(u_scene, uv).rgb;
  float l_nw = luma(texture(u_scene, uv + vec2(-0.5, -0.5) * u_texel).rgb);
  float l_ne = luma(texture(u_scene, uv + vec2(0.5, -0.5) * u_texel).rgb);
  float l_sw = luma(texture(u_scene, uv + vec2(-0.5, 0.5) * u_texel).rgb);
  float l_se = luma(texture(u_scene, uv + vec2(0.5, 0.5) * u_texel).rgb);
  float l_m = luma(c_m);
  float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
  float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));

  // Gradient across the edge, turned by 90 degrees: the edge's direction.
  vec2 dir = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
  float dir_reduce = max(0.25 * (l_nw + l_ne + l_sw + l_se) * (1.0 / 8.0), 1.0 / 128.0);
  float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + dir_reduce);
  dir = clamp(dir * scale, vec2(-8.0), vec2(8.0)) * u_texel;

  vec3 near_avg = 0.5 * (texture(u_scene, uv + dir * (1.0 / 3.0 - 0.5)).rgb +
                         texture(u_scene, uv + dir * (2.0 / 3.0 - 0.5)).rgb);
  vec3 wide_avg = 0.5 * near_avg + 0.25 * (texture(u_scene, uv - 0.5 * dir).rgb +
                                           texture(u_scene, uv + 0.5 * dir).rgb);
  float l_wide = luma(wide_avg);
  vec3 rgb = (l_wide < l_min || l_wide > l_max) ? near_avg : wide_avg;
  // Low-contrast pixels keep their exact colour (the usual FXAA thresholds): the table's faint grid, which
  // its shader already anti-aliases, looks the same inside the filtered rectangle and outside it.
  frag_color = vec4(l_max - l_min < max(1.0 / 16.0, 0.125 * l_max) ? c_m : rgb, 1.0);
}
