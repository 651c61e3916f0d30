#version 330 core
// The bodies: Blinn-Phong with one directional key light, ambient fill and a filtered shadow map.
// MATERIALS (the materials program): the vertex's material colour multiplies u_color, its specular colour and
// exponent replace u_specular and u_shininess, a second directional light (the fill, unshadowed; black in the
// plain lighting) is added. SOLAR_CELLS (with MATERIALS; the solar array's ribbon) draws solar cells
// procedurally from the surface coordinates where the vertex's pattern is 1: a variant of its own, because
// llvmpipe evaluates both sides of a branch and the pattern would cost every body's fragments.
in vec3 v_position_w;
in vec3 v_normal_w;
in vec4 v_position_light;
#ifdef MATERIALS
in vec4 v_color;
flat in vec4 v_specular;
in vec2 v_uv;
flat in float v_pattern;
uniform vec3 u_fill_to_light_w;  // unit vector towards the fill light
uniform vec3 u_fill_rgb;
uniform vec2 u_pattern_size_m;   // the patterned surface's length (u) and width (v)
#endif

uniform vec4 u_color;
uniform vec3 u_to_light_w;      // unit vector towards the light
uniform vec3 u_eye_w;
uniform vec3 u_light_rgb;
uniform vec3 u_ambient_rgb;
uniform float u_specular;
uniform float u_shininess;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;    // 1 / shadow map size

out vec4 frag_color;

float litFraction() {
  vec3 p = v_position_light.xyz / v_position_light.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // Four bilinear (hardware 2x2 PCF) taps half a texel apart: soft edges at a third of 3x3 PCF's cost.
  vec2 o = vec2(0.5 * u_shadow_texel);
  float sum = texture(u_shadow_map, vec3(p.xy + vec2(-o.x, -o.y), p.z)) +
              texture(u_shadow_map, vec3(p.xy + vec2(o.x, -o.y), p.z)) +
              texture(u_shadow_map, vec3(p.xy + vec2(-o.x, o.y), p.z)) +
              texture(u_shadow_map, vec3(p.xy + vec2(o.x, o.y), p.z));
  return 0.25 * sum;
}

#ifdef SOLAR_CELLS
// 1 on a line of width `width_m` at every multiple of `pitch_m` (offset by half a pitch), anti-aliased over a
// pixel; 0 elsewhere.
float lines(float x_m, float pitch_m, float width_m) {
  float d = abs(fract(x_m / pitch_m + 0.5) - 0.5) * pitch_m;  // distance to the nearest line (m)
  float aa = max(fwidth(x_m), 1e-6);
  return 1.0 - smoothstep(0.5 * width_m - 0.5 * aa, 0.5 * width_m + 0.5 * aa, d);
}

// A solar array's face: three panels in a silver frame, each a grid of dark blue cells between lighter
// interconnect lines. uv: from the root along the array (u) and across from its centreline (v), metres.
void solarCells(vec2 uv, inout vec3 kd, inout vec3 ks, inout float shininess) {
  float length_m = u_pattern_size_m.x, half_width_m = 0.5 * u_pattern_size_m.y;
  float panel_m = length_m / 3.0;
  float frame_m = 0.011;
  float edge_m = min(min(uv.x, length_m - uv.x), half_width_m - abs(uv.y));
  float hinge_m = abs(fract(uv.x / panel_m + 0.5) - 0.5) * panel_m;
  float aa = max(fwidth(uv.x) + fwidth(uv.y), 1e-6);
  float frame = max(1.0 - smoothstep(frame_m - aa, frame_m, edge_m),
                    1.0 - smoothstep(0.5 * frame_m - aa, 0.5 * frame_m, hinge_m));
  // Cells about 3 cm: an even count across the width and along each panel.
  float cell_v = 2.0 * (half_width_m - frame_m) / max(1.0, floor(2.0 * (half_width_m - frame_m) / 0.03 + 0.5));
  float cell_u = (panel_m - frame_m) / max(1.0, floor((panel_m - frame_m) / 0.03 + 0.5));
  float grid = max(lines(uv.x - 0.5 * frame_m, cell_u, 0.0022), lines(uv.y + half_width_m - frame_m, cell_v, 0.0022));
  vec3 cell = vec3(0.035, 0.060, 0.170);
  vec3 line_rgb = vec3(0.36, 0.42, 0.56);
  vec3 frame_rgb = vec3(0.74, 0.75, 0.78);
  kd = mix(mix(cell, line_rgb, grid), frame_rgb, frame);
  ks = mix(vec3(0.55, 0.62, 0.80), vec3(0.65), frame);
  shininess = mix(90.0, 40.0, frame);
}
#endif

void main() {
  vec3 n = normalize(v_normal_w);
  vec3 v = normalize(u_eye_w - v_position_w);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open meshes and the table seen from below stay lit
  float diffuse = max(dot(n, u_to_light_w), 0.0);
  vec3 h = normalize(u_to_light_w + v);
#ifdef MATERIALS
  vec4 base = u_color * v_color;
  vec3 kd = base.rgb;
  vec3 ks = v_specular.rgb;
  float shininess = v_specular.a;
#ifdef SOLAR_CELLS
  if (v_pattern > 0.5) solarCells(v_uv, kd, ks, shininess);
#endif
  vec3 specular = diffuse > 0.0 ? ks * pow(max(dot(n, h), 0.0), shininess) : vec3(0.0);
  float fill = max(dot(n, u_fill_to_light_w), 0.0);
  float lit = litFraction();
  vec3 rgb = kd * (u_ambient_rgb + lit * diffuse * u_light_rgb + fill * u_fill_rgb) + lit * specular * u_light_rgb;
  frag_color = vec4(rgb, base.a);
#else
  float specular = diffuse > 0.0 ? u_specular * pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  float lit = litFraction();
  vec3 rgb = u_color.rgb * (u_ambient_rgb + lit * diffuse * u_light_rgb) + lit * specular * u_light_rgb;
  frag_color = vec4(rgb, u_color.a);
#endif
}
