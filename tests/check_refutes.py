#!/usr/bin/env python3
"""Every row of `jamscope check` that holds could fail: plants deliberately
broken rules, one at a time, in a scratch copy of the tree, rebuilds the
command, runs `jamscope check --max-n 12 --no-random`, and reports which rows
each broken rule turns (holds -> FAILS, confirmed -> contradicted, or a row
that is no longer tried).  Exits 1 if a row that holds in the unbroken tree
is turned by none of them, or if a broken rule turns nothing.

    tests/check_refutes.py [--only NAME ...] [--list] [SOURCE_ROOT]

Run by the default suite (`meson test check-refutes`, about two minutes on
two cores) or by hand.  Each rule names a file, text
that must occur in it exactly once, and its replacement (stale text is a
failure, as in mutate.py).
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mutate import arguments, planted, scratch_build  # noqa: E402
from test_check import rows  # noqa: E402

CHECK = ["check", "--max-n", "12", "--no-random"]

# (name, file, original text, broken text, what the broken rule does)
BROKEN = [
    ("slow-blocked-moves", "src/slow.c",
     "    return rule184(l, x, r) ^ inv;",
     "    return (rule184(l, x, r) & ~(x & r & (r >> 1))) ^ inv;",
     "the slow rule on one word: a particle with two ahead of it vanishes"),
    ("slow-stuck-at-0", "src/slow.c",
     "    return rule184(l, x, r) ^ inv;",
     "    return ((rule184(l, x, r) | (i == 0 ? x & 1 : 0)) &\n"
     "            ~(uint64_t)(i == 0 && (x & 3) == 1 && src->sites > 2 ? 2 : 0)) ^ inv;",
     "the slow rule on one word: a particle at site 0 never moves"),
    ("cycle-period-doubled", "src/cycle.c",
     "        status = jam_orbit_find(&ops, max_steps, transient, period);",
     "        status = jam_orbit_find(&ops, max_steps, transient, period);\n"
     "        *period *= 2;",
     "the cycle search reports twice the period"),
    ("slow-dual-edge", "src/slow.c",
     "    uint64_t r = ring_right_word(src, i) ^ inv;",
     "    uint64_t r = ring_right_word(src, i);",
     "the dual's step on one word reads the sites ahead uncomplemented"),
    ("slow-interior-carry", "src/slow.c",
     "uint64_t l = (x << 1) | ((s[i - 1] ^ inv) >> 63);",
     "uint64_t l = (x << 1);",
     "the slow rule loses the carry from the word behind (the line's windows)"),
    ("slow-displacement", "src/slow.c",
     "            disp[k++] = ((target >> b) & 1) ? 0 : 1;",
     "            disp[k++] = ((target >> b) & 1) ? 0 : (word & (word - 1)) != 0;",
     "the slow displacements say the last particle of each word stays"),
    ("speedy-wrap", "src/speedy.c",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps);",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps + (i + 1 == src->words));",
     "the speedy step reads one site too far round the wrap"),
    ("speedy-site0-sticks", "src/speedy.c",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps);",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps) | (src->w[i] & 1);",
     "the speedy step keeps a particle at site 0 besides moving it"),
    ("speedy-last-gap", "src/speedy.c",
     "    disp[k] = first + r->sites - prev - 1;",
     "    disp[k] = first + r->sites - prev;",
     "the speedy displacements give the last particle one site too many"),
    ("tracer-skips-next", "src/tracer.c",
     "size_t p = y + 1 < n ? jam_ring_next_set(x, y + 1) : n;",
     "size_t p = y + 2 < n ? jam_ring_next_set(x, y + 2) : n;",
     "a forward tracer skips a particle right in front of it"),
    ("tracer-not-strictly-beyond", "src/tracer.c",
     "size_t p = y + 1 < n ? jam_ring_next_set(x, y + 1) : n;",
     "size_t p = y + 1 < n ? jam_ring_next_set(x, y) : n;",
     "a forward tracer jumps to the nearest particle at or beyond its site"),
    ("tracer-one-site", "src/tracer.c",
     "    int64_t jump = jam_tracer_jump_ring(x, (size_t)tr->y, tr->dir);",
     "    int64_t jump = tr->dir == JAM_FORWARD ? 1 : -1;",
     "the tracer moves one site a step whatever the particles do"),
    ("road-forward-blind", "src/road.c",
     "            f[i] = x & ~ahead;",
     "            f[i] = x;",
     "every particle of the road moves forward, the site ahead empty or not"),
    ("road-no-diagonal", "src/road.c",
     "uint64_t left_free = ~up.w[i] & ~ring_left_word(&up, i);",
     "uint64_t left_free = ~up.w[i];",
     "the road's left move without its (x-1, y+1) condition"),
    ("road-moving-no-test", "src/road.c",
     "    return row->w[i] & ring_right_word(row, i);",
     "    return 0;",
     "the moving reading drops the far test altogether"),
    ("road-right-first-row", "src/road.c",
     "            uint64_t blocked = x & ahead;",
     "            uint64_t blocked = x & ahead & (y ? ~(uint64_t)0 : 0);",
     "row 0 of the road never changes lanes"),
]


def verdict_word(v):
    return v.split(" (")[0] if v else None


def main():
    args, chosen = arguments(BROKEN)
    if args is None:
        return 0
    if subprocess.run(["git", "-C", args.root, "rev-parse"], capture_output=True).returncode:
        print("not a git checkout: nothing to copy the tree from (skipped)")
        return 77
    made = scratch_build(args.root, "refute", target=["jamscope"])
    if not made:
        return 1
    scratch, tree, build, log = made
    jam = os.path.join(build, "jamscope")
    base_run = subprocess.run([jam] + CHECK, capture_output=True, text=True)
    if base_run.returncode != 0:
        print("the unbroken tree's check fails")
        return 1
    base = rows(base_run.stdout)
    holding = [c for c, (_, v) in base.items() if verdict_word(v) in ("holds", "confirmed")]
    turned_by = {c: [] for c in holding}

    problems = 0
    for name, what, state in planted(tree, build, log, chosen, target=["jamscope"]):
        if state != "built":
            print(f"{name:28} " + ("STALE: the text to break does not occur exactly once"
                                   if state == "stale" else
                                   "does not build (a broken rule must compile)"))
            problems += 1
            continue
        try:
            r = subprocess.run([jam] + CHECK, capture_output=True, text=True, timeout=900)
            got = rows(r.stdout) if "claim " in r.stdout else {}
        except subprocess.TimeoutExpired:
            got = {}
        turned = [c for c in holding
                  if verdict_word(got.get(c, (None, None))[1]) not in ("holds", "confirmed")]
        for c in turned:
            turned_by[c].append(name)
        print(f"{name:28} turns {len(turned)} row(s)  ({what})", flush=True)
        for c in turned:
            print(f"    {c}: {got.get(c, (None, 'gone'))[1]}")
        problems += not turned

    if not args.only:
        print("\nrows that hold, and the broken rules that turn them:")
        for c in holding:
            print(f"  {c}: {', '.join(turned_by[c]) or 'NONE'}")
            problems += not turned_by[c]
    shutil.rmtree(scratch)
    print(f"{problems} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
