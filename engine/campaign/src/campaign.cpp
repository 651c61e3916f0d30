#include "ccsim/campaign/campaign.hpp"
#include "ccsim/sim/output_dir.hpp"
#include "ccsim/log/run_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ccsim/campaign/json.hpp"
#include "ccsim/scenario/compose.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/schema.hpp"

namespace ccsim::campaign {
namespace fs = std::filesystem;
using scenario::diagnostic;
using scenario::Field;
using scenario::Node;
using scenario::Origin;
using scenario::Type;

namespace {

const std::vector<std::string> kTopKeys = {"base", "runs", "seed", "dispersions", "criteria", "keep_worst", "plots",
                                           "description"};
const std::vector<std::string> kDefaultPlots = {"contact.peak_force_N", "contact.duration_s", "attitude.max_error_deg"};

// What the schema says of a key path: the field, and whether the path names one element of a Vector/NumberList.
struct KeyInfo {
  const Field* field = nullptr;
  bool element = false;
  std::string error;
  bool integer() const { return field->type == Type::Integer || (element && field->integer_items); }
  bool number() const {
    return field->type == Type::Number || (element && !field->integer_items) || field->type == Type::Integer;
  }
};

// `whole_vector`: the path must name a whole 2-element vector of numbers (a polar dispersion) instead of one number.
KeyInfo schemaAt(const std::string& path, bool whole_vector = false) {
  KeyInfo info;
  const Field* f = &scenario::scenarioSchema();
  bool in_item = false;  // f is a List and the walk is inside one of its items
  std::string walked;
  const auto segs = scenario::splitKeyPath(path);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string& seg = segs[i];
    walked += (walked.empty() ? "" : ".") + seg;
    if (seg.empty()) {
      info.error = "empty segment in the scenario key path";
      return info;
    }
    if (f->type == Type::List && !in_item) {
      if (!scenario::isIndexSegment(seg)) {
        info.error = "'" + walked.substr(0, walked.size() - seg.size() - 1) + "' is a list: use a numeric index";
        return info;
      }
      in_item = true;
      continue;
    }
    if (f->type == Type::Map || (f->type == Type::List && in_item)) {
      std::vector<std::string> names;
      const Field* next = nullptr;
      for (const Field& c : f->children) {
        names.push_back(c.key);
        if (c.key == seg) next = &c;
      }
      if (next == nullptr) {
        info.error = "unknown scenario key '" + walked + "'" + scenario::didYouMean(seg, names) + " (ccsim schema lists them)";
        return info;
      }
      f = next;
      in_item = false;
      continue;
    }
    if ((f->type == Type::Vector || f->type == Type::NumberList) && !info.element) {
      if (!scenario::isIndexSegment(seg)) {
        info.error = "'" + walked + "': " + "a vector's element is named by its index";
        return info;
      }
      info.element = true;
      continue;
    }
    info.error = "scenario key '" + walked + "' does not exist: '" + walked.substr(0, walked.size() - seg.size() - 1) +
                 "' has no keys";
    return info;
  }
  const bool pair = f->type == Type::Vector && f->length == 2 && !f->integer_items;  // what polar sets
  if (whole_vector) {
    if (info.element) {
      const std::string vec = path.substr(0, path.rfind('.'));
      info.error = "polar sets a whole 2-element vector: name the vector ('" + vec + "'), not one of its elements";
    } else if (f->type == Type::Vector || f->type == Type::NumberList) {
      if (!pair)
        info.error = "polar sets a 2-element vector of numbers: '" + path + "' is " +
                     (f->type == Type::NumberList ? std::string("a list of numbers of varying length")
                      : f->integer_items      ? std::string("a vector of integers")
                                              : "a " + std::to_string(f->length) + "-element vector");
    } else {
      info.error = "polar sets a whole 2-element vector: '" + path + "' is not a vector (it is a " +
                   std::string(f->type == Type::Map || f->type == Type::List ? "section"
                               : f->type == Type::Number || f->type == Type::Integer ? "number"
                                                                                      : "non-numeric key") +
                   ")";
    }
    if (!info.error.empty()) return info;
  } else if (f->type == Type::Vector || f->type == Type::NumberList) {
    if (!info.element) {
      info.error = "'" + path + "' is a vector: disperse one element ('" + path + ".0')" +
                   (pair ? std::string(", or both at once with {polar: {radius: {min, max}, angle_deg: {min, max}}}")
                         : std::string());
      return info;
    }
  } else if (f->type != Type::Number && f->type != Type::Integer) {
    info.error = "scenario key '" + path + "' is not numeric (it is a " +
                 std::string(f->type == Type::Map || f->type == Type::List ? "section" : "non-numeric key") + ")";
    return info;
  }
  info.field = f;
  return info;
}

// The node at a key path of a tree (nullptr when absent).
Node* nodeAt(Node& root, const std::string& path) {
  Node* cur = &root;
  for (const auto& seg : scenario::splitKeyPath(path)) {
    if (cur->isMap()) {
      cur = cur->find(seg);
    } else if (cur->isSeq() && scenario::isIndexSegment(seg) &&
               scenario::indexValue(seg, cur->items.size()) < cur->items.size()) {
      cur = &cur->items[scenario::indexValue(seg, cur->items.size())];
    } else {
      return nullptr;
    }
    if (cur == nullptr) return nullptr;
  }
  return cur;
}

bool scalarNumber(const Node& n, double& out) {
  if (!n.isScalar() || n.quoted) return false;
  const auto r = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), out);
  return r.ec == std::errc() && r.ptr == n.scalar.data() + n.scalar.size() && std::isfinite(out);
}

bool scalarInteger(const Node& n, long long lo, long long hi, long long& out) {
  if (!n.isScalar() || n.quoted) return false;
  const auto r = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), out);
  return r.ec == std::errc() && r.ptr == n.scalar.data() + n.scalar.size() && out >= lo && out <= hi;
}

bool inRange(const scenario::Range& r, double v) {
  if (r.min && (r.min_exclusive ? v <= *r.min : v < *r.min)) return false;
  if (r.max && (r.max_exclusive ? v >= *r.max : v > *r.max)) return false;
  return true;
}

std::string rangeText(const scenario::Range& r) {
  std::string s;
  if (r.min) s += (r.min_exclusive ? "> " : ">= ") + formatNumber(*r.min);
  if (r.max) s += (s.empty() ? "" : " and ") + std::string(r.max_exclusive ? "< " : "<= ") + formatNumber(*r.max);
  return s.empty() ? "any number" : s;
}

class Loader {
 public:
  std::vector<std::string> errors;

  void fail(const Origin& o, const std::string& key, const std::string& what) { errors.push_back(diagnostic(o, key, what)); }

  // parent.name, a finite number (false, with the problem recorded, otherwise).
  bool number(const Node* parent, const std::string& name, const std::string& path, double& out) {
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
  void known(const Node& m, const std::string& path, const std::vector<std::string>& keys) {
    for (const auto& [k, v] : m.entries)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) fail(v.key_origin, path + "." + k, "unknown key" + scenario::didYouMean(k, keys));
  }

  // parent.name: {min: A, max: B}, finite, A <= B.
  bool bounds(const Node& parent, const std::string& name, const std::string& path, double& lo, double& hi) {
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
  void polar(Campaign& c, Dispersion d, const std::string& kp, const Node& spec, const KeyInfo& info) {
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
  void dispersion(Campaign& c, const std::string& key, const Node& spec, const Origin& where) {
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
    if (const Node* u = spec.find("uniform")) {
      const std::string up = kp + ".uniform";
      d.dist.kind = Distribution::Kind::Uniform;
      if (!u->isMap()) {
        fail(u->origin, up, "expected {min: A, max: B}");
        return;
      }
      known(*u, up, {"min", "max"});
      if (!number(u, "min", up, d.dist.a) || !number(u, "max", up, d.dist.b)) return;
      if (!(d.dist.a < d.dist.b)) {
        fail(u->origin, up, "empty range: min (" + formatNumber(d.dist.a) + ") must be below max (" +
                                formatNumber(d.dist.b) + ")");
        return;
      }
      lo = d.dist.a;
      hi = d.dist.b;
    } else if (const Node* n = spec.find("normal")) {
      const std::string np = kp + ".normal";
      d.dist.kind = Distribution::Kind::Normal;
      if (!n->isMap()) {
        fail(n->origin, np, "expected {mean: M, std: S, truncate: [LO, HI]}");
        return;
      }
      known(*n, np, {"mean", "std", "truncate"});
      if (!number(n, "mean", np, d.dist.a) || !number(n, "std", np, d.dist.b)) return;
      if (!(d.dist.b > 0)) {
        fail(n->find("std")->origin, np + ".std", "must be > 0");
        return;
      }
      lo = -HUGE_VAL;
      hi = HUGE_VAL;
      if (const Node* t = n->find("truncate")) {
        if (!t->isSeq() || t->items.size() != 2 || !scalarNumber(t->items[0], d.dist.lo) ||
            !scalarNumber(t->items[1], d.dist.hi)) {
          fail(t->origin, np + ".truncate", "expected [LO, HI], two finite numbers");
          return;
        }
        if (!(d.dist.lo < d.dist.hi)) {
          fail(t->origin, np + ".truncate", "empty range: LO must be below HI");
          return;
        }
        const double mass = normalMass(d.dist.a, d.dist.b, d.dist.lo, d.dist.hi);
        if (mass < 1e-3) {
          fail(t->origin, np + ".truncate",
               "keeps only " + formatNumber(mass) + " of the distribution (at least 0.001 is needed)");
          return;
        }
        d.dist.truncated = true;
        lo = d.dist.lo;
        hi = d.dist.hi;
      }
    } else if (const Node* ch = spec.find("choice")) {
      d.dist.kind = Distribution::Kind::Choice;
      if (!ch->isSeq() || ch->items.empty()) {
        fail(ch->origin, kp + ".choice", "expected a non-empty list of values");
        return;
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
    }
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
      fail(where, kp, "the draws reach [" + formatNumber(lo) + ", " + formatNumber(hi) + "], outside the key's range (" +
                          rangeText(r) + ")" + (d.dist.kind == Distribution::Kind::Normal ? ": truncate the normal" : ""));
    c.dispersions.push_back(d);
  }
};

}  // namespace

Campaign loadCampaign(const std::string& path) {
  Campaign c;
  c.file = fs::absolute(path).lexically_normal().string();
  c.name = fs::path(path).stem().string();
  Node root = scenario::parseYamlFile(path);
  Loader L;
  const Origin file_origin{path, 1, 1};
  if (!root.isMap()) throw scenario::ScenarioError({diagnostic(root.origin, "", "a campaign file is a map of keys")});
  for (const auto& [k, v] : root.entries)
    if (std::find(kTopKeys.begin(), kTopKeys.end(), k) == kTopKeys.end())
      L.fail(v.key_origin, k, "unknown key" + scenario::didYouMean(k, kTopKeys));

  // base
  bool base_ok = false;
  const Node* base = root.find("base");
  if (base == nullptr || !base->isScalar() || base->scalar.empty()) {
    L.fail(base ? base->origin : file_origin, "base", base ? "expected the base scenario's path" : "missing (the base scenario's path)");
  } else {
    fs::path p(base->scalar);
    if (p.is_relative()) p = fs::path(c.file).parent_path() / p;
    c.base_path = p.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      L.fail(base->origin, "base", "no such scenario file: " + c.base_path);
    } else {
      try {
        Node eff = scenario::composeScenario(c.base_path, {});
        std::vector<std::string> render_errors;  // the runs do not render
        auto problems = scenario::validateAndFillDefaults(eff, c.base_path, &render_errors);
        if (problems.empty()) scenario::buildScenario(eff, c.base_path);
        base_ok = problems.empty();
        for (auto& m : problems) L.errors.push_back(m);
        c.base_effective = eff;
        c.base_effective_yaml = scenario::emitYaml(eff);
        c.base_file_hash = log::sha256Hex(sim::readTextFile(c.base_path));
        c.base_effective_hash = log::sha256Hex(c.base_effective_yaml);
      } catch (const scenario::ScenarioError& e) {
        for (const auto& m : e.messages()) L.errors.push_back(m);
      }
    }
  }
  // runs, seed, keep_worst
  long long v = 0;
  if (const Node* r = root.find("runs"); r == nullptr) {
    L.fail(file_origin, "runs", "missing (the number of runs)");
  } else if (!scalarInteger(*r, 1, 10000000, v)) {
    L.fail(r->origin, "runs", "expected an integer from 1 to 10000000, got '" + r->scalar + "'");
  } else {
    c.runs = static_cast<long>(v);
  }
  if (const Node* s = root.find("seed")) {
    std::uint64_t seed = 0;
    const auto res = std::from_chars(s->scalar.data(), s->scalar.data() + s->scalar.size(), seed);
    if (!s->isScalar() || s->quoted || res.ec != std::errc() || res.ptr != s->scalar.data() + s->scalar.size())
      L.fail(s->origin, "seed", "expected an integer from 0 to 2^64 - 1, got '" + s->scalar + "'");
    c.seed = seed;
  } else {
    c.seed = 1;
  }
  if (const Node* k = root.find("keep_worst")) {
    if (!scalarInteger(*k, 0, 1000, v)) L.fail(k->origin, "keep_worst", "expected an integer from 0 to 1000");
    c.keep_worst = static_cast<int>(v);
  }
  // criteria
  if (const Node* cr = root.find("criteria")) {
    if (!cr->isSeq() && !cr->isNull()) L.fail(cr->origin, "criteria", "expected a list of 'KEY OP VALUE' strings");
    for (std::size_t i = 0; cr->isSeq() && i < cr->items.size(); ++i) {
      const Node& item = cr->items[i];
      try {
        if (!item.isScalar()) throw std::invalid_argument("expected a string 'KEY OP VALUE'");
        c.criteria.push_back(parseCriterion(item.scalar));
        c.criteria_origins.push_back(item.origin);
      } catch (const std::invalid_argument& e) {
        L.fail(item.origin, "criteria." + std::to_string(i), e.what());
      }
    }
  }
  // plots
  c.plots = kDefaultPlots;
  if (const Node* pl = root.find("plots")) {
    c.plots.clear();
    if (!pl->isSeq()) L.fail(pl->origin, "plots", "expected a list of summary.json keys");
    const auto& known = knownSummaryKeys();
    for (std::size_t i = 0; pl->isSeq() && i < pl->items.size(); ++i) {
      const Node& item = pl->items[i];
      if (std::find(known.begin(), known.end(), item.scalar) == known.end())
        L.fail(item.origin, "plots." + std::to_string(i), "unknown summary.json key '" + item.scalar + "'" + scenario::didYouMean(item.scalar, known));
      else
        c.plots.push_back(item.scalar);
    }
  }
  // dispersions (only with a valid base: their reach is checked against it)
  const Node* ds = root.find("dispersions");
  if (ds != nullptr && !ds->isMap() && !ds->isNull()) L.fail(ds->origin, "dispersions", "expected a map of scenario keys");
  if (ds != nullptr && ds->isMap() && base_ok) {
    for (const auto& [k, spec] : ds->entries) L.dispersion(c, k, spec, spec.key_origin);
    // A polar dispersion sets its vector whole: no other dispersion may set one of its elements.
    for (const auto& p : c.dispersions) {
      if (p.dist.kind != Distribution::Kind::Polar) continue;
      for (const auto& e : c.dispersions)
        if (e.key.rfind(p.key + ".", 0) == 0)
          L.fail(e.origin, "dispersions." + e.key,
                 "'" + p.key + "' is set whole by its polar dispersion (" + p.origin.str() +
                     "): disperse either the vector or its elements");
    }
  }
  if (!L.errors.empty()) throw scenario::ScenarioError(L.errors);

  // The campaign as composed: the file's tree with the base made absolute and the defaults filled in.
  Node composed = root;
  composed.find("base")->scalar = c.base_path;
  if (composed.find("seed") == nullptr) composed.set("seed", scenario::parseYaml(std::to_string(c.seed), "<default>"));
  if (composed.find("keep_worst") == nullptr)
    composed.set("keep_worst", scenario::parseYaml(std::to_string(c.keep_worst), "<default>"));
  if (Node* cr = composed.find("criteria"); cr != nullptr && cr->isSeq())
    for (std::size_t i = 0; i < cr->items.size(); ++i) cr->items[i].scalar = c.criteria[i].text;
  std::string plots = "[";
  for (std::size_t i = 0; i < c.plots.size(); ++i) plots += (i ? ", " : "") + c.plots[i];
  composed.set("plots", scenario::parseYaml(plots + "]", "<default>"));
  c.composed = scenario::emitYaml(composed);
  // Every run of the campaign must be a valid scenario (a normal draw outside a key's range, a cross-key check):
  // checked by the caller for the runs it will run (runInputs), before any run starts.
  return c;
}

std::vector<ValueColumn> valueColumns(const Campaign& c) {
  std::vector<ValueColumn> cols;
  for (std::size_t i = 0; i < c.dispersions.size(); ++i) {
    const Distribution& d = c.dispersions[i].dist;
    for (const auto& suffix : columnSuffixes(d)) {
      const bool scatter = d.kind == Distribution::Kind::Polar ? (suffix == ".radius" || suffix == ".angle_deg")
                                                               : d.kind != Distribution::Kind::RunSeed;
      cols.push_back({c.dispersions[i].key + suffix, i, scatter});
    }
  }
  return cols;
}

RunInputs runInputs(const Campaign& c, long k) {
  RunInputs in;
  Node eff = c.base_effective;
  const std::uint64_t key = runKey(c.seed, static_cast<std::uint64_t>(k));
  for (const auto& d : c.dispersions) {
    const auto texts = sampleColumns(d.dist, streamKey(key, d.key), d.base_value);
    Node* n = nodeAt(eff, d.key);
    // One number, or a polar draw's two elements (texts[0], texts[1]) into the vector's items.
    const std::size_t set = d.dist.kind == Distribution::Kind::Polar ? 2 : 1;
    for (std::size_t i = 0; i < set; ++i) {
      Node* target = d.dist.kind == Distribution::Kind::Polar ? &n->items.at(i) : n;
      Node value = scenario::parseYaml(texts[i], d.origin.file);
      value.origin = d.origin;
      value.key_origin = target->key_origin;
      *target = value;
    }
    in.values.insert(in.values.end(), texts.begin(), texts.end());
  }
  std::vector<std::string> render_errors;
  auto problems = scenario::validateAndFillDefaults(eff, c.file, &render_errors);
  if (problems.empty()) {
    try {
      scenario::buildScenario(eff, c.base_path);
    } catch (const scenario::ScenarioError& e) {
      problems = e.messages();
    }
  }
  if (!problems.empty()) {
    for (auto& m : problems) m += " (run " + std::to_string(k) + " of the campaign)";
    throw scenario::ScenarioError(problems);
  }
  const Node* seed = nodeAt(eff, "simulation.seed");
  in.seed = seed != nullptr ? seed->scalar : "";
  in.yaml = "# ccsim sweep: run " + std::to_string(k) + " of campaign " + c.file + " (seed " + std::to_string(c.seed) +
            ")\n" + scenario::emitYaml(eff);
  return in;
}

}  // namespace ccsim::campaign
