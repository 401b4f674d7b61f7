#!/usr/bin/env bash
# Regenerates the reference figures of test_regression.cpp from the command lines of its TESTs
# (only for a deliberate change of results: say why in the commit and in README.md here).
# Usage: tests/pipeline/reference/regenerate.sh [build dir, default build]
set -euo pipefail
cd "$(dirname "$0")/../../.."
rn="${1:-build}/railnoise"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ref=tests/pipeline/reference
"$rn" run cases/insulated_joint_100kmh.toml --out "$tmp/insulated_joint_100kmh" --quiet >/dev/null
"$rn" run cases/wheel_flat_150kmh.toml --out "$tmp/wheel_flat_150kmh" --quiet >/dev/null
"$rn" run cases/wheel_flat_passby_150kmh.toml --out "$tmp/wheel_flat_passby_150kmh" --quiet >/dev/null
"$rn" run cases/urban_rolling_noise.toml --out "$tmp/urban_rolling_noise" --quiet >/dev/null
"$rn" run cases/urban_rolling_noise.toml --set run.domain=frequency --out "$tmp/urban_freq" --quiet >/dev/null
"$rn" run cases/wheel_flat_150kmh.toml --set run.domain=frequency --set 'vehicle.flats=[]' \
  --set track.roughness=sato --out "$tmp/flat_freq" --quiet >/dev/null
"$rn" run bench/cases/reference_flat.toml --out "$tmp/reference_flat" --quiet >/dev/null
"$rn" frf cases/insulated_joint_100kmh.toml --out "$tmp/frf" >/dev/null
for run in "$tmp"/*/; do
  name=$(basename "$run")
  (cd "$run" && find . -name '*.json' | sed 's|^\./||') | while read -r f; do
    /usr/bin/python3 - "$run/$f" "$ref/$name.${f//\//.}" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in ("wall_time_s", "railnoise_version")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
open(sys.argv[2], "w").write(json.dumps(strip(d), indent=2, sort_keys=True) + "\n")
PY
  done
done
echo "references written to $ref"
