#!/bin/sh
# Every style and overlay of the streamed diagram against the paper style
# on the same work, in the same run, alternating (so both see the machine
# in the same state): the best of R runs of each, and the ratio (issue's
# target: within 1.5x).  Prints figures; it never fails on time.
#   bench/bench_styles.sh JAMSCOPE [R]
set -eu
jamscope=$1 runs=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

best() { # wall time of one run of "$@", in seconds
    s=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    e=$(date +%s.%N)
    awk "BEGIN { print $e - $s }"
}

row() { # label, then the diagram's arguments; the style's own after a --
    label=$1
    shift
    base="" extra=""
    while [ "$1" != "--" ]; do base="$base $1"; shift; done
    shift
    extra="$*"
    bp=999 bs=999
    for _ in $(seq "$runs"); do
        # shellcheck disable=SC2086
        t=$(best "$jamscope" diagram $base -o "$out/p.png")
        bp=$(awk "BEGIN { print ($t < $bp) ? $t : $bp }")
        # shellcheck disable=SC2086
        t=$(best "$jamscope" diagram $base $extra -o "$out/s.png")
        bs=$(awk "BEGIN { print ($t < $bs) ? $t : $bs }")
    done
    printf '%-46s %8.3f s %8.3f s %6.2fx\n' "$label" "$bs" "$bp" "$(awk "BEGIN { print $bs / $bp }")"
}

small="--init random:rho=0.4,seed=1 -N 1000 --steps 1000000 --width 1000 --height 2000"
mid="--init random:rho=0.4,seed=1 -N 100000 --steps 100000 --width 2000 --height 2000"
big="--init random:rho=0.4,seed=1 -N 1000000 --steps 10000 --width 2000 --height 2000"
printf '%-46s %10s %10s %7s\n' "diagram (best of $runs)" style paper ratio
for size in small mid big; do
    eval "args=\$$size"
    case $size in
        small) what="N=1000, 10^6 steps, 1000x2000" ;;
        mid) what="N=10^5, 10^5 steps, 2000^2" ;;
        big) what="N=10^6, 10^4 steps, 2000^2" ;;
    esac
    # shellcheck disable=SC2086
    row "$what --style flow" $args -- --style flow
    # shellcheck disable=SC2086
    row "$what --style holes" $args -- --style holes
    # shellcheck disable=SC2086
    row "$what --style density" $args -- --style density
    # shellcheck disable=SC2086
    row "$what --grid" $args -- --grid
    # shellcheck disable=SC2086
    row "$what flow + backward tracer" $args -- --style flow --tracer backward
done
