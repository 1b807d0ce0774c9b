#!/usr/bin/env python3
"""Sweeps in parts: shards merged equal the unsharded sweep byte for byte;
a missing, repeated, mismatched or unfinished shard is refused (exit 2,
naming it); a sweep killed mid-way and run again resumes from its finished
rows (and redoes a torn one) and ends with the same CSV.

usage: test_sweep_parts.py JAMSCOPE
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

J = os.path.abspath(sys.argv[1])
fails = []


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        fails.append(what)


def run(*args, code=0):
    p = subprocess.run([J] + list(args), capture_output=True, text=True)
    if p.returncode != code:
        print(p.stdout, p.stderr)
    return p


with tempfile.TemporaryDirectory() as d:
    os.chdir(d)
    A = ['-N', '300', '--densities', '0.05:0.95:0.05', '--seeds', '3', '--tracer']
    run('sweep', *A, '-o', 'all.csv')
    whole = open('all.csv').read()
    for n in (1, 2, 3, 7):
        for i in range(1, n + 1):
            run('sweep', *A, '--shard', f'{i}/{n}', '-o', f'p{n}-{i}.csv')
        run('sweep', '--merge', *[f'p{n}-{i}.csv' for i in range(1, n + 1)], '-o', f'm{n}.csv')
        check(open(f'm{n}.csv').read() == whole, f'{n} shards merged are the unsharded CSV')
    run('sweep', '--merge', 'p3-3.csv', 'p3-1.csv', 'p3-2.csv', '-o', 'any-order.csv')
    check(open('any-order.csv').read() == whole, 'the order of the shard files does not matter')

    def refused(args, msg, name):
        p = run('sweep', '--merge', *args, '-o', 'bad.csv', code=2)
        check(p.returncode == 2 and re.search(msg, p.stderr) and not os.path.exists('bad.csv'),
              f'{name}: exit 2, "{msg}", no output ({p.returncode}: {p.stderr.strip()})')

    refused(['p3-1.csv', 'p3-3.csv'], r'shard 2/3 is missing', 'a missing shard')
    refused(['p3-1.csv', 'p3-2.csv', 'p3-2.csv', 'p3-3.csv'],
            r'p3-2.csv: shard 2/3 is given twice', 'a repeated shard')
    run('sweep', '-N', '301', *A[2:], '--shard', '2/3', '-o', 'other.csv')
    refused(['p3-1.csv', 'other.csv', 'p3-3.csv'], r'other.csv: a shard of another sweep',
            'a shard of another sweep')
    refused(['p3-1.csv', 'p2-2.csv', 'p3-3.csv'], r'p2-2.csv: one of 2 shards, and p3-1.csv one of 3',
            'a shard of another split')
    text = open('p3-2.csv').read()
    open('cut.csv', 'w').write(text[:-5])
    refused(['p3-1.csv', 'cut.csv', 'p3-3.csv'], r'cut.csv: its last row is cut short',
            'an unfinished shard')
    open('short.csv', 'w').write(''.join(text.splitlines(True)[:-1]))
    refused(['p3-1.csv', 'short.csv', 'p3-3.csv'], r'short.csv: holds \d+ rows, shard 2/3 has',
            'a shard with a row missing')
    refused(['all.csv'], r'all.csv: not a shard', 'a plain sweep CSV')

    # Resuming: big enough rings that the sweep can be stopped half-way.
    B = ['-N', '30000', '--densities', '0.02:0.98:0.02', '--seeds', '1', '--threads', '2']
    run('sweep', *B, '-o', 'ref.csv')
    p = subprocess.Popen([J, 'sweep'] + B + ['-o', 'r.csv'], stdout=subprocess.DEVNULL)
    rows = 0
    for _ in range(3000):
        time.sleep(0.01)
        if os.path.exists('r.csv.partial'):
            rows = open('r.csv.partial').read().count('\n') - 1
            if rows >= 4:
                break
    p.send_signal(signal.SIGTERM)
    p.wait()
    done = open('r.csv.partial').read().count('\n') - 1 if os.path.exists('r.csv.partial') else 0
    check(p.returncode in (143, -15) and done >= 4 and not os.path.exists('r.csv'),
          f'killed half-way: exit {p.returncode}, {done} rows in r.csv.partial, no r.csv')
    # A torn row, as a kill in the middle of a write leaves.
    with open('r.csv.partial', 'a') as f:
        f.write('48\t0.98,1,0.02')
    r = run('sweep', *B, '-o', 'r.csv')
    m = re.search(r'resumed (\d+) of (\d+) points', r.stdout)
    check(m is not None and int(m.group(1)) == done and int(m.group(2)) == 49,
          f'the restart resumes the {done} finished rows and redoes the torn one ({r.stdout.strip()})')
    check(open('r.csv').read() == open('ref.csv').read() and not os.path.exists('r.csv.partial'),
          'the resumed sweep ends with the uninterrupted CSV, and no partial file')
    # A shard resumes too, and its CSV still holds all its rows.
    lines = open('p3-2.csv').read().splitlines()
    sweep_line = lines[0].replace('# jamscope sweep shard 2/3: ', '# jamscope sweep partial: shard 2/3 ')
    with open('again.csv.partial', 'w') as f:
        f.write(sweep_line + '\n')
        for r, row in enumerate(lines[2:6]):
            f.write(f'{3 * r + 1}\t{row}\n')
    p = run('sweep', *A, '--shard', '2/3', '-o', 'again.csv')
    check('resumed 4 of' in p.stdout and open('again.csv').read() == open('p3-2.csv').read(),
          f'a resumed shard writes the same CSV ({p.stdout.strip()})')
    # A partial file of another sweep is not taken for this one's.
    open('x.csv.partial', 'w').write('# jamscope sweep partial: model=slow N=1\n0\t1,2,3\n')
    p = run('sweep', *A, '-o', 'x.csv', code=2)
    check(p.returncode == 2 and 'x.csv.partial: left by a different sweep' in p.stderr,
          'a partial file of another sweep is refused')

    # The random model: its points sharded, merged and resumed are one run's
    # (the generator is a function of the seed, step and site alone).
    R = ['--model', 'nasch', '--vmax', '4', '--p', '0.3', '-N', '400', '--densities',
         '0.05:0.65:0.1', '--seeds', '3', '-T', '300', '--tracer']
    run('sweep', *R, '-o', 'rand.csv')
    whole = open('rand.csv').read()
    for n in (2, 5):
        for i in range(1, n + 1):
            run('sweep', *R, '--shard', f'{i}/{n}', '-o', f'r{n}-{i}.csv')
        run('sweep', '--merge', *[f'r{n}-{i}.csv' for i in range(n, 0, -1)], '-o', f'rm{n}.csv')
        check(open(f'rm{n}.csv').read() == whole,
              f'random: {n} shards merged are the unsharded CSV')
    run('sweep', '--merge', *[f'r2-{i}.csv' for i in (1, 2)], '-o', 'rm2.svg')
    run('sweep', *R, '-o', 'rand.svg')
    check(open('rm2.svg').read() == open('rand.svg').read(), 'random: the merged plot is the plot')
    run('sweep', *R[:5], '0.4', *R[6:], '--shard', '2/2', '-o', 'rother.csv')
    refused(['r2-1.csv', 'rother.csv'], r'rother.csv: a shard of another sweep',
            'random: a shard with another p')
    lines = open('r5-3.csv').read().splitlines()
    with open('rres.csv.partial', 'w') as f:
        f.write(lines[0].replace('# jamscope sweep shard 3/5: ',
                                 '# jamscope sweep partial: shard 3/5 ') + '\n')
        for r, row in enumerate(lines[2:4]):
            f.write(f'{5 * r + 2}\t{row}\n')
        f.write('12\t0.25,1,2.0')  # torn
    p = run('sweep', *R, '--shard', '3/5', '-o', 'rres.csv')
    check('resumed 2 of' in p.stdout and open('rres.csv').read() == open('r5-3.csv').read(),
          f'random: a resumed shard writes the same CSV ({p.stdout.strip()})')

sys.exit(1 if fails else 0)
