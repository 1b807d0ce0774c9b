#!/usr/bin/env python3
"""Every symbol the library defines for the outside starts with jam_ (the
symbols a sanitizer adds for it, __odr_asan.jam_..., are the sanitizer's)."""
import subprocess
import sys

nm, lib = sys.argv[1], sys.argv[2]
SANITIZER = ("__odr_asan", "__asan", "__ubsan", "__sancov")
out = subprocess.run([nm, "-g", "--defined-only", lib], capture_output=True,
                     text=True, check=True).stdout
bad = []
count = 0
for line in out.splitlines():
    parts = line.split()
    if len(parts) == 3:
        count += 1
        if not parts[2].startswith("jam_") and not parts[2].startswith(SANITIZER):
            bad.append(parts[2])
if count == 0:
    print("no symbols found in", lib)
    sys.exit(1)
for name in bad:
    print("exported without the jam_ prefix:", name)
sys.exit(1 if bad else 0)
