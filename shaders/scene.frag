#version 330 core
// The bodies: Blinn-Phong with one directional key light, ambient fill and a filtered shadow map.
in vec3 v_position_w;
in vec3 v_normal_w;
in vec4 v_position_light;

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

void main() {
  vec3 n = normalize(v_normal_w);
  vec3 v = normalize(u_eye_w - v_position_w);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open meshes and the table seen from below stay lit
  float diffuse = max(dot(n, u_to_light_w), 0.0);
  vec3 h = normalize(u_to_light_w + v);
  float specular = diffuse > 0.0 ? u_specular * pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  float lit = litFraction();
  vec3 rgb = u_color.rgb * (u_ambient_rgb + lit * diffuse * u_light_rgb) + lit * specular * u_light_rgb;
  frag_color = vec4(rgb, u_color.a);
}
