#!/usr/bin/env python3
"""Run time against error: isolux's structured solve at several tolerances
and the uniform element-meshing baseline (`isolux solve --method elements`)
at several element sizes, each measured against the scene's path-traced
reference with `isolux compare --json` (total irradiance, all points).

Drives the real executable, one run at a time. Writes one CSV row per run
(wall and CPU time of the solve, its evaluations, RMS and max relative
error over all reference points) to OUT.csv; with --append, adds to an
existing file (several invocations, one table). Rows are flushed as they
come into WORK/OUT.csv.partial, moved to OUT.csv at the end.

Example (BENCHMARKS.md, "Element meshing against isolux"):
  nice -n 5 scripts/bench_element_baseline.py --scene office \\
      --tolerances 0.2,0.1,0.05 --sizes 1,0.5,0.35 --exact-sizes 1 \\
      --out docs/figures/element_baseline.csv
"""
import argparse
import csv
import json
import os
import resource
import shutil
import subprocess
import sys
import time

COLUMNS = ["scene", "method", "parameter", "wall_s", "cpu_s", "evaluations", "rms_relative",
           "max_relative", "points", "elements", "interreflection_s", "load1", "status",
           "rms_except_ceiling", "max_except_ceiling"]

# Extra solve options per scene: the office's shadows with the extremal
# events only (its default all-events solve is far slower).
SCENE_OPTIONS = {"office": ["--events", "extremal"]}


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_one(exe, scene, method, parameter, work, timeout, threads):
    scene_path = f"data/scenes/{scene}/{scene}.json"
    out = os.path.join(work, f"{scene}_{method}_{parameter}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, "solve", scene_path, "--out", out, "--quiet"]
    if threads:
        cmd += ["--threads", str(threads)]
    direct = method.endswith("-direct")  # direct light only, against the reference's direct part
    base = method[: -len("-direct")] if direct else method
    if direct:
        cmd += ["--no-interreflection"]
    if base == "structured":
        cmd += ["--tolerance", str(parameter)] + SCENE_OPTIONS.get(scene, [])
    elif base.startswith("structured-h"):
        # isolux with a finer interreflection mesh than its default
        cmd += ["--tolerance", str(parameter), "--element-size", base[len("structured-h"):]]
        cmd += SCENE_OPTIONS.get(scene, [])
    elif base == "elements":
        cmd += ["--method", "elements", "--element-size", str(parameter)]
    elif base == "elements-exact":
        cmd += ["--method", "elements", "--element-size", str(parameter),
                "--element-visibility", "exact"]
    else:
        raise SystemExit(f"unknown method {method}")
    row = {"scene": scene, "method": method, "parameter": parameter,
           "load1": f"{os.getloadavg()[0]:.2f}"}
    print("+", " ".join(cmd), file=sys.stderr, flush=True)
    cpu0, wall0 = cpu_of_children(), time.monotonic()
    try:
        subprocess.run(cmd, check=True, timeout=timeout, stdout=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        row.update(wall_s=f"{time.monotonic() - wall0:.2f}", status=f"timeout {timeout} s")
        return row
    row["wall_s"] = f"{time.monotonic() - wall0:.3f}"
    row["cpu_s"] = f"{cpu_of_children() - cpu0:.3f}"
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    e = report["totals"]["evaluations"]
    row["evaluations"] = e["value"] + e["derivative"]
    row["elements"] = (report.get("elements") or {}).get("elements", "")
    ir = report.get("interreflection") or {}
    row["interreflection_s"] = f"{ir['seconds']:.3f}" if ir.get("ran") else ""
    row.update(score(exe, scene, out, "direct" if direct else "total"))
    row["status"] = "ok"
    return row


def score(exe, scene, out, part="total"):
    """RMS and max relative error over all points, and over all but the
    surfaces named "ceiling" (lit by reflected light only)."""
    compared = subprocess.run(
        [exe, "compare", out, f"data/references/{scene}.csv", "--json", "--part", part],
        check=True, capture_output=True, text=True)
    result = json.loads(compared.stdout)
    overall = result["all"]
    rest = [s for s in result["surfaces"] if s["name"] != "ceiling"]
    n = sum(s["points"] for s in rest)
    squares = sum(s["points"] * s["rms_relative_error"] ** 2 for s in rest)
    return {"rms_relative": overall["rms_relative_error"],
            "max_relative": overall["max_relative_error"], "points": overall["points"],
            "rms_except_ceiling": (squares / n) ** 0.5 if n else "",
            "max_except_ceiling": max((s["max_relative_error"] for s in rest), default="")}


def numbers(text):
    return [float(x) for x in text.split(",") if x]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--exe", default="build/release/app/isolux")
    parser.add_argument("--scene", required=True, help="office, corridor, ... (data/scenes/)")
    parser.add_argument("--tolerances", default="", help="structured runs, e.g. 0.2,0.1,0.05")
    parser.add_argument("--sizes", default="", help="element runs (shadow rays), m")
    parser.add_argument("--exact-sizes", default="", help="element runs, exact visibility, m")
    parser.add_argument("--fine-indirect", default="",
                        help="SIZE:TOLERANCES, e.g. 0.5:0.05: isolux with --element-size SIZE")
    parser.add_argument("--direct-tolerances", default="",
                        help="structured runs without interreflection (against E_direct)")
    parser.add_argument("--direct-sizes", default="",
                        help="element runs without interreflection (against E_direct), m")
    parser.add_argument("--direct-exact-sizes", default="",
                        help="the same with exact visibility, m")
    parser.add_argument("--out", required=True, help="the CSV")
    parser.add_argument("--append", action="store_true", help="add to an existing OUT.csv")
    parser.add_argument("--work", default="out/bench_elements", help="solve directories")
    parser.add_argument("--timeout", type=float, default=1800, help="per run, s")
    parser.add_argument("--threads", type=int, default=0, help="--threads for every solve")
    parser.add_argument("--rescore", action="store_true",
                        help="only compare OUT.csv's finished runs again (their WORK dirs)")
    args = parser.parse_args()
    if args.rescore:
        with open(args.out) as f:
            rows = list(csv.DictReader(f))
        for row in rows:
            if row["status"] == "ok":
                out = os.path.join(args.work, f"{row['scene']}_{row['method']}_{row['parameter']}")
                part = "direct" if row["method"].endswith("-direct") else "total"
                row.update(score(args.exe, row["scene"], out, part))
        partial = os.path.join(args.work, os.path.basename(args.out) + ".partial")
        with open(partial, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=COLUMNS)
            writer.writeheader()
            writer.writerows(rows)
        shutil.move(partial, args.out)
        return

    runs = [("structured", t) for t in numbers(args.tolerances)]
    runs += [("elements", h) for h in numbers(args.sizes)]
    runs += [("elements-exact", h) for h in numbers(args.exact_sizes)]
    runs += [("structured-direct", t) for t in numbers(args.direct_tolerances)]
    runs += [("elements-direct", h) for h in numbers(args.direct_sizes)]
    runs += [("elements-exact-direct", h) for h in numbers(args.direct_exact_sizes)]
    if args.fine_indirect:
        size, tolerances = args.fine_indirect.split(":")
        runs += [(f"structured-h{size}", t) for t in numbers(tolerances)]
    os.makedirs(args.work, exist_ok=True)
    partial = os.path.join(args.work, os.path.basename(args.out) + ".partial")
    rows = []
    if args.append and os.path.exists(args.out):
        with open(args.out) as f:
            rows = list(csv.DictReader(f))
    with open(partial, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow(row)
        f.flush()
        for method, parameter in runs:
            row = run_one(args.exe, args.scene, method, parameter, args.work, args.timeout,
                          args.threads)
            print(row, file=sys.stderr, flush=True)
            writer.writerow(row)
            f.flush()
        os.fsync(f.fileno())
    shutil.move(partial, args.out)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
