#!/usr/bin/env bash
# Issue 4's benchmark: simulated seconds per wall second of each paper case without rendering, against
# the floor (stepping the bare Bullet world of the same model, build/bench/ccsim_bench), in one run;
# and peak memory for a short and a ten-times-longer run. Prints a Markdown table (docs/benchmarks.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CCSIM_BUILD_DIR:-$root/build}"
exe="$build/app/ccsim"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
floor=$("$build/bench/ccsim_bench" --benchmark_filter=BM_PlantStep --benchmark_repetitions=5 \
          --benchmark_report_aggregates_only=true --benchmark_format=json |
        python3 -c 'import json,sys; d=json.load(sys.stdin); print([b for b in d["benchmarks"] if b["name"].endswith("_median")][0]["sim_s_per_wall_s"])')
echo "| case | simulated s / wall s | ratio to the floor (${floor%.*}x) | overhead over the floor |"
echo "|---|---|---|---|"
for f in fig4a_mbpd fig4b_impedance fig5a_ccc_ideal fig5b_ccc_nonideal; do
  "$exe" run "$root/scenarios/paper/$f.yaml" --no-render --quiet --force --out "$tmp/$f"
  python3 - "$tmp/$f/summary.json" "$floor" "$f" <<'PY'
import json, sys
rtf = json.load(open(sys.argv[1]))["timing"]["real_time_factor"]
floor = float(sys.argv[2])
print(f"| {sys.argv[3]} | {rtf:.1f} | {rtf / floor:.2f} | {floor / rtf - 1:+.0%} |")
PY
done
echo
echo "| fig5b_ccc_nonideal, --no-render | peak RSS |"
echo "|---|---|"
for d in 5 50; do  # 10x longer; past ~54 s the drifting base takes the held EE out of reach (docs/results.md)
  /usr/bin/time -f "%M" -o "$tmp/rss" "$exe" run "$root/scenarios/paper/fig5b_ccc_nonideal.yaml" --no-render --quiet \
    --force --out "$tmp/m$d" --set simulation.duration_s=$d >/dev/null 2>&1 || true
  echo "| ${d} s simulated | $(( $(tail -n 1 "$tmp/rss") / 1024 )) MiB |"
done
