#version 330 core
// Lit pass: world-space position and normal for Blinn-Phong, light-space position for the shadow lookup.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
uniform float u_shadow_offset_m;  // normal offset of the shadow lookup (about two shadow-map texels): no acne

out vec3 v_position_w;
out vec3 v_normal_w;
out vec4 v_position_light;

void main() {
  vec4 p_w = u_model * vec4(a_position, 1.0);
  v_position_w = p_w.xyz;
  v_normal_w = u_normal_matrix * a_normal;
  v_position_light = u_light_view_proj * vec4(p_w.xyz + normalize(v_normal_w) * u_shadow_offset_m, 1.0);
  gl_Position = u_view_proj * p_w;
}
