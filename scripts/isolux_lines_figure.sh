#!/usr/bin/env bash
# The isolux lines figure of docs/outputs.md: solves a scene (default
# data/scenes/office/office.json) into a temporary folder, then renders its
# DIR/field.vtu (cells inside their polygons, coloured by the point array
# `irradiance`, quadratic cells subdivided as ParaView's Nonlinear
# Subdivision Level 2 does, ceiling cut away) with DIR/isolux.vtp on top in
# black, seen from straight above, offscreen with VTK's Python (Debian
# python3-vtk9, the library ParaView is built on; scripts/field_view.py)
# under xvfb-run, into
# docs/figures/isolux_lines.png. (Debian's python3-paraview, for pvbatch,
# conflicts with python3-vtk9, which the build's libvtk9-dev set uses.)
#
#   scripts/isolux_lines_figure.sh [SCENE.json]   # uses build/release/app/isolux
#   SOLVED=DIR scripts/isolux_lines_figure.sh     # renders an earlier solve's DIR
#   OUT=FILE.png ...                              # elsewhere than docs/figures/
#
# A docs tool, not needed by `make test`. Exit status 0 on success.
set -euo pipefail

cd "$(dirname "$0")/.."
isolux=${ISOLUX:-build/release/app/isolux}
scene=${1:-data/scenes/office/office.json}
out=${OUT:-docs/figures/isolux_lines.png}

source scripts/figure_tools.sh
require_isolux "$isolux"
require_vtk_python
require_xvfb

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -n "${SOLVED:-}" ]]; then
  cp "$SOLVED/field.vtu" "$SOLVED/isolux.vtp" "$work/" && mkdir "$work/solve" && mv "$work"/*.vt? "$work/solve/"
else
  "$isolux" solve "$scene" --out "$work/solve" --quiet
fi
mkdir -p "$(dirname "$out")"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1400x1024x24" \
  "$figure_python" scripts/field_view.py "$work/solve" "$scene" "$out.tmp.png" \
  --lines isolux.vtp --line-colour 0,0,0 --view top --size 1400,900
mv "$out.tmp.png" "$out"
echo "wrote $out"
