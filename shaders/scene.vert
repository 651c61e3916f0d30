#version 330 core
// Lit pass: world-space position and normal for Blinn-Phong, light-space position for the shadow lookup.
// MATERIALS (defined by the renderer for the materials program) adds the vertex's material: colour, specular
// colour and exponent, and surface coordinates with a pattern id; without it this is the plain program.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef MATERIALS
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_specular;  // rgb, Blinn-Phong exponent
layout(location = 4) in vec3 a_pattern;   // surface coordinates u, v (m), pattern id
#endif

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
uniform float u_shadow_offset_m;  // normal offset of the shadow lookup (about two shadow-map texels): no acne

out vec3 v_position_w;
out vec3 v_normal_w;
out vec4 v_position_light;
#ifdef MATERIALS
out vec4 v_color;
flat out vec4 v_specular;
out vec2 v_uv;
flat out float v_pattern;
#endif

void main() {
  vec4 p_w = u_model * vec4(a_position, 1.0);
  v_position_w = p_w.xyz;
  v_normal_w = u_normal_matrix * a_normal;
  v_position_light = u_light_view_proj * vec4(p_w.xyz + normalize(v_normal_w) * u_shadow_offset_m, 1.0);
  gl_Position = u_view_proj * p_w;
#ifdef MATERIALS
  v_color = a_color;
  v_specular = a_specular;
  v_uv = a_pattern.xy;
  v_pattern = a_pattern.z;
#endif
}
