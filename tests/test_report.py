#!/usr/bin/env python3
"""`jamscope report`: the PDF decoded.  Its page size (A4) and count; its
text (pdftotext) holds, for every claim of check-verdicts.txt, the claim's
name in the summary table and as a heading, followed by its verdict with
the sizes tried; every contradicted claim's counterexamples are there as
captions; every word lies inside its page (pdftotext -bbox); the same
command gives the same bytes; and the wrong outputs are refused with exit
status 2.

    test_report.py JAMSCOPE VERDICTS
"""
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def main():
    jam, verdicts = sys.argv[1], sys.argv[2]
    want = []
    with open(verdicts, encoding="utf-8") as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                claim, sizes, verdict = line.rstrip("\n").split("\t")
                want.append((claim, sizes, verdict))
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        pdf = os.path.join(tmp, "report.pdf")
        r = run([jam, "report", "-o", pdf])
        if r.returncode != 0:
            print(f"jamscope report exited {r.returncode}: {r.stderr}")
            return 1
        info = run(["pdfinfo", pdf]).stdout
        pages = int(re.search(r"^Pages:\s+(\d+)", info, re.M)[1])
        size = re.search(r"^Page size:\s+([\d.]+) x ([\d.]+) pts", info, re.M)
        if not 10 <= pages <= 40:
            problems.append(f"{pages} pages (expected 10..40)")
        if (round(float(size[1])), round(float(size[2]))) != (595, 842):
            problems.append(f"page size {size[1]} x {size[2]}, not A4")
        text = run(["pdftotext", "-layout", pdf, "-"]).stdout
        flat = re.sub(r"\s+", " ", text)
        for claim, sizes, verdict in want:
            word = verdict.split(" (")[0]
            count = flat.count(claim)
            if count < 2:
                problems.append(f"{claim!r} appears {count} times (the table and its heading)")
                continue
            # After its heading (the last occurrence): the verdict and sizes.
            after = flat[flat.rindex(claim):][:1200]
            m = re.search(r"(holds|confirmed|contradicted|FAILS|differs|not tried): "
                          r"([NW]) = (\d+)\.\.(\d+)", after)
            n_sizes = re.match(r"([NW])=(\d+)\.\.(\d+)", sizes)
            if not m or m[1] != word or (m[2], m[3], m[4]) != n_sizes.groups():
                problems.append(f"{claim!r}: verdict {m.group(0) if m else None!r}, "
                                f"expected {word}: {sizes}")
            if word == "contradicted":
                example = verdict[len("contradicted ("):].split(")")[0]
                if "counterexample" not in after or example.split(":")[0] not in after:
                    problems.append(f"{claim!r}: its counterexample {example!r} is not drawn")
        # Every word inside its page, a margin's width from the edge.
        xml = run(["pdftotext", "-bbox", pdf, "-"]).stdout
        root = ET.fromstring(re.sub(r'xmlns="[^"]+"', "", xml, count=1))
        outside = 0
        for page in root.iter("page"):
            w, h = float(page.get("width")), float(page.get("height"))
            for word in page.iter("word"):
                x0, y0 = float(word.get("xMin")), float(word.get("yMin"))
                x1, y1 = float(word.get("xMax")), float(word.get("yMax"))
                if x0 < 20 or y0 < 10 or x1 > w - 20 or y1 > h - 10:
                    outside += 1
                    if outside <= 3:
                        problems.append(f"word {word.text!r} at {x0:.0f},{y0:.0f}-{x1:.0f},"
                                        f"{y1:.0f} leaves the page")
        again = os.path.join(tmp, "again.pdf")
        r2 = run([jam, "report", "-o", again])
        with open(pdf, "rb") as a, open(again, "rb") as b:
            if r2.returncode != 0 or a.read() != b.read():
                problems.append("a second run gives other bytes")
        for args, why in (([], "no -o"), (["-o", os.path.join(tmp, "r.png")], "a .png name"),
                          (["-o", pdf, "--max-n", "40"], "--max-n 40")):
            r3 = run([jam, "report"] + args)
            if r3.returncode != 2 or not r3.stderr.startswith("jamscope: "):
                problems.append(f"{why}: exit {r3.returncode}, {r3.stderr!r}")
        if os.path.exists(os.path.join(tmp, "r.png")):
            problems.append("a refused output was written")
    for p in problems:
        print(p)
    print(f"{pages} pages, {len(want)} claims, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
