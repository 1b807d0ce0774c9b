"""Pattern files in and out: --init @FILE and rle:FILE give the runs of the
literal they hold; print's RLE reads back, and bgolly (Debian's golly) runs
it to the same history; bad files are refused with their position, exit 2,
nothing written.

    test_patterns.py JAMSCOPE            everything but bgolly
    test_patterns.py JAMSCOPE BGOLLY     bgolly's round trip alone (exit 77,
                                         skipped, when BGOLLY is not there)
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

JAM = sys.argv[1]
BGOLLY = sys.argv[2] if len(sys.argv) > 2 else None
if BGOLLY is not None and not os.access(BGOLLY, os.X_OK):
    print(f"bgolly ({BGOLLY or 'not found'}) is not installed (Debian's golly package): "
          "its round trip is skipped")
    sys.exit(77)
failures = []


def run(*args, status=0, stdin=None):
    p = subprocess.run([JAM, *map(str, args)], capture_output=True, text=True, input=stdin,
                       timeout=120)
    if p.returncode != status:
        failures.append(f"{args}: exit {p.returncode}, wanted {status}: {p.stderr.strip()}")
    return p


def check(cond, what):
    if not cond:
        failures.append(what)


def decode_rle(text):
    """An RLE pattern's rows as '0'/'1' strings, written from Golly's
    description of the format (independent of jamscope's reader)."""
    lines = [l for l in text.splitlines() if not l.startswith("#")]
    m = re.match(r"x\s*=\s*(\d+)\s*,\s*y\s*=\s*(\d+)(?:\s*,\s*rule\s*=\s*(\S+))?", lines[0])
    header = {"x": m.group(1), "y": m.group(2), "rule": m.group(3)}
    w, h = int(header["x"]), int(header["y"])
    rows, row, count = [], "", ""
    for c in "".join(lines[1:]):
        if c.isdigit():
            count += c
            continue
        n = int(count or 1)
        count = ""
        if c in "bo":
            row += ("1" if c == "o" else "0") * n
        elif c in "$!":
            rows.append(row.ljust(w, "0"))
            rows += ["0" * w] * (n - 1 if c == "$" else 0)
            row = ""
            if c == "!":
                break
    rows += ["0" * w] * (h - len(rows))
    return rows, header


def print_rows(*args):
    out = run("print", *args).stdout.splitlines()
    return [line.split()[0] for line in out]


tmp = tempfile.mkdtemp()


def path(name, content, mode="w"):
    p = os.path.join(tmp, name)
    with open(p, mode) as f:
        f.write(content)
    return p


def files():
    lit = "0011011100010"
    # @FILE: comments, blank lines, blanks and CRLF are nothing.
    f = path("fig.txt", "# Fig. 1D-ex-fig (a)\r\n\r\n  0011 0111 \t00010\r\n# end\n")
    for args in (["--steps", 7], ["--steps", 7, "--model", "speedy"], ["--steps", 5, "--dual"]):
        check(run("print", "--init", "@" + f, *args).stdout ==
              run("print", "--init", lit, *args).stdout, f"@FILE {args}")
        check(run("stats", "--init", "@" + f, *args).stdout.replace("@" + f, lit) ==
              run("stats", "--init", lit, *args).stdout, f"@FILE stats {args}")
    road = path("road.txt", "111111\n010101\n# row 2\n000000\n")
    check(run("print", "--model", "road2d", "--init", "@" + road, "--steps", 4).stdout ==
          run("print", "--model", "road2d", "--init", "111111/010101/000000", "--steps", 4).stdout,
          "@FILE road")
    check(run("print", "--init", "@-", "--steps", 3, stdin="0011011100010\n").stdout ==
          run("print", "--init", lit, "--steps", 3).stdout, "@- (standard input)")

    # rle:FILE: the first row on a ring of its width, of -N, or on the line at Pos.
    r = path("fig.rle", "#N fig\n#CXRLE Pos=-4,0\nx = 13, y = 2, rule = W184\n"
                        "2b2ob3o3b\no$13o!\n")
    check(print_rows("--init", "rle:" + r, "--steps", 7) == print_rows("--init", lit, "--steps", 7),
          "rle: on a ring of its width")
    check(print_rows("--init", "rle:" + r, "-N", 20, "--steps", 5) ==
          print_rows("--init", lit + "0" * 7, "--steps", 5), "rle: on a ring of -N")
    check(print_rows("--init", "rle:" + r, "--lattice", "line", "--window", "-10:20", "--steps", 6)
          == print_rows("--init", lit + "@-4", "--lattice", "line", "--window",
                        "-10:20", "--steps", 6), "rle: on the line at Pos=-4")
    check(print_rows("--init", lit + "@-4", "--lattice", "line", "--window", "-4:8") ==
          [lit], "a literal's @X puts it at site X")
    check(print_rows("--init", lit + "@3", "--steps", 4) ==
          [r[-3:] + r[:-3] for r in print_rows("--init", lit, "--steps", 4)],
          "a literal's @X rotates a ring")
    check(print_rows("--model", "road2d", "--init", "rle:" + r, "--steps", 3) ==
          print_rows("--model", "road2d", "--init", lit + "/" + "1" * 13, "--steps", 3),
          "rle: rows of a road")

    # --start on the line: the rows of the stepped run from T0 on.
    for spec, t0 in (("1101101110101100111@-7", 300), ("random:rho=0.45,seed=4", 999),
                     ("sturmian:rho=0.6", 123)):
        for extra in ([], ["--dual"], ["--model", "speedy"]):
            line = ["--lattice", "line", "--window", "-50:80", "--init", spec, *extra]
            check(print_rows(*line, "--start", t0, "--steps", 4) ==
                  print_rows(*line, "--steps", t0 + 4)[-5:], f"--start {t0} on the line {spec} {extra}")

    # print's RLE: the rows printed, read back by rle: and by an independent decoder.
    for args in (["--init", "random:rho=0.4,seed=3", "-N", 150],
                 ["--init", lit, "--dual"],
                 ["--init", "1101101110101100111@-7", "--lattice", "line", "--window", "-40:90"]):
        hist = path("h.rle", "")
        run("print", *args, "--steps", 30, "-o", hist)
        with open(hist) as fh:
            text = fh.read()
        rows, header = decode_rle(text)
        check(rows == print_rows(*args, "--steps", 30), f"print -o .rle rows {args}")
        check(all(len(line) <= 70 for line in text.splitlines() if line[:1] != "#"),
              "RLE lines of 70 at most")
        init = path("i.rle", "")
        run("print", *args, "--format", "rle", "-o", init)
        check(print_rows(*[a if a != args[1] else "rle:" + init for a in args], "--steps", 30)
              == print_rows(*args, "--steps", 30), f"RLE round trip {args}")
    # The line's window of an infinite configuration: the rows, Pos its first site.
    hist = path("s.rle", "")
    line_args = ["--init", "sturmian:rho=0.35", "--lattice", "line", "--window", "-40:90"]
    run("print", *line_args, "--steps", 30, "-o", hist)
    text = open(hist).read()
    check(decode_rle(text)[0] == print_rows(*line_args, "--steps", 30), "a window's RLE rows")
    check("#CXRLE Pos=-40,0" in text, "a window's RLE Pos")
    roadrle = path("r.rle", "")
    run("print", "--model", "road2d", "-N", 30, "-K", 3, "--init", "random:rho=0.4,seed=1",
        "--steps", 2, "-o", roadrle)
    rows, _ = decode_rle(open(roadrle).read())
    want = [r for line in print_rows("--model", "road2d", "-N", 30, "-K", 3, "--init",
                                     "random:rho=0.4,seed=1", "--steps", 2)
            for r in line.split("/") + ["0" * 30]][:-1]
    check(rows == want, "a road's RLE: K rows a step, an empty row between")
    # A road's RLE read back by jamscope: runs of empty rows come out of
    # print as N$ and must come back as N rows (roads of 1..12 rows, with
    # empty lanes at the top, the bottom and in between; seeded).
    import random
    rng = random.Random(33)
    for case in range(40):
        k, n = rng.randint(1, 12), rng.randint(1, 25)
        lanes = ["".join(rng.choice("0001") for _ in range(n)) if rng.random() < 0.5 else "0" * n
                 for _ in range(k)]
        spec = "/".join(lanes)
        roadrle = path("rr.rle", "")
        run("print", "--model", "road2d", "--init", spec, "--steps", 0, "-o", roadrle)
        text = open(roadrle).read()
        back = print_rows("--model", "road2d", "--init", "rle:" + roadrle, "-N", n, "-K", k,
                          "--steps", 0)
        check(decode_rle(text)[0] == lanes and back == [spec],
              f"a road's RLE read back: {spec} ({text.splitlines()[-1]!r} read as {back})")
    # Rings too, with runs of empty sites at either end.
    for spec in ("1", "0001", "1000", "0" * 40 + "1" + "0" * 40, "1" * 75 + "0" * 3):
        ringrle = path("ring.rle", "")
        run("print", "--init", spec, "--steps", 0, "-o", ringrle)
        check(print_rows("--init", "rle:" + ringrle, "-N", len(spec), "--steps", 3) ==
              print_rows("--init", spec, "--steps", 3), f"a ring's RLE read back: {spec}")

    # Bad files: exit 2, one line naming the place, nothing written.
    bad = {
        "missing": ("@" + os.path.join(tmp, "none.txt"), "No such file"),
        "folder": ("@" + tmp, "is a folder"),
        "junk": ("@" + path("junk.bin", b"01\x00\xff\x7f01", "wb"), "line 1, column 3"),
        "rows": ("@" + path("rows.txt", "0101\n011\n"), "line 2: a row of 3 sites"),
        "empty": ("@" + path("empty.txt", "# nothing\n\n"), "no sites"),
        "two rows": ("@" + path("two.txt", "01\n10\n"), "rows are for --model road2d"),
        "huge header": ("rle:" + path("huge.rle", "x = 99999999999999999999999, y = 1\no!\n"),
                        "line 1, column 5"),
        "huge pattern": ("rle:" + path("big.rle", "x = 1099511627776, y = 1\no!\n"),
                         "larger than"),
        "count": ("rle:" + path("count.rle", "x = 10, y = 1\n99999999999999999999999o!\n"),
                  "line 2, column 1"),
        "wide": ("rle:" + path("wide.rle", "x = 3, y = 1\n4o!\n"), "line 2, column 1: a row longer"),
        "tall": ("rle:" + path("tall.rle", "x = 3, y = 1\no$o!\n"), "more rows"),
        "tag": ("rle:" + path("tag.rle", "x = 3, y = 1\nozo!\n"), "line 2, column 2"),
        "unended": ("rle:" + path("end.rle", "x = 3, y = 1\nobo\n"), "expected '!'"),
        "no header": ("rle:" + path("nohead.rle", "obo!\n"), "line 1, column 1"),
        "no name": ("@", "needs a file name"),
    }
    if os.path.exists("/dev/zero"):
        bad["device"] = ("@/dev/zero", "is a device")
    if os.path.exists("/proc/self/mem"):
        bad["unreadable"] = ("@/proc/self/mem", "cannot read")
    for name, (spec, words) in bad.items():
        out = os.path.join(tmp, "never.txt")
        p = run("print", "--init", spec, "-o", out, status=2)
        lines = p.stderr.strip().splitlines()
        check(len(lines) == 1 and lines[0].startswith("jamscope: --init: ") and words in lines[0],
              f"bad file {name}: {p.stderr!r}")
        check(not os.path.exists(out), f"bad file {name}: an output was written")


def bgolly():
    # bgolly runs what jamscope wrote to jamscope's history.
    if True:
        cases = [(["--init", "random:rho=0.45,seed=7", "-N", 97], 40),
                 (["--init", "random:rho=0.6,seed=2", "-N", 64, "--dual"], 40),
                 (["--init", "1101101110101100111", "--lattice", "line", "--window", "-60:80"], 40)]
        for args, steps in cases:
            init = path("g.rle", "")
            run("print", *args, "-o", init)
            out = os.path.join(tmp, "out.rle")
            p = subprocess.run([BGOLLY, "-q", "-q", "-m", str(steps), "-o", out, init],
                               capture_output=True, text=True, timeout=120)
            check(p.returncode == 0 and os.path.exists(out), f"bgolly {args}: {p.stderr}")
            if not os.path.exists(out):
                continue
            rows, header = decode_rle(open(out).read())
            ours = print_rows(*args, "--steps", steps)
            if "--lattice" in args:
                # bgolly writes the history's bounding box: align ours to it.
                first = min(r.index("1") for r in ours if "1" in r)
                last = max(r.rindex("1") for r in ours if "1" in r)
                ours = [r[first:last + 1] for r in ours]
                rows = [r[:last + 1 - first] for r in rows]
            check(rows == ours, f"bgolly's history of {args} is jamscope's print")



try:
    bgolly() if BGOLLY else files()
finally:
    shutil.rmtree(tmp)

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
