#!/usr/bin/env python3
"""Figures and sweeps as users get them: the sweep's CSV equals the theory
where the paper proves it and does not depend on the thread count; every
named plot is written as PDF (one page, its text extractable), SVG (well
formed XML of the right size) and PNG (decoded here: white paper, a dark
axis frame where the layout puts it); the same command gives the same
bytes; bad input is refused."""
import fractions
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import png_decode

jamscope = sys.argv[1]
failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)


def run(*args, code=0):
    p = subprocess.run([jamscope, *args], capture_output=True, text=True)
    if p.returncode != code:
        failures.append(f"{args}: exit {p.returncode}, expected {code}: {p.stderr.strip()}")
    return p


def png_pixels(path):
    """(width, height, pixel(x, y) -> (r, g, b)), decoded by png_decode."""
    w, h, rows = png_decode.png_pixels(path)
    return w, h, lambda x, y: rows[y][x]


with tempfile.TemporaryDirectory() as d:
    # The sweep: v = min(1, N/m - 1) exactly, on every ring (Theorem 1D-th).
    csv1, csv2 = os.path.join(d, "one.csv"), os.path.join(d, "two.csv")
    run("sweep", "-N", "60", "--densities", "0.05:0.95:0.05", "--seeds", "3",
        "--threads", "1", "--tracer", "-o", csv1)
    run("sweep", "-N", "60", "--densities", "0.05:0.95:0.05", "--seeds", "3",
        "--threads", "2", "--tracer", "-o", csv2)
    lines = open(csv1).read().splitlines()
    expect(lines[0] == "rho,seed,velocity,flow,transient,period,tracer_forward,"
           "tracer_backward,m,velocity_exact", f"sweep header {lines[0]}")
    expect(len(lines) == 1 + 19 * 3, f"{len(lines) - 1} sweep rows")
    expect(open(csv1, "rb").read() == open(csv2, "rb").read(), "1 and 2 threads differ")
    for line in lines[1:]:
        f = dict(zip(lines[0].split(","), line.split(",")))
        m, n = int(f["m"]), 60
        want = min(fractions.Fraction(1), fractions.Fraction(n, m) - 1) if m else 0
        expect(fractions.Fraction(f["velocity_exact"]) == want, f"sweep row {line}")
        expect(int(f["transient"]) <= min(m, n - m), f"transient in {line}")
        if m >= 2:
            bw = -max(1, n / m - 1)
            expect(abs(float(f["tracer_backward"]) - bw) < 1e-9, f"backward tracer in {line}")
            if 2 * m <= n:
                expect(float(f["tracer_forward"]) == 1, f"forward tracer in {line}")

    # Every named plot, every format.
    pdftotext, pdfinfo = shutil.which("pdftotext"), shutil.which("pdfinfo")
    texts = {"fundamental": ["fundamental diagram", "density \u03c1", "velocity v", "flow"],
             "tracer": ["against the flow", "tracer speed"],
             "variational": ["variational principle", "time t"],
             "transient": ["Transients", "particles m"]}
    for name, words in texts.items():
        pdf, svg, png = (os.path.join(d, f"{name}.{e}") for e in ("pdf", "svg", "png"))
        for out in (pdf, svg, png):
            run("plot", name, "-N", "120", "--seeds", "2", "-o", out)
        head = open(pdf, "rb").read()
        expect(head.startswith(b"%PDF-") and b"%%EOF" in head[-64:], f"{name}: not a PDF")
        if pdfinfo:
            info = subprocess.run([pdfinfo, pdf], capture_output=True, text=True).stdout
            import re
            expect(re.search(r"^Pages:\s+1$", info, re.M) and "246 x 187 pts" in info,
                   f"{name}: pdfinfo says {info}")
        if pdftotext:
            text = subprocess.run([pdftotext, pdf, "-"], capture_output=True, text=True).stdout
            for word in words:
                expect(word in text, f"{name}: '{word}' not in the PDF's text")
        root = ET.parse(svg).getroot()
        expect(root.tag.endswith("svg") and root.get("width", "").startswith("246"),
               f"{name}: SVG root {root.tag} {root.attrib}")
        expect(len(list(root.iter())) > 50, f"{name}: SVG has almost nothing in it")
        w, h, px = png_pixels(png)
        expect((w, h) == (1025, 780), f"{name}: PNG {w}x{h}")
        expect(px(3, 3) == (255, 255, 255), f"{name}: the corner is {px(3, 3)}")
        # The frame's left edge: x = 38 pt, half way down the first panel.
        edge = [px(x, 300) for x in range(155, 162)]
        expect(min(sum(c) for c in edge) < 200, f"{name}: no axis near x=158: {edge}")
        again = os.path.join(d, f"{name}-again.pdf")
        run("plot", name, "-N", "120", "--seeds", "2", "-o", again)
        # the same command: only the output's name differs, which is not in the file
        expect(open(again, "rb").read() == head, f"{name}: two runs differ")

    # diagram --axes: the figure of Fig. 1D-ex-fig (a) in the flow style.
    fig = {e: os.path.join(d, f"fig.{e}") for e in ("pdf", "svg", "png")}
    for e, out in fig.items():
        run("diagram", "--axes", "--init", "0011011100010", "--steps", "7", "--style", "flow",
            "-o", out)
    if pdftotext:
        text = subprocess.run([pdftotext, fig["pdf"], "-"], capture_output=True, text=True).stdout
        for word in ("slow, N = 13, m = 6, \u03c1 = 0.462", "site x", "time t", "moving", "blocked"):
            expect(word in text, f"figure: '{word}' not in the PDF's text")
    ET.parse(fig["svg"])
    w, h, px = png_pixels(fig["png"])
    scale = 300 / 72
    # 38 pt left, 16 pt top, 200 pt wide, 200 * 8 / 13 pt high; cell centres:
    def cell(x, t):
        return (int((38 + (x + 0.5) / 13 * 200) * scale),
                int((16 + (t + 0.5) / 8 * (200 * 8 / 13)) * scale))
    expect(px(*cell(2, 0)) == (215, 25, 28), f"figure: blocked cell (2,0) is {px(*cell(2, 0))}")
    expect(px(*cell(3, 0)) == (44, 123, 182), f"figure: moving cell (3,0) is {px(*cell(3, 0))}")
    expect(px(*cell(0, 0)) == (255, 255, 255), f"figure: empty cell (0,0) is {px(*cell(0, 0))}")
    expect(sum(px(int(38 * scale), cell(0, 4)[1])) < 300, "figure: no frame at x = 38 pt")
    again = os.path.join(d, "fig-again.pdf")
    run("diagram", "--axes", "--init", "0011011100010", "--steps", "7", "--style", "flow",
        "-o", again)
    expect(open(again, "rb").read() == open(fig["pdf"], "rb").read(), "figure: two runs differ")

    # A world line across the ring's edge is split there, never drawn across
    # the figure: a tracer riding a jam that straddles site 0.
    wrap = os.path.join(d, "wrap.png")
    run("diagram", "--axes", "--init", "jam:m=8,at=36", "-N", "40", "--steps", "3",
        "--tracer", "forward@38", "-o", wrap)
    w, h, px = png_pixels(wrap)
    area_h = 200 * 4 / 40 if 200 * 4 / 40 >= 60 else 60
    orange = 0
    for y in range(int(16 * scale), int((16 + area_h) * scale)):
        for x in range(int((38 + 10 / 40 * 200) * scale), int((38 + 30 / 40 * 200) * scale)):
            r, g, b = px(x, y)
            orange += r > 200 and 60 < g < 200 and b < 100
    expect(orange == 0, f"wrap: {orange} tracer pixels across the middle of the figure")
    edge = [px(x, int((16 + 0.5 / 4 * area_h) * scale)) for x in range(int(38 * scale), w - 40)]
    expect(any(r > 200 and 60 < g < 200 and b < 100 for r, g, b in edge),
           "wrap: the tracer is not drawn at all")

    # The road's figure: one panel per row, side by side, with the cells of
    # the literal at t = 0 (row 0 first), each panel named in the PDF.
    rows = ["0110", "1000", "0001"]
    road = {e: os.path.join(d, f"road.{e}") for e in ("pdf", "png")}
    for out in road.values():
        run("diagram", "--axes", "--model", "road2d", "--init", "/".join(rows), "--steps", "2",
            "-o", out)
    if pdftotext:
        text = subprocess.run([pdftotext, road["pdf"], "-"], capture_output=True, text=True).stdout
        for word in ("road2d, N = 4, K = 3, m = 4", "row 0", "row 1", "row 2", "particle"):
            expect(word in text, f"road figure: '{word}' not in the PDF's text")
    w, h, px = png_pixels(road["png"])
    # 16 image columns (3 panels of 4 and two gaps of 2) over 200 pt from
    # 38 pt; 25 pt from the top (title and row names), 60 pt high.
    for y, row in enumerate(rows):
        for x, c in enumerate(row):
            at = (int((38 + (y * 6 + x + 0.5) * 200 / 16) * scale),
                  int((25 + 0.5 / 3 * 60) * scale))
            want = (0, 0, 0) if c == "1" else (255, 255, 255)
            expect(px(*at) == want, f"road figure: row {y} site {x} is {px(*at)}, not {want}")
    run("diagram", "--axes", "--model", "road2d", "--init", "/".join(rows), "--worldlines",
        "-o", road["png"], code=2)

    # The road's sweep.  K = 1 is the slow ring, row for row, whatever the
    # lane-change rule; for K = 2 every point agrees with `stats` of the
    # same road (its own summary code), and shards merge back into it.
    slow = run("sweep", "-N", "30", "--densities", "0.1:0.9:0.2", "--seeds", "2",
               "-o", "-").stdout.splitlines()
    road1 = run("sweep", "--model", "road2d", "-K", "1", "--lane-change", "left-first,none",
                "-N", "30", "--densities", "0.1:0.9:0.2", "--seeds", "2", "-o", "-").stdout
    road1 = road1.splitlines()
    expect(road1[0] == slow[0] + ",K,lane_change", f"road sweep header: {road1[0]}")
    expect([r.rsplit(",", 2)[0] for r in road1[1:]] == slow[1:] * 2,
           "road sweep, K = 1: not the slow ring's rows")
    expect([r.rsplit(",", 2)[1:] for r in road1[1:]] ==
           [["1", "left-first"]] * 10 + [["1", "none"]] * 10, "road sweep: K, lane_change")
    road2 = os.path.join(d, "road2.csv")
    run("sweep", "--model", "road2d", "-K", "2,3", "-N", "12", "--densities", "0.25:0.75:0.25",
        "--seeds", "2", "-o", road2)
    rows2 = open(road2).read().splitlines()[1:]
    expect(len(rows2) == 12, f"road sweep: {len(rows2)} rows, not 2 K x 3 densities x 2 seeds")
    for row in rows2:
        f = row.split(",")
        m_row = round(float(f[0]) * 12)
        st = run("stats", "--model", "road2d", "-N", "12", "-K", f[8], "--init",
                 f"random:m={m_row},seed={f[1]}").stdout
        summary = dict(l[2:].split("=", 1) for l in st.splitlines() if l.startswith("# "))
        expect((summary.get("transient"), summary.get("period"),
                summary.get("final_velocity_exact")) == (f[4], f[5], f[7]),
               f"road sweep row {row} disagrees with stats: {summary}")
    for i in (1, 2):
        run("sweep", "--model", "road2d", "-K", "2,3", "-N", "12", "--densities",
            "0.25:0.75:0.25", "--seeds", "2", "--shard", f"{i}/2",
            "-o", os.path.join(d, f"road-shard{i}.csv"))
    merged = os.path.join(d, "road-merged.csv")
    run("sweep", "--merge", os.path.join(d, "road-shard1.csv"), os.path.join(d, "road-shard2.csv"),
        "-o", merged)
    expect(open(merged).read() == open(road2).read(), "road sweep: the merged shards differ")
    run("sweep", "--model", "road2d", "-K", "2,3", "-N", "12", "--densities", "0.25:0.75:0.25",
        "-o", os.path.join(d, "x.png"), code=2)
    run("sweep", "-K", "2", "-N", "12", "--densities", "0.25:0.75:0.25", "-o", road2, code=2)

    run("diagram", "--axes", "--init", "0101", "-o", os.path.join(d, "x.gif"), code=2)
    run("sweep", "-N", "50", "--densities", "0.9:0.1:0.1", "-o", csv1, code=2)
    run("sweep", "-N", "50", "--densities", "0.1:0.9:0", "-o", csv1, code=2)
    run("sweep", "-N", "50", "--densities", "0.1:1.5:0.1", "-o", csv1, code=2)
    run("sweep", "--densities", "0.1:0.9:0.1", "-o", csv1, code=2)
    run("sweep", "-N", "50", "--densities", "0.1:0.9:0.1", "-o", os.path.join(d, "x.txt"), code=2)
    run("plot", "sideways", "-o", os.path.join(d, "x.png"), code=2)
    run("plot", "fundamental", "-o", "/nonexistent-folder/x.pdf", code=1)
    left = sorted(f for f in os.listdir(d) if ".tmp." in f)
    expect(not left, f"temporary files left: {left}")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
sys.exit(1 if failures else 0)
