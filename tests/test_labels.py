#!/usr/bin/env python3
"""The labels of figures, read back from the PDF with poppler's pdftotext
-bbox: each word's value and where it stands.  The colour bar of an
area-averaged diagram reads the occupied share rising from the bottom,
evenly stepped within the contrast's range LO..HI (0..1 by default) and
reaching within a step of both ends; in the holes style, which draws
empty places dark, it reads the empty share, 1 - the paper style's label
in each place.  The time axis counts down the page from
the first step, the site axis to the right from the first site (within
a step of the line's window's ends).

usage: test_labels.py JAMSCOPE
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

J = os.path.abspath(sys.argv[1])
fails = []
if not shutil.which('pdftotext'):
    print('SKIP: pdftotext (poppler-utils) is not installed')
    sys.exit(77)


def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        fails.append(what)


WORD = re.compile(r'<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" '
                  r'yMax="([0-9.]+)">([^<]*)</word>')
SI = {'k': 1e3, 'M': 1e6, 'G': 1e9}


def words(pdf):
    text = subprocess.run(['pdftotext', '-bbox', pdf, '-'], capture_output=True, text=True,
                          check=True).stdout
    return [(float(a), float(b), float(c), float(d), w) for a, b, c, d, w in WORD.findall(text)]


def number(w):
    w = w.replace('\u2212', '-')
    m = re.fullmatch(r'(-?[0-9]+(?:\.[0-9]+)?)([kMG]?)', w)
    return float(m.group(1)) * SI.get(m.group(2), 1) if m else None


def columns(ws, edge):
    """Numeric words whose left (edge 0) or right (edge 2) ends line up
    within 1.5 pt: the tick columns, as [(x, [(y, value), ...])]."""
    found = sorted((w[edge], (w[1] + w[3]) / 2, number(w[4])) for w in ws
                   if number(w[4]) is not None)
    cols = []
    for x, y, v in found:
        if cols and x - cols[-1][0] <= 1.5:
            cols[-1][1].append((y, v))
        else:
            cols.append((x, [(y, v)]))
    return [c for c in cols if len(c[1]) >= 3]


def colour_bar(ws):
    """The labels right of the panel, left-aligned: bottom to top."""
    x, col = max(columns(ws, 0))
    return [v for _, v in sorted(col, reverse=True)]


def time_axis(ws):
    """The labels left of the panel, right-aligned: top to bottom."""
    x, col = min(columns(ws, 2))
    return [v for _, v in sorted(col)]


def site_axis(ws):
    """The numbers along the bottom row of labels: left to right."""
    nums = [w for w in ws if number(w[4]) is not None and w[1] > 20]
    bottom = max(w[1] for w in nums)
    return [number(w[4]) for w in sorted(nums) if abs(w[1] - bottom) < 2]


def evenly(vs):
    steps = [b - a for a, b in zip(vs, vs[1:])]
    return all(abs(s - steps[0]) < 1e-9 for s in steps) and steps[0] != 0


with tempfile.TemporaryDirectory() as d:
    os.chdir(d)
    base = ['diagram', '--axes', '--init', 'random:rho=0.4,seed=1', '-N', '20000',
            '--steps', '4000']
    for contrast, lo, hi in (('none', 0.0, 1.0), ('0.2:0.7', 0.2, 0.7),
                             ('0.35:0.45', 0.35, 0.45), ('auto', 0.0, 1.0)):
        bars = {}
        for style in ('paper', 'holes', 'density'):
            out = f'{style}-{contrast}.pdf'
            p = subprocess.run([J, *base, '--style', style, '--contrast', contrast, '-o', out],
                               capture_output=True, text=True)
            if p.returncode != 0:
                check(False, f'{style} {contrast}: exit {p.returncode}: {p.stderr.strip()}')
                continue
            ws = words(out)
            bar = bars[style] = colour_bar(ws)
            title = 'empty' if style == 'holes' else 'occupied'
            shares = [1 - v for v in bar] if style == 'holes' else bar
            check(evenly(shares) and shares[1] > shares[0] and
                  all(lo - 1e-9 <= v <= hi + 1e-9 for v in shares) and
                  (contrast == 'auto' or (shares[0] - lo < shares[1] - shares[0] and
                                          hi - shares[-1] < shares[1] - shares[0])) and
                  any(w[4] == title for w in ws),
                  f'{style}, contrast {contrast}: the colour bar reads {bar} bottom to top '
                  f'("{title} share" over {lo:g}..{hi:g})')
        if 'paper' in bars and 'holes' in bars:
            check(len(bars['holes']) == len(bars['paper']) and
                  all(abs(h - (1 - p)) < 1e-9 for h, p in zip(bars['holes'], bars['paper'])),
                  f'contrast {contrast}: holes labels are 1 - the paper style\'s, in the same '
                  f'places ({bars["holes"]} against {bars["paper"]})')

    # The axes: time down the page from the first step, sites to the right.
    for extra, first_step in (([], 0), (['--start', '500'], 500)):
        p = subprocess.run([J, 'diagram', '--axes', '--init', 'random:rho=0.4,seed=2', '-N',
                            '300', '--steps', '200', *extra, '-o', 'axes.pdf'],
                           capture_output=True, text=True)
        ws = words('axes.pdf')
        time, sites = time_axis(ws), site_axis(ws)
        check(p.returncode == 0 and time[0] == first_step and time[-1] == first_step + 200 and
              evenly(time) and time[1] > time[0] and sites[0] == 0 and sites[-1] == 300 and
              evenly(sites) and sites[1] > sites[0],
              f'axes {extra}: time {time} down the page, sites {sites} to the right')
    p = subprocess.run([J, 'diagram', '--axes', '--lattice', 'line', '--window', '-50:50',
                        '--init', 'jam:m=20,at=-10', '--steps', '40', '-o', 'line.pdf'],
                       capture_output=True, text=True)
    sites = site_axis(words('line.pdf'))
    step = sites[1] - sites[0]
    check(p.returncode == 0 and -50 <= sites[0] < -50 + step and 50 - step < sites[-1] <= 50 and
          0 in sites and evenly(sites),
          f'the line\'s window -50..50: sites {sites}')

print(f'{len(fails)} failed' if fails else 'all passed')
sys.exit(1 if fails else 0)
