#include "campaign_reader.hpp"

#include <algorithm>
#include <cmath>

#include "ccsim/campaign/file_json.hpp"
#include "ccsim/campaign/sampling.hpp"
#include "ccsim/scenario/names.hpp"

namespace ccsim::campaign::detail {
using scenario::Node;

namespace {
// A bound of a draw's support for a message: an untruncated normal reaches "-inf" and "inf" (formatNumber writes
// JSON's "null" for them).
std::string bound(double v) { return std::isinf(v) ? (v < 0 ? "-inf" : "inf") : formatNumber(v); }
}  // namespace
using scenario::Origin;

// parent.name, a finite number (false, with the problem recorded, otherwise).
bool CampaignReader::number(const Node* parent, const std::string& name, const std::string& path, double& out) {
  const Node* n = parent->find(name);
  if (n == nullptr) {
    fail(parent->origin, path, "missing '" + name + "'");
    return false;
  }
  if (!scalarNumber(*n, out)) {
    fail(n->origin, path + "." + name, "expected a finite number, got '" + n->scalar + "'");
    return false;
  }
  return true;
}

// Every key of the map `m` is one of `keys`.
void CampaignReader::known(const Node& m, const std::string& path, const std::vector<std::string>& keys) {
  for (const auto& [k, v] : m.entries)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) fail(v.key_origin, path + "." + k, "unknown key" + scenario::didYouMean(k, keys));
}

// parent.name: {min: A, max: B}, finite, A <= B.
bool CampaignReader::bounds(const Node& parent, const std::string& name, const std::string& path, double& lo, double& hi) {
  const Node* n = parent.find(name);
  if (n == nullptr) {
    fail(parent.origin, path, "missing '" + name + "' ({min: A, max: B})");
    return false;
  }
  const std::string np = path + "." + name;
  if (!n->isMap()) {
    fail(n->origin, np, "expected {min: A, max: B}");
    return false;
  }
  const std::size_t before = errors.size();
  known(*n, np, {"min", "max"});
  if (!number(n, "min", np, lo) || !number(n, "max", np, hi) || errors.size() != before) return false;
  if (!(lo <= hi)) {
    fail(n->origin, np, "empty range: min (" + formatNumber(lo) + ") must not exceed max (" + formatNumber(hi) + ")");
    return false;
  }
  return true;
}

// A polar dispersion: {polar: {radius: {min, max}, angle_deg: {min, max}, radius_law: area | linear}} on a whole
// 2-vector (info already checked that the key is one).
void CampaignReader::polar(Campaign& c, Dispersion d, const std::string& kp, const Node& spec, const KeyInfo& info) {
  const std::string pp = kp + ".polar";
  const std::size_t before = errors.size();
  for (const auto& [k, v] : spec.entries) {
    if (k == "polar") continue;
    if (k == "relative")
      fail(v.key_origin, kp + ".relative", "relative applies to uniform and normal draws, not to polar");
    else if (k == "uniform" || k == "normal" || k == "choice")
      fail(v.key_origin, kp + "." + k, "expected exactly one of uniform, normal, choice, polar: '" + k + "' beside polar");
    else
      fail(v.key_origin, kp + "." + k, "unknown key" + scenario::didYouMean(k, {"polar", "relative"}));
  }
  const Node& p = *spec.find("polar");
  if (!p.isMap()) {
    fail(p.origin, pp, "expected {radius: {min: A, max: B}, angle_deg: {min: A, max: B}}, optionally radius_law: "
                       "area | linear");
    return;
  }
  known(p, pp, {"radius", "angle_deg", "radius_law"});
  d.dist.kind = Distribution::Kind::Polar;
  if (bounds(p, "radius", pp, d.dist.r_min, d.dist.r_max) && d.dist.r_min < 0)
    fail(p.find("radius")->find("min")->origin, pp + ".radius.min",
         "must be >= 0 (a radius), got " + formatNumber(d.dist.r_min));
  if (bounds(p, "angle_deg", pp, d.dist.angle_min, d.dist.angle_max) && d.dist.angle_max - d.dist.angle_min > 360)
    fail(p.find("angle_deg")->origin, pp + ".angle_deg",
         "spans " + formatNumber(d.dist.angle_max - d.dist.angle_min) +
             " deg: at most 360 (beyond, some directions would be drawn twice as often)");
  if (const Node* law = p.find("radius_law")) {
    if (law->isScalar() && law->scalar == "area") {
      d.dist.radius_linear = false;
    } else if (law->isScalar() && law->scalar == "linear") {
      d.dist.radius_linear = true;
    } else {
      fail(law->origin, pp + ".radius_law",
           "expected area or linear, got '" + law->scalar + "'" + scenario::didYouMean(law->scalar, {"area", "linear"}));
    }
  }
  if (errors.size() != before) return;
  // The support of each element: the bounding box of the annulus sector (its corners, and the outer radius at
  // every multiple of 90 deg inside the angle range).
  double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
  auto add = [&](double r, double a) {
    const double x = r * cosDeg(a), y = r * sinDeg(a);
    xlo = std::min(xlo, x);
    xhi = std::max(xhi, x);
    ylo = std::min(ylo, y);
    yhi = std::max(yhi, y);
  };
  for (const double r : {d.dist.r_min, d.dist.r_max})
    for (const double a : {d.dist.angle_min, d.dist.angle_max}) add(r, a);
  // (The span is at most 360 deg: at most five multiples of 90 inside.)
  for (int i = 0; i < 5; ++i) {
    const double a = (std::ceil(d.dist.angle_min / 90) + i) * 90;
    if (a > d.dist.angle_max) break;
    add(d.dist.r_max, a);
  }
  const auto& r = info.field->range;
  if (!inRange(r, xlo) || !inRange(r, xhi) || !inRange(r, ylo) || !inRange(r, yhi))
    fail(d.origin, kp, "the draws reach [" + formatNumber(xlo) + ", " + formatNumber(xhi) + "] x [" +
                           formatNumber(ylo) + ", " + formatNumber(yhi) + "], outside the elements' range (" +
                           rangeText(r) + ")");
  c.dispersions.push_back(d);
}

// One dispersion: `spec` is the value written under dispersions.KEY.
void CampaignReader::dispersion(Campaign& c, const std::string& key, const Node& spec, const Origin& where) {
  const std::string kp = "dispersions." + key;
  Dispersion d;
  d.key = key;
  d.origin = where;
  const bool is_polar = spec.isMap() && spec.find("polar") != nullptr;
  const KeyInfo info = schemaAt(key, is_polar);
  if (!info.error.empty()) {
    fail(where, kp, info.error);
    return;
  }
  Node* base = nodeAt(c.base_effective, key);
  if (base == nullptr || base->isNull()) {
    fail(where, kp, "the base scenario does not set '" + key + "' (an optional key without a default): set it there");
    return;
  }
  d.base_value = std::nan("");
  scalarNumber(*base, d.base_value);
  if (is_polar) {
    polar(c, d, kp, spec, info);
    return;
  }
  if (spec.isScalar() && spec.scalar == "per_run") {
    if (!info.integer()) {
      fail(spec.origin, kp, "per_run draws an integer seed: '" + key + "' is not an integer key");
      return;
    }
    d.dist.kind = Distribution::Kind::RunSeed;
    c.dispersions.push_back(d);
    return;
  }
  if (!spec.isMap()) {
    fail(spec.origin, kp, "expected {uniform: {min, max}}, {normal: {mean, std, truncate: [lo, hi]}}, {choice: [...]}, "
                          "{polar: {radius: {min, max}, angle_deg: {min, max}}} or per_run");
    return;
  }
  int kinds = 0;
  for (const auto& [k, v] : spec.entries) {
    if (k == "uniform" || k == "normal" || k == "choice") {
      ++kinds;
    } else if (k == "relative") {
      if (!v.isScalar() || (v.scalar != "true" && v.scalar != "false")) fail(v.origin, kp + ".relative", "expected true or false");
      d.dist.relative = v.scalar == "true";
    } else {
      fail(v.key_origin, kp + "." + k, "unknown key" + scenario::didYouMean(k, {"uniform", "normal", "choice", "polar", "relative"}));
    }
  }
  if (kinds != 1) {
    fail(spec.origin, kp, "expected exactly one of uniform, normal, choice, polar, got " + std::to_string(kinds));
    return;
  }
  const std::size_t before = errors.size();
  double lo = 0, hi = 0;  // the support, in the key's units
  bool ok = true;
  if (const Node* u = spec.find("uniform"))
    ok = uniform(u, kp, d, lo, hi);
  else if (const Node* n = spec.find("normal"))
    ok = normal(n, kp, d, lo, hi);
  else if (const Node* ch = spec.find("choice"))
    ok = choice(ch, kp, info, d, lo, hi);
  if (!ok) return;
  if (errors.size() != before) return;
  if (info.integer() && d.dist.kind != Distribution::Kind::Choice) {
    fail(where, kp, "'" + key + "' is an integer key: use choice or per_run");
    return;
  }
  if (d.dist.relative) {
    if (d.dist.kind == Distribution::Kind::Choice) {
      fail(where, kp + ".relative", "relative applies to uniform and normal draws");
      return;
    }
    if (!std::isfinite(d.base_value)) {
      fail(where, kp + ".relative", "the base value of '" + key + "' is not a number");
      return;
    }
    const double a = lo * d.base_value, b = hi * d.base_value;
    lo = std::min(a, b);
    hi = std::max(a, b);
  }
  const auto& r = info.field->range;
  if (!inRange(r, lo) || !inRange(r, hi))
    fail(where, kp, "the draws reach [" + bound(lo) + ", " + bound(hi) + "], outside the key's range (" +
                        rangeText(r) + ")" + (d.dist.kind == Distribution::Kind::Normal ? ": truncate the normal" : ""));
  c.dispersions.push_back(d);
}

// {uniform: {min: A, max: B}}: the support [A, B].
bool CampaignReader::uniform(const Node* u, const std::string& kp, Dispersion& d, double& lo, double& hi) {
  const std::string up = kp + ".uniform";
  d.dist.kind = Distribution::Kind::Uniform;
  if (!u->isMap()) {
    fail(u->origin, up, "expected {min: A, max: B}");
    return false;
  }
  known(*u, up, {"min", "max"});
  if (!number(u, "min", up, d.dist.a) || !number(u, "max", up, d.dist.b)) return false;
  if (!(d.dist.a < d.dist.b)) {
    fail(u->origin, up, "empty range: min (" + formatNumber(d.dist.a) + ") must be below max (" +
                            formatNumber(d.dist.b) + ")");
    return false;
  }
  lo = d.dist.a;
  hi = d.dist.b;
  return true;
}

// {normal: {mean: M, std: S, truncate: [LO, HI]}}: the support the truncation's, else the whole line.
bool CampaignReader::normal(const Node* n, const std::string& kp, Dispersion& d, double& lo, double& hi) {
  const std::string np = kp + ".normal";
  d.dist.kind = Distribution::Kind::Normal;
  if (!n->isMap()) {
    fail(n->origin, np, "expected {mean: M, std: S, truncate: [LO, HI]}");
    return false;
  }
  known(*n, np, {"mean", "std", "truncate"});
  if (!number(n, "mean", np, d.dist.a) || !number(n, "std", np, d.dist.b)) return false;
  if (!(d.dist.b > 0)) {
    fail(n->find("std")->origin, np + ".std", "must be > 0");
    return false;
  }
  lo = -HUGE_VAL;
  hi = HUGE_VAL;
  if (const Node* t = n->find("truncate")) {
    if (!t->isSeq() || t->items.size() != 2 || !scalarNumber(t->items[0], d.dist.lo) ||
        !scalarNumber(t->items[1], d.dist.hi)) {
      fail(t->origin, np + ".truncate", "expected [LO, HI], two finite numbers");
      return false;
    }
    if (!(d.dist.lo < d.dist.hi)) {
      fail(t->origin, np + ".truncate", "empty range: LO must be below HI");
      return false;
    }
    const double mass = normalMass(d.dist.a, d.dist.b, d.dist.lo, d.dist.hi);
    if (mass < 1e-3) {
      fail(t->origin, np + ".truncate",
           "keeps only " + formatNumber(mass) + " of the distribution (at least 0.001 is needed)");
      return false;
    }
    d.dist.truncated = true;
    lo = d.dist.lo;
    hi = d.dist.hi;
  }
  return true;
}

// {choice: [...]}: the values as written (integers for an integer key); the support from the least to the greatest.
bool CampaignReader::choice(const Node* ch, const std::string& kp, const KeyInfo& info, Dispersion& d, double& lo,
                            double& hi) {
  d.dist.kind = Distribution::Kind::Choice;
  if (!ch->isSeq() || ch->items.empty()) {
    fail(ch->origin, kp + ".choice", "expected a non-empty list of values");
    return false;
  }
  lo = HUGE_VAL;
  hi = -HUGE_VAL;
  for (std::size_t i = 0; i < ch->items.size(); ++i) {
    double v = 0;
    long long iv = 0;
    const Node& item = ch->items[i];
    const bool ok = info.integer() ? scalarInteger(item, -9000000000000000LL, 9000000000000000LL, iv)
                                   : scalarNumber(item, v);
    if (!ok) {
      fail(item.origin, kp + ".choice." + std::to_string(i),
           std::string("expected ") + (info.integer() ? "an integer" : "a finite number") + ", got '" +
               item.scalar + "'");
      continue;
    }
    if (info.integer()) v = static_cast<double>(iv);
    d.dist.choices.push_back(item.scalar);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return true;
}

}  // namespace ccsim::campaign::detail
