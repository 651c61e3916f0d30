#!/bin/bash
# Campaign throughput: `ccsim sweep --jobs 1` against `--jobs 2` on the same small campaign, alternated ROUNDS
# times (default 3), each a fresh output directory. Prints per measurement the campaign's wall time, runs per
# core-hour (runs / (wall x jobs)), the sum of the runs' process wall times and of their simulation times
# (summary.json timing.wall_s), and the campaign's overhead over its runs. docs/benchmarks.md, "Campaigns".
#
#   scripts/bench-sweep.sh [CCSIM] [ROUNDS] [RUNS]      (default build/app/ccsim, 3, 12)
set -euo pipefail
cd "$(dirname "$0")/.."
CCSIM=$(readlink -f "${1:-build/app/ccsim}")
ROUNDS=${2:-3}
RUNS=${3:-12}
WORK=$(mktemp -d /tmp/ccsim-bench-sweep.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
# The paper's fig5b conditions, 2 s simulated (~0.5 s of wall time a run): the campaign's own costs stay visible.
cat >"$WORK/short.yaml" <<YAML
extends: $PWD/scenarios/paper/fig5b_ccc_nonideal.yaml
simulation: {duration_s: 2}
YAML
cat >"$WORK/bench.yaml" <<YAML
base: short.yaml
runs: $RUNS
seed: 1
dispersions:
  conditions.uncertainty.base_mass_factor: {uniform: {min: 0.9, max: 1.1}}
  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}
  simulation.seed: per_run
criteria: ["contact.losses == 0"]
YAML
# overhead_campaign: core time outside the runs' processes (the sweep's own work, idle slots);
# overhead_total: core time outside the runs' simulations (that, plus each process's start-up and scenario loading).
printf '%-6s %-5s %8s %12s %11s %10s %18s %15s\n' round jobs wall_s runs/core-h sum_proc_s sum_sim_s overhead_campaign overhead_total
for round in $(seq "$ROUNDS"); do
  for jobs in 1 2; do
    out="$WORK/r$round-j$jobs"
    start=$(date +%s.%N)
    "$CCSIM" sweep "$WORK/bench.yaml" --jobs "$jobs" --out "$out" --quiet
    end=$(date +%s.%N)
    proc=$(grep -o '"run_wall_s_sum": [0-9.e+-]*' "$out/campaign.json" | awk '{ print $2 }')
    sim=$(awk -F, 'NR > 1 { s += $(NF - 1) } END { printf "%.3f", s }' "$out/results.csv")
    awk -v r="$round" -v j="$jobs" -v a="$start" -v b="$end" -v p="$proc" -v s="$sim" -v n="$RUNS" 'BEGIN {
      w = b - a; c = w * j
      printf "%-6s %-5s %8.2f %12.0f %11.2f %10.2f %17.1f%% %14.1f%%\n", r, j, w, n / (c / 3600), p, s, 100 * (c - p) / c, 100 * (c - s) / c }'
  done
done
