"""isolux.irradiance (the Python module) against `isolux irradiance` on the
same million points: CPU time of each, alternating, medians of 3 runs.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_irradiance.py \
        build/release/app/isolux [SCENE.json] [--unoccluded]

The points are a uniform grid on the occluded box's floor (z = 0) facing
up. The command's time includes reading the points' CSV and writing its
result, which is what a user of the command pays; the module's includes
making its arrays.
"""
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import isolux

executable = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
args = [a for a in sys.argv[2:] if not a.startswith("--")]
scene_path = args[0] if args else os.path.join(here, "..", "data", "scenes", "occluded_box.json")
unoccluded = "--unoccluded" in sys.argv

n = 1000
x, y = np.meshgrid(np.linspace(-1.99, 1.99, n), np.linspace(-1.99, 1.99, n))
points = np.column_stack([x.ravel(), y.ravel(), np.zeros(n * n)])
normals = np.tile([0.0, 0.0, 1.0], (n * n, 1))

work = tempfile.mkdtemp()
csv = os.path.join(work, "points.csv")
with open(csv, "w") as f:
    f.write("x,y,z,nx,ny,nz\n")
    np.savetxt(f, np.column_stack([points, normals]), delimiter=",", fmt="%.17g")


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def command():
    before = cpu_of_children()
    cmd = [executable, "irradiance", scene_path, "--points", csv, "--out",
           os.path.join(work, "e.csv")] + (["--unoccluded"] if unoccluded else [])
    subprocess.run(cmd, check=True)
    return cpu_of_children() - before


scene = isolux.Scene.read(scene_path)


def module():
    before = time.process_time()
    values = isolux.irradiance(scene, points, normals, unoccluded=unoccluded)
    assert values.shape == (n * n,)
    return time.process_time() - before


times = {"command": [], "module": []}
for _ in range(3):
    times["command"].append(command())
    times["module"].append(module())
c, m = statistics.median(times["command"]), statistics.median(times["module"])
print(f"{n * n} points, {os.path.basename(scene_path)}{' --unoccluded' if unoccluded else ''}: "
      f"command {c:.2f} s CPU, module {m:.2f} s CPU, module / command {m / c:.2f}")
