#!/usr/bin/env python3
"""The multi-word goldens (tests/golden/multiword.list, made by
tests/golden/make_multiword.py from the paper's words alone): jamscope's
output for each listed command equals NAME.txt byte for byte, exit 0.

usage: test_goldens.py JAMSCOPE GOLDEN_DIR
"""
import os
import subprocess
import sys

jam, golden = sys.argv[1], sys.argv[2]
bad = 0
cases = [l.split() for l in open(os.path.join(golden, 'multiword.list'))
         if l.strip() and not l.startswith('#')]
for name, *args in cases:
    p = subprocess.run([jam, *args], capture_output=True)
    want = open(os.path.join(golden, name + '.txt'), 'rb').read()
    ok = p.returncode == 0 and p.stdout == want
    if not ok:
        got, exp = p.stdout.decode().splitlines(), want.decode().splitlines()
        first = next((i for i, (a, b) in enumerate(zip(got, exp)) if a != b), min(len(got), len(exp)))
        print(f'FAIL {name}: exit {p.returncode}, first difference at line {first + 1}')
        bad += 1
    else:
        print(f'ok   {name}')
print(f'{len(cases)} goldens, {bad} failed')
sys.exit(1 if bad or len(cases) < 7 else 0)
