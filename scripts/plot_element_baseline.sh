#!/usr/bin/env bash
# Plots docs/figures/element_baseline.csv (scripts/bench_element_baseline.py)
# to docs/figures/element_baseline.png: RMS relative error of the total
# irradiance against the path-traced reference, over wall time (top) and
# over kernel evaluations (bottom), log-log, one column per scene, one line
# per method: isolux's structured solve (one point per tolerance) and the
# uniform element meshing (one point per element size; shadow rays, and
# exact visibility). Needs gnuplot (Debian: gnuplot-nox); not part of the
# build.
set -euo pipefail
cd "$(dirname "$0")/.."
csv=docs/figures/element_baseline.csv
png=docs/figures/element_baseline.png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenes=$(awk -F, 'NR > 1 && $13 == "ok" { print $1 }' "$csv" | sort -u | sort -r)
for s in $scenes; do
  for m in structured elements elements-exact; do
    # wall_s, evaluations, rms_relative, parameter (label)
    awk -F, -v s="$s" -v m="$m" 'NR > 1 && $1 == s && $2 == m && $13 == "ok" { print $4, $6, $7, $3 }' \
      "$csv" | sort -g > "$tmp/${s}_$m.dat"
  done
done
count=$(echo "$scenes" | wc -w)
gnuplot <<GP
set terminal pngcairo size $((650 * count)),1000 font ",10"
set output "$png.tmp"
set multiplot layout 2,$count title "Total irradiance against the path-traced reference: isolux (labels: tolerance) against uniform element meshing (labels: element size, m)"
set logscale xy
set grid
set key top right
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
do for [s in "$scenes"] {
  set title s." (RMS relative error over all reference points)"
  set xlabel "wall time of the solve, s (2 shared cores)"
  set ylabel "RMS relative error"
  plot "$tmp/".s."_structured.dat" using 1:3 with linespoints lw 2 pt 7 title "isolux (structured)", \
       "" using 1:3:4 with labels offset 1.5,0.8 notitle, \
       "$tmp/".s."_elements.dat" using 1:3 with linespoints lw 2 pt 5 title "elements, shadow rays", \
       "" using 1:3:4 with labels offset 1.5,-0.8 notitle, \
       "$tmp/".s."_elements-exact.dat" using 1:3 with points pt 9 ps 1.5 title "elements, exact visibility"
}
do for [s in "$scenes"] {
  set title s.": against kernel evaluations"
  set xlabel "kernel evaluations (report.json totals)"
  set ylabel "RMS relative error"
  plot "$tmp/".s."_structured.dat" using 2:3 with linespoints lw 2 pt 7 title "isolux (structured)", \
       "" using 2:3:4 with labels offset 1.5,0.8 notitle, \
       "$tmp/".s."_elements.dat" using 2:3 with linespoints lw 2 pt 5 title "elements, shadow rays", \
       "" using 2:3:4 with labels offset 1.5,-0.8 notitle, \
       "$tmp/".s."_elements-exact.dat" using 2:3 with points pt 9 ps 1.5 title "elements, exact visibility"
}
unset multiplot
GP
mv "$png.tmp" "$png"
echo "wrote $png"
