#!/bin/sh
# Every benchmark, one after the other, each printing its figures with the
# baselines measured in the same run and the ratios: the README's
# performance section is this run's output (about ten minutes).  Passes or
# fails nothing.  The benchmark programs come in the environment (empty:
# not built here): BENCH_STEP BENCH_SUMMARY BENCH_STATS BENCH_NASCH BENCH_STREAM BENCH_PNG
# BENCH_ANIM.
#   bench_all.sh JAMSCOPE GALLERY_README
set -eu
jamscope=$1
gallery=$2
here=$(dirname "$0")
section() { printf '\n==== %s ====\n\n' "$1"; }
run() { # NAME PROGRAM ARGS...: the program if it was built
    name=$1
    shift
    if [ -n "$1" ]; then
        section "$name"
        "$@"
    fi
}

printf "machine: %s (family %s, model %s), %s cores\n" \
    "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)" \
    "$(sed -n 's/^cpu family[[:space:]]*: //p' /proc/cpuinfo | head -n 1)" \
    "$(sed -n 's/^model[[:space:]]*: //p' /proc/cpuinfo | head -n 1)" "$(nproc)"
run "ring kernels (bench_step)" "${BENCH_STEP:-}"
run "exact summary and random rings (bench_summary)" "${BENCH_SUMMARY:-}"
run "observables each step against stepping (bench_stats)" "${BENCH_STATS:-}"
run "the random model's kernels (bench_nasch)" "${BENCH_NASCH:-}"
section "a random sweep on one thread and on two (bench_nasch_sweep.sh)"
sh "$here/bench_nasch_sweep.sh" "$jamscope"
run "streamed diagram against bare stepping (bench_stream)" "${BENCH_STREAM:-}" "$jamscope"
run "PNG encoding and simulate-and-emit (bench_png)" "${BENCH_PNG:-}" quick
run "GL frames and GIF frames (bench_anim)" "${BENCH_ANIM:-}"
section "the line's --start against HashLife (bench_line_start.sh)"
sh "$here/bench_line_start.sh" "$jamscope"
section "cairo figures and sweeps (bench_figures.sh)"
sh "$here/bench_figures.sh" "$jamscope"
section "videos for talks: MP4, WebM against the GIF (bench_video.sh)"
sh "$here/bench_video.sh" "$jamscope"
section "memory against T, cost against T, the big diagram, the gallery (bench_memory.sh)"
sh "$here/bench_memory.sh" "$jamscope" "$gallery"
