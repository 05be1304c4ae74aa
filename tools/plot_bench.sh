#!/usr/bin/env bash
# Plots run time against error for each configuration the benchmark measured every
# variant on (OUT/*.dat, written by `bench`), marking the Pareto front: the variants no
# other variant beats in both time and error. Writes OUT/runtime_vs_error.svg.
set -euo pipefail
out=${1:-out/bench}
shopt -s nullglob
files=("$out"/*.dat)
[[ ${#files[@]} -gt 0 ]] || { echo "plot: no .dat files in $out (run the benchmark first)" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "plot: gnuplot not found (make setup installs gnuplot-nox)" >&2; exit 1; }

n=${#files[@]}
script="set terminal svg size 900,$((360 * n)) dynamic font 'DejaVu Sans,11' background rgb 'white'
set output '$out/runtime_vs_error.svg'
set multiplot layout $n,1
set logscale y
set xlabel 'median frame time (ms; the fast rows on the threads their name says)'
set ylabel 'RMSE against the reference (8-bit units, log)'
set grid
set key top right
"
for f in "${files[@]}"; do
  title=$(basename "$f" .dat | sed 's/_/ /g')
  # RMSE 0 cannot go on a log axis: draw it at 1e-3.
  script+="set title '$title'
plot '$f' using 1:(\$2 > 0 ? \$2 : 1e-3) with points pt 7 ps 0.8 lc rgb '#888888' title 'variant', \\
     '' using 1:(\$2 > 0 ? \$2 : 1e-3):4 with labels offset 0.8,0.6 left font ',8' notitle, \\
     '< awk \"\\\$3 == 1\" $f | sort -g' using 1:(\$2 > 0 ? \$2 : 1e-3) with linespoints pt 7 ps 1.1 lw 2 lc rgb '#d62728' title 'Pareto front'
"
done
script+="unset multiplot
"
gnuplot <<<"$script"
echo "plot: wrote $out/runtime_vs_error.svg"
