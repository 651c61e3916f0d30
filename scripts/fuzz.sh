#!/usr/bin/env bash
# Fuzzes the scenario layer, `ccsim inspect --state`, the campaign file, a URDF chaser, and the readers of ccsim's
# own outputs and compare's inputs (JSON, PNG, telemetry.csv, tolerance files, log.h5) with libFuzzer
# (docs/architecture.md, "Fuzzing").
#   scripts/fuzz.sh [SECONDS]    # each target runs SECONDS (default 300); the targets run side by side
# Builds build-fuzz/ with clang (ASan + UBSan; -fsanitize=fuzzer on the targets only), seeds the working corpora
# (build-fuzz/corpus/<target>/) from the shipped scenarios and campaigns, tests/fuzz/seeds/<target>/ (a run's
# telemetry.csv and log.h5), tests/fuzz/corpus/<target>/ and inputs written here, merges what adds coverage back into
# tests/fuzz/corpus/<target>/ (but for log), and copies every new
# crash / timeout / OOM reproducer to tests/fuzz/corpus/<target>/, which tests/fuzz/replay_test.cpp replays in
# the normal build. Environment: FUZZ_BUILD_DIR (build-fuzz), FUZZ_TIMEOUT (5 s per input),
# FUZZ_RSS_MB (2048), FUZZ_MAX_LEN (65536; log: at least its seed's size), FUZZ_TARGETS (all:
# "scenario inspect campaign urdf json png telemetry tolerances log").
set -euo pipefail

cd "$(dirname "$0")/.."
ROOT=$PWD
SECS=${1:-300}
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
TIMEOUT=${FUZZ_TIMEOUT:-5}
RSS_MB=${FUZZ_RSS_MB:-2048}
MAX_LEN=${FUZZ_MAX_LEN:-65536}
ALL="scenario inspect campaign urdf json png telemetry tolerances log"
TARGETS=${FUZZ_TARGETS:-$ALL}
for t in $TARGETS; do
  case " $ALL " in *" $t "*) ;; *) echo "fuzz: unknown target '$t' ($ALL)" >&2; exit 2 ;; esac
done

# clang 16 and libFuzzer's runtime (Debian 12: clang-16, libclang-rt-16-dev) are needed here only, never in CI.
scripts/install-deps.sh
need=()
command -v clang++-16 >/dev/null || need+=(clang-16)
[ -f /usr/lib/llvm-16/lib/clang/16/lib/linux/libclang_rt.fuzzer-x86_64.a ] || need+=(libclang-rt-16-dev)
if [ ${#need[@]} -gt 0 ]; then
  echo "fuzz: installing ${need[*]}" >&2
  SUDO=""; if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >&2
fi

SAN="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16 \
  -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCCSIM_WERROR=OFF -DCCSIM_BUILD_BENCH=OFF -DCCSIM_BUILD_TESTS=ON -DCCSIM_FUZZ=ON >/dev/null
cmake --build "$BUILD" --target $(for t in $TARGETS; do printf '%s_fuzz ' "$t"; done)

# Seeds: every shipped scenario (also with a few --set lines), and planar and spatial states.
seed() {
  local t=$1 dir="$BUILD/corpus/$1"
  mkdir -p "$dir" "$BUILD/artifacts/$t"
  if [ "$t" = json ]; then
    # ccsim's own JSON files: a summary, a campaign record, a report; and the edges of the grammar.
    printf '%s\n' '{"contact": {"peak_force_N": 1.25, "losses": 0}, "ok": true, "name": "x\u00e9", "t": [1e-300, -0.5, null]}' \
      > "$dir/seed-summary.json"
    printf '%s' '{"a":{"b":{"c":[[[]],{}]}},"e":1E+308,"s":"\ud83d\ude00"}' > "$dir/seed-nested.json"
    printf '%s' '[0, -0, 0.1e-2, 123456789012345678901234567890]' > "$dir/seed-numbers.json"
  elif [ "$t" = campaign ]; then
    # The shipped campaigns name their base as ../capture/...: the input is written to scenarios/fuzz/ of a copy.
    for f in scenarios/campaigns/*.yaml; do cp "$f" "$dir/seed-$(basename "$f")"; done
    printf 'base: robust_nonideal.yaml\nruns: 3\nseed: 7\ndisperse:\n  system.target.mass_kg: {uniform: [10, 20]}\n' \
      > "$dir/seed-flat-base.yaml"
  elif [ "$t" = urdf ]; then
    cp scenarios/spatial/chaser_7joint.urdf "$dir/seed-chaser_7joint.urdf"
  elif [ "$t" = telemetry ]; then
    printf 't_s,a_m,b_deg\n0,1,nan\n0.001,-inf,2e-308\n' > "$dir/seed-small.csv"
    printf 't_s\n' > "$dir/seed-header-only.csv"
  elif [ "$t" = tolerances ]; then
    # docs/compare.md's example file, and globs at their edges.
    sed -n '/^## Tolerance file/,/^Precedence/p' docs/compare.md | sed -n '/^```yaml/,/^```/p' | sed '1d;$d' > "$dir/seed-docs.yaml"
    printf 'ignore: ["[a-", "*?*?*?*?*?*a", "[]]", "\\\\"]\nimages: {files: {"[!a]*": {threshold: 0}}}\n' > "$dir/seed-globs.yaml"
  elif [ "$t" = png ]; then
    for f in tests/golden/*.png; do cp "$f" "$dir/seed-$(basename "$f")"; done
  elif [ "$t" = scenario ]; then
    find scenarios -name '*.yaml' | while read -r f; do cp "$f" "$dir/seed-$(basename "$f")"; done
    { cat scenarios/tests/smoke.yaml; printf '#set simulation.duration_s=2\n#set controller.type=impedance\n#set render.panels=[]\n'; } \
      > "$dir/seed-smoke-set.yaml"
    { printf 'extends: [common.yaml, system.yaml]\n#set system.joints=[1, 2]\n#set extends=x\n'; } > "$dir/seed-extends-set.yaml"
  else
    printf '%s\n' '{"base": {"position": [0.1, 0.2], "angle": 0.1, "velocity": [0.01, -0.02], "angular_velocity": 0.03},' \
      ' "wheels": {"angle": [0.3], "rate": [2.0]},' ' "joints": {"angle": [0.3, -0.9, 0.5], "rate": [0.1, 0.2, -0.1]}}' \
      > "$dir/seed-planar.json"
    # A leading newline (an even first byte) selects the spatial scenario.
    printf '\n%s\n' '{"base": {"position": [0.1, 0.2, 0], "quaternion": [0.99875026039496628, 0, 0, 0.049979169270678331],' \
      ' "velocity": [0.01, -0.02, 0], "angular_velocity": [0, 0, 0.03]}, "wheels": {"angle": [0.3], "rate": [2.0]},' \
      ' "joints": {"angle": [0.3, -0.9, 0.5], "rate": [0.1, 0.2, -0.1]}}' > "$dir/seed-spatial.json"
    printf '{"base": {"position": [1e308, -1e308], "angle": 1e300, "velocity": [0, 0], "angular_velocity": 0}}\n' > "$dir/seed-huge.json"
  fi
  cp tests/fuzz/seeds/"$t"/* "$dir/" 2>/dev/null || true
  cp tests/fuzz/corpus/"$t"/* "$dir/" 2>/dev/null || true
}

# Runs one target for SECS seconds; restarts after a finding so that the rest of the time is still used.
fuzz_one() {
  local t=$1 end=$((SECONDS + SECS)) log="$BUILD/fuzz-$1.log" max_len=$MAX_LEN malloc_limit=$RSS_MB
  local asan=$ASAN_OPTIONS
  if [ "$t" = log ]; then
    # A log.h5 seed is ~180 KB (HDF5's chunks): the mutations must be allowed to keep its whole length. libhdf5
    # mallocs what a damaged header declares (up to terabytes) and handles the failure, or reads nothing into it: a C
    # malloc may fail here (allocator_may_return_null; libFuzzer's malloc limit at 1 TB) while C++'s new still
    # reports, and the RSS limit still bounds the memory used.
    max_len=$(( MAX_LEN > 262144 ? MAX_LEN : 262144 )) malloc_limit=1048576 asan="$asan:allocator_may_return_null=1"
  fi
  : > "$log"
  while [ $SECONDS -lt "$end" ]; do
    ASAN_OPTIONS=$asan "$BUILD/tests/fuzz/${t}_fuzz" "$BUILD/corpus/$t" -max_total_time=$((end - SECONDS)) \
      -timeout="$TIMEOUT" -rss_limit_mb="$RSS_MB" -malloc_limit_mb="$malloc_limit" -max_len="$max_len" -print_final_stats=1 \
      -artifact_prefix="$BUILD/artifacts/$t/" >>"$log" 2>&1 || echo "fuzz: $t: finding (see $log)" >&2
  done
  mkdir -p "tests/fuzz/corpus/$t"
  # The corpus is kept: what of the working corpus adds coverage is merged into tests/fuzz/corpus/<target>/ (the
  # replay test runs it). Not for log: its inputs are whole ~180 KB files; its reproducers are kept below.
  if [ "$t" != log ]; then
    ASAN_OPTIONS=$asan "$BUILD/tests/fuzz/${t}_fuzz" -merge=1 "tests/fuzz/corpus/$t" "$BUILD/corpus/$t" >>"$log" 2>&1 ||
      echo "fuzz: $t: the merge failed (see $log)" >&2
  fi
  for a in "$BUILD/artifacts/$t"/*; do
    [ -f "$a" ] || continue
    [ -e "tests/fuzz/corpus/$t/$(basename "$a")" ] || { cp "$a" "tests/fuzz/corpus/$t/"; echo "fuzz: $t: kept $(basename "$a")" >&2; }
  done
  echo "fuzz: $t: $(grep -E '^#[0-9]+' "$log" | tail -1)" >&2
  grep -E 'stat::number_of_executed_units' "$log" | awk -v t="$t" '{n += $2} END {print "fuzz: " t ": executions " n}' >&2
}

# libhdf5's own leaks and over-reads on a crafted file are not ccsim's findings (tests/fuzz/{lsan,asan}.supp say why).
export LSAN_OPTIONS="suppressions=$ROOT/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export ASAN_OPTIONS="suppressions=$ROOT/tests/fuzz/asan.supp${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
pids=()
for t in $TARGETS; do seed "$t"; fuzz_one "$t" & pids+=($!); done
rc=0
for p in "${pids[@]}"; do wait "$p" || rc=1; done
exit $rc
