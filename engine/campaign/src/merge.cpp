#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "ccsim/campaign/campaign.hpp"
#include "ccsim/log/run_log.hpp"
#include "ccsim/campaign/results.hpp"
#include "ccsim/campaign/stats.hpp"
#include "ccsim/campaign/sweep.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/scenario/text.hpp"

namespace ccsim::campaign {
namespace fs = std::filesystem;

namespace {

// A shell word in single quotes.
std::string sh(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool hasControlCharacter(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

// Slurm's job name: the campaign's name with anything but letters, digits, '.', '_' and '-' as '_'.
std::string jobName(const std::string& name) {
  std::string out;
  for (const char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ? c : '_';
  return out;
}

// A directory an earlier `--emit slurm` wrote: its three scripts, regular files.
bool isSlurmDir(const fs::path& dir) {
  std::error_code ec;
  if (fs::symlink_status(dir, ec).type() != fs::file_type::directory) return false;
  for (const char* f : {"sweep.sbatch", "merge.sbatch", "submit.sh"})
    if (fs::symlink_status(dir / f, ec).type() != fs::file_type::regular) return false;
  return true;
}

// A composed campaign without its base's path (the one line that depends on where the machine holds the files):
// shards of one campaign run on machines with other checkouts compare equal.
std::string withoutBasePath(const std::string& composed) {
  scenario::Node n = scenario::parseYaml(composed, "campaign.yaml");
  std::erase_if(n.entries, [](const auto& e) { return e.first == "base"; });
  return scenario::emitYaml(n);
}

}  // namespace

SweepReport sweepMerge(const fs::path& out_path, const std::vector<fs::path>& shards, bool force,
                       const fs::path& campaign) {
  const auto t0 = std::chrono::steady_clock::now();
  if (shards.empty())
    throw CampaignError(CampaignError::Kind::Usage, "sweep-merge needs at least one shard directory");
  // Every shard: a complete campaign directory of the same campaign; together, every run exactly once.
  std::string composed, file;
  std::map<long, fs::path> owner;
  double shard_wall = 0;
  for (const auto& s : shards) {
    if (!isCampaignDir(s) || !fs::is_regular_file(s / "campaign.json"))
      throw CampaignError(CampaignError::Kind::Invalid, s.string() + " is not a complete campaign directory (campaign.yaml, state.json, campaign.json)");
    const Json state = parseJson(outputs::readTextFile(s / "state.json"));
    if (!state.find("complete") || !state.find("complete")->asBool())
      throw CampaignError(CampaignError::Kind::Invalid, s.string() + " is an incomplete campaign (continue it with --resume first)");
    const std::string text = outputs::readTextFile(s / "campaign.yaml");
    const Json cj = parseJson(outputs::readTextFile(s / "campaign.json"));
    if (composed.empty()) {
      composed = withoutBasePath(text);
      file = campaign.empty() ? cj.find("campaign")->find("file")->asString() : campaign.string();
    } else if (withoutBasePath(text) != composed) {
      throw CampaignError(CampaignError::Kind::Invalid, s.string() + " is a shard of another campaign than " + shards.front().string() +
                                                            " (campaign.yaml differs)");
    }
    if (const Json* ex = cj.find("execution"); ex && ex->find("wall_s")) shard_wall += ex->find("wall_s")->asNumber();
    for (const auto& e : fs::directory_iterator(s / "runs")) {
      const std::string name = e.path().filename().string();
      if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
      const long k = std::stol(name);
      if (owner.count(k) != 0)
        throw CampaignError(CampaignError::Kind::Invalid, "run " + std::to_string(k) + " is in both " + owner[k].string() + " and " + s.string());
      owner[k] = s;
    }
  }
  Campaign c;
  try {
    c = loadCampaign(file);
  } catch (const scenario::ScenarioError& e) {
    throw CampaignError(CampaignError::Kind::Invalid,
                        "the shards' campaign file " + file + " is not valid now" +
                            (campaign.empty() ? " (on a machine that holds it elsewhere, name it with --campaign)" : ""),
                        e.messages());
  }
  if (withoutBasePath(c.composed) != composed)
    throw CampaignError(CampaignError::Kind::Invalid, "the campaign file " + file + " changed since the shards ran (its composition differs)");
  // Every shard drew its runs from the base scenario (and all it extends) as it is now.
  for (const auto& s : shards) {
    std::error_code ec;
    if (!fs::is_regular_file(s / "base.yaml", ec) || outputs::readTextFile(s / "base.yaml") != c.base_effective_yaml)
      throw CampaignError(CampaignError::Kind::Invalid, "the base scenario " + c.base_path +
                                                            " (or a file it extends) changed since " + s.string() +
                                                            " ran (its base.yaml differs from the base as composed now)");
  }
  for (long k = 0; k < c.runs; ++k) {
    if (owner.count(k) == 0)
      throw CampaignError(CampaignError::Kind::Invalid, "no shard holds run " + std::to_string(k) + " (of 0.." + std::to_string(c.runs - 1) +
                                                            "): a shard is missing");
  }
  {
    outputs::refuseInputAsOutput(out_path, shards, "OUT");
    std::error_code ec;
    if (fs::symlink_status(out_path, ec).type() != fs::file_type::not_found && force && !isCampaignDir(out_path))
      throw outputs::OutputDirError("output path " + out_path.string() +
                                " is not a campaign directory: --force replaces only one a ccsim sweep wrote");
    outputs::StagedOutputDir out(out_path, force, outputs::Replace::kAnyDirectory);
    std::vector<RunRecord> recs;
    for (const auto& [k, s] : owner) {
      auto r = readRunRecord(c, s, k);
      if (!r) throw std::runtime_error("run " + std::to_string(k) + " of " + s.string() + " has no run.json");
      outputs::linkOrCopyFiles(runDir(s, k), runDir(out.staging(), k));
      recs.push_back(*r);
    }
    writeFileAtomic(out.staging() / "campaign.yaml", c.composed);  // this machine's paths
    fs::copy_file(shards.front() / "base.yaml", out.staging() / "base.yaml");
    Execution ex;
    Json from = Json::array();
    for (const auto& s : shards) from.push(Json::string(fs::absolute(s).lexically_normal().string()));
    ex.info.set("merged_from", from);
    ex.info.set("shards_wall_s_sum", Json::number(shard_wall));
    ex.info.set("merge_wall_s",
                Json::number(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    writeResults(c, out.staging(), recs, "all", ex);
    Json state = Json::object();
    state.set("campaign_sha256", Json::string(log::sha256Hex(c.composed)));
    state.set("selection", Json::string("all"));
    state.set("complete", Json::boolean(true));
    writeFileAtomic(out.staging() / "state.json", state.dump(kFileJson));
    out.commit();
    SweepReport report;
    report.dir = out_path;
    report.runs = recs.size();
    for (const auto& r : recs) report.passed += r.passed;
    report.wilson = wilson(report.passed, static_cast<long>(recs.size()));
    report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.shards = shards.size();
    return report;
  }
}

SweepReport emitSlurm(const SweepOptions& o, int shards) {
  const Campaign c = loadCampaignOrThrow(o.campaign);
  // No more array tasks than runs: an empty shard would leave nothing to merge.
  shards = static_cast<int>(std::min<long>(shards, std::max<long>(1, c.runs)));
  const fs::path final_dir = o.out.empty() ? fs::path("out") / (c.name + "-slurm") : o.out;
  const std::string root = fs::absolute(final_dir).lexically_normal().string();
  std::error_code ec;
  const std::string exe = fs::read_symlink(o.exe, ec).string();
  const std::string ccsim = ec ? o.exe : exe;
  const std::string camp = c.file;
  const int jobs = std::max(1, o.jobs);
  // Every path goes into the scripts single-quoted (sh), which no character but a control character (a newline ends
  // the shell's line and Slurm's directive) can break out of: those are refused.
  if (hasControlCharacter(root))
    throw outputs::OutputDirError("output path " + scenario::printable(root) +
                              " holds a control character (a newline, a tab...): the Slurm scripts cannot quote it");
  for (const std::string* p : {&ccsim, &camp})
    if (hasControlCharacter(*p))
      throw CampaignError(CampaignError::Kind::Invalid, scenario::printable(*p) +
                                                            " holds a control character (a newline, a tab...): the "
                                                            "Slurm scripts cannot quote it");
  outputs::refuseInputAsOutput(final_dir, {fs::path(o.campaign)}, "--out");
  // --force replaces only a directory an earlier --emit slurm wrote (its three scripts), as sweep --force replaces
  // only a campaign directory.
  if (o.force && fs::symlink_status(final_dir, ec).type() != fs::file_type::not_found && !isSlurmDir(final_dir))
    throw outputs::OutputDirError("output path " + final_dir.string() +
                              " is not a directory `ccsim sweep --emit slurm` wrote (sweep.sbatch, merge.sbatch, "
                              "submit.sh): --force replaces only one");
  const std::string job = jobName(c.name);
  {
    outputs::StagedOutputDir out(final_dir, o.force, outputs::Replace::kAnyDirectory);
    const std::string n = std::to_string(shards);
    // The logs' paths go on sbatch's command line (submit.sh), quoted: an #SBATCH directive cannot quote one.
    std::string a = "#!/bin/bash\n# ccsim sweep as a Slurm array job: one array task per shard (docs/campaigns.md, \"Slurm\").\n";
    a += "#SBATCH --job-name=ccsim-" + job + "\n#SBATCH --array=0-" + std::to_string(shards - 1) + "\n";
    a += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(jobs) + "\n";
    a += "set -euo pipefail\n";
    a += "exec " + sh(ccsim) + " sweep " + sh(camp) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n + "\" --jobs \"${SLURM_CPUS_PER_TASK:-" +
         std::to_string(jobs) + "}\" --out " + sh(root + "/shards/") + "\"${SLURM_ARRAY_TASK_ID}\" --force --quiet\n";
    std::string m = "#!/bin/bash\n# Merges the shards once every array task succeeded (submitted with --dependency=afterok).\n";
    m += "#SBATCH --job-name=ccsim-" + job + "-merge\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    m += "set -euo pipefail\n";
    m += "exec " + sh(ccsim) + " sweep-merge " + sh(root + "/merged") + " --force";
    for (int i = 0; i < shards; ++i) m += " " + sh(root + "/shards/" + std::to_string(i));
    m += "\n";
    std::string s = "#!/bin/bash\n# Submits the array and the merge after it; prints both job ids.\nset -euo pipefail\n";
    s += "cd " + sh(root) + "\nmkdir -p logs shards\n";
    s += "array=$(sbatch --parsable --output=" + sh(root + "/logs/shard-%a.log") + " sweep.sbatch)\narray=${array%%;*}\n";
    s += "merge=$(sbatch --parsable --output=" + sh(root + "/logs/merge.log") +
         " --dependency=afterok:${array} merge.sbatch)\nmerge=${merge%%;*}\n";
    s += "echo \"array job ${array}, merge job ${merge}; the result: \"" + sh(root + "/merged") + "\n";
    writeFileAtomic(out.staging() / "sweep.sbatch", a);
    writeFileAtomic(out.staging() / "merge.sbatch", m);
    writeFileAtomic(out.staging() / "submit.sh", s);
    for (const char* f : {"sweep.sbatch", "merge.sbatch", "submit.sh"})
      ::chmod((out.staging() / f).c_str(), 0755);
    fs::create_directories(out.staging() / "logs");
    fs::create_directories(out.staging() / "shards");
    out.commit();
  }
  SweepReport report;
  report.dir = final_dir;
  report.runs = static_cast<std::size_t>(c.runs);
  report.shards = static_cast<std::size_t>(shards);
  return report;
}

}  // namespace ccsim::campaign
