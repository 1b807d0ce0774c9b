"""The tests' own models, written from the paper and the documentation,
never from the library: rule 184 and its dual, NaSch's four rules, and
the documented generator (SplitMix64 keyed by seed and step, four sites
to a draw)."""

import numpy as np

M64 = (1 << 64) - 1


def mix(seed, k):
    z = (seed + k * 0x9E3779B97F4A7C15) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def u16(seed, t, x):
    return (mix(mix(seed, t + 1), (x >> 2) + 1) >> (16 * (x & 3))) & 0xFFFF


def q16(p):
    return 0 if p <= 0 else 65536 if p >= 1 else int(p * 65536 + 0.5)


def rule184(x):
    """The slow model: a particle moves right iff the site ahead is empty,
    all at once, on a ring."""
    x = np.asarray(x, dtype=bool)
    return ((x & np.roll(x, -1)) | (np.roll(x, 1) & ~x)).astype(np.uint8)


def rule184_dual(x):
    """T* Y = (T Y*)*, Y* the complement: the holes' motion."""
    return (1 - rule184(1 - np.asarray(x, dtype=np.uint8))).astype(np.uint8)


def nasch_step(state, speeds, t, vmax, p, seed, p0=None):
    """NaSch's four rules on a ring, all at once (p0: a standing car's
    braking, slow-to-start)."""
    n = len(state)
    cars = [x for x in range(n) if state[x]]
    q = q16(p)
    q0 = q if p0 is None else q16(p0)
    new_state, new_speeds = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    for i, x in enumerate(cars):
        ahead = cars[(i + 1) % len(cars)]
        gap = (ahead - x - 1) % n if len(cars) > 1 else n - 1
        v = min(int(speeds[x]) + 1, vmax, gap)
        if v > 0 and u16(seed, t, x) < (q if speeds[x] else q0):
            v -= 1
        new_state[(x + v) % n] = 1
        new_speeds[(x + v) % n] = v
    return new_state, new_speeds
