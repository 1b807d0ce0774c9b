#!/bin/sh
# A random sweep of 50 densities x 10 seeds on rings of 10^5 sites, 10^4
# steps each (V = 1, p = 0.25), on one thread and on two: the points are
# independent, so two threads should take half the time.  Then the same
# at V = 5 with 10^3 steps.  Prints figures; passes or fails nothing.
#   bench_nasch_sweep.sh JAMSCOPE
set -eu
jamscope=$1
out=$(mktemp)
trap 'rm -f "$out"' EXIT
seconds() { # ARGS...: wall seconds of one run of jamscope ARGS
    start=$(date +%s.%N)
    "$jamscope" "$@" -o "$out"
    end=$(date +%s.%N)
    echo "$start $end" | awk '{ printf "%.2f", $2 - $1 }'
}
for case in "1 10000" "5 1000"; do
    set -- $case
    args="sweep --model nasch --vmax $1 --p 0.25 -N 100000 --densities 0.02:0.99:0.02"
    args="$args --seeds 10 -T $2"
    one=$(seconds $args --threads 1)
    two=$(seconds $args --threads 2)
    echo "V = $1, 50 densities x 10 seeds, N = 10^5, T = $2: one thread $one s," \
         "two $two s: $(echo "$one $two" | awk '{ printf "%.2f", $1 / $2 }')x"
done
