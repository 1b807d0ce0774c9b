#!/usr/bin/env python3
"""`jamscope check`: every row's sizes and verdict pinned (check-verdicts.txt):
a row that flips between holds and contradicted, a counterexample or a
range of sizes that changes, a row that appears or disappears, each fails
here.

    test_check.py JAMSCOPE VERDICTS
"""
import re
import subprocess
import sys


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
    print(f"{len(got)} rows, {problems} problems")
    return 1 if problems or not got else 0


if __name__ == "__main__":
    sys.exit(main())
