#!/usr/bin/env bash
# Plots docs/figures/element_baseline.csv (scripts/bench_element_baseline.py)
# to docs/figures/element_baseline.png: RMS relative error against the
# path-traced reference over wall time (top row) and over kernel
# evaluations (bottom row), log-log. One column per scene and part: the
# total irradiance (isolux's structured solve, one point per tolerance,
# with its default 1 m interreflection elements and with 0.5 m; the
# uniform element meshing, one point per element size, shadow rays and
# exact visibility) and the direct light alone (--no-interreflection,
# against the reference's direct part). Needs gnuplot (Debian:
# gnuplot-nox); not part of the build.
set -euo pipefail
cd "$(dirname "$0")/.."
csv=docs/figures/element_baseline.csv
png=docs/figures/element_baseline.png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One data file per scene and method: wall_s, evaluations, rms_relative,
# label, rms_except_ceiling.
awk -F, -v dir="$tmp" 'NR > 1 && $13 == "ok" {
  print $4, $6, $7, $3, $14 > (dir "/" $1 "_" $2 ".dat") }' "$csv"
for f in "$tmp"/*.dat; do sort -g "$f" -o "$f"; done
panels=()
for s in office corridor; do
  if [ -e "$tmp/${s}_structured.dat" ] || [ -e "$tmp/${s}_elements.dat" ]; then
    panels+=("$s:total" "$s:walls")
  fi
  [ -e "$tmp/${s}_structured-direct.dat" ] && panels+=("$s:direct")
done
{
  echo "set terminal pngcairo size $((560 * ${#panels[@]})),1000 font ',10'"
  echo "set output '$png.tmp'"
  echo "set multiplot layout 2,${#panels[@]} title 'RMS relative error against the path-traced reference: isolux (labels: tolerance) against uniform element meshing (labels: element size, m); 2 shared cores'"
  echo "set logscale xy; set grid; set key bottom left; set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1"
  for row in time evaluations; do
    for p in "${panels[@]}"; do
      s=${p%%:*}; part=${p##*:}
      if [ "$row" = time ]; then x=1; echo "set xlabel 'wall time of the solve, s'"; else x=2; echo "set xlabel 'kernel evaluations (report.json totals)'"; fi
      echo "set ylabel 'RMS relative error'"
      y=3
      if [ "$part" != direct ]; then
        if [ "$part" = total ]; then
          echo "set title '$s: total irradiance, all points'"
        else
          y=5
          echo "set title '$s: total irradiance, all points but the ceiling'"
        fi
        series=("structured|isolux|7|#9400d3" "structured-h0.5|isolux, 0.5 m interreflection elements|6|#0072b2"
                "elements|elements, shadow rays|5|#e69f00" "elements-exact|elements, exact visibility|9|#d62728")
      else
        echo "set title '$s: direct light only (--no-interreflection), against the direct part'"
        series=("structured-direct|isolux|7|#9400d3" "elements-direct|elements, shadow rays|5|#e69f00"
                "elements-exact-direct|elements, exact visibility|9|#d62728")
      fi
      plots=()
      for item in "${series[@]}"; do
        IFS='|' read -r method title pt colour <<< "$item"
        f="$tmp/${s}_$method.dat"
        [ -e "$f" ] || continue
        plots+=("'$f' using $x:$y with linespoints lw 2 pt $pt ps 1.3 lc rgb '$colour' title '$title'")
        plots+=("'$f' using $x:$y:4 with labels offset 1.8,0.7 font ',8' notitle")
      done
      (IFS=,; echo "plot ${plots[*]}")
    done
  done
  echo "unset multiplot"
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
mv "$png.tmp" "$png"
echo "wrote $png"
