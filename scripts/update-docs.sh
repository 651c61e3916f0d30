#!/usr/bin/env bash
# Regenerates the key reference embedded in docs/scenarios.md from the schema (`ccsim schema`).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
exe="${CCSIM_BUILD_DIR:-$root/build}/app/ccsim"
doc="$root/docs/scenarios.md"
python3 - "$doc" "$("$exe" schema)" <<'PY'
import sys
path, ref = sys.argv[1], sys.argv[2] + "\n"
text = open(path).read()
begin, end = "<!-- BEGIN GENERATED: ccsim schema -->\n", "<!-- END GENERATED -->"
b, e = text.index(begin) + len(begin), text.index(end)
open(path, "w").write(text[:b] + ref + text[e:])
PY
echo "updated $doc"
