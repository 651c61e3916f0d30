#include "ccsim/campaign/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "ccsim/campaign/file_json.hpp"

namespace ccsim::campaign {
namespace {
constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
constexpr int kMaxRedraws = 100000;
}  // namespace

// floor(u n) for the stream's first uniform draw: each of the n values with probability 1/n (to 2^-53).
std::size_t choiceIndex(const Distribution& d, std::uint64_t stream) {
  const auto n = d.choices.size();
  const auto idx = static_cast<std::size_t>(uniform01(stream, 0) * static_cast<double>(n));
  return idx < n ? idx : n - 1;
}

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + kGolden;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::uint64_t runKey(std::uint64_t campaign_seed, std::uint64_t run) {
  return splitmix64(campaign_seed ^ splitmix64(run * kGolden));
}
std::uint64_t streamKey(std::uint64_t run_key, const std::string& key_path) {
  return splitmix64(run_key ^ fnv1a64(key_path));
}
std::uint64_t draw64(std::uint64_t stream, std::uint64_t i) { return splitmix64(stream + (i + 1) * kGolden); }
double uniform01(std::uint64_t stream, std::uint64_t i) {
  return static_cast<double>(draw64(stream, i) >> 11) * 0x1.0p-53;
}

double normalMass(double mean, double std, double lo, double hi) {
  const double s = std * std::numbers::sqrt2;
  return 0.5 * (std::erf((hi - mean) / s) - std::erf((lo - mean) / s));
}

double sampleValue(const Distribution& d, std::uint64_t stream, double base) {
  switch (d.kind) {
    case Distribution::Kind::Uniform: {
      const double v = d.a + (d.b - d.a) * uniform01(stream, 0);
      return d.relative ? base * v : v;
    }
    case Distribution::Kind::Normal: {
      for (int pair = 0; pair < kMaxRedraws; ++pair) {
        // Box-Muller: u1 in (0, 1] so that the log is finite.
        const double u1 = 1.0 - uniform01(stream, 2 * static_cast<std::uint64_t>(pair));
        const double u2 = uniform01(stream, 2 * static_cast<std::uint64_t>(pair) + 1);
        const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
        const double v = d.a + d.b * z;
        if (!d.truncated || (v >= d.lo && v <= d.hi)) return d.relative ? base * v : v;
      }
      throw std::runtime_error("normal draw: no value inside the truncation after " + std::to_string(kMaxRedraws) +
                               " draws");
    }
    case Distribution::Kind::Choice: {
      char* end = nullptr;
      const std::string& text = d.choices[choiceIndex(d, stream)];
      const double v = std::strtod(text.c_str(), &end);
      return end != nullptr && *end == '\0' && !text.empty() ? v : std::nan("");
    }
    case Distribution::Kind::RunSeed:
      return static_cast<double>(draw64(stream, 0) % 9000000000000000ULL);
    case Distribution::Kind::Polar:
      return std::nan("");
  }
  return std::nan("");
}

double cosDeg(double deg) {
  const double a = std::fmod(deg, 360.0);  // exact
  if (std::fmod(a, 90.0) == 0.0) {
    const int q = static_cast<int>(a / 90.0);  // -3 ... 3
    return q == 0 ? 1.0 : (q == 2 || q == -2) ? -1.0 : 0.0;
  }
  return std::cos(a * (std::numbers::pi / 180.0));
}

double sinDeg(double deg) {
  const double a = std::fmod(deg, 360.0);
  if (std::fmod(a, 90.0) == 0.0) {
    const int q = static_cast<int>(a / 90.0);
    return q == 1 || q == -3 ? 1.0 : q == -1 || q == 3 ? -1.0 : 0.0;
  }
  return std::sin(a * (std::numbers::pi / 180.0));
}

PolarDraw samplePolar(const Distribution& d, std::uint64_t stream) {
  PolarDraw p;
  const double u0 = uniform01(stream, 0), u1 = uniform01(stream, 1);
  if (d.r_min == d.r_max) {
    p.radius = d.r_min;
  } else if (d.radius_linear) {
    p.radius = d.r_min + (d.r_max - d.r_min) * u0;
  } else {
    // F(r) = (r^2 - r_min^2) / (r_max^2 - r_min^2) on [r_min, r_max]: its inverse at u0, sqrt(r_min^2 + u0 (r_max^2 -
    // r_min^2)), scaled by r_max so that no square overflows (r_max > r_min >= 0 here).
    const double q = d.r_min / d.r_max;
    p.radius = d.r_max * std::sqrt(q * q + u0 * (1.0 - q * q));
    p.radius = std::clamp(p.radius, d.r_min, d.r_max);  // rounding
  }
  p.angle_deg = d.angle_min + (d.angle_max - d.angle_min) * u1;
  p.x = p.radius * cosDeg(p.angle_deg) + 0.0;  // + 0: no "-0" at r = 0
  p.y = p.radius * sinDeg(p.angle_deg) + 0.0;
  return p;
}

const std::vector<std::string>& columnSuffixes(const Distribution& d) {
  static const std::vector<std::string> one = {""};
  static const std::vector<std::string> polar = {".0", ".1", ".radius", ".angle_deg"};
  return d.kind == Distribution::Kind::Polar ? polar : one;
}

std::vector<std::string> sampleColumns(const Distribution& d, std::uint64_t stream, double base) {
  if (d.kind != Distribution::Kind::Polar) return {sample(d, stream, base)};
  const PolarDraw p = samplePolar(d, stream);
  return {formatNumber(p.x), formatNumber(p.y), formatNumber(p.radius), formatNumber(p.angle_deg)};
}

std::string sample(const Distribution& d, std::uint64_t stream, double base) {
  if (d.kind == Distribution::Kind::Choice) {
    return d.choices[choiceIndex(d, stream)];
  }
  if (d.kind == Distribution::Kind::RunSeed) return std::to_string(draw64(stream, 0) % 9000000000000000ULL);
  if (d.kind == Distribution::Kind::Polar) throw std::logic_error("sample: a polar draw has several values (sampleColumns)");
  return formatNumber(sampleValue(d, stream, base));
}

}  // namespace ccsim::campaign
