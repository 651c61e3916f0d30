#!/usr/bin/env bash
# The moving_nonideal whole-run benchmark: `ccsim run scenarios/capture/moving_nonideal.yaml --no-render` against its
# plant floor, the plant's own stepping cost for the same simulated time, measured as docs/benchmarks.md measures
# robust_nonideal's: the steps before the grasp at fig5b's panel-and-slosh step (BM_PlantStepPanelSlosh),
# the steps from the grasp on at the holding step (BM_PlantStepPanelSloshHolding: the grasp constraint through the
# deformable world), both from build/bench/ccsim_bench. This machine's speed swings by tens of percent over seconds,
# so floors and runs alternate: ROUNDS rounds (default 5), each the two floors then one run; a run's ratio is taken
# against its own round's floor; medians and ranges over the rounds are printed.
# Usage: bench/moving-nonideal-floor.sh [ROUNDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CCSIM_BUILD_DIR:-$root/build}"
rounds="${1:-5}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for rep in $(seq 1 "$rounds"); do
  "$build/bench/ccsim_bench" --benchmark_min_time=0.5 --benchmark_format=json \
    --benchmark_filter='BM_PlantStepPanelSlosh$|BM_PlantStepPanelSloshHolding$' > "$tmp/floors.$rep.json"
  # The run's process CPU time (user + system, start-up included) beside its timing.wall_s: on this shared machine the
  # wall time also counts the time the process waited for a core.
  /usr/bin/time -f "%U %S" -o "$tmp/cpu.$rep" \
    "$build/app/ccsim" run "$root/scenarios/capture/moving_nonideal.yaml" --no-render --quiet --force --out "$tmp/run.$rep"
done
python3 - "$tmp" "$rounds" <<'PY'
import json, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
med = statistics.median
rows = []
for rep in range(1, rounds + 1):
    bench = json.load(open(f"{tmp}/floors.{rep}.json"))["benchmarks"]
    assert all(x["time_unit"] == "ns" for x in bench)
    b = {x["name"]: x["cpu_time"] * 1e-9 for x in bench}      # the floors' CPU time (the steadier figure here)
    bw = {x["name"]: x["real_time"] * 1e-9 for x in bench}    # and their wall time
    s = json.load(open(f"{tmp}/run.{rep}/summary.json"))
    steps, wall = s["timing"]["steps"], s["timing"]["wall_s"]
    step_s = s["timing"]["sim_duration_s"] / steps
    cpu = sum(float(x) for x in open(f"{tmp}/cpu.{rep}").read().split()[-2:])
    grasp = s["capture"]["grasp_time_s"] if s["capture"].get("grasped") else None
    pre = round(grasp / step_s) if grasp is not None else steps
    floor = pre * b["BM_PlantStepPanelSlosh"] + (steps - pre) * b["BM_PlantStepPanelSloshHolding"]
    floor_w = pre * bw["BM_PlantStepPanelSlosh"] + (steps - pre) * bw["BM_PlantStepPanelSloshHolding"]
    rows.append(dict(free=b["BM_PlantStepPanelSlosh"] * 1e6, hold=b["BM_PlantStepPanelSloshHolding"] * 1e6,
                     grasp=grasp, steps=steps, pre=pre, floor=floor, wall=wall, ratio=wall / floor, ratio_w=wall / floor_w, cpu=cpu, ratio_cpu=cpu / floor,
                     outcome=s["capture"].get("outcome")))
for i, r in enumerate(rows, 1):
    print(f"round {i}: step {r['free']:.2f} us, holding {r['hold']:.2f} us; grasp {r['grasp']} s ({r['pre']} of "
          f"{r['steps']} steps before it), outcome {r['outcome']}; floor {r['floor']:.2f} s, run {r['wall']:.2f} s "
          f"(timing.wall_s), ratio {r['ratio']:.3f} (to the floors' wall time {r['ratio_w']:.3f}); "
          f"the run's process CPU {r['cpu']:.2f} s, ratio {r['ratio_cpu']:.3f}")
def m(k): return med(r[k] for r in rows)
def rng(k, f): return f"{min(r[k] for r in rows):{f}}-{max(r[k] for r in rows):{f}}"
print(f"median over {rounds} rounds: step {m('free'):.2f} us ({rng('free', '.2f')}), holding {m('hold'):.2f} us "
      f"({rng('hold', '.2f')}), floor {m('floor'):.2f} s, run {m('wall'):.2f} s ({rng('wall', '.2f')}), "
      f"ratio {m('ratio'):.3f} ({rng('ratio', '.3f')}), i.e. {m('ratio') - 1:+.1%} over the floor; "
      f"to the floors' wall time {m('ratio_w'):.3f} ({rng('ratio_w', '.3f')}); "
      f"the run's process CPU time {m('cpu'):.2f} s ({rng('cpu', '.2f')}) against the floor: "
      f"ratio {m('ratio_cpu'):.3f} ({rng('ratio_cpu', '.3f')}), {m('ratio_cpu') - 1:+.1%}")
PY
