#include "ccsim/campaign/campaign.hpp"
#include "ccsim/campaign/errors.hpp"
#include "campaign_reader.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/log/run_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ccsim/campaign/file_json.hpp"
#include "ccsim/scenario/compose.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/names.hpp"
#include "ccsim/scenario/schema.hpp"

namespace ccsim::campaign {
namespace fs = std::filesystem;
using scenario::diagnostic;
using scenario::Node;
using scenario::Origin;
using detail::nodeAt;
using detail::scalarInteger;
using detail::scalarNumber;

namespace {

const std::vector<std::string> kTopKeys = {"base", "runs", "seed", "dispersions", "criteria", "keep_worst", "plots",
                                           "run_time_limit_s",
                                           "description"};
const std::vector<std::string> kDefaultPlots = {"contact.peak_force_N", "contact.duration_s", "attitude.max_error_deg"};

}  // namespace

namespace {

// base: the scenario file, composed, validated and built as a run would be; its texts and hashes. Returns whether
// it is a valid scenario (the dispersions' reach is checked against it).
bool readBase(const Node& root, const Origin& file_origin, Campaign& c, detail::CampaignReader& L) {
  const Node* base = root.find("base");
  if (base == nullptr || !base->isScalar() || base->scalar.empty()) {
    L.fail(base ? base->origin : file_origin, "base", base ? "expected the base scenario's path" : "missing (the base scenario's path)");
    return false;
  }
  fs::path p(base->scalar);
  if (p.is_relative()) p = fs::path(c.file).parent_path() / p;
  c.base_path = p.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    L.fail(base->origin, "base", "no such scenario file: " + c.base_path);
    return false;
  }
  try {
    Node eff = scenario::composeScenario(c.base_path, {});
    std::vector<std::string> render_errors;  // the runs do not render
    auto problems = scenario::validateAndFillDefaults(eff, c.base_path, &render_errors);
    if (problems.empty()) scenario::buildScenario(eff, c.base_path);
    for (auto& m : problems) L.errors.push_back(m);
    c.base_effective = eff;
    c.base_effective_yaml = scenario::emitYaml(eff);
    c.base_file_hash = log::sha256Hex(outputs::readTextFile(c.base_path));
    c.base_effective_hash = log::sha256Hex(c.base_effective_yaml);
    return problems.empty();
  } catch (const scenario::ScenarioError& e) {
    for (const auto& m : e.messages()) L.errors.push_back(m);
    return false;
  }
}

// runs, seed (default 1), keep_worst.
void readCounts(const Node& root, const Origin& file_origin, Campaign& c, detail::CampaignReader& L) {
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
  if (const Node* t = root.find("run_time_limit_s")) {
    double limit = 0;
    if (!scalarNumber(*t, limit) || !(limit > 0) || limit > 1e6)
      L.fail(t->origin, "run_time_limit_s", "expected a wall-clock time in seconds, > 0 and at most 1e6, got '" +
                                                t->scalar + "'");
    else
      c.run_time_limit_s = limit;
  }
}

void readCriteria(const Node& root, Campaign& c, detail::CampaignReader& L) {
  const Node* cr = root.find("criteria");
  if (cr == nullptr) return;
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

void readPlots(const Node& root, Campaign& c, detail::CampaignReader& L) {
  c.plots = kDefaultPlots;
  const Node* pl = root.find("plots");
  if (pl == nullptr) return;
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

// dispersions (only with a valid base: their reach is checked against it).
void readDispersions(const Node& root, bool base_ok, Campaign& c, detail::CampaignReader& L) {
  const Node* ds = root.find("dispersions");
  if (ds != nullptr && !ds->isMap() && !ds->isNull()) L.fail(ds->origin, "dispersions", "expected a map of scenario keys");
  if (ds == nullptr || !ds->isMap() || !base_ok) return;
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

// The campaign as composed: the file's tree with the base made absolute and the defaults filled in.
std::string composedText(Node composed, const Campaign& c) {
  composed.find("base")->scalar = c.base_path;
  if (composed.find("seed") == nullptr) composed.set("seed", scenario::parseYaml(std::to_string(c.seed), "<default>"));
  if (composed.find("keep_worst") == nullptr)
    composed.set("keep_worst", scenario::parseYaml(std::to_string(c.keep_worst), "<default>"));
  if (Node* cr = composed.find("criteria"); cr != nullptr && cr->isSeq())
    for (std::size_t i = 0; i < cr->items.size(); ++i) cr->items[i].scalar = c.criteria[i].text;
  std::string plots = "[";
  for (std::size_t i = 0; i < c.plots.size(); ++i) plots += (i ? ", " : "") + c.plots[i];
  composed.set("plots", scenario::parseYaml(plots + "]", "<default>"));
  return scenario::emitYaml(composed);
}

}  // namespace

Campaign loadCampaign(const std::string& path) {
  Campaign c;
  c.file = fs::absolute(path).lexically_normal().string();
  c.name = fs::path(path).stem().string();
  Node root = scenario::parseYamlFile(path);
  detail::CampaignReader L;
  const Origin file_origin{path, 1, 1};
  if (!root.isMap()) throw scenario::ScenarioError({diagnostic(root.origin, "", "a campaign file is a map of keys")});
  for (const auto& [k, v] : root.entries)
    if (std::find(kTopKeys.begin(), kTopKeys.end(), k) == kTopKeys.end())
      L.fail(v.key_origin, k, "unknown key" + scenario::didYouMean(k, kTopKeys));
  const bool base_ok = readBase(root, file_origin, c, L);
  readCounts(root, file_origin, c, L);
  readCriteria(root, c, L);
  readPlots(root, c, L);
  readDispersions(root, base_ok, c, L);
  if (!L.errors.empty()) throw scenario::ScenarioError(L.errors);
  c.composed = composedText(root, c);
  // Every run of the campaign must be a valid scenario (a normal draw outside a key's range, a cross-key check):
  // checked by the caller for the runs it will run (runInputs), before any run starts.
  return c;
}

Campaign loadCampaignOrThrow(const std::string& path) {
  try {
    return loadCampaign(path);
  } catch (const scenario::ScenarioError& e) {
    throw CampaignError(CampaignError::Kind::Invalid, "invalid campaign (" + problems(e.messages().size()) + ")",
                        e.messages());
  }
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
