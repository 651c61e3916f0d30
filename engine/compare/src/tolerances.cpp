#include "ccsim/compare/tolerances.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/tree.hpp"

namespace ccsim::compare {
namespace {

using scenario::Node;

std::string joinMessages(const std::vector<std::string>& messages) {
  std::string out;
  for (const auto& m : messages) out += (out.empty() ? "" : "\n") + m;
  return out;
}

class Reader {
 public:
  std::vector<std::string> errors;

  void fail(const scenario::Origin& where, const std::string& path, const std::string& what) {
    errors.push_back(scenario::diagnostic(where, path, what));
  }

  // Map check: every key must be one of `allowed`. False (with an error) if `n` is not a map.
  bool keys(const Node& n, const std::string& path, const std::vector<std::string>& allowed) {
    if (!n.isMap()) {
      fail(n.origin, path, "expected a map with the keys " + list(allowed));
      return false;
    }
    for (const auto& [key, value] : n.entries) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string hint = scenario::didYouMean(key, allowed);
      fail(value.key_origin, join(path, key), "unknown key" + (hint.empty() ? "; expected one of " + list(allowed) : hint));
    }
    return true;
  }

  std::optional<double> number(const Node& n, const std::string& path, double lo, double hi) {
    if (!n.isScalar() || n.quoted) {
      fail(n.origin, path, "expected a number");
      return std::nullopt;
    }
    double v = 0;
    const char* begin = n.scalar.data();
    const char* end = begin + n.scalar.size();
    if (begin != end && *begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
      fail(n.origin, path, "expected a finite number, got '" + n.scalar + "'");
      return std::nullopt;
    }
    if (v < lo || v > hi) {
      fail(n.origin, path, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + n.scalar);
      return std::nullopt;
    }
    return v;
  }

  std::optional<int> integer(const Node& n, const std::string& path, int lo, int hi) {
    const auto v = number(n, path, lo, hi);
    if (!v) return std::nullopt;
    if (*v != std::floor(*v)) {
      fail(n.origin, path, "expected an integer, got " + n.scalar);
      return std::nullopt;
    }
    return static_cast<int>(*v);
  }

  PartialTolerance tolerance(const Node& n, const std::string& path) {
    PartialTolerance t;
    if (!keys(n, path, {"abs", "rel"})) return t;
    if (const Node* a = n.find("abs")) t.abs = number(*a, path + ".abs", 0, std::numeric_limits<double>::max());
    if (const Node* r = n.find("rel")) t.rel = number(*r, path + ".rel", 0, std::numeric_limits<double>::max());
    return t;
  }

  std::vector<std::pair<std::string, PartialTolerance>> named(const Node& n, const std::string& path) {
    std::vector<std::pair<std::string, PartialTolerance>> out;
    if (!n.isMap()) {
      fail(n.origin, path, "expected a map of names to {abs, rel}");
      return out;
    }
    for (const auto& [key, value] : n.entries) out.emplace_back(key, tolerance(value, join(path, key)));
    return out;
  }

  std::vector<std::string> patterns(const Node& n, const std::string& path) {
    std::vector<std::string> out;
    if (!n.isSeq()) {
      fail(n.origin, path, "expected a list of names or glob patterns");
      return out;
    }
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      const Node& item = n.items[i];
      if (!item.isScalar() || item.scalar.empty()) {
        fail(item.origin, path + "." + std::to_string(i + 1), "expected a name or glob pattern");
        continue;
      }
      out.push_back(item.scalar);
    }
    return out;
  }

  void numeric(const Node& n, const std::string& path, const char* names_key, NumericTolerances& t) {
    if (!keys(n, path, {"default", names_key, "units", "ignore"})) return;
    if (const Node* d = n.find("default")) {
      const PartialTolerance p = tolerance(*d, path + ".default");
      if (p.abs) t.defaults.abs = p.abs;
      if (p.rel) t.defaults.rel = p.rel;
    }
    if (const Node* c = n.find(names_key)) t.names = named(*c, path + "." + names_key);
    if (const Node* u = n.find("units")) t.units = named(*u, path + ".units");
    if (const Node* i = n.find("ignore")) {
      for (auto& p : patterns(*i, path + ".ignore")) t.ignore.push_back(std::move(p));
    }
  }

  void imageFields(const Node& n, const std::string& path, std::optional<int>& threshold,
                   std::optional<double>& max_fraction, std::optional<double>& min_psnr_db) {
    if (const Node* v = n.find("threshold")) threshold = integer(*v, path + ".threshold", 0, 255);
    if (const Node* v = n.find("max_fraction")) max_fraction = number(*v, path + ".max_fraction", 0, 1);
    if (const Node* v = n.find("min_psnr_db")) min_psnr_db = number(*v, path + ".min_psnr_db", 0, 1000);
  }

  void images(const Node& n, ImageTolerances& t) {
    if (!keys(n, "images", {"threshold", "max_fraction", "min_psnr_db", "files"})) return;
    ImageRule d;
    imageFields(n, "images", d.threshold, d.max_fraction, d.min_psnr_db);
    if (d.threshold) t.defaults.threshold = *d.threshold;
    if (d.max_fraction) t.defaults.max_fraction = *d.max_fraction;
    if (d.min_psnr_db) t.defaults.min_psnr_db = *d.min_psnr_db;
    const Node* files = n.find("files");
    if (files == nullptr) return;
    if (!files->isMap()) {
      fail(files->origin, "images.files", "expected a map of file patterns to {threshold, max_fraction, min_psnr_db}");
      return;
    }
    for (const auto& [pattern, value] : files->entries) {
      const std::string path = join("images.files", pattern);
      ImageRule rule;
      rule.pattern = pattern;
      if (keys(value, path, {"threshold", "max_fraction", "min_psnr_db"}))
        imageFields(value, path, rule.threshold, rule.max_fraction, rule.min_psnr_db);
      t.files.push_back(rule);
    }
  }

 private:
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string list(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  static std::string fmt(double v) {
    if (v >= 1e300) return "inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
};

bool matchSet(const std::string& p, std::size_t& pi, char c) {
  // p[pi] == '['; on return pi is past the closing ']'. An unterminated '[' is a literal.
  std::size_t k = pi + 1;
  bool negate = false;
  if (k < p.size() && (p[k] == '!' || p[k] == '^')) {
    negate = true;
    ++k;
  }
  bool hit = false;
  const std::size_t first = k;
  while (k < p.size() && (p[k] != ']' || k == first)) {
    if (k + 2 < p.size() && p[k + 1] == '-' && p[k + 2] != ']') {
      hit = hit || (c >= p[k] && c <= p[k + 2]);
      k += 3;
    } else {
      hit = hit || c == p[k];
      ++k;
    }
  }
  if (k >= p.size()) {  // no closing bracket: a literal '['
    ++pi;
    return c == '[';
  }
  pi = k + 1;
  return hit != negate;
}

}  // namespace

bool globMatch(const std::string& p, const std::string& s) {
  // Iterative matcher with one backtrack point for the last '*' (linear in practice, never exponential).
  std::size_t pi = 0, si = 0, star_p = std::string::npos, star_s = 0;
  while (si < s.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star_p = pi++;
      star_s = si;
      continue;
    }
    if (pi < p.size()) {
      std::size_t next = pi + 1;
      bool ok = false;
      if (p[pi] == '?') {
        ok = true;
      } else if (p[pi] == '[') {
        next = pi;
        ok = matchSet(p, next, s[si]);
      } else {
        ok = p[pi] == s[si];
      }
      if (ok) {
        pi = next;
        ++si;
        continue;
      }
    }
    if (star_p == std::string::npos) return false;
    pi = star_p + 1;
    si = ++star_s;
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

bool Tolerance::accepts(double ref, double actual) const { return ratio(ref, actual) <= 1.0; }

double Tolerance::ratio(double a, double b) const {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : HUGE_VAL;
  if (a == b) return 0.0;  // also equal infinities
  if (std::isinf(a) || std::isinf(b)) return HUGE_VAL;
  const double d = std::fabs(a - b);
  const double allowed = std::max(abs, rel * std::max(std::fabs(a), std::fabs(b)));
  return allowed > 0 ? d / allowed : HUGE_VAL;
}

Tolerance NumericTolerances::resolve(const std::string& name) const {
  const PartialTolerance* exact = nullptr;
  const PartialTolerance* pattern = nullptr;
  std::string exact_key, pattern_key;
  for (const auto& [key, t] : names) {
    if (key == name && exact == nullptr) {
      exact = &t;
      exact_key = key;
    } else if (pattern == nullptr && key != name && globMatch(key, name)) {
      pattern = &t;
      pattern_key = key;
    }
  }
  const PartialTolerance* unit = nullptr;
  std::string unit_key;
  for (const auto& [suffix, t] : units) {
    if (suffix.size() <= name.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        (unit == nullptr || suffix.size() > unit_key.size())) {
      unit = &t;
      unit_key = suffix;
    }
  }
  Tolerance out;
  std::string abs_from = "default", rel_from = "default";
  if (defaults.abs) out.abs = *defaults.abs;
  if (defaults.rel) out.rel = *defaults.rel;
  // From the least specific to the most specific: each level overrides what it sets.
  const std::pair<const PartialTolerance*, std::string> levels[] = {
      {unit, "units." + unit_key}, {pattern, names_key + "." + pattern_key}, {exact, names_key + "." + exact_key}};
  for (const auto& [level, label] : levels) {
    if (level == nullptr) continue;
    if (level->abs) {
      out.abs = *level->abs;
      abs_from = label;
    }
    if (level->rel) {
      out.rel = *level->rel;
      rel_from = label;
    }
  }
  out.source = abs_from == rel_from ? abs_from : "abs " + abs_from + ", rel " + rel_from;
  return out;
}

bool NumericTolerances::ignored(const std::string& name) const {
  return std::any_of(ignore.begin(), ignore.end(), [&](const std::string& p) { return globMatch(p, name); });
}

ImageTolerance ImageTolerances::resolve(const std::string& file) const {
  ImageTolerance out = defaults;
  bool threshold = false, fraction = false, psnr = false;
  for (const ImageRule& r : files) {
    if (!globMatch(r.pattern, file)) continue;
    if (r.threshold && !threshold) {
      out.threshold = *r.threshold;
      threshold = true;
    }
    if (r.max_fraction && !fraction) {
      out.max_fraction = *r.max_fraction;
      fraction = true;
    }
    if (r.min_psnr_db && !psnr) {
      out.min_psnr_db = *r.min_psnr_db;
      psnr = true;
    }
  }
  return out;
}

bool Tolerances::fileIgnored(const std::string& relative_path) const {
  return std::any_of(ignore.begin(), ignore.end(), [&](const std::string& p) { return globMatch(p, relative_path); });
}

Tolerances defaultTolerances() {
  Tolerances t;
  // docs/compare.md, "Defaults": 100x the largest response measured to a one-ulp change of an input.
  t.telemetry.defaults = {1e-6, 1e-6};
  t.summary.defaults = {1e-6, 1e-6};
  t.summary.ignore = kWallClockSummaryKeys;
  t.summary.names_key = "keys";
  return t;
}

ToleranceError::ToleranceError(std::vector<std::string> messages)
    : std::runtime_error(joinMessages(messages)), messages_(std::move(messages)) {}

Tolerances loadTolerances(const std::string& path) {
  Node root;
  try {
    root = scenario::parseYamlFile(path);
  } catch (const scenario::ScenarioError& e) {
    throw ToleranceError(e.messages());
  }
  Tolerances t = defaultTolerances();
  t.source = path;
  if (root.isNull()) return t;  // an empty file: the defaults
  Reader r;
  if (r.keys(root, "", {"telemetry", "summary", "images", "ignore"})) {
    if (const Node* n = root.find("telemetry")) r.numeric(*n, "telemetry", "columns", t.telemetry);
    if (const Node* n = root.find("summary")) r.numeric(*n, "summary", "keys", t.summary);
    if (const Node* n = root.find("images")) r.images(*n, t.images);
    if (const Node* n = root.find("ignore")) t.ignore = r.patterns(*n, "ignore");
  }
  if (!r.errors.empty()) throw ToleranceError(r.errors);
  return t;
}

}  // namespace ccsim::compare
