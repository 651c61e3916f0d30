#version 330 core
// Expands each segment into a quad of constant width in pixels (core profile has no wide lines).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_px;
uniform float u_width_px;

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;  // segment crosses the eye plane: skip rather than flip
  vec2 sa = a.xy / a.w * u_viewport_px * 0.5;
  vec2 sb = b.xy / b.w * u_viewport_px * 0.5;
  vec2 d = sb - sa;
  float len = length(d);
  if (len < 1e-6) return;
  vec2 n = vec2(-d.y, d.x) / len * (0.5 * u_width_px);
  vec2 off = n / (u_viewport_px * 0.5);
  gl_Position = vec4(a.xy + off * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - off * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + off * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - off * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
