#!/usr/bin/env python3
"""Sweeps on MPI: `mpirun -n 1`, `-n 2` and `-n 3` (oversubscribed on two
cores, as root with the flags OpenMPI asks for there) write the CSV and the
plot the plain run writes, byte for byte: the density sweeps, and the open
road's (alpha, beta) grid and its phase diagram.  Skipped (exit 77) when jamscope
was built without MPI.

usage: test_mpi.py JAMSCOPE MPI_BUILT [MPIRUN]
"""
import os
import subprocess
import sys
import tempfile

if sys.argv[2] != 'yes' or len(sys.argv) < 4:
    print('jamscope was built without MPI (-Dmpi=enabled): skipped')
    sys.exit(77)
J, MPIRUN = os.path.abspath(sys.argv[1]), sys.argv[3]
A = ['sweep', '-N', '3000', '--densities', '0.02:0.98:0.04', '--seeds', '3', '--tracer']
flags = ['--oversubscribe'] + (['--allow-run-as-root'] if os.geteuid() == 0 else [])
bad = 0
with tempfile.TemporaryDirectory() as d:
    os.chdir(d)
    # The random model too: its numbers do not depend on the ranks.
    R = ['sweep', '--model', 'nasch', '-N', '2000', '--densities', '0.05:0.65:0.1', '--seeds',
         '3', '-T', '400', '--tracer']
    # The open road's (alpha, beta) grid, its points shared by the ranks.
    O = ['sweep', '--lattice', 'open', '-N', '200', '--model', 'nasch', '--vmax', '1', '--p',
         '0.25', '--alpha', '0.1:1:0.15', '--beta', '0.1:1:0.3', '--seeds', '3', '--steps',
         '2000']
    for name, args in (('det', A), ('rand', R), ('open', O)):
        subprocess.run([J] + args + ['-o', f'plain-{name}.csv'], check=True)
        subprocess.run([J] + args + ['-o', f'plain-{name}.svg'], check=True)
        for n in (1, 2, 3):
            for ext in ('csv', 'svg') if n == 3 else ('csv',):
                out = f'mpi{n}-{name}.{ext}'
                p = subprocess.run([MPIRUN] + flags + ['-n', str(n), J] + args + ['-o', out],
                                   capture_output=True, text=True)
                same = p.returncode == 0 and \
                    open(out, 'rb').read() == open(f'plain-{name}.{ext}', 'rb').read()
                print(('ok  ' if same else 'FAIL') + f' mpirun -n {n}: {out} is the plain run\'s')
                if not same:
                    print(p.stdout, p.stderr)
                    bad += 1
    left = sorted(f for f in os.listdir('.') if 'partial' in f or '.tmp.' in f)
    if left:
        print('FAIL files left:', left)
        bad += 1
sys.exit(1 if bad else 0)
