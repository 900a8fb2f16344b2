#!/usr/bin/env bash
# Checks that a refactoring left isolux's results unchanged: solves a fixed
# set of shipped scenes and compares every output file byte for byte with a
# baseline made by an earlier binary (report.json without its timings and
# peak memory, which vary from run to run).
#
# Usage:
#   scripts/check_identical.sh --save BASELINE_DIR [ISOLUX]   # make the baseline
#   scripts/check_identical.sh BASELINE_DIR [ISOLUX]          # compare against it
# ISOLUX defaults to build/release/app/isolux. Keep BASELINE_DIR outside the
# repository. The outputs of a comparison go to BASELINE_DIR.check/ and are
# kept there for a look when something differs. Exit 0 when every file is
# identical, 1 when one differs or is missing.
#
# The scenes (a few minutes on 2 cores): the office at its default
# tolerance (shadows, many emitters, interreflection, clusters, near
# field), the room (a desk's shadow on an OBJ model), the Cornell box
# (interreflection with coloured walls, two boxes' shadows) and the box
# over a floor (one shadow, one reflecting floor). --threads 2: the
# results do not depend on the thread count, but fixing it keeps the runs
# alike.
set -euo pipefail

save=false
if [[ ${1:-} == --save ]]; then
  save=true
  shift
fi
if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 [--save] BASELINE_DIR [ISOLUX]" >&2
  exit 2
fi
baseline=$(realpath -m "$1")
root=$(cd "$(dirname "$0")/.." && pwd)
isolux=$(realpath -m "${2:-$root/build/release/app/isolux}")
if [[ ! -x "$isolux" ]]; then
  echo "$0: $isolux not found; build first" >&2
  exit 2
fi

scenes=(
  "office data/scenes/office/office.json"
  "room data/scenes/room.json"
  "cornell data/scenes/cornell/cornell.json"
  "occluded_box data/scenes/occluded_box.json"
)

if $save; then out=$baseline; else out=$baseline.check; fi
rm -rf "$out"
mkdir -p "$out"

# report.json without the keys that measure the run rather than the result.
strip_report() {
  python3 - "$1" <<'PY'
import json, sys
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items()
                if not (k in ("seconds", "phases") or k.endswith("_seconds")
                        or k.startswith("peak_memory"))}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))
PY
}

cd "$root"
for entry in "${scenes[@]}"; do
  read -r name scene <<<"$entry"
  start=$(date +%s)
  "$isolux" solve "$scene" --out "$out/$name" --threads 2 --quiet
  echo "$name: solved in $(($(date +%s) - start)) s"
done
if $save; then
  echo "baseline saved in $baseline"
  exit 0
fi

status=0
for entry in "${scenes[@]}"; do
  read -r name scene <<<"$entry"
  for file in "$baseline/$name"/*; do
    base=$(basename "$file")
    if [[ ! -f "$out/$name/$base" ]]; then
      echo "DIFFERENT $name/$base: missing"
      status=1
    elif [[ $base == report.json ]]; then
      if cmp -s <(strip_report "$file") <(strip_report "$out/$name/$base"); then
        echo "identical $name/$base (without timings and peak memory)"
      else
        echo "DIFFERENT $name/$base"
        status=1
      fi
    elif cmp -s "$file" "$out/$name/$base"; then
      echo "identical $name/$base"
    else
      echo "DIFFERENT $name/$base"
      status=1
    fi
  done
  for file in "$out/$name"/*; do
    [[ -e "$baseline/$name/$(basename "$file")" ]] || {
      echo "DIFFERENT $name/$(basename "$file"): not in the baseline"
      status=1
    }
  done
done
if ((status == 0)); then echo "all outputs identical"; else echo "outputs differ"; fi
exit $status
