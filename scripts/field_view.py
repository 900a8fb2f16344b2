"""Renders a solve's DIR/field.vtu the way ParaView shows it (the cells
inside their polygons, coloured by the point array `irradiance`, quadratic
cells subdivided as ParaView's Nonlinear Subdivision Level 2 does, a colour
bar, the ceiling cut away) with one of its line files on top, offscreen
with VTK's Python (Debian python3-vtk9, the library ParaView is built on),
for the figures of docs/outputs.md (scripts/paraview_screenshot.sh,
scripts/isolux_lines_figure.sh). Run under xvfb-run:

    field_view.py DIR SCENE.json OUT.png --lines discontinuities.vtp|isolux.vtp
                  [--line-colour R,G,B] [--view corner|top] [--size W,H]
"""
import argparse
import json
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

parser = argparse.ArgumentParser()
parser.add_argument("folder")
parser.add_argument("scene")
parser.add_argument("png")
parser.add_argument("--lines", default="discontinuities.vtp")
parser.add_argument("--line-colour", default="1,1,1")
parser.add_argument("--view", choices=["corner", "top"], default="corner")
parser.add_argument("--size", default="1280,960")
args = parser.parse_args()
folder, png = args.folder, args.png
camera = json.load(open(args.scene)).get("camera", {"vertical_fov": 45})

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

lines_path = os.path.join(folder, args.lines)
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
    lines_actor.GetProperty().SetColor(*(float(c) for c in args.line_colour.split(",")))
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

x0, x1, y0, y1, z0, z1 = reader.GetOutput().GetBounds()
view = renderer.GetActiveCamera()
if args.view == "corner":
    # Above the room's far corner, looking down at its middle: the scene's
    # own camera (inside the room) shows little of the floor.
    view.SetPosition(x0 + 0.95 * (x1 - x0), y0 + 0.97 * (y1 - y0), z1 + 1.6 * (z1 - z0))
    view.SetFocalPoint(0.5 * (x0 + x1) - 0.15 * (x1 - x0), 0.5 * (y0 + y1) - 0.1 * (y1 - y0), z0)
    view.SetViewUp(0, 0, 1)
    view.SetViewAngle(camera["vertical_fov"])
else:
    # Straight down on the floor, the whole plan in view.
    view.ParallelProjectionOn()
    view.SetFocalPoint(0.5 * (x0 + x1) + 0.06 * (x1 - x0), 0.5 * (y0 + y1), z0)
    view.SetPosition(0.5 * (x0 + x1) + 0.06 * (x1 - x0), 0.5 * (y0 + y1), z1 + 10 * (z1 - z0))
    view.SetViewUp(0, 1, 0)
    view.SetParallelScale(0.56 * (y1 - y0))
renderer.ResetCameraClippingRange()
width, height = (int(v) for v in args.size.split(","))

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
