#!/usr/bin/env python3
"""Writes jamscope(1) from the program's own help texts:
make_manpage.py JAMSCOPE OUT VERSION."""
import subprocess
import sys

jamscope, out, version = sys.argv[1:4]
COMMANDS = ["print", "stats", "diagram", "animate", "sweep", "plot", "check", "gallery"]


def helptext(*args):
    return subprocess.run([jamscope, *args], capture_output=True, text=True,
                          check=True).stdout


def roff(text):
    lines = []
    for line in text.rstrip("\n").split("\n"):
        line = line.replace("\\", "\\e")
        if line.startswith((".", "'")):
            line = "\\&" + line
        lines.append(line)
    return "\n".join(lines)


top = helptext("--help")
summaries = {}
for line in top.splitlines():
    parts = line.split(None, 1)
    if len(parts) == 2 and parts[0] in COMMANDS:
        summaries[parts[0]] = parts[1]

page = [
    f'.TH JAMSCOPE 1 "" "jamscope {version}" "User Commands"',
    ".SH NAME",
    "jamscope \\- the traffic models of M. Blank (2000), simulated exactly, checked and drawn",
    ".SH SYNOPSIS",
    ".B jamscope",
    ".I COMMAND",
    "[\\fIOPTIONS\\fR]",
    ".br",
    ".B jamscope help",
    ".I COMMAND",
    ".br",
    ".B jamscope --version",
    ".SH DESCRIPTION",
    "jamscope simulates the slow and speedy particle models of M. Blank,",
    "\\(lqVariational principles in the analysis of traffic flows\\(rq (2000),",
    "on rings, on exact windows of the unbounded line and on the multi-row road;",
    "prints configurations as in the paper's figures, measures them, draws",
    "space-time diagrams, figures and animations, and checks the paper's claims.",
    ".SH COMMANDS",
]
for cmd in COMMANDS:
    page += [".TP", f".B {cmd}", summaries.get(cmd, "")]
for cmd in COMMANDS:
    page += [f".SS jamscope {cmd}", ".nf", roff(helptext(cmd, "--help")), ".fi"]
page += [
    ".SH EXIT STATUS",
    "0 on success, 2 for bad usage or bad input, 1 for a failure while working",
    "(a write failed, memory ran out, \\fBcheck\\fR found a bug).",
    "Every error is one line on standard error: \\fBjamscope: what: why\\fR.",
    ".SH FILES",
    "Outputs are written to a temporary file beside the target and renamed",
    "into place when complete; a symbolic link is written through; devices,",
    "FIFOs and /dev/stdout are written directly. The file name's extension picks",
    "the format; \\fB--format\\fR does for names that say none (\\fB-o -\\fR).",
    ".SH SEE ALSO",
    "The README and gallery/README.md of the jamscope sources; pkg-config",
    "packages \\fBjamscope\\fR and \\fBjamscope-render\\fR for the C library.",
]
with open(out, "w") as f:
    f.write("\n".join(page) + "\n")
