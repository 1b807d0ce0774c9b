#!/bin/sh
# Sweeps and figures: a 100-density x 10-seed sweep on N = 10^5 with 1 and
# 2 threads (the ratio), a 1000 x 1000-cell figure as PDF and SVG (time
# and size), and the report as PDF and as HTML (time, size, the ratio).
# Prints figures; passes or fails nothing.
#   bench_figures.sh JAMSCOPE [N]
set -eu
jamscope=$1
n=${2:-100000}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

now() { date +%s.%N; }
t0=$(now); "$jamscope" sweep -N "$n" --densities 0.01:1:0.01 --seeds 10 --threads 1 -o "$dir/one.csv"; t1=$(now)
"$jamscope" sweep -N "$n" --densities 0.01:1:0.01 --seeds 10 --threads 2 -o "$dir/two.csv"; t2=$(now)
cmp -s "$dir/one.csv" "$dir/two.csv" && same=identical || same=DIFFERENT
awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$n" -v s="$same" 'BEGIN {
    printf "sweep 100 densities x 10 seeds, N = %d: 1 thread %.2f s, 2 threads %.2f s, speed-up %.2fx (CSVs %s)\n",
           n, b - a, c - b, (b - a) / (c - b), s }'
for fmt in pdf svg png; do
    t0=$(now)
    "$jamscope" diagram --axes --init random:rho=0.45,seed=1 -N 1000 --steps 999 \
        --tracer forward@0 --tracer backward@500 -o "$dir/fig.$fmt"
    t1=$(now)
    size=$(wc -c < "$dir/fig.$fmt")
    awk -v a="$t0" -v b="$t1" -v f="$fmt" -v z="$size" 'BEGIN {
        printf "figure of 1000 x 1000 cells with 2 tracers as %s: %.3f s, %d bytes\n", f, b - a, z }'
done
t0=$(now); "$jamscope" report -o "$dir/report.pdf"; t1=$(now)
"$jamscope" report -o "$dir/report.html"; t2=$(now)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v p="$(wc -c < "$dir/report.pdf")" \
    -v h="$(wc -c < "$dir/report.html")" 'BEGIN {
    printf "report: PDF %.2f s, %d bytes; HTML %.2f s, %d bytes; HTML/PDF time %.2fx\n",
           b - a, p, c - b, h, (c - b) / (b - a) }'
