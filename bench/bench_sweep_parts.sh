#!/bin/sh
# A fixed sweep (50 densities x 4 seeds, N = 10^5, one thread per
# process) as one process, as two shards run at once and merged, and on
# MPI with 1 and 2 ranks (when jamscope was built with -Dmpi=enabled and
# mpirun is there): times and speed-ups against the single process, and
# whether every output is the same CSV.  Prints figures; passes or fails
# nothing.
#   bench_sweep_parts.sh JAMSCOPE [MPIRUN]
set -eu
jamscope=$1
mpirun=${2:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args="-N 100000 --densities 0.02:1:0.02 --seeds 4 --threads 1"
now() { date +%s.%N; }
report() { # name start end file
    awk -v n="$1" -v a="$2" -v b="$3" -v base="$base" -v same="$4" 'BEGIN {
        printf "%-34s %7.2f s  %5.2fx  %s\n", n, b - a, base / (b - a), same }'
}
t0=$(now); "$jamscope" sweep $args -o "$dir/one.csv"; t1=$(now)
base=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
report "one process" "$t0" "$t1" ""
t0=$(now)
"$jamscope" sweep $args --shard 1/2 -o "$dir/p1.csv" &
"$jamscope" sweep $args --shard 2/2 -o "$dir/p2.csv" &
wait
"$jamscope" sweep --merge "$dir/p1.csv" "$dir/p2.csv" -o "$dir/merged.csv"
t1=$(now)
cmp -s "$dir/one.csv" "$dir/merged.csv" && same="same CSV" || same="DIFFERENT CSV"
report "2 shards at once, merged" "$t0" "$t1" "$same"
if [ -n "$mpirun" ] && "$jamscope" --version >/dev/null; then
    flags="--oversubscribe"
    [ "$(id -u)" -ne 0 ] || flags="$flags --allow-run-as-root"
    for p in 1 2; do
        t0=$(now)
        # shellcheck disable=SC2086
        "$mpirun" $flags -n $p "$jamscope" sweep $args -o "$dir/mpi$p.csv" >/dev/null 2>&1 || true
        t1=$(now)
        cmp -s "$dir/one.csv" "$dir/mpi$p.csv" && same="same CSV" || same="DIFFERENT CSV (not an MPI build?)"
        report "mpirun -n $p" "$t0" "$t1" "$same"
    done
fi
