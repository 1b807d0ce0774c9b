#!/usr/bin/env python3
"""Figures authors can adapt, decoded: --size gives the PDF's page size and
the PNG's pixels at --dpi, whose pHYs chunk says the same; --title,
--no-title, --xlabel, --ylabel, --font-size reach the PDF's text; every
word of every figure (plots and diagram --axes, up to a million sites)
lies inside its page (pdftotext -bbox); large site numbers read in SI
multiples with the right values; the tracer plot and a figure's tracers
are named forward and backward; plot --from a sweep's CSV (merged shards
too) is the figure of the same sweep byte for byte; bad values exit 2.

    test_figure_options.py JAMSCOPE
"""
import os
import re
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

JAM = sys.argv[1]
problems = []


def expect(ok, what):
    if not ok:
        problems.append(what)


def run(*args, code=0):
    r = subprocess.run([JAM, *map(str, args)], capture_output=True, text=True)
    expect(r.returncode == code, f"{' '.join(map(str, args))}: exit {r.returncode} "
           f"(expected {code}): {r.stderr.strip()}")
    return r


def page_size(pdf):
    info = subprocess.run(["pdfinfo", pdf], capture_output=True, text=True).stdout
    m = re.search(r"Page size:\s+([\d.]+) x ([\d.]+) pts", info)
    return (float(m[1]), float(m[2])) if m else None


def words(pdf):
    """(text, xMin, yMin, xMax, yMax) of every word, and the page size."""
    xml = subprocess.run(["pdftotext", "-bbox", pdf, "-"], capture_output=True,
                         text=True).stdout
    root = ET.fromstring(re.sub(r'xmlns="[^"]+"', "", xml, count=1))
    page = next(root.iter("page"))
    out = [(w.text, *(float(w.get(k)) for k in ("xMin", "yMin", "xMax", "yMax")))
           for w in page.iter("word")]
    return out, float(page.get("width")), float(page.get("height"))


def all_inside(pdf, what):
    ws, pw, ph = words(pdf)
    bad = [w for w in ws if w[1] < 0 or w[2] < 0 or w[3] > pw or w[4] > ph]
    expect(ws and not bad, f"{what}: words outside the {pw} x {ph} page: {bad[:3]}")
    return ws


def png_info(path):
    """(width, height, pHYs (x, y, unit) or None)."""
    data = open(path, "rb").read()
    pos, w, h, phys = 8, None, None, None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif kind == b"pHYs":
            phys = struct.unpack(">IIB", body)
        pos += 12 + n
    return w, h, phys


with tempfile.TemporaryDirectory() as d:
    p = lambda name: os.path.join(d, name)  # noqa: E731

    # The default: one column, 300 dpi written into the PNG.
    run("plot", "fundamental", "-N", "100", "--seeds", "1", "-o", p("f.png"))
    w, h, phys = png_info(p("f.png"))
    expect((w, h) == (1025, 780), f"default PNG {w}x{h}")
    expect(phys == (11811, 11811, 1), f"default pHYs {phys} (300 dpi = 11811 px/m)")

    # --size in inches, centimetres and points; --dpi.
    for size, want in (("7x3in", (504, 216)), ("8.6x6cm", (243.8, 170.1)),
                       ("300x200pt", (300, 200)), ("5in", (360, 273.7))):
        run("plot", "fundamental", "-N", "100", "--seeds", "1", "--size", size, "-o", p("s.pdf"))
        got = page_size(p("s.pdf"))
        expect(got and abs(got[0] - want[0]) < 0.5 and abs(got[1] - want[1]) < 0.5,
               f"--size {size}: page {got}, expected {want}")
        all_inside(p("s.pdf"), f"plot --size {size}")
    run("plot", "tracer", "-N", "100", "--seeds", "1", "--size", "4x3in", "--dpi", "150",
        "-o", p("t.png"))
    w, h, phys = png_info(p("t.png"))
    expect((w, h) == (600, 450) and phys == (5906, 5906, 1), f"4x3in at 150 dpi: {w}x{h} {phys}")

    # The text: title, no title, labels, font size.
    run("plot", "fundamental", "-N", "100", "--seeds", "1", "--title", "Verkehr: ρ → v",
        "--xlabel", "Dichte ρ", "--ylabel", "Geschwindigkeit", "-o", p("t.pdf"))
    text = subprocess.run(["pdftotext", p("t.pdf"), "-"], capture_output=True, text=True).stdout
    for want in ("Verkehr: ρ → v", "Dichte ρ", "Geschwindigkeit"):
        expect(want in text, f"--title/--xlabel/--ylabel: {want!r} not in the PDF")
    expect("fundamental diagram" not in text, "--title did not replace the title")
    run("plot", "fundamental", "-N", "100", "--seeds", "1", "--no-title", "-o", p("n.pdf"))
    text = subprocess.run(["pdftotext", p("n.pdf"), "-"], capture_output=True, text=True).stdout
    expect("fundamental diagram" not in text and "density ρ" in text, "--no-title")
    heights = {}
    for pt in (7.5, 12):
        run("plot", "fundamental", "-N", "100", "--seeds", "1", "--font-size", pt,
            "--size", "6x4in", "-o", p(f"font{pt}.pdf"))
        ws = all_inside(p(f"font{pt}.pdf"), f"--font-size {pt}")
        dens = [w for w in ws if w[0] == "density"]
        heights[pt] = dens[0][4] - dens[0][2] if dens else 0
    expect(heights[12] > heights[7.5] * 1.4, f"--font-size: label heights {heights}")

    # The tracer plot names its lines and its band as the theorem says.
    run("plot", "tracer", "-N", "100", "--seeds", "1", "-o", p("tr.pdf"))
    text = subprocess.run(["pdftotext", p("tr.pdf"), "-"], capture_output=True, text=True).stdout
    for want in ("forward tracer", "backward tracer", "depends on X", "N = 8 examples",
                 "ρ ≤ 1/2", "max(1, 1/ρ − 1)"):
        expect(want in text, f"tracer plot: {want!r} not in its legend")
    all_inside(p("tr.pdf"), "plot tracer")

    # diagram --axes: every label inside, and large sites in SI multiples
    # with the right values.
    for n, last in ((10000, "10k"), (1000000, "1M")):
        run("diagram", "--axes", "--init", "random:rho=0.4,seed=1", "-N", n, "--steps", 100,
            "-o", p(f"d{n}.pdf"))
        ws = all_inside(p(f"d{n}.pdf"), f"diagram --axes -N {n}")
        ticks = [w[0] for w in ws if re.fullmatch(r"\d+[kM]?", w[0]) and w[2] > 60]
        expect(ticks and ticks[-1] == last, f"-N {n}: the last site label is "
               f"{ticks[-1] if ticks else None}, expected {last}")
    run("diagram", "--axes", "--init", "random:rho=0.3,seed=2", "-N", 60, "--steps", 40,
        "--tracer", "forward@3", "--tracer", "backward@10", "--size", "12x10cm",
        "--title", "two tracers", "-o", p("dt.pdf"))
    text = subprocess.run(["pdftotext", p("dt.pdf"), "-"], capture_output=True, text=True).stdout
    for want in ("forward tracer", "backward tracer", "two tracers"):
        expect(want in text, f"diagram legend: {want!r} missing")
    got = page_size(p("dt.pdf"))
    expect(got and abs(got[0] - 340.2) < 0.5 and abs(got[1] - 283.5) < 0.5,
           f"diagram --size 12x10cm: {got}")
    all_inside(p("dt.pdf"), "diagram with tracers")

    # plot --from: a sweep's CSV (and merged shards) plotted again is the
    # figure the plot draws from its own sweep of the same points, byte for
    # byte.
    run("sweep", "-N", 1000, "--densities", "0.02:0.98:0.02", "--seeds", 5, "-o", p("fd.csv"))
    run("plot", "fundamental", "--from", p("fd.csv"), "-o", p("from.png"))
    run("plot", "fundamental", "-o", p("own.png"))
    expect(open(p("from.png"), "rb").read() == open(p("own.png"), "rb").read(),
           "plot fundamental --from its sweep's CSV differs from plot fundamental")
    for i in (1, 2):
        run("sweep", "-N", 1000, "--densities", "0.05:0.95:0.025", "--seeds", 5, "--tracer",
            "--shard", f"{i}/2", "-o", p(f"part{i}.csv"))
    run("sweep", "--merge", p("part1.csv"), p("part2.csv"), "-o", p("merged.csv"))
    run("plot", "tracer", "--from", p("merged.csv"), "--title", "merged", "-o", p("tm.png"))
    run("plot", "tracer", "--title", "merged", "-o", p("to.png"))
    expect(open(p("tm.png"), "rb").read() == open(p("to.png"), "rb").read(),
           "plot tracer --from merged shards differs from plot tracer")
    run("plot", "fundamental", "--from", p("fd.csv"), "--size", "9x6cm", "-o", p("fs.pdf"))
    all_inside(p("fs.pdf"), "plot --from --size")
    run("sweep", "--model", "nasch", "-N", 200, "--densities", "0.1:0.5:0.2", "--seeds", 2,
        "--steps", 200, "-o", p("ns.csv"))
    run("plot", "fundamental", "--from", p("ns.csv"), "-o", p("ns.pdf"))
    text = subprocess.run(["pdftotext", p("ns.pdf"), "-"], capture_output=True, text=True).stdout
    expect("random model" in text and "min(1" not in text,
           "a random sweep's CSV: plotted without the paper's curve")

    # --contrast on an area-averaged diagram: LO:HI is the plain image's
    # shares stretched (a reference computed here from its decoded greys);
    # auto spans nearly the whole range; the figure gets a colour bar.
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from png_decode import png_pixels
    base = ["diagram", "--init", "random:rho=0.4,seed=1", "-N", 20000, "--steps", 4000,
            "--width", 200, "--height", 200]
    run(*base, "-o", p("plain.png"))
    run(*base, "--contrast", "0.3:0.5", "-o", p("lohi.png"))
    run(*base, "--contrast", "auto", "-o", p("auto.png"))
    _, _, plain = png_pixels(p("plain.png"))
    _, _, lohi = png_pixels(p("lohi.png"))
    _, _, auto = png_pixels(p("auto.png"))
    worst = 0
    for y in range(0, 200, 7):
        for x in range(0, 200, 7):
            share = 1 - plain[y][x][0] / 255
            t = min(1, max(0, (share - 0.3) / 0.2))
            worst = max(worst, abs(lohi[y][x][0] - 255 * (1 - t)))
    expect(worst <= 3, f"--contrast 0.3:0.5: a grey {worst} off the stretched plain one")
    greys = [px[0] for row in auto for px in row]
    plain_greys = [px[0] for row in plain for px in row]
    expect(max(plain_greys) - min(plain_greys) < 120 and min(greys) < 20 and max(greys) > 235,
           f"--contrast auto: plain {min(plain_greys)}..{max(plain_greys)}, "
           f"stretched {min(greys)}..{max(greys)}")
    run(*base[:-4], "--axes", "--contrast", "auto", "-o", p("bar.pdf"))
    text = subprocess.run(["pdftotext", p("bar.pdf"), "-"], capture_output=True, text=True).stdout
    expect("occupied share" in text and "particle" not in text,
           "an averaged figure has a colour bar (and no 'particle' swatch)")
    all_inside(p("bar.pdf"), "the figure with a colour bar")

    # Bad values: exit 2, one line, nothing written.
    for args in (["plot", "fundamental", "--size", "0x0", "-o", p("x.png")],
                 ["plot", "fundamental", "--size", "3furlong", "-o", p("x.png")],
                 ["plot", "fundamental", "--palette", "rainbow", "-o", p("x.png")],
                 ["plot", "fundamental", "--dpi", "10", "-o", p("x.png")],
                 ["plot", "fundamental", "--font-size", "99", "-o", p("x.png")],
                 ["diagram", "--init", "0101", "--title", "t", "-o", p("x.png")],
                 ["plot", "variational", "--from", p("fd.csv"), "-o", p("x.png")],
                 ["plot", "tracer", "--from", p("fd.csv"), "-o", p("x.png")],
                 ["plot", "fundamental", "--from", p("missing.csv"), "-o", p("x.png")],
                 ["plot", "fundamental", "--from", p("own.png"), "-o", p("x.png")],
                 ["diagram", "--init", "0101", "--contrast", "0.5:0.2", "-o", p("x.png")],
                 ["diagram", "--init", "0101", "--contrast", "bright", "-o", p("x.png")]):
        r = run(*args, code=2)
        expect(r.stderr.startswith("jamscope: ") and r.stderr.count("\n") == 1,
               f"{args}: {r.stderr!r}")
    expect(not os.path.exists(p("x.png")), "a refused figure was written")

for pr in problems:
    print(pr)
print(f"{len(problems)} problems")
sys.exit(1 if problems else 0)
