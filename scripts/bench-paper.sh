#!/usr/bin/env bash
# Issue 4's benchmark: simulated seconds per wall second of each paper case without rendering, against
# the floors (stepping the bare Bullet world of the same model, and the plant's own step; build/bench/ccsim_bench), in one run;
# and peak memory for a short and a ten-times-longer run. Prints a Markdown table (docs/benchmarks.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CCSIM_BUILD_DIR:-$root/build}"
exe="$build/app/ccsim"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# Floors, medians of 5: stepping the bare Bullet world of each model (btMultiBodyDynamicsWorld::stepSimulation for
# the rigid model of fig4a, fig4b, fig5a; the deformable world for fig5b's panel and slosh), and the rigid plant's own
# step (Bullet's Featherstone routines called directly, bit-identical to the world's step; docs/plant.md).
floors=$("$build/bench/ccsim_bench" --benchmark_repetitions=5 --benchmark_min_time=1 --benchmark_report_aggregates_only=true \
           --benchmark_filter='BM_PlantStep$|BM_PlantStepThroughWorld$|BM_PlantStepPanelSlosh$' --benchmark_format=json |
         python3 -c 'import json,sys; d=json.load(sys.stdin); m={b["run_name"]: b["sim_s_per_wall_s"] for b in d["benchmarks"] if b["name"].endswith("_median")}; print(m["BM_PlantStepThroughWorld"], m["BM_PlantStep"], m["BM_PlantStepPanelSlosh"])')
read -r world_rigid plant_rigid world_panel <<< "$floors"
echo "floors (s/s, medians of 5): rigid model through Bullet's world ${world_rigid}, the rigid plant's direct step ${plant_rigid}; panel and slosh (deformable world) ${world_panel}"
echo
echo "| case | simulated s / wall s | bare Bullet world | ratio to it | the plant's step | overhead over the plant's step |"
echo "|---|---|---|---|---|---|"
for f in fig4a_mbpd fig4b_impedance fig5a_ccc_ideal fig5b_ccc_nonideal; do
  world=$world_rigid plant=$plant_rigid
  [ "$f" = fig5b_ccc_nonideal ] && world=$world_panel plant=$world_panel
  for rep in 1 2 3; do  # the machine is noisy: the median of three runs
    "$exe" run "$root/scenarios/paper/$f.yaml" --no-render --quiet --force --out "$tmp/$f.$rep"
  done
  python3 - "$world" "$plant" "$f" "$tmp/$f".{1,2,3}/summary.json <<'PY'
import json, statistics, sys
world, plant = float(sys.argv[1]), float(sys.argv[2])
rtf = statistics.median(json.load(open(p))["timing"]["real_time_factor"] for p in sys.argv[4:])
print(f"| {sys.argv[3]} | {rtf:.1f} | {world:.1f} | {rtf / world:.2f} | {plant:.1f} | {plant / rtf - 1:+.0%} |")
PY
done
echo
echo "| fig5b_ccc_nonideal, --no-render | simulated | peak RSS |"
echo "|---|---|---|"
rss() {  # label, duration, extra options...
  local label="$1" d="$2"
  shift 2
  /usr/bin/time -f "%M" -o "$tmp/rss" "$exe" run "$root/scenarios/paper/fig5b_ccc_nonideal.yaml" --no-render --quiet \
    --force --out "$tmp/m$d" --set simulation.duration_s="$d" "$@" >/dev/null 2>&1 || true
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
