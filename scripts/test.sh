#!/usr/bin/env bash
# The tests: install what is missing, build (Release), run the whole CTest suite (fast and slow labels).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "${CCSIM_BUILD_DIR:-$root/build}"
exec ctest --output-on-failure -j"$(nproc)" "$@"
