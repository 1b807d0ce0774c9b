#!/usr/bin/env python3
"""The gallery, rendered twice: the renders are byte-identical, every entry
shows what its section of gallery/README.md says (the paper's text blocks,
the cells of the diagrams, the velocities of Theorems 1D-th, 1D-speedy-th
and 2D-th, the tracer speeds of Theorem tr-th), and the images committed
under gallery/images are what the current code renders (decoded pixels).

usage: test_gallery.py JAMSCOPE IMAGE_PIXELS GALLERY_README GOLDEN_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_decode import gif_delays  # noqa: E402

JAMSCOPE, PIXELS, README, GOLDEN = sys.argv[1:5]
IMAGES = os.path.join(os.path.dirname(README), 'images')
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print('FAIL:', what)


def pixels(path):
    """(width, height, [frame bytes]) of a PNG or GIF, RGBA."""
    out = subprocess.run([PIXELS, path], check=True, capture_output=True).stdout
    head, _, data = out.partition(b'\n')
    w, h, n = map(int, head.split())
    size = w * h * 4
    assert len(data) == n * size, path
    return w, h, [data[i * size:(i + 1) * size] for i in range(n)]


def rgb(img, x, y, frame=0):
    w, _, frames = img
    i = 4 * (y * w + x)
    return tuple(frames[frame][i:i + 3])


def summary(path):
    keys = {}
    for line in open(path):
        if line.startswith('# ') and '=' in line:
            k, v = line[2:].rstrip('\n').split('=', 1)
            keys[k] = v
    return keys


def records(path):
    lines = [l.rstrip('\n') for l in open(path) if not l.startswith('#')]
    head = lines[0].split(',')
    return [dict(zip(head, l.split(','))) for l in lines[1:]]


def sh_commands(text):
    """The outputs of the README's commands, in order."""
    outs, block = [], None
    for line in text.splitlines():
        if line.startswith('```'):
            block = None if block is not None else line[3:].strip()
            continue
        if block == 'sh' and line.startswith('jamscope '):
            words = line.split()
            outs.append(words[words.index('-o') + 1])
    return outs


def render(dest):
    t = subprocess.run([JAMSCOPE, 'gallery', '-o', dest, README], capture_output=True,
                       text=True)
    if t.returncode != 0:
        print(t.stdout, t.stderr)
        sys.exit(1)
    return t.stdout


text = open(README).read()
outputs = sh_commands(text)
tmp = tempfile.mkdtemp(prefix='jamscope-gallery-')
try:
    a, b = os.path.join(tmp, 'a'), os.path.join(tmp, 'b')
    listing = render(a)
    render(b)
    print(listing.splitlines()[-1])

    # Every command made its file and nothing else (but the gallery's own
    # page, index.html); the two renders agree.
    made = sorted(os.listdir(a))
    check(made == sorted(outputs + ['index.html']),
          'the gallery made exactly its commands\' files and index.html')
    check(sorted(os.listdir(b)) == made, 'both renders made the same files')
    for name in made:
        same = open(os.path.join(a, name), 'rb').read() == open(os.path.join(b, name), 'rb').read()
        check(same, f'{name}: byte-identical in two renders')

    def path(name):
        return os.path.join(a, name)

    # Fig. 1D-ex-fig and 1D-ex-fig-speedy: the text blocks, byte for byte,
    # and every cell of the diagrams (scale 12, grid lines between cells).
    for fig in ('fig-1d-ex-a', 'fig-1d-ex-b', 'fig-1d-ex-speedy-a', 'fig-1d-ex-speedy-b'):
        golden = open(os.path.join(GOLDEN, fig + '.txt')).read()
        check(open(path(fig + '.txt')).read() == golden, f'{fig}.txt is the paper\'s figure')
        rows = [l.split()[0] for l in golden.splitlines()]
        img = pixels(path(fig + '.png'))
        check(img[0] >= 13 * 12 and img[1] >= 8 * 12, f'{fig}.png has 12-pixel cells')
        bad = [(x, t) for t, row in enumerate(rows) for x, c in enumerate(row)
               if (rgb(img, 12 * x + 6, 12 * t + 6) == (0, 0, 0)) != (c == '1')]
        check(not bad, f'{fig}.png: every cell as in the paper (wrong: {bad[:5]})')

    # Theorem 1D-th on the two examples; Theorem 1D-speedy-th: N/m - 1 at
    # every step.
    s = summary(path('fig-1d-ex-a.csv'))
    check((s['transient'], s['period'], s['final_velocity_exact']) == ('5', '13', '1/1'),
          'fig-1d-ex-a: transient 5, period 13, velocity 1')
    s = summary(path('fig-1d-ex-b.csv'))
    check((s['transient'], s['final_velocity_exact']) == ('1', '5/8'),
          'fig-1d-ex-b: transient 1, velocity 5/8')
    for fig, v in (('fig-1d-ex-speedy-a', Fraction(7, 6)), ('fig-1d-ex-speedy-b', Fraction(5, 8))):
        vs = [Fraction(int(r['moves']), int(r['m'])) for r in records(path(fig + '.csv'))]
        check(len(vs) == 8 and all(x == v for x in vs), f'{fig}: velocity {v} at every step')

    # The figures: titles in the PDF's text, an SVG, world lines drawn.
    for pdf, title in (('fig-1d-ex-a.pdf', 'slow, N = 13, m = 6'),
                       ('fig-1d-ex-b.pdf', 'slow, N = 13, m = 8'),
                       ('fig-1d-ex-speedy-a.pdf', 'speedy, N = 13, m = 6'),
                       ('fig-av-speed-den.pdf', 'density')):
        t = subprocess.run(['pdftotext', path(pdf), '-'], capture_output=True, text=True)
        check(t.returncode == 0 and title in t.stdout, f'{pdf} reads "{title}"')
    svg = open(path('fig-1d-ex-a.svg')).read()
    check(svg.startswith('<?xml') and '<svg' in svg, 'fig-1d-ex-a.svg is an SVG')
    with_lines = pixels(path('fig-1d-ex-speedy-a-figure.png'))
    plain = subprocess.run([JAMSCOPE, 'diagram', '--axes', '--model', 'speedy', '--init',
                            '0011011100010', '--steps', '7', '--style', 'flow', '-o',
                            os.path.join(tmp, 'plain.png')], check=True)
    plain = pixels(os.path.join(tmp, 'plain.png'))
    w, h, _ = plain
    diff = [(x, y) for y in range(0, h, 2) for x in range(0, w, 2)
            if rgb(plain, x, y) != rgb(with_lines, x, y)]
    dark = [p for p in diff if max(rgb(with_lines, *p)) < 90]
    check(len(diff) > 500 and len(dark) > len(diff) // 3,
          f'the speedy figure draws dark world lines ({len(dark)} of {len(diff)} changed pixels)')

    # Fig. av-speed-den's sweep: every ring at min(1, N/m - 1) exactly.
    rows = records(path('fig-av-speed-den.csv'))
    wrong = [r for r in rows
             if Fraction(r['velocity_exact']) != min(Fraction(1), Fraction(1000, int(r['m'])) - 1)]
    check(len(rows) == 49 * 5 and not wrong, f'the sweep is on the theory curve ({wrong[:2]})')

    # The dual is the complement of the direct run (T*Y = (T Y*)*).
    flip = str.maketrans('01', '10')
    direct = [l.split()[0] for l in open(path('dual-direct.txt'))]
    dual = [l.split()[0] for l in open(path('dual-dual.txt'))]
    check(len(direct) == 31 and dual == [r.translate(flip) for r in direct],
          'the dual run is the complement of the direct one')

    # The line: velocity 1 below 1/2, within 2/m of 1/rho - 1 above it.
    last = records(path('line-sturmian-0.4.csv'))[-1]
    check(Fraction(int(last['moves']), int(last['m'])) == 1, 'Sturmian 0.4 on the line: velocity 1')
    last = records(path('line-sturmian-0.6.csv'))[-1]
    v, m = Fraction(int(last['moves']), int(last['m'])), int(last['m'])
    check(abs(v - Fraction(2, 3)) <= Fraction(2, m), f'Sturmian 0.6 on the line: velocity {v}')

    # Theorem 2D-th: X_k has period 2 and velocity 1/(2k+1); the random road
    # stays under min(1, 1/rho - 1).
    for k in (1, 2, 3):
        s = summary(path(f'road-xk-{k}.csv'))
        check((s['period'], s['final_velocity_exact']) == ('2', f'1/{2 * k + 1}'),
              f'X_{k}: period 2, velocity 1/{2 * k + 1} ({s["period"]}, {s["final_velocity_exact"]})')
        img = pixels(path(f'road-xk-{k}.png'))
        check(img[0] == (k + 1) * 24 * 6 + 2 * k, f'road-xk-{k}.png: {k + 1} panels of 24 cells')
    rows = records(path('road-random.csv'))
    bound = [r for r in rows[6:]
             if Fraction(r['velocity']) > min(1, 1 / Fraction(r['density']) - 1) + Fraction(1, 10**9)]
    check(not bound and 'lane_left' in rows[0], 'the random road obeys Theorem 2D-th')

    # Theorem tr-th: forward speed 1 below 1/2, backward -max(1, 1/rho - 1);
    # the N = 8 examples: speed 1, and jumps 2, 2, 1 (5/3).
    for name in ('tracer-low.csv', 'tracer-high.csv'):
        s = summary(path(name))
        for k in ('tracer', 'tracer2'):
            if s[k + '_predicted_exact']:
                check(s[k + '_speed_exact'] == s[k + '_predicted_exact'],
                      f'{name}: {k} speed {s[k + "_speed_exact"]} as predicted')
    s = summary(path('tracer-low.csv'))
    check((s['tracer_speed_exact'], s['tracer2_speed_exact']) == ('1/1', '-3/1'),
          'tracers at rho 1/4: speeds 1 and -3')
    check(summary(path('tracer-n8-a.csv'))['tracer_speed_exact'] == '1/1', '01011111: speed 1')
    check(summary(path('tracer-n8-b.csv'))['tracer_speed_exact'] == '5/3', '01111011: speed 5/3')
    s_values = [int(l.split('S=')[1]) for l in open(path('tracer-n8-b.txt'))]
    jumps = [b - a for a, b in zip(s_values, s_values[1:])]
    check(jumps[-3:] in ([2, 2, 1], [2, 1, 2], [1, 2, 2]) and sum(jumps[-3:]) == 5,
          f'01111011: periodic jumps 2, 2, 1 ({jumps})')

    # Random traffic: V = 1 on the exact curve within 4 standard errors (and
    # a few thousandths for the finite rings and runs); spontaneous jams
    # stop cars (free < m); the backward tracer wins at rho = 0.08, the
    # forward one at 0.2.
    import math
    for r in records(path('nasch-v1-exact.csv')):
        rho, v, se = float(r['rho']), float(r['velocity']), float(r['velocity_se'])
        exact = (1 - math.sqrt(1 - 4 * (1 - 32768 / 65536) * rho * (1 - rho))) / 2 / rho
        check(abs(v - exact) <= 4 * se + 0.003, f'nasch V=1 at rho={rho}: {v} +- {se}, exact {exact}')
    rows = records(path('nasch-jams.csv'))
    check(len(rows) == 601 and any(int(r['free']) < int(r['m']) - 10 for r in rows[300:]),
          'nasch-jams: cars stand in jams')
    speeds = {round(float(r['rho']), 2): (float(r['tracer_forward']), -float(r['tracer_backward']))
              for r in records(path('nasch-tracer.csv'))}
    check(speeds[0.08][1] > speeds[0.08][0] and speeds[0.2][0] > speeds[0.2][1],
          f'nasch tracers: against the flow wins at 0.08, with it at 0.2 ({speeds[0.08]}, '
          f'{speeds[0.2]})')

    # The talk GIFs: every image of the animation, looping, in colour, and
    # a second's pause on the last (one more, unchanged image).
    for name, frames, size in (('talk-jam-dissolving.gif', 30 * 2 + 1, (400, 400)),
                               ('talk-road.gif', 40 * 2 + 1, (640, 180)),
                               ('talk-against-the-flow.gif', 40 * 2 + 1, (640, 120)),
                               ('talk-nasch.gif', 60 * 2 + 1, (400, 400))):
        w, h, fr = pixels(path(name))
        colours = {fr[len(fr) // 2][i:i + 3] for i in range(0, len(fr[0]), 4 * 7)}
        delays = gif_delays(path(name))
        check((w, h) == size and len(delays) == frames + 1 and len(colours) > 4 and
              delays[-1] == 100 and set(delays[:-1]) == {4},
              f'{name}: {frames} images of {size[0]}x{size[1]}, 4/100 s each, then 1 s '
              f'({len(delays)} images, {w}x{h}, delays {sorted(set(delays))})')
        check(b'NETSCAPE2.0' in open(path(name), 'rb').read(), f'{name} loops')

    # The committed images are what the code renders now.
    shown = re.findall(r'\]\(images/([^)]+)\)', text)
    check(len(shown) >= 20, f'the README shows the gallery ({len(shown)} images)')
    for name in shown:
        committed = os.path.join(IMAGES, name)
        if not os.path.exists(committed):
            check(False, f'images/{name} is committed')
            continue
        if name.endswith('.mp4'):  # a video: equal bytes (the writer is deterministic)
            check(open(committed, 'rb').read() == open(path(name), 'rb').read(),
                  f'images/{name} is current (run: meson compile -C build gallery)')
            continue
        check(pixels(committed) == pixels(path(name)),
              f'images/{name} is current (run: meson compile -C build gallery)')
    # The committed reports are what the code writes now, byte for byte.
    for report in ('report.pdf', 'report.html'):
        check(f']({report})' in text, f'the gallery links {report}')
        committed = os.path.join(os.path.dirname(README), report)
        check(os.path.exists(committed) and open(committed, 'rb').read() ==
              open(path(report), 'rb').read(),
              f'{report} is current (run: build/jamscope report -o gallery/{report})')
    # And its web page (tests/test_web.py opens it in a browser).
    check(os.path.exists(path('index.html')), 'the gallery writes index.html')
    # The top-level README shows some of them.
    top = open(os.path.join(os.path.dirname(README), '..', 'README.md')).read()
    top_shown = re.findall(r'\]\(gallery/images/([^)]+)\)', top)
    check(len(top_shown) >= 4 and set(top_shown) <= set(shown),
          f'the top README shows committed gallery images ({top_shown})')
finally:
    shutil.rmtree(tmp)

if failures:
    print(f'{len(failures)} failed')
    sys.exit(1)
print('gallery: all checks passed')
