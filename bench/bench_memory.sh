#!/bin/sh
# Peak memory of every streaming output at T = 10^3 and T = 10^6 steps (the
# same N: memory must not grow with T), the cost against T (linear), the
# 10^6 x 10^6 diagram averaged into 2000 x 2000 with one and two threads,
# and the whole gallery.  Prints figures; passes or fails nothing.
#   bench_memory.sh JAMSCOPE GALLERY_README
set -eu
jamscope=$1
gallery=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# Seconds and peak RSS (KiB) of one command.
measure() {
    /usr/bin/time -f '%e %M' -o "$dir/time" "$@" >/dev/null 2>&1
    cat "$dir/time"
}

printf '%-34s %12s %12s %12s %12s\n' "output (N = 1000)" "T=10^3 s" "T=10^3 KiB" "T=10^6 s" "T=10^6 KiB"
row() {
    name=$1
    shift
    a=$(measure "$@" --steps 1000)
    b=$(measure "$@" --steps 1000000)
    printf '%-34s %12s %12s %12s %12s\n' "$name" ${a% *} ${a#* } ${b% *} ${b#* }
}
row "diagram PNG, paper (1-bit)" "$jamscope" diagram --init random:rho=0.45,seed=1 -N 1000 --width 1000 -o "$dir/a.png"
row "diagram PNG, flow + tracer" "$jamscope" diagram --init random:rho=0.45,seed=1 -N 1000 --width 1000 --style flow --tracer forward -o "$dir/b.png"
row "diagram PNG, density (8-bit)" "$jamscope" diagram --init random:rho=0.45,seed=1 -N 1000 --width 1000 --style density -o "$dir/c.png"
row "stats CSV" "$jamscope" stats --init random:rho=0.45,seed=1 -N 1000 --no-cycle -o "$dir/s.csv"
row "line window PNG" "$jamscope" diagram --lattice line --window 0:999 --init random:rho=0.45,seed=1 --width 1000 -o "$dir/l.png"
a=$(measure "$jamscope" animate --init random:rho=0.45,seed=1 -N 200 --steps 100 --substeps 1 --size 320x200 -o "$dir/a.gif")
b=$(measure "$jamscope" animate --init random:rho=0.45,seed=1 -N 200 --steps 2000 --substeps 1 --size 320x200 -o "$dir/b.gif")
printf '%-34s %12s %12s %12s %12s   (T = 100 and 2000 GIF frames)\n' "animate GIF" ${a% *} ${a#* } ${b% *} ${b#* }

printf '\ncost against T (diagram PNG, N = 10^5, 2000 x 2000 pixels)\n'
for t in 10000 100000 1000000; do
    r=$(measure "$jamscope" diagram --init random:rho=0.45,seed=1 -N 100000 --steps $t --width 2000 --height 2000 -o "$dir/t.png")
    awk -v t=$t -v s=${r% *} 'BEGIN { printf "  T = %8d: %6.2f s, %.3g site-steps/s\n", t, s, 1e5 * t / s }'
done

printf '\n10^6 x 10^6 cells averaged into 2000 x 2000 (target: under 20 s)\n'
for th in 1 2; do
    r=$(measure "$jamscope" diagram --init random:rho=0.45,seed=1 -N 1000000 --steps 999999 --width 2000 --height 2000 --threads $th -o "$dir/big.png")
    echo "  --threads $th: ${r% *} s, ${r#* } KiB"
done

printf '\nthe gallery (target: under 30 s)\n'
r=$(measure "$jamscope" gallery -o "$dir/gallery" "$gallery")
echo "  $(ls "$dir/gallery" | wc -l) files: ${r% *} s, ${r#* } KiB"
