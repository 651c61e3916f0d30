#pragma once
// A campaign file (docs/campaigns.md): a base scenario, a number of runs, a campaign seed, dispersions on scenario
// keys and success criteria over summary.json. Loaded and validated like a scenario: every problem is reported as
// file:line:col: key.path: what is wrong, and nothing is run or created when there is one.
#include <cstdint>
#include <string>
#include <vector>

#include "ccsim/campaign/criteria.hpp"
#include "ccsim/campaign/sampling.hpp"
#include "ccsim/scenario/tree.hpp"

namespace ccsim::campaign {

struct Dispersion {
  std::string key;            // scenario key path ("system.target.mass_kg", "system.arm.links.1.mass_kg"; for a
                              // polar dispersion the whole 2-vector, "system.target.velocity_mps")
  Distribution dist;
  scenario::Origin origin;    // where the dispersion is written
  double base_value = 0;      // the base scenario's value (NaN when it is not a number)
};

struct Campaign {
  std::string file;            // the campaign file, absolute
  std::string name;            // its stem
  std::string base_path;       // the base scenario, absolute
  long runs = 0;
  std::uint64_t seed = 0;
  std::vector<Dispersion> dispersions;
  std::vector<Criterion> criteria;
  std::vector<scenario::Origin> criteria_origins;
  int keep_worst = 3;                  // runs kept whole per criterion (docs/campaigns.md, "Outputs")
  double run_time_limit_s = 0;         // a run's wall-clock limit (0: none); past it the run is stopped, "timeout"
  std::vector<std::string> plots;      // metrics with a histogram and a CDF
  std::string composed;                // the campaign as composed: defaults filled in, base absolute (YAML)
  std::string base_file_hash;          // SHA-256 (hex) of the base scenario file's bytes
  std::string base_effective_hash;     // SHA-256 (hex) of the base's effective scenario (extends and defaults applied)
  std::string base_effective_yaml;     // that effective scenario
  scenario::Node base_effective;       // the base, validated, defaults filled in
};

// Reads and validates a campaign file, its base scenario and the reach of every dispersion (the key exists in the
// schema and in the base, is numeric, the distribution's support is inside the key's range). Throws
// scenario::ScenarioError with every problem.
Campaign loadCampaign(const std::string& path);
// loadCampaign for a command: its problems thrown as CampaignError (invalid), "invalid campaign (N problems)".
Campaign loadCampaignOrThrow(const std::string& path);

// The value columns of a campaign (results.csv, run.json's "values"), in order: one per dispersion (its key), four
// for a polar one (KEY.0, KEY.1, KEY.radius, KEY.angle_deg).
struct ValueColumn {
  std::string name;
  std::size_t dispersion = 0;  // index into Campaign::dispersions
  bool scatter = false;        // a candidate axis of the pass/fail scatter (numeric draws; polar: radius and angle)
};
std::vector<ValueColumn> valueColumns(const Campaign& c);

struct RunInputs {
  std::vector<std::string> values;  // one per value column (valueColumns), as written into the scenario
  std::string seed;                 // the run's simulation.seed
  std::string yaml;                 // the run's effective scenario (what `ccsim run` reads)
};

// Run k's effective scenario: the base with every dispersed key set to its draw for (campaign seed, k), validated
// again (schema and cross-key checks). Throws scenario::ScenarioError naming the run.
RunInputs runInputs(const Campaign& c, long k);

}  // namespace ccsim::campaign
