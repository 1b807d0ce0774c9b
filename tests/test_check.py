#!/usr/bin/env python3
"""`jamscope check`: every row's sizes and verdict pinned (check-verdicts.txt):
a row that flips between holds and contradicted, a counterexample or a
range of sizes that changes, a row that appears or disappears, each fails
here.  And every counterexample it prints, the smallest and the clear one,
is recomputed from the printed configuration by check_reference.py (the
paper's rules site by site): it must be one, say what the reference says,
and a clear one must be clear.  A contradicted row whose counterexample
this script cannot read fails too.

    test_check.py JAMSCOPE VERDICTS
"""
import os
import re
import subprocess
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_reference as ref  # noqa: E402


def rows(text):
    lines = text.splitlines()
    head = next(i for i, l in enumerate(lines) if l.startswith("claim "))
    cols = [lines[head].index(c) for c in ("source", "sizes", "tried", "verdict")]
    out = {}
    for line in lines[head + 1:]:
        if not line.strip():
            break
        claim = line[:cols[0]].rstrip()
        sizes = re.split(r"\s{2,}", line[cols[1]:cols[3]].strip())[0]  # tried is right-aligned
        out[claim] = (sizes, line[cols[3]:].rstrip())
    return out


def bits(text):
    return tuple(int(c) for c in text)


def road_rows(text):
    return tuple(tuple(int(c) for c in row) for row in text.split("/"))


def show(x):
    return "".join(map(str, x))


def fraction_text(v):
    return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"


def ring_clear(x):
    return len(x) >= 3 and 0 < sum(x) < len(x)


def check_single(example, clear):
    m = re.fullmatch(r"N=(\d+) m=(\d+) ([01]+): transient (\d+) = m - 1, the paper says (\d+)",
                     example)
    x = bits(m[3])
    mu = ref.transient(x)
    count = sum(x)
    assert len(x) == int(m[1]) and count == int(m[2]), "N, m"
    assert ref.clusters(x) == 1 and sum(1 for i in range(len(x)) if x[i] and not x[(i + 1) % len(x)]) == 1, \
        "not one cluster"
    assert 2 <= count < len(x) - count, "not m < N - m"
    assert mu == int(m[4]) and mu != count and int(m[5]) == count, f"transient {mu}"
    assert not clear or ring_clear(x)


def check_free_time(example, clear):
    m = re.fullmatch(r"N=(\d+) m=(\d+) ([01]+): all free at t=(\d+), min\(m, m~\) = (\d+) "
                     r"\(m~ = (\d+)\)", example)
    x = bits(m[3])
    count, t, holes = sum(x), ref.free_time(x), ref.longest_empty_run(x)
    assert len(x) == int(m[1]) and count == int(m[2]), "N, m"
    assert 2 * count <= len(x), "rho > 1/2"
    assert holes == int(m[6]) and min(count, holes) == int(m[5]), f"m~ = {holes}"
    assert t == int(m[4]) and t > min(count, holes), f"all free at {t}"
    assert t <= min(count, len(x) - count), "Theorem 1D-th itself fails"
    if clear:
        assert ring_clear(x) and 2 * count < len(x), "not clear (rho = 1/2)"


def check_dual_formula(example, clear):
    m = re.fullmatch(r"N=(\d+) m=(\d+) ([01]+): the formula gives ([01]+) \((\d+) particles?\), "
                     r"T\* gives ([01]+)", example)
    x = bits(m[3])
    printed, real = ref.dual_as_printed(x), ref.dual(x)
    assert show(printed) == m[4] and show(real) == m[6], f"{show(printed)}, {show(real)}"
    assert printed != real and sum(printed) == int(m[5])
    if clear:
        assert ring_clear(x) and sum(printed) != sum(x), "not clear"


def check_monotone(example, clear):
    m = re.fullmatch(r"([01]+), tags at (\d+),(\d+): velocity (.*) at t=0\.\.(\d+)"
                     r"(, falling before its maximum)?", example)
    pattern, a, b = m[1], int(m[2]), int(m[3])
    v = ref.tagged_velocities(pattern, a, b, 2 * len(pattern))
    shown = [fraction_text(f) for f in v[:int(m[5]) + 1]]
    assert " -> ".join(shown) == m[4], f"velocities {shown}"
    falls = [t for t in range(len(v) - 1) if v[t + 1] < v[t]]
    assert falls and falls[0] < int(m[5]), "no fall"
    if clear:
        first_max = v.index(max(v))
        assert m[6] and falls[0] < first_max and first_max == int(m[5]), "not before the maximum"
        assert len(pattern) >= 3


READINGS = {"": ("closed", "occupied"), " walls": ("walls", "occupied"),
            " periodic": ("periodic", "occupied"), " moving": ("closed", "moving")}


def check_mirror(label, example, clear):
    m = re.fullmatch(r"N=(\d+) K=(\d+) ([01/]+): T\* and mirrored T differ(, under every boundary)?",
                     example)
    rows = road_rows(m[3])
    assert len(rows[0]) == int(m[1]) and len(rows) == int(m[2])
    boundary, compete = READINGS[label]
    assert ref.mirror_fails(rows, boundary, compete), "the mirror holds there"
    if m[4]:
        assert all(ref.mirror_fails(rows, b, "occupied") for b in ("closed", "walls", "periodic"))
    if clear:
        n, k, count = len(rows[0]), len(rows), sum(map(sum, rows))
        assert n >= 3 and 0 < count < n * k, "not clear"


KINDS = {"a jam": "jam", "a hole cluster": "holes", "a dense block (110)": "dense"}


def check_moving(claim, verdict):
    """The longest transient a section 3 row reports on its moving inputs,
    recomputed: the input's D, its settling time, and the estimate
    D/|1 - 2 rho| it stays within (a problem, or None)."""
    m = re.search(r"the longest transient (\d+) steps \(sturmian:rho=([0-9.]+),phase=([0-9.]+) "
                  r"with (.*) of (\d+) sites at 0; its estimate ([0-9.]+)\)", verdict)
    if not m:
        return f"{claim}: no longest transient of inputs that move in {verdict!r}"
    rho, phase, length = float(m[2]), float(m[3]), int(m[5])
    d, settled = ref.inserted_settle(rho, phase, KINDS[m[4]], length, int(m[1]) + 20)
    estimate = d / abs(1 - 2 * rho)
    if settled != int(m[1]) or f"{estimate:.1f}" != m[6]:
        return f"{claim}: the reference settles at {settled} (D = {d}, estimate {estimate:.1f})"
    if not 50 <= settled <= estimate:
        return f"{claim}: the inputs barely move, or pass the estimate: {settled} > {estimate}"
    return None


def check_xk_rules(example, clear):
    m = re.fullmatch(r"N=(\d+) K=(\d+) ([01/]+): (closed|walls|periodic) rows, left-first, "
                     r"far test (occupied|moving): not period 2 at 1/\(2k\+1\)", example)
    rows = tuple(tuple(r) for r in road_rows(m[3]))
    k0 = sum(1 for r in rows if all(r))
    assert len(rows[0]) == int(m[1]) and len(rows) == int(m[2])
    assert all(all(rows[y]) for y in range(k0)), "not X_k's full rows"
    assert rows[k0] == tuple(x % 2 for x in range(len(rows[0]))), "not X_k's alternating row"
    assert not any(map(any, rows[k0 + 1:])), "not X_k's empty rows"
    one = ref.road_step(rows, m[4], m[5])
    two = ref.road_step(one, m[4], m[5])
    moved = sum(a != b for ra, rb in zip(rows, one) for a, b in zip(ra, rb))
    assert two != rows or moved * (2 * k0 + 1) != 2 * sum(map(sum, rows)), "X_k holds there"
    if clear:
        assert len(rows[0]) >= 3


BLOCKS = {"a jam of {}, then as many holes": "jam", "{} holes, then a jam as long": "holes",
          "{} sites of 110, then as many of 100": "thirds"}


def check_half(claim, verdict):
    """The latest time to velocity 1 Theorem 1D-unb-half-th's row reports
    on its moving inputs, recomputed (a problem, or None)."""
    m = re.search(r"velocity 1 between the tags from t = (\d+) at the latest "
                  r"\(sturmian:rho=0\.5(,phase=0\.5)? with (.*) at 0\)\)$", verdict)
    if not m:
        return f"{claim}: no latest time of inputs that move in {verdict!r}"
    length = int(re.search(r"\d+", m[3])[0])
    block = BLOCKS[m[3].replace(str(length), "{}", 1)]
    settled = ref.half_settle(0.5 if m[2] else 0.0, block, length, int(m[1]) + 20)
    if settled != int(m[1]) or settled < 20:
        return f"{claim}: the reference reaches velocity 1 at t = {settled}"
    return None


def check_examples(claim, verdict):
    """Recomputes the row's counterexamples; returns a problem or None."""
    found = re.fullmatch(r"contradicted \((.*?)\)(?: \(clear: (.*)\))?", verdict)
    if not found:
        return None if not verdict.startswith("contradicted") else "unreadable verdict"
    examples = [(found[1], found[2] is None), (found[2], True)] if found[2] else [(found[1], True)]
    mirror = re.fullmatch(r"road2d( walls| periodic| moving)?: (T\* = T mirrored in x and y, "
                          r"K >= 3|the same, K >= 3 and N >= 3)", claim)
    for example, clear in examples:
        try:
            if claim.startswith("slow: one cluster"):
                check_single(example, clear)
            elif claim.startswith("slow: rho <= 1/2, all free"):
                check_free_time(example, clear)
            elif claim.startswith("slow: eq. 1D-map-dual"):
                check_dual_formula(example, clear)
            elif claim.startswith("line: tagged velocity never decreases"):
                check_monotone(example, clear)
            elif mirror:
                check_mirror(mirror[1] or "", example, clear)
            elif claim.startswith("road2d, every rule: X_k"):
                check_xk_rules(example, clear)
            else:
                return f"no reference check for its counterexample {example!r}"
        except (AssertionError, TypeError) as e:
            return f"counterexample {example!r} does not stand: {e or 'unreadable'}"
    return None


def main():
    jam, verdicts = sys.argv[1], sys.argv[2]
    want = {}
    with open(verdicts, encoding="utf-8") as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                claim, sizes, verdict = line.rstrip("\n").split("\t")
                want[claim] = (sizes, verdict)
    r = subprocess.run([jam, "check"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"jamscope check exited {r.returncode}: {r.stderr}")
        return 1
    got = rows(r.stdout)
    problems = 0
    for claim, verdict in want.items():
        if claim not in got:
            print(f"missing row: {claim}")
            problems += 1
        elif got[claim] != verdict:
            print(f"{claim}: {got[claim]!r}, expected {verdict!r}")
            problems += 1
    for claim in got:
        if claim not in want:
            print(f"row not pinned in {verdicts}: {claim}: {got[claim]}")
            problems += 1
    recomputed = 0
    for claim, (_, verdict) in got.items():
        problem = check_examples(claim, verdict)
        if not problem and claim.startswith(("line: regular X, v", "line: transient <=")):
            problem = check_moving(claim, verdict)
            recomputed += not problem
        if not problem and claim.startswith("line: rho = 1/2, tagged velocity"):
            problem = check_half(claim, verdict)
            recomputed += not problem
        recomputed += verdict.startswith("contradicted") and not problem
        if problem:
            print(f"{claim}: {problem}")
            problems += 1
    print(f"{len(got)} rows, {recomputed} counterexamples and transients recomputed, "
          f"{problems} problems")
    return 1 if problems or not got else 0


if __name__ == "__main__":
    sys.exit(main())
