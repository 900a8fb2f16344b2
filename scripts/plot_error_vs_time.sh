#!/usr/bin/env bash
# Plots docs/figures/error_vs_time.csv (bench/error_vs_time_bench.cpp) to
# docs/figures/error_vs_time.png: maximum relative error against mean
# reconstruction time per face, one panel per suite, one line per method.
# Needs gnuplot (Debian: gnuplot-nox); not part of the build.
set -euo pipefail
cd "$(dirname "$0")/.."
csv=docs/figures/error_vs_time.csv
png=docs/figures/error_vs_time.png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for s in 1 2 3 4 5; do
  for m in structured uniform_bilinear uniform_biquadratic gradient; do
    awk -F, -v s="$s" -v m="$m" 'NR > 1 && $1 == s && $3 == m { print $4, $6 }' "$csv" \
      > "$tmp/s${s}_$m.dat"
  done
done
gnuplot <<GP
set terminal pngcairo size 1500,900 font ",10"
set output "$png.tmp"
set multiplot layout 2,3 title "Maximum relative error against reconstruction time per face (mean of 15 configurations; tolerances 20% to 0.1%)"
set logscale xy
set xlabel "seconds per face"
set ylabel "max relative error"
set grid
set key bottom left
titles = "'1: floor, source moves in x' '2: floor, source moves in x, y, z' '3: wall, source moves away' '4: receiver turns to the source' '5: tilted plane moves under'"
do for [s=1:5] {
  set title word(titles, s)
  plot "$tmp/s".s."_structured.dat" with linespoints lw 2 title "structured", \
       "$tmp/s".s."_uniform_bilinear.dat" with linespoints title "uniform bilinear", \
       "$tmp/s".s."_uniform_biquadratic.dat" with linespoints title "uniform biquadratic", \
       "$tmp/s".s."_gradient.dat" with linespoints title "radiosity gradient"
}
unset multiplot
GP
mv "$png.tmp" "$png"
echo "wrote $png"
