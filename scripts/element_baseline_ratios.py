#!/usr/bin/env python3
"""Equal-time and equal-evaluation ratios from docs/figures/element_baseline.csv
(scripts/bench_element_baseline.py), as Markdown tables for BENCHMARKS.md.

For each isolux run (a tolerance), the element baseline's RMS and max
relative error at the same wall time (and at the same number of kernel
evaluations) are interpolated log-log between the two element runs that
bracket it (shadow-ray visibility, the default). Outside the measured range
there is no interpolation: the row says which side, with the nearest run's
figure as a bound (a baseline that is slower than every isolux run at its
coarsest size cannot be interpolated at isolux's time).

Each pair of methods is tabled when both were run: isolux (structured)
against the elements (shadow rays; exact visibility), and the same with
direct light only (the "-direct" methods, against the reference's direct
part).

Usage: scripts/element_baseline_ratios.py [CSV]
"""
import csv
import math
import sys


def interpolate(points, x):
    """log-log interpolation of y(x) over points [(x, y)] sorted by x;
    (value, note) with note '' inside the range."""
    if not points:
        return None, "no runs"
    if x < points[0][0]:
        return points[0][1], f"< coarsest run ({points[0][0]:.3g})"
    if x > points[-1][0]:
        return points[-1][1], f"> finest run ({points[-1][0]:.3g})"
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1:
            if x1 == x0:
                return y0, ""
            w = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp((1 - w) * math.log(y0) + w * math.log(y1)), ""
    return None, "?"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "docs/figures/element_baseline.csv"
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    pairs = [("structured", "elements"), ("structured-h0.5", "elements"),
             ("structured", "elements-exact"),
             ("structured-direct", "elements-direct"),
             ("structured-direct", "elements-exact-direct")]
    for scene, (isolux, method) in [(s, p) for s in sorted({r["scene"] for r in rows},
                                                            reverse=True) for p in pairs]:
        ours = sorted((r for r in rows if r["scene"] == scene and r["method"] == isolux),
                      key=lambda r: -float(r["parameter"]))
        base = [r for r in rows if r["scene"] == scene and r["method"] == method]
        if not ours or len(base) < 2:  # one element run gives no curve
            continue
        for error, label in (("rms_relative", "RMS over all points"),
                             ("rms_except_ceiling", "RMS over all points but the ceiling's")):
            if any(not r.get(error) for r in ours + base):
                continue
            print(f"\n{scene}, {label}: {isolux} against {method}\n")
            print("| tolerance | wall s | CPU s | evaluations | isolux | elements at equal wall time "
                  "| ratio | at equal CPU time | ratio | at equal evaluations | ratio |")
            print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
            curves = {key: sorted((float(r[key]), float(r[error])) for r in base)
                      for key in ("wall_s", "cpu_s", "evaluations")}
            for r in ours:
                mine = float(r[error])
                cells = []
                for key in ("wall_s", "cpu_s", "evaluations"):
                    v, note = interpolate(curves[key], float(r[key]))
                    if v is None:
                        cells += ["-", "-"]
                        continue
                    cells.append(f"{100 * v:.1f}%" + (f" ({note})" if note else ""))
                    cells.append(("<= " if note.startswith(">") else ">= " if note else "")
                                 + f"{v / mine:.2f}")
                print(f"| {float(r['parameter']):g} | {float(r['wall_s']):.1f} "
                      f"| {float(r['cpu_s']):.1f} | {int(float(r['evaluations'])):,} "
                      f"| {100 * mine:.1f}% | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
