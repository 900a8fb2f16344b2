#!/usr/bin/env bash
# The isolux lines figure of docs/outputs.md: solves a scene (default
# data/scenes/office/office.json) into a temporary folder, then renders its
# DIR/field.vtu (cells inside their polygons, coloured by the point array
# `irradiance`, quadratic cells subdivided as ParaView's Nonlinear
# Subdivision Level 2 does, ceiling cut away) with DIR/isolux.vtp on top in
# black, seen from straight above, offscreen with VTK's Python (Debian
# python3-vtk9, the library ParaView is built on) under xvfb-run, into
# docs/figures/isolux_lines.png. (Debian's python3-paraview, for pvbatch,
# conflicts with python3-vtk9, which the build's libvtk9-dev set uses.)
#
#   scripts/isolux_lines_figure.sh [SCENE.json]   # uses build/release/app/isolux
#   SOLVED=DIR scripts/isolux_lines_figure.sh     # renders an earlier solve's DIR
#
# A docs tool, not needed by `make test`. Exit status 0 on success.
set -euo pipefail

cd "$(dirname "$0")/.."
isolux=${ISOLUX:-build/release/app/isolux}
python=/usr/bin/python3
scene=${1:-data/scenes/office/office.json}
out=docs/figures/isolux_lines.png

if [[ ! -x "$isolux" ]]; then
  echo "$0: $isolux not found; build first (make build)" >&2
  exit 2
fi
if ! "$python" -c 'import vtkmodules.vtkRenderingOpenGL2' 2>/dev/null; then
  echo "$0: $python has no VTK (apt-get install python3-vtk9)" >&2
  exit 2
fi
if ! command -v xvfb-run >/dev/null; then
  echo "$0: xvfb-run not found (apt-get install xvfb)" >&2
  exit 2
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -n "${SOLVED:-}" ]]; then
  cp "$SOLVED/field.vtu" "$SOLVED/isolux.vtp" "$work/" && mkdir "$work/solve" && mv "$work"/*.vt? "$work/solve/"
else
  "$isolux" solve "$scene" --out "$work/solve" --quiet --verbose
fi
cat >"$work/render.py" <<'PYTHON'
# Renders DIR/field.vtu (and DIR/discontinuities.vtp) through SCENE's camera.
import os
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL back end)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text of the colour bar)
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPlane
from vtkmodules.vtkFiltersCore import vtkClipPolyData, vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)

folder, scene_path, png = sys.argv[1:4]


reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(os.path.join(folder, "field.vtu"))
reader.Update()
# Only the cells inside the surfaces' polygons (docs/outputs.md, step 4).
inside = vtkThreshold()
inside.SetInputConnection(reader.GetOutputPort())
inside.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "inside")
inside.SetLowerThreshold(1)
inside.SetUpperThreshold(1)
inside.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
surface = vtkDataSetSurfaceFilter()
surface.SetInputConnection(inside.GetOutputPort())
surface.SetNonlinearSubdivisionLevel(2)  # as ParaView's Nonlinear Subdivision Level 2
# A cut-away: no ceiling (its plane and above), so that a camera above the
# room sees the floor, the desk and the inside of the walls.
top = reader.GetOutput().GetBounds()[5]
ceiling = vtkPlane()
ceiling.SetOrigin(0, 0, top - 1e-3 * (top - reader.GetOutput().GetBounds()[4]))
ceiling.SetNormal(0, 0, -1)
cut = vtkClipPolyData()
cut.SetInputConnection(surface.GetOutputPort())
cut.SetClipFunction(ceiling)
cut.Update()
field = cut.GetOutput()
irradiance = field.GetPointData().GetArray("irradiance")
if irradiance is None:
    sys.exit("field.vtu has no point array 'irradiance'")
low, high = irradiance.GetRange()
low = max(low, 0.0)  # the reconstruction may undershoot 0 by a hair in the dark
unit = reader.GetOutput().GetFieldData().GetAbstractArray("irradiance_unit")
unit = unit.GetValue(0) if unit is not None else ""

colours = vtkLookupTable()
colours.SetHueRange(0.667, 0.0)  # blue (dark) to red (bright), as ParaView's rainbow
colours.SetTableRange(low, high)
colours.Build()
mapper = vtkPolyDataMapper()
mapper.SetInputData(field)
mapper.SetScalarModeToUsePointFieldData()
mapper.SelectColorArray("irradiance")
mapper.SetLookupTable(colours)
mapper.SetScalarRange(low, high)
mapper.SetInterpolateScalarsBeforeMapping(True)
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().LightingOff()  # the colour is the value, not a shading

renderer = vtkRenderer()
renderer.SetBackground(0.32, 0.34, 0.43)  # ParaView's default background
renderer.AddActor(actor)

lines_path = os.path.join(folder, "isolux.vtp")
if os.path.exists(lines_path):
    lines = vtkXMLPolyDataReader()
    lines.SetFileName(lines_path)
    # The ceiling's lines cut away with the ceiling.
    lines_cut = vtkClipPolyData()
    lines_cut.SetInputConnection(lines.GetOutputPort())
    lines_cut.SetClipFunction(ceiling)
    lines_mapper = vtkPolyDataMapper()
    lines_mapper.SetInputConnection(lines_cut.GetOutputPort())
    lines_mapper.ScalarVisibilityOff()
    lines_actor = vtkActor()
    lines_actor.SetMapper(lines_mapper)
    lines_actor.GetProperty().SetColor(0, 0, 0)
    lines_actor.GetProperty().SetLineWidth(2)
    lines_actor.GetProperty().LightingOff()
    # Drawn over the surfaces they lie on, not hidden in their depth.
    lines_mapper.SetResolveCoincidentTopologyToPolygonOffset()
    renderer.AddActor(lines_actor)

bar = vtkScalarBarActor()
bar.SetLookupTable(colours)
bar.SetTitle("irradiance" + (" (" + unit + ")" if unit else ""))
bar.SetNumberOfLabels(5)
bar.SetLabelFormat("%.3g")
bar.SetPosition(0.86, 0.1)
bar.SetWidth(0.12)
bar.SetHeight(0.8)
renderer.AddActor2D(bar)

# Straight down on the floor, the whole plan in view.
x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
view = renderer.GetActiveCamera()
view.ParallelProjectionOn()
view.SetFocalPoint(0.5 * (x0 + x1) + 0.06 * (x1 - x0), 0.5 * (y0 + y1), z0)
view.SetPosition(0.5 * (x0 + x1) + 0.06 * (x1 - x0), 0.5 * (y0 + y1), z1 + 10 * (z1 - z0))
view.SetViewUp(0, 1, 0)
view.SetParallelScale(0.56 * (y1 - y0))
renderer.ResetCameraClippingRange()
width, height = 1400, 900

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(width, height)
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
grab.Update()
writer = vtkPNGWriter()
writer.SetFileName(png)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print("irradiance %.4g to %.4g %s; %d points, %d cells" %
      (low, high, unit, field.GetNumberOfPoints(), field.GetNumberOfCells()))
PYTHON
mkdir -p "$(dirname "$out")"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1400x1024x24" \
  "$python" "$work/render.py" "$work/solve" "$scene" "$out.tmp.png"
mv "$out.tmp.png" "$out"
echo "wrote $out"
