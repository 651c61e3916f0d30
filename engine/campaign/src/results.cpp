#include "ccsim/campaign/results.hpp"
#include "ccsim/log/run_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ccsim/campaign/stats.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/campaign/svg.hpp"
#include "ccsim/version.hpp"

namespace ccsim::campaign {
namespace fs = std::filesystem;
namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell(const Json& j) {
  switch (j.kind()) {
    case Json::Kind::Null: return "";
    case Json::Kind::Bool: return j.asBool() ? "true" : "false";
    case Json::Kind::Number: return formatNumber(j.asNumber());
    case Json::Kind::String: return j.asString();
    default: return j.dump(kCellJson);
  }
}

bool isTiming(const std::string& key) {
  const auto& t = timingColumns();
  return std::find(t.begin(), t.end(), key) != t.end();
}

// A run's value of a numeric metric (NaN when absent or not a number).
double metric(const RunRecord& r, const std::string& key) {
  const auto it = r.summary.find(key);
  return it != r.summary.end() && it->second.isNumber() ? it->second.asNumber() : std::nan("");
}

// The n runs with the largest (direction +1) or smallest (-1) value of `key`, ties by index; runs without it last.
std::vector<const RunRecord*> extremes(const std::vector<RunRecord>& recs, const std::string& key, int direction,
                                       std::size_t n) {
  std::vector<const RunRecord*> v;
  for (const auto& r : recs)
    if (std::isfinite(metric(r, key))) v.push_back(&r);
  std::sort(v.begin(), v.end(), [&](const RunRecord* a, const RunRecord* b) {
    const double x = metric(*a, key) * direction, y = metric(*b, key) * direction;
    return x != y ? x > y : a->index < b->index;
  });
  if (v.size() > n) v.resize(n);
  return v;
}

Json interval(const Interval& i) {
  Json a = Json::array();
  a.push(Json::number(i.lo));
  a.push(Json::number(i.hi));
  return a;
}

}  // namespace

fs::path runDir(const fs::path& campaign_dir, long k) { return campaign_dir / "runs" / std::to_string(k); }
fs::path runScenarioPath(const Campaign& c, const fs::path& campaign_dir, long k) {
  return runDir(campaign_dir, k) / (fs::path(c.base_path).stem().string() + ".yaml");
}

const std::vector<std::string>& timingColumns() {
  static const std::vector<std::string> cols = {"timing.real_time_factor", "timing.wall_s", "wall_s"};
  return cols;
}

void judge(const Campaign& c, RunRecord& rec) {
  rec.criteria.clear();
  rec.passed = rec.exit_code == 0 && rec.status == "ok";
  for (const auto& cr : c.criteria) {
    const bool ok = rec.exit_code == 0 && evaluate(cr, rec.summary);
    rec.criteria.push_back(ok);
    rec.passed = rec.passed && ok;
  }
}

void writeRunRecord(const fs::path& dir, const RunRecord& rec) {
  Json j = Json::object();
  j.set("index", Json::number(static_cast<double>(rec.index)));
  Json values = Json::array();
  for (const auto& v : rec.values) values.push(Json::string(v));
  j.set("values", values);
  j.set("seed", Json::string(rec.seed));
  j.set("status", Json::string(rec.status));
  j.set("exit_code", Json::number(rec.exit_code));
  j.set("wall_s", Json::number(rec.wall_s));
  j.set("message", Json::string(rec.message));
  writeFileAtomic(dir / "run.json", j.dump(kFileJson));
}

std::optional<RunRecord> readRunRecord(const Campaign& c, const fs::path& campaign_dir, long k) {
  const fs::path dir = runDir(campaign_dir, k);
  std::error_code ec;
  if (!fs::is_regular_file(dir / "run.json", ec)) return std::nullopt;
  RunRecord r;
  try {
    const Json j = parseJson(outputs::readTextFile(dir / "run.json"));
    r.index = k;
    for (const auto& v : j.find("values")->items()) r.values.push_back(v.asString());
    r.seed = j.find("seed")->asString();
    r.status = j.find("status")->asString();
    r.exit_code = static_cast<int>(j.find("exit_code")->asNumber());
    r.wall_s = j.find("wall_s")->asNumber();
    r.message = j.find("message")->asString();
    if (static_cast<long>(j.find("index")->asNumber()) != k || r.values.size() != valueColumns(c).size())
      throw std::runtime_error("it does not belong to this campaign");
    if (fs::is_regular_file(dir / "summary.json", ec)) r.summary = flatten(parseJson(outputs::readTextFile(dir / "summary.json")));
  } catch (const std::exception& e) {
    throw std::runtime_error("malformed run record " + (dir / "run.json").string() + ": " + e.what());
  }
  judge(c, r);
  return r;
}

namespace {

// results.csv: a row a run; its drawn values, outcome, criteria, every summary key of any run, the timing last.
std::string resultsCsv(const Campaign& c, const std::vector<RunRecord>& recs, const std::vector<std::string>& metrics) {
  std::string csv = "index,seed";
  for (const auto& col : valueColumns(c)) csv += "," + csvField(col.name);
  csv += ",status,exit_code,passed";
  for (const auto& cr : c.criteria) csv += "," + csvField("ok: " + cr.text);
  for (const auto& m : metrics) csv += "," + csvField(m);
  for (const auto& t : timingColumns()) csv += "," + t;
  csv += "\n";
  for (const auto& r : recs) {
    csv += std::to_string(r.index) + "," + csvField(r.seed);
    for (const auto& v : r.values) csv += "," + csvField(v);
    csv += "," + r.status + "," + std::to_string(r.exit_code) + "," + (r.passed ? "true" : "false");
    for (const bool ok : r.criteria) csv += ok ? ",true" : ",false";
    for (const auto& m : metrics) {
      const auto it = r.summary.find(m);
      csv += "," + (it == r.summary.end() ? std::string() : csvField(cell(it->second)));
    }
    for (const auto& t : timingColumns()) {
      if (t == "wall_s") {
        csv += "," + formatNumber(r.wall_s);
      } else {
        const auto it = r.summary.find(t);
        csv += "," + (it == r.summary.end() ? std::string() : cell(it->second));
      }
    }
    csv += "\n";
  }
  return csv;
}

// campaign.json's "success" (passed, rate, Wilson interval) and "outcomes" (runs per status).
void addSuccess(Json& j, const std::vector<RunRecord>& recs) {
  const auto n = static_cast<long>(recs.size());
  long passed = 0;
  std::map<std::string, long> outcomes;
  for (const auto& r : recs) {
    passed += r.passed;
    ++outcomes[r.status];
  }
  Json success = Json::object();
  success.set("passed", Json::number(static_cast<double>(passed)));
  success.set("runs", Json::number(static_cast<double>(n)));
  success.set("rate", Json::number(n > 0 ? static_cast<double>(passed) / static_cast<double>(n) : 0.0));
  success.set("wilson95", interval(wilson(passed, n)));
  j.set("success", success);
  Json out = Json::object();
  for (const auto& [s, count] : outcomes) out.set(s, Json::number(static_cast<double>(count)));
  j.set("outcomes", out);
}

Json criteriaJson(const Campaign& c, const std::vector<RunRecord>& recs) {
  const auto n = static_cast<long>(recs.size());
  Json crit = Json::array();
  for (std::size_t i = 0; i < c.criteria.size(); ++i) {
    long ok = 0;
    for (const auto& r : recs) ok += r.criteria[i];
    Json e = Json::object();
    e.set("criterion", Json::string(c.criteria[i].text));
    e.set("passed", Json::number(static_cast<double>(ok)));
    e.set("rate", Json::number(n > 0 ? static_cast<double>(ok) / static_cast<double>(n) : 0.0));
    e.set("wilson95", interval(wilson(ok, n)));
    crit.push(e);
  }
  return crit;
}

// One summary key over the runs: a boolean's true fraction, or a number's statistics and its `keep` highest and
// lowest runs; null when no run has it as either.
Json metricJson(const std::vector<RunRecord>& recs, const std::string& m, std::size_t keep) {
  std::vector<double> v;
  long trues = 0, bools = 0;
  for (const auto& r : recs) {
    const auto it = r.summary.find(m);
    if (it == r.summary.end()) continue;
    if (it->second.isNumber()) v.push_back(it->second.asNumber());
    if (it->second.isBool()) {
      ++bools;
      trues += it->second.asBool();
    }
  }
  Json e = Json::object();
  if (bools > 0) {
    e.set("n", Json::number(static_cast<double>(bools)));
    e.set("true", Json::number(static_cast<double>(trues)));
    e.set("true_fraction", Json::number(static_cast<double>(trues) / static_cast<double>(bools)));
    return e;
  }
  if (v.empty()) return Json();
  const Summary s = summarize(v);
  e.set("n", Json::number(static_cast<double>(s.n)));
  e.set("mean", Json::number(s.mean));
  e.set("std", Json::number(s.std));
  e.set("min", Json::number(s.min));
  e.set("max", Json::number(s.max));
  Json pct = Json::object();
  pct.set("p01", Json::number(s.p1));
  pct.set("p05", Json::number(s.p5));
  pct.set("p50", Json::number(s.p50));
  pct.set("p95", Json::number(s.p95));
  pct.set("p99", Json::number(s.p99));
  e.set("percentiles", pct);
  for (const int dirn : {1, -1}) {
    Json w = Json::array();
    for (const RunRecord* r : extremes(recs, m, dirn, keep)) {
      Json x = Json::object();
      x.set("index", Json::number(static_cast<double>(r->index)));
      x.set("value", Json::number(metric(*r, m)));
      w.push(x);
    }
    e.set(dirn > 0 ? "highest" : "lowest", w);
  }
  return e;
}

// The runs kept whole: per criterion the worst (by its direction) or the first failing; the highest of each plotted
// metric; the first that did not finish.
std::set<long> keptWhole(const Campaign& c, const std::vector<RunRecord>& recs) {
  const auto keep = static_cast<std::size_t>(c.keep_worst);
  std::set<long> whole;
  for (std::size_t i = 0; i < c.criteria.size(); ++i) {
    const int dirn = worseDirection(c.criteria[i]);
    if (dirn != 0) {
      for (const RunRecord* r : extremes(recs, c.criteria[i].key, dirn, keep)) whole.insert(r->index);
    }
    std::size_t failing = 0;
    for (const auto& r : recs)
      if (!r.criteria[i] && failing++ < keep) whole.insert(r.index);
  }
  for (const auto& m : c.plots)
    for (const RunRecord* r : extremes(recs, m, 1, keep)) whole.insert(r->index);
  std::size_t unfinished = 0;
  for (const auto& r : recs)
    if (r.status != "ok" && unfinished++ < keep) whole.insert(r.index);
  return whole;
}

std::string campaignJson(const Campaign& c, const std::vector<RunRecord>& recs, const std::vector<std::string>& metrics,
                         const std::string& selection, const Execution& execution, const std::set<long>& whole) {
  Json j = Json::object();
  j.set("ccsim_version", Json::string(kVersion));
  Json camp = Json::object();
  camp.set("file", Json::string(c.file));
  camp.set("composed", Json::string(c.composed));
  camp.set("composed_sha256", Json::string(log::sha256Hex(c.composed)));
  camp.set("runs", Json::number(static_cast<double>(c.runs)));
  camp.set("seed", Json::string(std::to_string(c.seed)));
  j.set("campaign", camp);
  Json base = Json::object();
  base.set("file", Json::string(c.base_path));
  base.set("file_sha256", Json::string(c.base_file_hash));
  base.set("effective_sha256", Json::string(c.base_effective_hash));
  j.set("base", base);
  j.set("selection", Json::string(selection));
  j.set("runs_recorded", Json::number(static_cast<double>(recs.size())));
  addSuccess(j, recs);
  j.set("criteria", criteriaJson(c, recs));
  Json mets = Json::object();
  for (const auto& m : metrics)
    if (Json e = metricJson(recs, m, static_cast<std::size_t>(c.keep_worst)); !e.isNull()) mets.set(m, e);
  j.set("metrics", mets);
  Json kept = Json::array();
  for (const long k : whole) kept.push(Json::number(static_cast<double>(k)));
  j.set("kept_whole", kept);
  j.set("execution", execution.info);
  return j.dump(kFileJson);
}

// plots/: each plotted metric's histogram and CDF, and the pass/fail scatter over the two numeric value columns most
// correlated with failure (a polar dispersion offers its radius and its angle, not its two elements).
void writePlots(const Campaign& c, const fs::path& dir, const std::vector<RunRecord>& recs) {
  std::error_code ec;
  fs::create_directories(dir / "plots", ec);
  for (const auto& m : c.plots) {
    std::vector<double> v;
    for (const auto& r : recs)
      if (std::isfinite(metric(r, m))) v.push_back(metric(r, m));
    writeFileAtomic(dir / "plots" / (m + ".hist.svg"), histogramSvg(c.name + ": " + m, m, v));
    writeFileAtomic(dir / "plots" / (m + ".cdf.svg"), cdfSvg(c.name + ": " + m, m, v));
  }
  const std::vector<ValueColumn> columns = valueColumns(c);
  std::vector<std::pair<double, std::size_t>> corr;
  std::vector<double> failed;
  for (const auto& r : recs) failed.push_back(r.passed ? 0.0 : 1.0);
  for (std::size_t d = 0; d < columns.size(); ++d) {
    if (!columns[d].scatter) continue;
    std::vector<double> x;
    for (const auto& r : recs) x.push_back(std::strtod(r.values[d].c_str(), nullptr));
    corr.push_back({std::fabs(correlation(x, failed)), d});
  }
  std::stable_sort(corr.begin(), corr.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (corr.empty()) return;
  std::vector<double> xs, ys;
  std::vector<bool> ok;
  const std::size_t dx = corr[0].second;
  const bool two = corr.size() > 1;
  for (const auto& r : recs) {
    xs.push_back(std::strtod(r.values[dx].c_str(), nullptr));
    ys.push_back(two ? std::strtod(r.values[corr[1].second].c_str(), nullptr) : static_cast<double>(r.index));
    ok.push_back(r.passed);
  }
  writeFileAtomic(dir / "plots" / "pass_fail_scatter.svg",
                  scatterSvg(c.name + ": pass (o) / fail (x)", columns[dx].name,
                             two ? columns[corr[1].second].name : "run index", xs, ys, ok));
}

}  // namespace

void writeResults(const Campaign& c, const fs::path& dir, std::vector<RunRecord>& recs, const std::string& selection,
                  const Execution& execution) {
  std::sort(recs.begin(), recs.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  // Every summary key of every run; the wall-clock ones last.
  std::set<std::string> keys;
  for (const auto& r : recs)
    for (const auto& [k, v] : r.summary) keys.insert(k);
  std::vector<std::string> metrics;
  for (const auto& k : keys)
    if (!isTiming(k)) metrics.push_back(k);
  writeFileAtomic(dir / "results.csv", resultsCsv(c, recs, metrics));
  const std::set<long> whole = keptWhole(c, recs);
  writeFileAtomic(dir / "campaign.json", campaignJson(c, recs, metrics, selection, execution, whole));
  // Only the kept runs keep their telemetry (and log); every run keeps its scenario, summary and record.
  for (const auto& r : recs) {
    if (whole.count(r.index) != 0) continue;
    std::error_code ec;
    const fs::path rd = runDir(dir, r.index);
    fs::remove(rd / "telemetry.csv", ec);
    if (r.status == "ok") fs::remove(rd / "log.txt", ec);
  }
  writePlots(c, dir, recs);
}

}  // namespace ccsim::campaign
