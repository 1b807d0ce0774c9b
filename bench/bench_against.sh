#!/bin/sh
# Two jamscope binaries on the same commands, in the same run, alternating
# (so both see the machine in the same state): the best of R runs of each,
# and new/old.  For a refactoring that must not change the speed:
#   bench/bench_against.sh OLD_JAMSCOPE NEW_JAMSCOPE [R]
# Prints figures only; it never fails on time.
set -eu
old=$1 new=$2 runs=${3:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

best() { # best wall time of one run of "$@", in seconds
    s=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    e=$(date +%s.%N)
    awk "BEGIN { print $e - $s }"
}

row() { # label, the output's extension, then the command's arguments
    label=$1 ext=$2
    shift 2
    bo=999 bn=999
    for _ in $(seq "$runs"); do
        t=$(best "$old" "$@" -o "$out/old.$ext")
        bo=$(awk "BEGIN { print ($t < $bo) ? $t : $bo }")
        t=$(best "$new" "$@" -o "$out/new.$ext")
        bn=$(awk "BEGIN { print ($t < $bn) ? $t : $bn }")
    done
    printf '%-44s %8.3f s %8.3f s %6.2fx\n' "$label" "$bo" "$bn" "$(awk "BEGIN { print $bn / $bo }")"
}

printf '%-44s %10s %10s %7s\n' "command (best of $runs)" old new new/old
row "print 1000 sites x 10^4 steps" txt print --init random:rho=0.4,seed=1 -N 1000 --steps 10000
row "stats 10^5 sites x 2000 steps (CSV)" csv stats --init random:rho=0.45 -N 100000 --steps 2000 --no-cycle
row "stats 10^4 sites, exact summary" csv stats --init random:rho=0.5 -N 10000 --steps 1
row "stats line window 1000 x 2000 steps" csv stats --lattice line --window 0:999 --init sturmian:rho=0.7 --steps 2000
row "diagram 10^5 x 10^4 into 1000^2" png diagram --init random:rho=0.4 -N 100000 --steps 10000 --width 1000 --height 1000
row "diagram 2^20 x 2^15 into 1024^2" png diagram --init random:rho=0.4 -N 1048576 --steps 32768 --width 1024 --height 1024
row "diagram flow 1000 x 2000, 2 tracers" png diagram --init random:rho=0.4 -N 1000 --steps 2000 --style flow --tracer forward --tracer backward
row "diagram --axes speedy --worldlines 200x200" pdf diagram --axes --model speedy --init random:rho=0.4 -N 200 --steps 200 --worldlines
row "diagram road 2000 x 8 x 2000" png diagram --model road2d --init random:rho=0.3 -N 2000 -K 8 --steps 2000
row "animate 200 sites x 20 steps GIF" gif animate --init random:rho=0.4 -N 200 --steps 20 --size 320x180
row "sweep 1000 sites, 19 densities x 4 seeds" csv sweep -N 1000 --densities 0.05:0.95:0.05 --seeds 4
row "sweep 10^5 sites, 99 densities" csv sweep -N 100000 --densities 0.01:0.99:0.01
row "sweep nasch 2000 sites x 4000 steps, 19 x 2" csv sweep --model nasch --vmax 5 --p 0.25 -N 2000 --densities 0.05:0.95:0.05 --seeds 2 -T 4000
row "sweep road 200 x 4, 9 densities x 3 seeds" csv sweep --model road2d -K 4 -N 200 --densities 0.1:0.9:0.1 --seeds 3
