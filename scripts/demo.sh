#!/usr/bin/env bash
# The main job: install what is missing, build (Release), run the default scenario.
# usage: scripts/demo.sh [SCENARIO] [extra ccsim run options]   (default: the README's scenario)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
scenario="${1:-$root/scenarios/capture/robust_nonideal.yaml}"
shift || true
name="$(basename "$scenario" .yaml)"
exec "${CCSIM_BUILD_DIR:-$root/build}/app/ccsim" run "$scenario" --out "$root/out/$name" --force "$@"
