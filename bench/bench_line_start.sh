#!/bin/sh
# --start on the line against Golly's HashLife on the same row: a random
# row of 10^5 cells (rule W184, the slow model) on an empty line, brought to
# generation T0 = 10^6 (and jamscope alone to 10^12); wall-clock seconds
# and peak memory of each, in one run.  Needs bgolly (Debian's golly) for
# the baseline; prints figures, never passes or fails on time.
#
#   bench_line_start.sh JAMSCOPE [BGOLLY]
set -eu
jam=$1
bgolly=${2:-$(command -v bgolly || true)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$jam" print --lattice line --window 0:99999 --init random:rho=0.4,seed=1 -o "$tmp/row.rle"
echo "a random row of 10^5 cells at density 0.4 (rule W184), the window of 10^5 sites"
echo "from site T0 (the pattern's free-flowing front) at generation T0:"
for t0 in 1000000 1000000000000; do
    /usr/bin/time -f "  jamscope print --start $t0      %e s  %M KB" \
        "$jam" print --lattice line --window "$t0:$((t0 + 99999))" --init "rle:$tmp/row.rle" \
        --start "$t0" -o "$tmp/w.txt"
done
if [ -n "$bgolly" ]; then
    /usr/bin/time -o "$tmp/time" -f "  bgolly -a HashLife -m 1000000   %e s  %M KB" \
        "$bgolly" -q -q -a HashLife -m 1000000 -o "$tmp/out.mc" "$tmp/row.rle" >/dev/null 2>&1
    cat "$tmp/time"
else
    echo "  (bgolly not installed: Debian's golly package gives the HashLife baseline)"
fi
