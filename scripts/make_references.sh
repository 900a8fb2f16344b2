#!/usr/bin/env bash
# Path-traced references for the shipped scenes (data/references/README.md):
# `isolux reference` at deterministic stratified points on every receiver,
# written to data/references/<scene>.csv, with the wall and CPU time of each.
#
# Usage: scripts/make_references.sh BUILD_DIR [SCENE...]
#   SCENE: office, cornell, corridor, room (default: all four)
# The settings per scene are below; they were chosen so that each scene
# takes at most ~5 minutes on 2 cores and the median relative standard
# error is under 0.5% (data/references/README.md has the figures).
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 BUILD_DIR [office|cornell|corridor|room ...]" >&2
  exit 2
fi
build_dir=$(cd "$1" && pwd)
shift
cd "$(dirname "$0")/.."
isolux="$build_dir/app/isolux"
if [[ ! -x "$isolux" ]]; then
  echo "$0: $isolux not found; build first (make build)" >&2
  exit 2
fi

# scene file, points per surface, points per m^2, paths per point
settings() {
  case "$1" in
    office) echo "data/scenes/office/office.json 4 2 262144" ;;
    cornell) echo "data/scenes/cornell/cornell.json 32 0 131072" ;;
    corridor) echo "data/scenes/corridor/corridor.json 4 2 32768" ;;
    room) echo "data/scenes/room.json 8 4 65536" ;;
    *) echo "$0: unknown scene '$1' (office, cornell, corridor, room)" >&2; return 2 ;;
  esac
}

scenes=("$@")
[[ ${#scenes[@]} -eq 0 ]] && scenes=(office cornell corridor room)
mkdir -p data/references
# Wall and CPU time of each (bash's `time`: the CPU time tells what the
# run would take on idle cores when the machine is shared).
TIMEFORMAT="%R s wall, %U s user CPU"
for name in "${scenes[@]}"; do
  read -r scene per_surface per_m2 samples < <(settings "$name")
  echo "$name:"
  time "$isolux" reference "$scene" --out "data/references/$name.csv" \
    --points-per-surface "$per_surface" --points-per-m2 "$per_m2" --samples "$samples" --seed 1
done
