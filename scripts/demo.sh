#!/usr/bin/env bash
# The isolux demo: direct irradiance on a floor grid under a square lamp,
# a room with a desk, then the default scene, the office.
#
# Usage: scripts/demo.sh BUILD_DIR   (e.g. build/release; `make demo` passes it)
# Writes out/demo/irradiance.csv under the repository root and prints a
# summary. Then a room with a desk (data/scenes/room.json, OBJ+MTL) solved
# with exact shadows and rendered from its camera.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
# Resolve BUILD_DIR before moving to the repository root, so that a path
# relative to the caller's directory still works.
build_dir=$(cd "$1" && pwd)
cd "$(dirname "$0")/.."

isolux="$build_dir/app/isolux"
if [[ ! -x "$isolux" ]]; then
  echo "$0: $isolux not found; build first (make build)" >&2
  exit 2
fi

scene=data/scenes/square_lamp.json
points=data/scenes/floor_grid.csv
out=out/demo/irradiance.csv
mkdir -p "$(dirname "$out")"
"$isolux" irradiance "$scene" --points "$points" --out "$out"

echo "isolux demo: 1 m x 1 m lamp (L = 100 W/(m^2 sr)) 2.5 m above a 4 m x 4 m floor"
awk -F, 'NR > 1 {
           n++; sum += $7
           if (n == 1 || $7 < min) min = $7
           if (n == 1 || $7 > max) max = $7
         }
         END {
           printf "  points:  %d\n", n
           printf "  min E:   %.6g W/m^2\n", min
           printf "  max E:   %.6g W/m^2\n", max
           printf "  mean E:  %.6g W/m^2\n", sum / n
         }' "$out"
echo "  output:  $out (columns x,y,z,nx,ny,nz,E)"

# The seed's structured sampling along a line across the floor, under the lamp.
line_out=out/demo/line.json
"$isolux" line "$scene" --from -2,0.1,0 --to 2,0.1,0 --normal 0,0,1 \
  --tolerance 0.01 --out "$line_out"
segments=$(grep -c '"degree"' "$line_out")
echo "isolux demo: structured sampling along y = 0.1 across the floor, tolerance 1%"
echo "  segments: $segments, $(tr -d ' \n' < "$line_out" | grep -o '"evaluations":{[^}]*}')"
echo "  output:   $line_out (JSON: critical points, regions, segments with bounds)"

# The whole floor: structured tensor-product reconstruction, for ParaView.
solve_out=out/demo/solve
"$isolux" solve "$scene" --out "$solve_out" --tolerance 0.05 --quiet
echo "isolux demo: the floor's irradiance field, structured sampling at 5%"
echo "  output:   $solve_out/field.vtu (open in ParaView, colour by irradiance; docs/outputs.md)"
echo "            $solve_out/report.json"

# A room from OBJ+MTL: a window wall, a desk and a ceiling panel. The desk
# shadows the floor: exact shadows on a discontinuity mesh (docs/occlusion.md).
room_out=out/demo/room
"$isolux" solve data/scenes/room.json --out "$room_out" --quiet
"$isolux" render "$room_out/field.vtu" --scene data/scenes/room.json \
  --out "$room_out/view.exr" --png "$room_out/view.png"
"$isolux" render "$room_out/field.vtu" --scene data/scenes/room.json \
  --camera 0.3,0.3,2.4,2.1,2.0,0,0,0,1,70,640,480 \
  --out "$room_out/desk.exr" --png "$room_out/desk.png"
echo "isolux demo: the room with its desk's shadow"
echo "  output:   $room_out/field.vtu, $room_out/discontinuities.vtp (ParaView)"
echo "            $room_out/view.png, $room_out/desk.png (renders; .exr beside them)"

# The same room as a design: calculation surfaces with EN 12464-1
# requirements, their plans (PNG and SVG) and one printable HTML report.
design_out=out/demo/design
"$isolux" solve data/scenes/room_design.json --out "$design_out" --render --quiet
"$isolux" report "$design_out" > /dev/null
echo "isolux demo: the room as a design, its requirements judged"
echo "  output:   $design_out/report.html (open in a browser), $design_out/calculation.json"
echo "            $design_out/calculation-0.png, $design_out/calculation-0.svg (plans)"

# The default scene: an office with 12 ceiling panels, desks and partitions
# (data/scenes/office, thousands of OBJ faces): exact shadows (extremal
# events), many emitters as dominant plus merged, interreflection; about a
# minute on 2 cores (BENCHMARKS.md "Accuracy against path-traced references"). Then its camera view.
office_out=out/demo/office
echo "isolux demo: solving the office (about a minute on 2 cores)..."
"$isolux" solve data/scenes/office/office.json --out "$office_out" \
  --render "$office_out/view.exr"
echo "isolux demo: the office, direct and reflected light with exact shadows"
echo "  output:   $office_out/field.vtu, $office_out/discontinuities.vtp (ParaView)"
echo "            $office_out/view.png (render; view.exr beside it), $office_out/report.json"
echo "  compare:  $isolux compare $office_out data/references/office.csv"
