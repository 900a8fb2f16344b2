#!/usr/bin/env bash
# The ParaView-style screenshot of docs/outputs.md, made by our own tooling:
# solves data/scenes/room.json into a temporary folder, then renders its
# DIR/field.vtu (the surfaces' cells inside their polygons, coloured by the
# point array `irradiance`, quadratic cells subdivided as ParaView's
# Nonlinear Subdivision Level 2 does, with a colour bar) and the lines of
# DIR/discontinuities.vtp over it, seen from above the room with the
# ceiling cut away, offscreen with VTK's Python (Debian python3-vtk9) under
# xvfb-run (scripts/field_view.py), into docs/figures/paraview_field.png.
#
#   scripts/paraview_screenshot.sh            # uses build/release/app/isolux
#   ISOLUX=path/to/isolux scripts/paraview_screenshot.sh
#
# A docs tool, not needed by `make test`: installs xvfb itself if missing
# (apt-get, as root). Exit status 0 on success.
set -euo pipefail

cd "$(dirname "$0")/.."
isolux=${ISOLUX:-build/release/app/isolux}
out=docs/figures/paraview_field.png

source scripts/figure_tools.sh
require_isolux "$isolux"
require_vtk_python
require_xvfb

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$isolux" solve data/scenes/room.json --out "$work/room" --quiet >/dev/null
mkdir -p "$(dirname "$out")"
# Written next to the figure, then renamed: never a truncated PNG.
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$figure_python" scripts/field_view.py "$work/room" data/scenes/room.json "$out.tmp.png" \
  --lines discontinuities.vtp --view corner
mv "$out.tmp.png" "$out"
echo "wrote $out"
