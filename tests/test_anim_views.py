#!/usr/bin/env python3
"""Readable views of big rings, decoded from the PNG frames: --lines L
draws L road bands; --span S --follow jam centres the view on the jam, so
the cars along a band are the jam's (counted from the pixels: m - 1
blocked red ones and the free one at its head blue, against the init
spec); --follow tracer keeps the tracer in the middle; cars are longer
than they are wide; an open road's ramp and bottleneck are marked at
their sites; bad combinations exit 2.

    test_anim_views.py JAMSCOPE
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_decode import png_pixels  # noqa: E402

JAM = sys.argv[1]
problems = []


def expect(ok, what):
    if not ok:
        problems.append(what)


def run(*args, code=0):
    r = subprocess.run([JAM, "animate", *map(str, args)], capture_output=True, text=True)
    expect(r.returncode == code, f"animate {args}: exit {r.returncode}: {r.stderr.strip()}")
    return r


def asphalt(p):
    return 60 < p[0] < 110 and abs(p[0] - p[2]) < 20


def red(p):
    return p[0] > 150 and p[1] < 70 and p[2] < 70


def blue(p):
    return p[2] > 120 and p[0] < 90


def runs(row, test):
    """The runs of consecutive pixels passing `test`, as (start, length)."""
    out, start = [], None
    for i, p in enumerate(row + [(255, 255, 255)]):
        if test(p) and start is None:
            start = i
        elif not test(p) and start is not None:
            out.append((start, i - start))
            start = None
    return out


with tempfile.TemporaryDirectory() as d:
    frame = os.path.join(d, "f%03d.png")
    first = os.path.join(d, "f000.png")

    # Four lines of a 400-site ring: four road bands down the middle column.
    run("--init", "random:rho=0.3,seed=1", "-N", 400, "--steps", 0, "--size", "800x400",
        "--lines", 4, "-o", frame)
    w, h, px = png_pixels(first)
    column = [px[y][w // 2] for y in range(h)]
    road = runs(column, lambda p: asphalt(p) or red(p) or blue(p))
    expect(len(road) == 4, f"--lines 4: {len(road)} road bands down the middle ({road})")

    # A jam of 20 cars at sites 1000..1019 of 3000, viewed 60 sites wide
    # round it: along the band, 19 blocked cars and the free one in front.
    run("--init", "jam:m=20,at=1000", "-N", 3000, "--steps", 0, "--size", "960x200",
        "--span", 60, "--follow", "jam", "-o", frame)
    w, h, px = png_pixels(first)
    col = [px[y][w // 2] for y in range(h)]
    band = runs(col, lambda p: asphalt(p) or red(p) or blue(p))
    expect(len(band) == 1, f"--span: one band ({band})")
    if band:
        y = band[0][0] + band[0][1] // 2
        row = px[y]
        reds, blues = runs(row, red), runs(row, blue)
        expect(len(reds) == 19 and len(blues) == 1,
               f"--follow jam: {len(reds)} blocked and {len(blues)} free cars in view, "
               "expected the jam's 19 and 1")
        if reds and blues:
            expect(blues[0][0] > reds[-1][0], "the free car is the jam's head, on its right")
            middle = (reds[0][0] + blues[0][0] + blues[0][1]) / 2
            expect(abs(middle - w / 2) < w / 10, f"the jam is not in the middle ({middle})")
            length = reds[0][1]
            wide = runs([px[yy][reds[0][0] + length // 2] for yy in range(h)], red)
            expect(wide and length > 1.5 * wide[0][1],
                   f"cars in proportion: {length} px long, {wide[0][1] if wide else 0} wide")

    # A tracer followed: its marker stays in the middle third for 8 steps.
    run("--init", "random:rho=0.6,seed=5", "-N", 2000, "--steps", 8, "--substeps", 1,
        "--size", "960x160", "--span", 80, "--follow", "tracer", "--tracer", "backward@500",
        "-o", frame)
    for t in (0, 4, 8):
        w, h, px = png_pixels(os.path.join(d, f"f{t:03d}.png"))
        orange = [x for y in range(h) for x in range(w)
                  if px[y][x][0] > 200 and 100 < px[y][x][1] < 160 and px[y][x][2] < 60]
        at = sum(orange) / len(orange) if orange else -1
        expect(w / 3 < at < 2 * w / 3, f"--follow tracer, t={t}: the tracer at x = {at:.0f} "
               f"of {w}")

    # An open road's on-ramp and bottleneck, marked under the strip: an
    # amber bar at the ramp's site, a purple one along the zone's sites.
    run("--lattice", "open", "--model", "nasch", "--alpha", 1, "--beta", 1, "--init", "0" * 40,
        "--steps", 0,
        "--size", "800x200", "--ramp", "10:0.5", "--zone", "25:34:vmax=2", "-o", frame)
    w, h, px = png_pixels(first)
    cell = (w - 16) / 40

    def span_of(test):
        xs = [x for y in range(h) for x in range(w) if test(px[y][x])]
        return (min(xs), max(xs)) if xs else (-1, -1)

    amber = span_of(lambda p: p[0] > 200 and 150 < p[1] < 210 and p[2] < 60)
    purple = span_of(lambda p: p[0] > 170 and 90 < p[1] < 150 and p[2] > 130)
    expect(abs((amber[0] + amber[1]) / 2 - (8 + 10.5 * cell)) < cell / 2,
           f"the ramp's mark at x {amber}, site 10 at {8 + 10.5 * cell:.0f}")
    expect(abs(purple[0] - (8 + 25 * cell)) < cell / 2 and
           abs(purple[1] - (8 + 35 * cell)) < cell / 2,
           f"the zone's mark at x {purple}, sites 25..34 at {8 + 25 * cell:.0f}.."
           f"{8 + 35 * cell:.0f}")

    for args in (["--view", "ring", "--lines", 2], ["--follow", "jam"],
                 ["--span", 10, "--follow", "tracer"], ["--lines", 0], ["--follow", "car"]):
        run("--init", "jam:m=5", "-N", 50, *args, "-o", frame, code=2)

    # PNG frames at any --png-level, on one thread or two, are the same
    # pixels (as RGB: the frames are opaque); level 9 makes smaller files.
    road = ["--model", "road2d", "--init", "random:rho=0.3,seed=2", "-N", 40, "-K", 3,
            "--steps", 3, "--substeps", 2, "--size", "320x180"]
    seen = {}
    for tag, args in (("default", []), ("1", ["--png-level", 1]), ("9", ["--png-level", 9]),
                      ("one thread", ["--threads", 1])):
        os.makedirs(os.path.join(d, tag), exist_ok=True)
        run(*road, *args, "-o", os.path.join(d, tag, "f%02d.png"))
        files = sorted(os.listdir(os.path.join(d, tag)))
        seen[tag] = ([png_pixels(os.path.join(d, tag, f)) for f in files],
                     sum(os.path.getsize(os.path.join(d, tag, f)) for f in files))
        with open(os.path.join(d, tag, files[0]), "rb") as f:
            head = f.read(26)
        expect(len(files) == 7 and head[25] == 2,
               f"PNG frames at {tag}: {len(files)} files, colour type {head[25]} (2 is RGB)")
    for tag in ("1", "9", "one thread"):
        expect(seen[tag][0] == seen["default"][0], f"PNG frames at {tag}: other pixels")
    expect(seen["9"][1] < seen["1"][1],
           f"--png-level 9 ({seen['9'][1]} bytes) is not smaller than 1 ({seen['1'][1]})")
    for bad in (0, 10, "x", -1):
        run(*road, "--png-level", bad, "-o", os.path.join(d, "x%02d.png"), code=2)
    run(*road, "--png-level", 5, "-o", os.path.join(d, "x.gif"), code=2)
    expect(not os.path.exists(os.path.join(d, "x.gif")) and
           not os.path.exists(os.path.join(d, "x00.png")), "a refused --png-level wrote")

for pr in problems:
    print(pr)
print(f"{len(problems)} problems")
sys.exit(1 if problems else 0)
