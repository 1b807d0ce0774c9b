#!/usr/bin/env python3
"""Runs jamscope once and checks its exit code and output.

usage: cli.py JAMSCOPE [--exit N] [--stdout FILE] [--stdout-re RE]
              [--stderr-re RE] -- ARGS...

A failing run (exit != 0) must print exactly one line on stderr, of the form
"jamscope: what: why".
"""
import argparse
import re
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("jamscope")
    ap.add_argument("--exit", type=int, default=0)
    ap.add_argument("--stdout", help="file the output must equal byte for byte")
    ap.add_argument("--stdout-re", action="append", default=[])
    ap.add_argument("--stderr-re")
    ap.add_argument("--redirect", help="send stdout to this file (e.g. /dev/full)")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    opt = ap.parse_args(argv[:split])
    args = argv[split + 1:]

    out = open(opt.redirect, "wb") if opt.redirect else subprocess.PIPE
    proc = subprocess.run([opt.jamscope] + args, stdout=out,
                          stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    stdout = proc.stdout if proc.stdout is not None else b""
    stderr = proc.stderr.decode("utf-8", "replace")
    problems = []
    if proc.returncode != opt.exit:
        problems.append(f"exit {proc.returncode}, expected {opt.exit}")
    if opt.exit != 0:
        lines = stderr.splitlines()
        if len(lines) != 1 or not re.match(r"^jamscope: \S[^ ]*: .+", lines[0]):
            problems.append("stderr is not one 'jamscope: what: why' line")
    if opt.stderr_re and not re.search(opt.stderr_re, stderr):
        problems.append(f"stderr does not match {opt.stderr_re!r}")
    if opt.stdout:
        want = open(opt.stdout, "rb").read()
        if stdout != want:
            problems.append(f"stdout differs from {opt.stdout}")
    for r in opt.stdout_re:
        if not re.search(r, stdout.decode("utf-8", "replace"), re.M):
            problems.append(f"stdout does not match {r!r}")
    if problems:
        print("$ jamscope " + " ".join(args))
        print("--- stdout ---\n" + stdout.decode("utf-8", "replace")[-3000:])
        print("--- stderr ---\n" + stderr)
        for p in problems:
            print("FAIL: " + p)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
