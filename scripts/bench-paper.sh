#!/usr/bin/env bash
# The paper cases' benchmark: simulated seconds per wall second of each paper case without rendering, against
# the floors (the plant stepped through Bullet's world of the same model, and the plant's own step; build/bench/ccsim_bench), in turns;
# and peak memory for a short and a ten-times-longer run. Prints a Markdown table (docs/benchmarks.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CCSIM_BUILD_DIR:-$root/build}"
exe="$build/app/ccsim"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The floors: the plant stepped through Bullet's world of each model (btMultiBodyDynamicsWorld::stepSimulation for the rigid
# model of fig4a, fig4b, fig5a; the deformable world for fig5b's panel and slosh), and the rigid plant's own step
# (Bullet's Featherstone routines called directly, bit-identical to the world's step; docs/plant.md).
# This machine's speed swings by tens of percent over seconds, so floors and cases are measured in turns: five
# rounds, each the floors then the four cases; a case's ratio is taken within its round; medians over the rounds.
for rep in 1 2 3 4 5; do
  "$build/bench/ccsim_bench" --benchmark_min_time=0.5 --benchmark_format=json \
    --benchmark_filter='BM_PlantStep$|BM_PlantStepThroughWorld$|BM_PlantStepPanelSlosh$' > "$tmp/floors.$rep.json"
  for f in fig4a_mbpd fig4b_impedance fig5a_ccc_ideal fig5b_ccc_nonideal; do
    "$exe" run "$root/scenarios/paper/$f.yaml" --no-render --quiet --force --out "$tmp/$f.$rep"
  done
done
python3 - "$tmp" <<'PY'
import json, statistics, sys
tmp = sys.argv[1]
cases = ["fig4a_mbpd", "fig4b_impedance", "fig5a_ccc_ideal", "fig5b_ccc_nonideal"]
med = statistics.median
rounds = []
for rep in range(1, 6):
    b = {x["name"]: x["sim_s_per_wall_s"] for x in json.load(open(f"{tmp}/floors.{rep}.json"))["benchmarks"]}
    rtf = {c: json.load(open(f"{tmp}/{c}.{rep}/summary.json"))["timing"]["real_time_factor"] for c in cases}
    rounds.append((b, rtf))
world_rigid = med(b["BM_PlantStepThroughWorld"] for b, _ in rounds)
plant_rigid = med(b["BM_PlantStep"] for b, _ in rounds)
world_panel = med(b["BM_PlantStepPanelSlosh"] for b, _ in rounds)
print(f"floors (simulated s / wall s, medians of 5 rounds): rigid model through Bullet's world {world_rigid:.1f}, "
      f"the rigid plant's direct step {plant_rigid:.1f}; panel and slosh (deformable world) {world_panel:.1f}")
print()
print("| case | simulated s / wall s (range) | through Bullet's world | ratio to it | the plant's own step | overhead over it |")
print("|---|---|---|---|---|---|")
for c in cases:
    world_key = "BM_PlantStepPanelSlosh" if c == "fig5b_ccc_nonideal" else "BM_PlantStepThroughWorld"
    plant_key = "BM_PlantStepPanelSlosh" if c == "fig5b_ccc_nonideal" else "BM_PlantStep"
    r = [rtf[c] for _, rtf in rounds]
    to_world = med(rtf[c] / b[world_key] for b, rtf in rounds)
    over_plant = med(b[plant_key] / rtf[c] - 1 for b, rtf in rounds)
    print(f"| {c} | {med(r):.1f} ({min(r):.1f}–{max(r):.1f}) | {med(b[world_key] for b, _ in rounds):.1f} | "
          f"{to_world:.2f} | {med(b[plant_key] for b, _ in rounds):.1f} | {over_plant:+.0%} |")
PY
echo
echo "| fig5b_ccc_nonideal, --no-render | simulated | peak RSS |"
echo "|---|---|---|"
rss() {  # label, duration, extra options...
  local label="$1" d="$2"
  shift 2
  local rc=0
  /usr/bin/time -f "%M" -o "$tmp/rss" "$exe" run "$root/scenarios/paper/fig5b_ccc_nonideal.yaml" --no-render --quiet \
    --force --out "$tmp/m$d" --set simulation.duration_s="$d" "$@" >/dev/null 2>"$tmp/rss.err" || rc=$?
  if [ "$rc" -ne 0 ]; then  # a run that fails measures nothing: say so instead of printing its memory
    echo "| $label | ${d} s | run failed (exit $rc): $(tail -n 1 "$tmp/rss.err") |"
    return
  fi
  echo "| $label | ${d} s | $(( $(tail -n 1 "$tmp/rss") / 1024 )) MiB |"
}
# The capture case itself: past ~54 s the drifting base takes the held EE out of reach (docs/results.md).
rss "as written" 5
rss "as written" 50
# The same plant (panel, slosh, noise, multi-rate, uncertainty) and controller with the target moved out of
# reach and the path ending at a reachable point: no contact, so it runs 300 s.
for d in 30 300; do
  rss "target at (0, 3) m, path end (0.3, 0.85) m" "$d" --set 'system.target.position_m=[0, 3.0]' \
    --set 'trajectory.ee_goal_m=[0.3, 0.85]'
done
