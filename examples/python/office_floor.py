"""Solves the shipped office with the isolux Python module and plots its
floor's illuminance (direct and reflected light) as a false-colour map
with isolux lines, as docs/python.md shows.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/office_floor.py OUT.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import isolux

here = os.path.dirname(os.path.abspath(__file__))
scene = isolux.Scene.read(os.path.join(here, "..", "..", "data", "scenes", "office", "office.json"))
field = isolux.solve(scene, tolerance=0.05)

# The floor's extent from its cells, then a 2 cm grid over it, probed with
# the floor's normal (so that a wall's edge does not answer for it).
floor_id = dict((name, i) for i, name in field.receivers)["floor"]
points = field.mesh(surface=floor_id)["points"]
(x0, y0, z), (x1, y1, _) = points.min(axis=0), points.max(axis=0)
x, y = np.meshgrid(np.arange(x0 + 0.01, x1, 0.02), np.arange(y0 + 0.01, y1, 0.02))
grid = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, z)])
normals = np.tile([0.0, 0.0, 1.0], (len(grid), 1))
e = field.probe(grid, normals).reshape(x.shape)

report = field.report
fig, ax = plt.subplots(figsize=(8, 6.2), dpi=110)
image = ax.imshow(e, origin="lower", extent=(x0, x1, y0, y1), cmap="viridis")
lines = ax.contour(x, y, e, levels=[100, 200, 300, 400, 500, 750], colors="white",
                   linewidths=0.8)
ax.clabel(lines, fmt="%d lx", fontsize=7)
fig.colorbar(image, ax=ax, label="illuminance E (lx)")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_title("office floor: direct and reflected light, isolux.solve(tolerance=0.05)\n"
             f"mean {np.nanmean(e):.0f} lx, min {np.nanmin(e):.0f} lx, "
             f"{report['totals']['cells']} cells, solved in {report['phases']['solve']:.0f} s")
ax.set_aspect("equal")
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "office_floor.png")
print(f"E over the floor: mean {np.nanmean(e):.1f} lx, min {np.nanmin(e):.1f} lx, "
      f"max {np.nanmax(e):.1f} lx")
