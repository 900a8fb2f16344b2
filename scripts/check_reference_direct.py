#!/usr/bin/env python3
"""Checks a reference table's direct part against exact direct light.

Usage: python3 scripts/check_reference_direct.py BUILD_DIR SCENE.json REFERENCE.csv

Runs `isolux irradiance SCENE.json` (exact backprojection past every
occluder) at every point of REFERENCE.csv (from `isolux reference`) and
prints, over the points where both are non-zero, the mean of
z^2 = ((E_direct - exact) / E_direct_standard_error)^2 (near 1 when the
path tracer's direct part and its standard error are right) and the
largest |z|; then every point where the exact value is 0 but the
reference's is not. Standard library only.
"""
import csv
import os
import subprocess
import sys
import tempfile


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.split("\n\n")[1])
    build, scene, reference = sys.argv[1:]
    with open(reference) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    columns = ["x", "y", "z", "nx", "ny", "nz"]
    with tempfile.TemporaryDirectory() as tmp:
        points = os.path.join(tmp, "points.csv")
        with open(points, "w") as f:
            f.write(",".join(columns) + "\n")
            for r in rows:
                f.write(",".join(r[c] for c in columns) + "\n")
        out = subprocess.run([os.path.join(build, "app", "isolux"), "irradiance", scene,
                              "--points", points], capture_output=True, text=True, check=True)
    exact = [float(line.split(",")[6]) for line in out.stdout.splitlines()[1:]]
    squares, worst, leaks = [], 0.0, []
    for r, e in zip(rows, exact):
        d, se = float(r["E_direct"]), float(r["E_direct_standard_error"])
        if se == 0:
            continue
        if e == 0:
            leaks.append((r, d, se))
            continue
        z = (d - e) / se
        squares.append(z * z)
        worst = max(worst, abs(z))
    print("%s: %d points, %d with direct light: mean z^2 %.3f, max |z| %.2f"
          % (reference, len(rows), len(squares), sum(squares) / max(len(squares), 1), worst))
    for r, d, se in leaks:
        print("  exact 0, reference %.3g +- %.2g at surface %s (%s, %s, %s)"
              % (d, se, r["surface_id"], r["x"], r["y"], r["z"]))


if __name__ == "__main__":
    main()
