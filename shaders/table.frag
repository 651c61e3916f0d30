#version 330 core
// The table: a flat, matte receiver of shadows. Its normal is +z everywhere and the light is directional, so
// its unlit and fully lit colours are the same at every fragment and come in as uniforms; per fragment only
// the shadow lookup and the grid remain (on llvmpipe the table covers most of the frame, so this is the
// fragment cost of the scene).
// SHADOW_TAPS (1 or 4) is defined by the renderer: 1 bilinear tap (hardware 2x2 PCF) when a shadow-map texel
// is no larger than a pixel on screen, 4 taps half a texel apart (a 3x3 tent) when it is larger.
in vec3 v_position_w;
in vec4 v_position_light;

uniform vec3 u_unlit_rgb;        // colour * ambient
uniform vec3 u_lit_rgb;          // colour * (ambient + diffuse * light)
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;    // 1 / shadow map size
uniform float u_grid_m;          // grid line spacing in the xy plane
uniform float u_grid_strength;   // how much a grid line darkens the table (0: no grid)

out vec4 frag_color;

float litFraction() {
  vec3 p = v_position_light.xyz / v_position_light.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
#if SHADOW_TAPS == 1
  return texture(u_shadow_map, p);
#else
  vec2 o = vec2(0.5 * u_shadow_texel);
  return 0.25 * (texture(u_shadow_map, vec3(p.xy + vec2(-o.x, -o.y), p.z)) +
                 texture(u_shadow_map, vec3(p.xy + vec2(o.x, -o.y), p.z)) +
                 texture(u_shadow_map, vec3(p.xy + vec2(-o.x, o.y), p.z)) +
                 texture(u_shadow_map, vec3(p.xy + vec2(o.x, o.y), p.z)));
#endif
}

void main() {
  vec3 rgb = mix(u_unlit_rgb, u_lit_rgb, litFraction());
  // Anti-aliased lines one pixel wide: distance to the nearest grid line in screen-space units.
  vec2 cell = v_position_w.xy / u_grid_m;
  vec2 dist = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2(1e-6));
  rgb *= 1.0 - u_grid_strength * (1.0 - clamp(min(dist.x, dist.y), 0.0, 1.0));
  frag_color = vec4(rgb, 1.0);
}
