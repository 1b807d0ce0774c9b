#!/usr/bin/env python3
"""Plants small bugs, one at a time, in a scratch copy of the tree, rebuilds,
runs the default test suite, and reports which tests caught each one.  A
mutation no test catches is a hole in the suite: the run then exits 1.

    tests/mutate.py [--only NAME ...] [--list] [--keep] [SOURCE_ROOT]

Run by hand (about four minutes a mutation on two cores) or by the long
suite (`meson test --suite long mutation`).  Each mutation names a file,
text that must occur in it exactly once, and its replacement; one that no
longer matches is reported as stale and counts as a failure, so the list
keeps up with the code.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

# (name, file, original text, mutated text, what the bug is)
MUTATIONS = [
    ("slow-interior-carry", "src/slow.c",
     "uint64_t l = (x << 1) | ((s[i - 1] ^ inv) >> 63);",
     "uint64_t l = (x << 1);",
     "the slow rule loses the carry from the word behind, away from the ring's "
     "ends only (N > 128)"),
    ("area-drops-a-cell", "render/raster.c",
     "v += count_range(w, c->first + 1, c->last, r->vp) * cu +",
     "v += count_range(w, c->first + 2, c->last, r->vp) * cu +",
     "area averaging drops one fully covered cell per pixel column"),
    ("tracer-not-strictly-beyond", "src/tracer.c",
     "size_t p = y + 1 < n ? jam_ring_next_set(x, y + 1) : n;",
     "size_t p = y + 1 < n ? jam_ring_next_set(x, y) : n;",
     "a forward tracer jumps to the nearest particle at or beyond its site"),
    ("road-no-diagonal", "src/road.c",
     "uint64_t left_free = ~up.w[i] & ~ring_left_word(&up, i);",
     "uint64_t left_free = ~up.w[i];",
     "the road's left move without its (x-1, y+1) condition"),
    ("words-cut-dropped", "render/raster.c",
     "                total += wc[end >> 6] & 0xffff;",
     "                total += 0;",
     "word-counted columns lose the bits left of their cutting edge"),
    ("planes-short", "render/raster.c",
     "for (unsigned p = 0; p < planes && _mm512_test_epi64_mask(c, c); p++, w += stride) {",
     "for (unsigned p = 0; p + 1 < planes && _mm512_test_epi64_mask(c, c); p++, w += stride) {",
     "the vector bit-plane counter stops one plane short"),
    ("split-no-halo", "src/cli/split_stream.c",
     "        jam_share_set_halo(me, edge(sp, parity, left, true), edge(sp, parity, right, false));",
     "",
     "the two-thread streamed diagram never refreshes its shares' halos"),
    ("speedy-wrap", "src/speedy.c",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps);",
     "dst->w[i] = ring_sites_word(src, 64 * (int64_t)i + steps + (i + 1 == src->words));",
     "the speedy step reads the ring's last word one site too far round the wrap"),
    ("nasch-brake-before-gap", "src/nasch.c",
     "    w = w < gap ? w : gap;\n    uint32_t qq = v ? c->q : c->q0;\n"
     "    w -= (uint64_t)(w > 0 && u16_at(c->key, c->origin + (int64_t)x) < qq);",
     "    uint32_t qq = v ? c->q : c->q0;\n"
     "    w -= (uint64_t)(w > 0 && u16_at(c->key, c->origin + (int64_t)x) < qq);\n"
     "    w = w < gap ? w : gap;",
     "the random model brakes before it slows to the gap (the scalar car kernel)"),
    ("nasch-words-sts-swapped", "src/nasch.c",
     "b = (s->moved[i] & b) | (~s->moved[i] & brakes(key, x0, s->q0));",
     "b = (~s->moved[i] & b) | (s->moved[i] & brakes(key, x0, s->q0));",
     "slow-to-start on the words gives p0 to the moving cars, p to the standing ones"),
    ("nasch-lane-of-16", "src/nasch.c",
     "return (uint32_t)(mix(key, block + 1) >> (16 * (unsigned)(x & 3))) & 0xFFFFu;",
     "return (uint32_t)(mix(key, block + 1) >> (16 * (unsigned)(x & 1))) & 0xFFFFu;",
     "a car reads the random number of the wrong site in its block of four"),
]


def run(cmd, cwd, log):
    with open(log, "a") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        return subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT).returncode


def copy_tree(root, tree):
    """The files git knows of, copied into a scratch tree."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=root, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, files):
        dst = os.path.join(tree, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(os.path.join(root, rel), dst)
    return tree


def scratch_build(root, name, target=()):
    """A scratch copy of the tree at `root`, configured and built (`target`:
    ninja's targets, all by default): (scratch folder, tree, build, log), or
    None (said) when the unchanged tree does not build."""
    scratch = tempfile.mkdtemp(prefix=f"jamscope-{name}-")
    log = os.path.join(scratch, f"{name}.log")
    tree = copy_tree(root, os.path.join(scratch, "src"))
    build = os.path.join(tree, "build")
    print(f"scratch tree {tree}; log {log}", flush=True)
    if run(["meson", "setup", build, "-Dbuildtype=debugoptimized"], tree, log) or \
            run(["ninja", "-C", build, *target], tree, log):
        print("the unchanged tree does not build; see the log")
        return None
    return scratch, tree, build, log


def planted(tree, build, log, chosen, target=()):
    """Plants each (name, file, old text, new text, what) of `chosen` in turn,
    rebuilds (`target`: ninja's targets, all by default) and yields (name,
    what, state): "stale" when the old text does not occur exactly once,
    "no-build", or "built"; the file is restored after each."""
    for name, rel, old, new, what in chosen:
        path = os.path.join(tree, rel)
        with open(path) as f:
            text = f.read()
        if text.count(old) != 1:
            yield name, what, "stale"
            continue
        with open(path, "w") as f:
            f.write(text.replace(old, new))
        try:
            built = run(["ninja", "-C", build, *target], tree, log) == 0
            yield name, what, "built" if built else "no-build"
        finally:
            with open(path, "w") as f:
                f.write(text)


def failed_tests(build):
    """The tests that did not pass, from meson's JSON log."""
    bad = []
    path = os.path.join(build, "meson-logs", "testlog.json")
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            if r.get("result") not in ("OK", "SKIP", "EXPECTEDFAIL"):
                bad.append(r["name"])
    return sorted(bad)


def arguments(table, keep=False):
    """The command line of a script over a table of (name, file, old, new,
    what): SOURCE_ROOT, --only NAME..., --list (printed here: None is
    returned), --keep; and the rows chosen."""
    ap = argparse.ArgumentParser()
    ap.add_argument("root", nargs="?", default=os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--list", action="store_true")
    if keep:
        ap.add_argument("--keep", action="store_true", help="keep the scratch tree")
    args = ap.parse_args()
    if args.list:
        for m in table:
            print(f"{m[0]:28} {m[1]:24} {m[4]}")
        return None, None
    return args, [m for m in table if not args.only or m[0] in args.only]


def main():
    args, chosen = arguments(MUTATIONS, keep=True)
    if args is None:
        return 0

    made = scratch_build(args.root, "mutate")
    if not made:
        return 1
    _, tree, build, log = made
    test = ["meson", "test", "-C", build, "--no-rebuild", "--num-processes", "2"]
    run(test, tree, log)
    baseline = failed_tests(build)
    if baseline:
        print("the unmutated tree fails:", ", ".join(baseline))
        return 1

    holes = 0
    for name, what, state in planted(tree, build, log, chosen):
        if state == "stale":
            print(f"{name:28} STALE: the text to mutate does not occur exactly once")
        elif state == "no-build":
            print(f"{name:28} does not build (a mutation must compile)")
        else:
            run(test, tree, log)
            caught = failed_tests(build)
            print(f"{name:28} {'caught by ' + ', '.join(caught) if caught else 'NOT CAUGHT'}"
                  f"  ({what})", flush=True)
            holes += not caught
            continue
        holes += 1
    run(["ninja", "-C", build], tree, log)
    if not args.keep:
        shutil.rmtree(tree)
    print(f"{len(chosen) - holes} of {len(chosen)} mutations caught")
    return 1 if holes else 0


if __name__ == "__main__":
    sys.exit(main())
