#!/usr/bin/env python3
"""stats as CSV and JSON: the columns users' scripts read, the summary, and
the values the paper predicts for its two example configurations; -o writes
atomically and leaves nothing else behind."""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile

jamscope = sys.argv[1]
failures = []


def run(*args):
    p = subprocess.run([jamscope, *args], capture_output=True, text=True)
    if p.returncode != 0:
        failures.append(f"{args}: exit {p.returncode}: {p.stderr}")
    return p.stdout


def expect(cond, what):
    if not cond:
        failures.append(what)


def csv_run(*args):
    text = run("stats", *args)
    rows = [l for l in text.splitlines() if not l.startswith("#")]
    summary = dict(l[2:].split("=", 1) for l in text.splitlines() if l.startswith("# "))
    return list(csv.DictReader(io.StringIO("\n".join(rows)))), summary


# Fig. 1D-ex-fig (a): m = 6 < N/2, every particle free from the transient on.
rows, s = csv_run("--init", "0011011100010", "--steps", "7")
expect(list(rows[0].keys())[:6] == ["t", "density", "velocity", "free", "clusters",
                                   "hole_clusters"], f"columns {list(rows[0].keys())}")
expect(len(rows) == 8, f"{len(rows)} records for --steps 7")
expect(rows[0]["free"] == "3" and rows[0]["clusters"] == "2", f"t=0 {rows[0]}")
expect(rows[0]["longest_cluster"] == "3" and rows[0]["longest_hole_cluster"] == "3",
       f"t=0 longest {rows[0]}")
frees = [int(r["free"]) for r in rows]
expect(frees == sorted(frees), f"free particles decrease: {frees}")
expect(s["predicted_velocity_exact"] == "1/1" and s["final_velocity_exact"] == "1/1",
       f"summary (a) {s}")
expect(int(s["transient"]) <= 6 and s["period"] == "13", f"summary (a) {s}")

# Fig. 1D-ex-fig (b): m = 8 > N/2, v = N/m - 1 = 5/8.
rows, s = csv_run("--init", "1011011100110", "--steps", "3")
expect(s["final_velocity_exact"] == "5/8" and s["predicted_velocity"] == "0.625",
       f"summary (b) {s}")

# Speedy: N/m - 1 at every step (7/6 for (a)).
rows, s = csv_run("--model", "speedy", "--init", "0011011100010", "--steps", "20")
expect(all(abs(float(r["velocity"]) - 7 / 6) < 1e-9 for r in rows),
       "speedy velocity not 7/6 at every step")
expect(s["transient"] == "0" and s["final_velocity_exact"] == "7/6", f"speedy {s}")

# The dual: T* on the complement of (a) is the complement of the run.
direct = run("print", "--init", "0011011100010", "--steps", "9").splitlines()
comp = "".join("1" if c == "0" else "0" for c in "0011011100010")
dual = run("print", "--dual", "--init", comp, "--steps", "9").splitlines()
flip = str.maketrans("01", "10")
expect([l.split()[0].translate(flip) for l in dual] == [l.split()[0] for l in direct],
       "print --dual is not the complement of the direct run")

# JSON: the same numbers, parseable.
doc = json.loads(run("stats", "--format", "json", "--init", "1011011100110",
                     "--steps", "4"))
expect(doc["N"] == 13 and doc["m"] == 8 and len(doc["records"]) == 5, "json header")
expect(doc["records"][0]["velocity"] == 4 / 8, f"json v(0) {doc['records'][0]}")
expect(doc["summary"]["final_velocity_exact"] == "5/8", f"json summary {doc['summary']}")
doc = json.loads(run("stats", "--format", "json", "--no-cycle", "--init",
                     "random:m=5,seed=3", "-N", "20"))
expect(doc["summary"]["period"] is None and doc["records"][0]["m"] == 5, "json no-cycle")

# -o: atomic file, nothing else left in the folder.
with tempfile.TemporaryDirectory() as d:
    target = os.path.join(d, "run.csv")
    run("stats", "--init", "jam:m=40", "-N", "100", "--steps", "60", "-o", target)
    expect(os.listdir(d) == ["run.csv"], f"left behind: {os.listdir(d)}")
    expect(open(target).read().startswith("t,density,velocity,free"), "-o content")
    expect(oct(os.stat(target).st_mode & 0o777) != "0o600", "-o file is 0600")
    # A jam of 40 on 100 sites: the longest transient case, 39 steps.
    expect("# transient=39\n" in open(target).read(), "jam:m=40 transient")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
sys.exit(1 if failures else 0)
