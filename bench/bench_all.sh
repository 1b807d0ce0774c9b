#!/bin/sh
# Every benchmark, one after the other, each printing its figures with the
# baselines measured in the same run and the ratios (the whole table of
# issue 10: about ten minutes).  Passes or fails nothing.
#   bench_all.sh JAMSCOPE GALLERY_README BENCH_STEP [BENCH_PNG [BENCH_ANIM]]
set -eu
jamscope=$1
gallery=$2
here=$(dirname "$0")
shift 2
section() { printf '\n==== %s ====\n\n' "$1"; }

section "ring kernels (bench_step)"
"$1"
if [ $# -ge 2 ]; then
    section "PNG encoding and simulate-and-emit (bench_png)"
    "$2" quick
fi
if [ $# -ge 3 ]; then
    section "GL frames and GIF frames (bench_anim)"
    "$3"
fi
section "cairo figures and sweeps (bench_figures.sh)"
sh "$here/bench_figures.sh" "$jamscope"
section "memory against T, cost against T, the big diagram, the gallery (bench_memory.sh)"
sh "$here/bench_memory.sh" "$jamscope" "$gallery"
