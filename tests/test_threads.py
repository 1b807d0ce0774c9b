#!/usr/bin/env python3
"""The two-thread pipeline (the simulation running ahead of the sink) gives
the same pictures as one thread: diagrams of every kind, a figure and a
GIF, compared by their decoded pixels (the recorded command lines differ).

usage: test_threads.py JAMSCOPE IMAGE_PIXELS
"""
import os
import subprocess
import sys
import tempfile

JAMSCOPE, PIXELS = sys.argv[1:3]
CASES = {
    'paper.png': ['diagram', '--init', 'random:rho=0.45,seed=1', '-N', '100000', '--steps',
                  '2999', '--width', '700', '--height', '600'],
    'flow-tracer.png': ['diagram', '--init', 'random:rho=0.6,seed=2', '-N', '3000', '--steps',
                        '999', '--style', 'flow', '--tracer', 'forward@5', '--tracer',
                        'backward@70', '--scale', '1'],
    'road.png': ['diagram', '--model', 'road2d', '--init', 'random:rho=0.3,seed=2', '-N', '3000',
                 '-K', '3', '--steps', '1000', '--style', 'flow'],
    'line.png': ['diagram', '--lattice', 'line', '--window', '-2000:1999', '--init',
                 'halves:left=random:rho=0.2,seed=1,right=random:rho=0.8,seed=2', '--steps',
                 '999', '--style', 'flow'],
    'figure.png': ['diagram', '--axes', '--worldlines', '--model', 'speedy', '--init',
                   'random:rho=0.3,seed=4', '-N', '1100', '--steps', '999', '--style', 'flow'],
    'road.gif': ['animate', '--model', 'road2d', '--init', 'random:rho=0.3,seed=2', '-N', '300',
                 '-K', '3', '--steps', '40', '--size', '320x120'],
}
bad = 0
with tempfile.TemporaryDirectory() as d:
    for name, args in CASES.items():
        pix = []
        for threads in ('1', '2'):
            out = os.path.join(d, threads + '-' + name)
            subprocess.run([JAMSCOPE] + args + ['--threads', threads, '-o', out], check=True)
            pix.append(subprocess.run([PIXELS, out], check=True, capture_output=True).stdout)
        same = pix[0] == pix[1]
        print(('ok  ' if same else 'FAIL') + f' {name}: one thread and two give the same pixels')
        bad += not same
sys.exit(1 if bad else 0)
