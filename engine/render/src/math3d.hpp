#pragma once
// Minimal column-major 4x4 / 3x3 matrix helpers for the renderer (double maths, float upload).
#include <array>
#include <cmath>

namespace ccsim::render::detail {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;   // column-major: m[col * 3 + row]
using Mat4 = std::array<double, 16>;  // column-major: m[col * 4 + row]

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? scale(a, 1.0 / n) : Vec3{0, 0, 0};
}

inline Mat4 identity4() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

inline Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c) {
    for (int rr = 0; rr < 4; ++rr) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
      r[c * 4 + rr] = s;
    }
  }
  return r;
}

inline Vec3 transformPoint(const Mat4& m, const Vec3& p) {
  return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]};
}

// Rotation from a (not necessarily unit) quaternion; zero quaternion gives identity.
inline Mat3 rotationFromQuaternion(const std::array<double, 4>& q_wxyz) {
  const double n = std::sqrt(q_wxyz[0] * q_wxyz[0] + q_wxyz[1] * q_wxyz[1] + q_wxyz[2] * q_wxyz[2] +
                             q_wxyz[3] * q_wxyz[3]);
  if (!(n > 0.0)) return {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double w = q_wxyz[0] / n, x = q_wxyz[1] / n, y = q_wxyz[2] / n, z = q_wxyz[3] / n;
  return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z),     2 * (x * z - w * y),
          2 * (x * y - w * z),     1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
          2 * (x * z + w * y),     2 * (y * z - w * x),     1 - 2 * (x * x + y * y)};
}

// The unit quaternion (w, x, y, z) of the rotation whose columns are the orthonormal, right-handed x, y, z
// (Shepperd's method: the largest of the four squares first).
inline std::array<double, 4> quaternionFromAxes(const Vec3& x, const Vec3& y, const Vec3& z) {
  const double t = x[0] + y[1] + z[2];
  std::array<double, 4> q{};
  if (t >= x[0] && t >= y[1] && t >= z[2]) {
    const double r = std::sqrt(1 + t), s = 0.5 / r;
    q = {0.5 * r, (y[2] - z[1]) * s, (z[0] - x[2]) * s, (x[1] - y[0]) * s};
  } else if (x[0] >= y[1] && x[0] >= z[2]) {
    const double r = std::sqrt(1 + x[0] - y[1] - z[2]), s = 0.5 / r;
    q = {(y[2] - z[1]) * s, 0.5 * r, (x[1] + y[0]) * s, (z[0] + x[2]) * s};
  } else if (y[1] >= z[2]) {
    const double r = std::sqrt(1 + y[1] - x[0] - z[2]), s = 0.5 / r;
    q = {(z[0] - x[2]) * s, (x[1] + y[0]) * s, 0.5 * r, (y[2] + z[1]) * s};
  } else {
    const double r = std::sqrt(1 + z[2] - x[0] - y[1]), s = 0.5 / r;
    q = {(x[1] - y[0]) * s, (z[0] + x[2]) * s, (y[2] + z[1]) * s, 0.5 * r};
  }
  return q;
}

// Right-handed view matrix; `up` is replaced when (nearly) parallel to the viewing direction.
inline Mat4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = normalized(sub(target, eye));
  Vec3 s = cross(f, up);
  if (norm(s) < 1e-9) s = cross(f, std::abs(f[1]) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0});
  s = normalized(s);
  const Vec3 u = cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
          -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

inline Mat4 perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
  const double t = 1.0 / std::tan(0.5 * fov_y_rad);
  Mat4 m{};
  m[0] = t / aspect;
  m[5] = t;
  m[10] = (far_m + near_m) / (near_m - far_m);
  m[11] = -1.0;
  m[14] = 2.0 * far_m * near_m / (near_m - far_m);
  return m;
}

inline Mat4 ortho(double l, double r, double b, double t, double n, double f) {
  Mat4 m = identity4();
  m[0] = 2.0 / (r - l);
  m[5] = 2.0 / (t - b);
  m[10] = -2.0 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  return m;
}

template <std::size_t N>
std::array<float, N> toFloat(const std::array<double, N>& m) {
  std::array<float, N> r{};
  for (std::size_t i = 0; i < N; ++i) r[i] = static_cast<float>(m[i]);
  return r;
}

}  // namespace ccsim::render::detail
