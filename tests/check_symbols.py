#!/usr/bin/env python3
"""Every symbol the core library defines for the outside starts with jam_."""
import subprocess
import sys

nm, lib = sys.argv[1], sys.argv[2]
out = subprocess.run([nm, "-g", "--defined-only", lib], capture_output=True,
                     text=True, check=True).stdout
bad = []
count = 0
for line in out.splitlines():
    parts = line.split()
    if len(parts) == 3:
        count += 1
        if not parts[2].startswith("jam_"):
            bad.append(parts[2])
if count == 0:
    print("no symbols found in", lib)
    sys.exit(1)
for name in bad:
    print("exported without the jam_ prefix:", name)
sys.exit(1 if bad else 0)
