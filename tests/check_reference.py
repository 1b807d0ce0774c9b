"""The paper's rules site by site, from its words and no code of jamscope's,
to recompute the counterexamples `jamscope check` prints (test_check.py).
Standard library only.

  slow (section 2):  a particle moves one site right iff that site is empty
  T* (Lemma dual-def): T*Y = (T Y*)*
  eq. 1D-map-dual as printed: (T*x)_i = 0 iff x_i = 1, x_{i+1} = 0 or
                      x_i = 0, x_{i-1} = 1 (indices round the ring)
  Sturmian (section 3): site x holds a particle iff floor((x+1) rho + phase)
                      - floor(x rho + phase) = 1
  the line (section 3): the slow rule on Z, all empty outside the pattern;
                      V between tagged particles at a < b: the free
                      particles of sites a..b-1 over the particles there
  road2d (section 5): forward if (x+1, y) is empty; else left to (x, y+1)
                      if (x, y+1) and (x-1, y+1) are empty; else right to
                      (x, y-1) if (x, y-1) and (x-1, y-1) are empty and the
                      far test passes; rows outside 0..K-1 are full
                      ("closed", "walls") or wrap ("periodic"); the far test
                      "occupied": (x, y-2) holds no particle (a closed
                      virtual row holds one, walls do not); "moving": the
                      particle at (x, y-2), if any, is not blocked ahead
                      (else it moves left into (x, y-1)); virtual rows
                      never move.
"""
import math
from fractions import Fraction


def slow(x):
    n = len(x)
    return tuple(1 if (x[i] and x[(i + 1) % n]) or (not x[i] and x[(i - 1) % n]) else 0
                 for i in range(n))


def complement(x):
    return tuple(1 - v for v in x)


def dual(x):
    return complement(slow(complement(x)))


def dual_as_printed(x):
    n = len(x)
    return tuple(0 if (x[i] and not x[(i + 1) % n]) or (not x[i] and x[(i - 1) % n]) else 1
                 for i in range(n))


def transient(x, step=slow):
    """The first t at which T^t x lies on its cycle."""
    seen, t = {}, 0
    while x not in seen:
        seen[x] = t
        x = step(x)
        t += 1
    return seen[x]


def all_free(x):
    """No particle has a particle on the site ahead."""
    n = len(x)
    return not any(x[i] and x[(i + 1) % n] for i in range(n))


def free_time(x):
    """The first t at which every particle of T^t x is free."""
    t = 0
    while not all_free(x):
        x = slow(x)
        t += 1
    return t


def longest_empty_run(x):
    """The longest run of empty sites round the ring."""
    n = len(x)
    if not any(x):
        return n
    best = run = 0
    for i in range(2 * n):
        run = run + 1 if not x[i % n] else 0
        best = max(best, min(run, n))
    return best


def clusters(x):
    """Runs of >= 2 particles round the ring."""
    n = len(x)
    return sum(1 for i in range(n) if x[i] and x[(i + 1) % n] and not x[(i - 1) % n])


def tagged_velocities(pattern, a, b, steps):
    """V between the particles at a < b of the pattern on an empty line,
    t = 0..steps, as Fractions."""
    occupied = {i for i, c in enumerate(pattern) if c == "1"}
    tags, out = [a, b], []
    for _ in range(steps + 1):
        inside = [s for s in occupied if tags[0] <= s < tags[1]]
        free = sum(1 for s in inside if s + 1 not in occupied)
        out.append(Fraction(free, len(inside)))
        tags = [t + (t + 1 not in occupied) for t in tags]
        occupied = {s + 1 if s + 1 not in occupied else s for s in occupied}
    return out


def road_step(rows, boundary="closed", compete="occupied", is_dual=False):
    k, n = len(rows), len(rows[0])
    inv = 1 if is_dual else 0

    def real(y):
        return 0 <= y < k or boundary == "periodic"

    def at(x, y):
        if not real(y):
            return 1
        return rows[y % k][x % n] ^ inv

    def far(x, y):
        if not real(y):
            return 1 if boundary == "closed" and compete == "occupied" else 0
        if compete == "occupied":
            return at(x, y)
        return at(x, y) and at(x + 1, y)

    count = [[0] * n for _ in range(k)]
    for y in range(k):
        for x in range(n):
            if not at(x, y):
                continue
            tx, ty = x, y
            if not at(x + 1, y):
                tx = x + 1
            elif not at(x, y + 1) and not at(x - 1, y + 1):
                ty = y + 1
            elif not at(x, y - 1) and not at(x - 1, y - 1) and not far(x, y - 2):
                ty = y - 1
            count[ty % k][tx % n] += 1
    assert all(c <= 1 for row in count for c in row), "two particles aim at one site"
    return tuple(tuple((1 if c else 0) ^ inv for c in row) for row in count)


def road_mirror(rows):
    k, n = len(rows), len(rows[0])
    return tuple(tuple(rows[k - 1 - y][n - 1 - x] for x in range(n)) for y in range(k))


def mirror_fails(rows, boundary="closed", compete="occupied"):
    """T* = (T X*)* against M T M X."""
    a = road_step(rows, boundary, compete, is_dual=True)
    b = road_mirror(road_step(road_mirror(rows), boundary, compete))
    return a != b


def sturmian_site(x, rho, phase):
    return 1 if math.floor((x + 1) * rho + phase) - math.floor(x * rho + phase) else 0


def inserted_settle(rho, phase, kind, length, steps):
    """A Sturmian background with sites 0..length-1 overwritten ("jam": all
    occupied, "holes": all empty, "dense": 110 repeated), run `steps` steps
    of the slow rule on the line: (D, the first t from which no cluster is
    left (rho < 1/2; no hole cluster above), D = 1 + the largest change of
    an interval's count).  A window wide enough that every site the
    insertion can reach by `steps` is exact (the light cone: a site
    depends on its two neighbours)."""
    lo, hi = -2 * steps - 4, length + 2 * steps + 4
    x = [sturmian_site(i, rho, phase) for i in range(lo, hi + 1)]
    p = pmax = pmin = 0
    for i in range(length):
        want = {"jam": 1, "holes": 0, "dense": 1 if i % 3 != 2 else 0}[kind]
        p += want - x[i - lo]
        pmax, pmin = max(pmax, p), min(pmin, p)
        x[i - lo] = want
    d = 1 + pmax - pmin
    bad = 1 if rho < 0.5 else 0
    settled = 0
    for t in range(steps + 1):
        # The sites the insertion can have reached, all exact at t.
        a, b = -t - 2 - lo, length + t + 2 - lo
        if any(x[i] == bad and x[i + 1] == bad for i in range(a, b)):
            settled = t + 1
        # The slow rule; the two end sites are outside the cone and kept.
        x = [x[0]] + [1 if (x[i] and x[i + 1]) or (not x[i] and x[i - 1]) else 0
                      for i in range(1, len(x) - 1)] + [x[-1]]
    return d, settled


def half_settle(phase, block, length, steps):
    """Theorem 1D-unb-half-th's moving inputs: a Sturmian background of
    density 1/2 with 2*length sites from 0 overwritten by `block` ("jam":
    a jam then as many holes; "holes": the other way round; "thirds":
    110 repeated, then 100 repeated), tags at the first particles from
    -200 and from 2*length + 200; the first t from which the velocity
    between them (free particles of sites a..b-1 over the particles
    there) stays 1, within `steps`."""
    def inserted(i):
        if block == "jam":
            return 1 if i < length else 0
        if block == "holes":
            return 0 if i < length else 1
        return (1 if i % 3 != 2 else 0) if i < length else (1 if i % 3 == 0 else 0)
    lo, hi = -200 - 2 * steps - 4, 2 * length + 200 + 2 * steps + 4
    x = [sturmian_site(i, 0.5, phase) for i in range(lo, hi + 1)]
    for i in range(2 * length):
        x[i - lo] = inserted(i)
    tags = []
    for start in (-200, 2 * length + 200):
        while not x[start - lo]:
            start += 1
        tags.append(start)
    settled = 0
    for t in range(steps + 1):
        a, b = tags[0] - lo, tags[1] - lo
        inside = [i for i in range(a, b) if x[i]]
        free = sum(1 for i in inside if not x[i + 1])
        if free != len(inside):
            settled = t + 1
        tags = [p + (0 if x[p + 1 - lo] else 1) for p in tags]
        x = [x[0]] + [1 if (x[i] and x[i + 1]) or (not x[i] and x[i - 1]) else 0
                      for i in range(1, len(x) - 1)] + [x[-1]]
    return settled
