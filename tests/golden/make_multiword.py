#!/usr/bin/env python3
"""Writes the multi-word goldens: the paper's rules on rings of several
hundred sites (many 64-bit words, every word boundary and the wrap), on a
window of the unbounded line, and on a road, computed here site by site
from the paper's words with no code of jamscope's, in `jamscope print`'s
format.  tests/test_goldens.py runs jamscope on the same inputs and wants
these files byte for byte.

How they were made: `python3 tests/golden/make_multiword.py` (any Python
3, standard library only); the initial configurations come from Python's
random.Random with the seeds below, written into the files' commands as
literals, so jamscope reads exactly the sites this script used.

  slow (section 2):   a particle moves one site right iff that site is empty
  dual:               T*Y = (T Y*)*, the complement's slow step complemented
  speedy (section 4): a particle moves right over every empty site ahead,
                      to the site just behind the next particle
  line (section 3):   the slow rule on Z; outside the literal all is empty
  road2d (section 5): forward if (x+1, y) is empty; else left to (x, y+1)
                      if (x, y+1) and (x-1, y+1) are empty; else right to
                      (x, y-1) if (x, y-1) and (x-1, y-1) are empty and
                      (x, y-2) holds no particle; else stay; rows outside
                      0..K-1 full (DESIGN.md's reading of the words)
"""
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def slow(x):
    n = len(x)
    return [1 if (x[i] and x[(i + 1) % n]) or (not x[i] and x[(i - 1) % n]) else 0
            for i in range(n)]


def dual(x):
    return [1 - v for v in slow([1 - v for v in x])]


def speedy(x):
    n, y = len(x), [0] * len(x)
    cars = [i for i in range(n) if x[i]]
    for k, i in enumerate(cars):
        nxt = cars[(k + 1) % len(cars)]
        y[(nxt - 1) % n if len(cars) > 1 else (i - 1) % n] = 1
    return y


def road(rows):
    k, n = len(rows), len(rows[0])

    def at(x, y):
        return 1 if y < 0 or y >= k else rows[y][x % n]

    new = [[0] * n for _ in range(k)]
    for y in range(k):
        for x in range(n):
            if not rows[y][x]:
                continue
            if not at(x + 1, y):
                new[y][(x + 1) % n] = 1
            elif not at(x, y + 1) and not at(x - 1, y + 1):
                new[y + 1][x] = 1
            elif not at(x, y - 1) and not at(x - 1, y - 1) and not at(x, y - 2):
                new[y - 1][x] = 1
            else:
                new[y][x] = 1
    return new


def text(x):
    return ''.join(map(str, x))


def write(name, args, lines):
    with open(os.path.join(HERE, name + '.txt'), 'w') as f:
        f.writelines(lines)
    return f"{name} {' '.join(args)}\n"


def ring_case(name, rule, n, density, seed, steps, extra=()):
    rnd = random.Random(seed)
    x0 = [1 if rnd.random() < density else 0 for _ in range(n)]
    x, lines = x0, []
    for t in range(steps + 1):
        lines.append(f'{text(x)}  t={t}\n')
        x = rule(x)
    model = 'speedy' if rule is speedy else 'slow'
    return write(name, ['print', '--model', model, *extra, '--init', text(x0), '--steps',
                        str(steps)], lines)


def line_case(name, width, at, first, last, seed, steps):
    rnd = random.Random(seed)
    lit = [1 if rnd.random() < 0.55 else 0 for _ in range(width)]
    # Sites first - steps - 1 .. last + steps + 1 hold every site the window
    # can feel; the segment's own ends are empty and stay far away.
    lo, hi = first - steps - 2, last + steps + 2
    x = [0] * (hi - lo + 1)
    for i, v in enumerate(lit):
        if lo <= at + i <= hi:
            x[at + i - lo] = v
    lines = []
    for t in range(steps + 1):
        lines.append(f'{text(x[first - lo:last - lo + 1])}  t={t}\n')
        x = [0] + slow(x)[1:-1] + [0]  # no wrap: the ends are beyond the cone
    return write(name, ['print', '--lattice', 'line', '--window', f'{first}:{last}', '--init',
                        f'{text(lit)}@{at}', '--steps', str(steps)], lines)


def road_case(name, n, k, density, seed, steps):
    rnd = random.Random(seed)
    rows = [[1 if rnd.random() < density else 0 for _ in range(n)] for _ in range(k)]
    init = '/'.join(text(r) for r in rows)
    lines = []
    for t in range(steps + 1):
        lines.append(f"{'/'.join(text(r) for r in rows)}  t={t}\n")
        rows = road(rows)
    return write(name, ['print', '--model', 'road2d', '--init', init, '--steps', str(steps)],
                 lines)


def main():
    manifest = [
        ring_case('multiword-slow-300', slow, 300, 0.45, 1, 40),
        ring_case('multiword-slow-dense-257', slow, 257, 0.62, 2, 40),
        ring_case('multiword-dual-200', dual, 200, 0.5, 3, 30, ['--dual']),
        ring_case('multiword-speedy-256', speedy, 256, 0.3, 4, 30),
        ring_case('multiword-speedy-321', speedy, 321, 0.7, 5, 30),
        line_case('multiword-line', 220, -60, -150, 249, 6, 60),
        road_case('multiword-road', 150, 3, 0.4, 7, 25),
    ]
    with open(os.path.join(HERE, 'multiword.list'), 'w') as f:
        f.write('# name, then the jamscope arguments whose output is name.txt\n')
        f.writelines(manifest)


if __name__ == '__main__':
    main()
