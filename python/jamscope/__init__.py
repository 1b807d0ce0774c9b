"""jamscope: the traffic models of M. Blank's *Variational principles in the
analysis of traffic flows* (2000), simulated exactly in C.

Every model runs in the C library (libjamscope); this package hands its
configurations and diagrams to numpy, its exact velocities as Fractions,
and writes the command line's files (PNG diagrams, figures, GIFs) through
the same C code (the tests run this example):

>>> import jamscope
>>> sim = jamscope.Sim(model="slow", init="0011011100010")
>>> s = sim.summary()                 # the orbit from t = 0, exactly
>>> s["transient"], s["period"], s["velocity"]
(5, 13, Fraction(1, 1))
>>> d = sim.diagram(steps=7)          # the paper's Fig. 1D-ex-fig (a)
>>> d.shape, d.dtype.name, sim.t
((8, 13), 'uint8', 7)

Long calls release the GIL and stop on Ctrl-C (KeyboardInterrupt) within
a twentieth of a second, leaving no partial file.  Bad input raises
ValueError with the message the CLI prints; files raise OSError.
"""

import contextlib as _contextlib
import os as _os

import numpy as _np

from . import _jamscope
from ._results import Animation, SweepResult, sweep_result as _sweep_result

__all__ = ["Sim", "sweep", "check", "report", "plot", "plot_data", "animate",
           "save_diagram", "save_stats", "SweepResult", "Animation", "__version__"]
__version__ = _jamscope.version()

_DIAGRAM_FORMATS = ("png", "pdf", "svg")


@_contextlib.contextmanager
def _output_file(path):
    """Yields a descriptor to write `path` through, by the CLI's rules
    (the library's jam_output: a file appears whole when complete, a link
    is written through, /dev/stdout is the redirection); on an exception
    (KeyboardInterrupt too) nothing is left."""
    path = _os.fspath(path)
    if not path:
        raise ValueError("path: the file name is empty")
    # "-" is a file of that name here, not stdout as on the command line.
    out = _jamscope.Output("./-" if path == "-" else path)
    try:
        yield out.fileno()
    except BaseException:
        out.close(False)
        raise
    out.close(True)


def _format_of(path, given, allowed, what):
    """The format a file gets, by the library's rule (the CLI's): its name's
    extension, which `given` (if any) must agree with, or for a name that
    says none (/dev/stdout, run.dat) `given` or the default, allowed[0]; a
    file is never written under another format's name."""
    return _jamscope.format_of(_os.fsdecode(_os.fspath(path)), given, allowed, what)


class _Bar:
    """progress=True: a line on stderr, rewritten as the call goes."""

    def __init__(self, label):
        import sys
        self.label, self.out, self.shown = label, sys.stderr, False

    def __call__(self, done, total):
        pct = 100.0 * done / total if total else 100.0
        self.out.write(f"\r{self.label}: {pct:5.1f}% ({done}/{total})")
        self.out.flush()
        self.shown = True

    def close(self):
        if self.shown:
            self.out.write("\n")
            self.out.flush()


@_contextlib.contextmanager
def _progress(progress, label):
    """The calling thread's progress hook for one call: None or False
    nothing, True a line on stderr, a callable called as f(done, total)
    about every 20 ms and at the end (raising in it stops the call)."""
    if progress is None or progress is False:
        yield
        return
    hook = _Bar(label) if progress is True else progress
    if not callable(hook):
        raise TypeError("progress: True, False, None or a callable f(done, total)")
    _jamscope._progress(hook)
    try:
        yield
    finally:
        _jamscope._progress(None)
        if isinstance(hook, _Bar):
            hook.close()


def _init_text(init):
    """An array-like of 0/1 (bool or integers) as the init spec it stands
    for: shape (N,) a ring's literal, (K, N) a road's rows joined by "/"."""
    try:
        a = _np.asarray(init)
    except ValueError as e:
        raise ValueError(f"init: an array of shape (N,) or (K, N): {e}") from None
    if a.dtype != bool and not _np.issubdtype(a.dtype, _np.integer):
        raise ValueError(f"init: an array of 0s and 1s (bool or integers), not {a.dtype}")
    if a.ndim not in (1, 2) or a.size == 0:
        raise ValueError(f"init: an array of shape (N,) or (K, N), not {a.shape}")
    if a.dtype != bool and not _np.isin(a, (0, 1)).all():
        raise ValueError("init: an array of 0s and 1s (bool or integers)")
    rows = _np.atleast_2d(a.astype(_np.uint8))
    return "/".join((row + ord("0")).tobytes().decode() for row in rows)


def _speed_array(speeds, state):
    """init_speed as N speeds: a number for every car, or an array-like of
    shape (N,) of integers (0 where there is no car)."""
    if isinstance(speeds, (bool, _np.bool_)):
        raise ValueError("init_speed: '0', 'max', a speed or an array of speeds, not a bool")
    a = _np.asarray(speeds)
    if a.ndim == 0:
        if not (_np.issubdtype(a.dtype, _np.integer) and a >= 0):
            raise ValueError(f"init_speed: a non-negative integer speed, not {speeds!r}")
        if a > 255:
            raise ValueError("init_speed: a speed above vmax")
        return _np.where(state.ravel() > 0, a, 0).astype(_np.uint8)
    if a.shape != (state.size,) or not _np.issubdtype(a.dtype, _np.integer):
        raise ValueError(f"init_speed: an integer array of shape ({state.size},), one speed "
                         f"a site, not {a.dtype} {a.shape}")
    if (a < 0).any() or (a > 255).any():
        raise ValueError("init_speed: speeds from 0 to vmax")
    if (a[state.ravel() == 0] != 0).any():
        raise ValueError("init_speed: a speed where there is no car")
    return a.astype(_np.uint8)


def _restore(made, speeds, steps):
    """A Sim from its keywords, its init speeds and the steps it took."""
    sim = Sim(**made) if speeds is None else Sim(init_speed=speeds, **made)
    if steps:
        sim.step(steps)
    return sim


class Sim(_jamscope.Sim):
    """One simulation of the paper's models, run in C.

    Every keyword is the CLI's option of that name (``jamscope print
    --help``); all are keyword-only.

    Parameters
    ----------
    model : str, default "slow"
        "slow" (rule 184), "speedy", "road2d" (the multi-row road of section
        5) or "nasch" (Nagel-Schreckenberg, the random model).
    N : int, optional
        The sites; taken from a literal ``init`` when not given.
    K : int, optional
        The road's rows (``model="road2d"``); taken from a literal.
    init : str or array-like
        The initial configuration: any init spec ("0011011100010",
        "random:rho=0.3,seed=1", "random:m=M,seed=S", "jam:m=M",
        "sturmian:rho=0.4", "blocked:k=1" for the road, ...), a pattern file
        ("rle:glider.rle", Golly's RLE; "@rows.txt", one 0/1 row a line, read
        by the CLI's own C code), or an array of 0s and 1s (bool or integers)
        of shape (N,), or (K, N) for the road.
    lattice : str, default "ring"
        "ring" (periodic), "line" (the unbounded line, computed exactly in
        ``window``) or "open" (a road fed at site 0 and drained past N - 1).
    window : (int, int), optional
        The line's shown sites a..b (``lattice="line"``, required there).
    tracers : list of str, optional
        Passive tracers, e.g. ``["forward@5", "backward"]``; observe() has
        their positions.
    dual : bool, default False
        Run the dual map T*Y = (T Y*)*.
    start : int, default 0
        Begin a ring at this step, computed at once.
    rows : str, default "closed"
        The road beyond rows 0..K-1: "closed" (the paper's), "walls" or
        "periodic".
    lane_change : str, default "left-first"
        The road's rule: "left-first", "right-first" or "none".
    horizon : int, optional
        The line's steps (default 1000).
    tags : (int, int), optional
        Two particles of the line followed (slow model).
    threads : int, default 1
        2 (or 0) steps rings of 2^20 sites and more on two threads.
    vmax : int, optional
        nasch: the speed limit V (default 5).
    p : float, optional
        nasch: the braking probability (default 0.25); road2d: braking (0:
        none).
    p0 : float, optional
        nasch: a standing car brakes with p0 (slow-to-start; default: p).
    seed : int, optional
        The dynamics' seed (default 1): nasch's braking, road2d's with p, the
        open road's entries and exits.
    init_speed : str, int or array-like, optional
        nasch: "0" (cars standing, the default), "max" (min(V, gap)), a
        speed for every car (0..V), or an integer array of shape (N,), each
        site's car's speed (0 where there is none), as ``speeds`` reads them.
    compete : str, default "occupied"
        The road's (x, y-2) test: "occupied" (the paper's) or "moving".
    alpha, beta : float or sequence of floats, optional
        The open road's entry and exit probabilities, in (0, 1] (required
        there): a car enters empty site 0 with probability alpha, the first
        car leaves past the end with probability beta.  road2d: one rate for
        every row or a sequence of K, one a row.
    zones : list of (int, int, int or None, float or None), optional
        The open road's bottlenecks (first, last, vmax, p), the CLI's --zone.
    ramps : list of (int, float), optional
        The open road's on-ramps (site, rate), the CLI's --ramp.

    Attributes
    ----------
    t : int
        The step: the steps taken (plus ``start``).
    N, K, m : int
        The sites (the line's window's width), the rows, the particles.
    model, lattice : str
        As given.
    window, horizon
        The line's window and steps (None elsewhere).
    state : numpy.ndarray
        The configuration, uint8 of shape (N,) or (K, N), a new copy.
    speeds : numpy.ndarray or None
        nasch: each site's car's speed now (0 where there is none): NaSch's
        state v(t), the jump each car made in the step into t.
    random : dict or None
        nasch's parameters (vmax, p, p0, seed, init_speed_max).

    Notes
    -----
    One rule for the time of an observable: observe() at t describes the
    configuration at t and the step t -> t+1 leaving it, as the rows of
    `jamscope stats` do, so ``observe()["moves"]`` (and ``velocity``) at
    t is the sum of ``speeds`` at t+1, while ``speeds`` at t are the
    jumps into t.  On the open road observe() also has the next step's ``entered``,
    ``left`` and ``middle`` (cars crossing the middle bond), and copies and
    pickles of a Sim are the same run (see ``__reduce__``).
    """

    def __init__(self, *, model="slow", N=None, K=None, init=None, lattice="ring",
                 window=None, tracers=None, dual=False, start=0, rows="closed",
                 lane_change="left-first", horizon=None, tags=None, threads=1, vmax=None,
                 p=None, p0=None, seed=None, init_speed=None, compete="occupied", alpha=None,
                 beta=None, zones=None, ramps=None):
        if init is not None and not isinstance(init, str):
            init = _init_text(init)
        speeds = None
        if init_speed is not None and not isinstance(init_speed, str):
            # A number (every car's) or an array (each site's car's): set
            # once the cars are placed.
            speeds, init_speed = init_speed, None
        given = dict(model=model, N=N, K=K, init=init, lattice=lattice, window=window,
                     tracers=tracers, dual=dual, start=start, rows=rows,
                     lane_change=lane_change, horizon=horizon, tags=tags, threads=threads,
                     vmax=vmax, p=p, p0=p0, seed=seed, init_speed=init_speed,
                     compete=compete, alpha=alpha, beta=beta, zones=zones, ramps=ramps)
        # None is "not given", as the C type reads a missing keyword.
        made = {k: v for k, v in given.items() if v is not None}
        super().__init__(**made)
        if speeds is not None:
            speeds = _speed_array(speeds, self.state)
            self._set_speeds(speeds)
        # What made it, for copies and pickles.
        self._made = (made, speeds, self.t)

    def __reduce__(self):
        """A copy or a pickle is the Sim made again from its keywords and
        stepped to the same t (the generator is keyed by the step, so the
        random models are the same run): exact, and as fast as stepping
        (a ring without tracers jumps there)."""
        made, speeds, t0 = self._made
        return (_restore, (made, speeds, self.t - t0))

    def _repr_png_(self):
        """Jupyter's picture of a Sim: the space-time diagram of its next
        steps (at most 400; a wide ring area-averaged to 800 pixels), drawn
        from a copy, so showing a Sim does not move it."""
        import copy
        import tempfile
        twin = copy.copy(self)
        steps = max(16, min(400, self.N))
        size = {} if self.N * self.K <= 800 else dict(width=800)
        with tempfile.TemporaryDirectory() as d:
            path = _os.path.join(d, "sim.png")
            twin.save_diagram(path, steps, **size)
            with open(path, "rb") as f:
                return f.read()

    def step(self, steps=1, *, progress=None):
        """Advances `steps` steps.  A ring without tracers jumps there
        exactly in O(N); other lattices step, releasing the GIL; Ctrl-C
        interrupts.  ``progress``: True shows a line on stderr, a callable
        is called as ``progress(done, total)`` (steps) about every 20 ms."""
        with _progress(progress, "step"):
            super().step(steps)

    def diagram(self, steps, width=None, height=None, *, progress=None):
        """The space-time diagram of rows t, t+1, ..., t+steps as a numpy
        array, advancing the Sim by `steps`.  Without a size: the exact
        cells, uint8 of shape (steps+1, N), or (steps+1, K, N) for the
        road.  With width and/or height: the pixels save_diagram (and
        `jamscope diagram --width/--height`) draws, as float64 occupied
        shares of shape (rows, columns) (road: (rows, K, columns), the
        columns of each row's panel, width being the image's with its K
        panels and the 2-pixel rules between them).  One rule for both:
        the cells at the largest integer scale that fits inside width x
        height (a missing side is no bound), each cell s x s entries of 0
        or 1; or, if not even one pixel a cell fits, exactly width x height
        (a missing side following the aspect), each entry the exact
        area-weighted share of occupied cells under the pixel, computed
        streaming (memory: the array and one row).
        Releases the GIL; Ctrl-C interrupts; ``progress`` as step's (the
        rows done)."""
        with _progress(progress, "diagram"):
            return super().diagram(steps, width, height)

    def save_stats(self, path, steps, *, warmup=None, cycle=True, cycle_limit=None,
                   format=None):
        """Writes `jamscope stats` of this Sim's configuration to `path`:
        one record a step t = 0..steps, then the summary, as CSV (a
        ``# key=value`` line each) or JSON, byte for byte the CLI's.

        The table runs from t = 0 on simulations made again from the Sim's
        keywords; the Sim itself does not move.

        Parameters
        ----------
        path : str or os.PathLike
            A .csv or .json file (or ``format`` for a name that says
            none), written whole or not at all.
        steps : int
            The last step T of the records.
        warmup : int, optional
            Time averages over t = warmup..T in the summary (the CLI's
            ``--warmup``; always there for the random models).
        cycle : bool, default True
            Search for the exact transient and period (``--no-cycle``
            when False).
        cycle_limit : int, optional
            Give the search up after this many steps (``--cycle-limit``).
        format : {"csv", "json"}, optional
            The format, where the name does not say it.
        """
        fmt = _format_of(path, format, ("csv", "json"), "save_stats")
        with _output_file(path) as fd:
            self._stats(fd, steps, fmt == "json", warmup, bool(cycle),
                        0 if cycle_limit is None else cycle_limit)

    def save_diagram(self, path, steps, *, style="paper", width=None, height=None,
                     scale=None, grid=False, window=4, axes=False, worldlines=False,
                     title=None, format=None):
        """Writes the space-time diagram of steps t..t+steps to `path`,
        advancing the Sim, as `jamscope diagram` does.

        A .png is the streamed diagram (cells at an integer scale, or
        area-averaged into width x height); ``axes=True`` (and every .pdf or
        .svg) makes the figure with axes, title and legend (world lines with
        ``worldlines=True``).  ``style``: paper, flow, holes or density.  The
        file appears whole when complete (written beside its name and
        renamed); a symbolic link is written through.
        """
        fmt = _format_of(path, format, _DIAGRAM_FORMATS, "save_diagram")
        if worldlines and not (axes or fmt != "png"):
            raise ValueError("worldlines: world lines are drawn in figures: add axes=True")
        if scale is not None and (width is not None or height is not None):
            raise ValueError("scale: give scale or width/height, not both")
        text = [
            ("Software", f"jamscope {__version__}"),
            ("Title", "space-time diagram"),
            ("Model", self._label()),
            ("N", str(self.N)),
            ("T", str(steps)),
            ("Style", style),
        ]
        if title is None:
            title = self._default_title()
        with _output_file(path) as fd:
            self._save_diagram(fd, steps, format=fmt, axes=bool(axes) or fmt != "png",
                               style=style, width=width or 0, height=height or 0,
                               scale=scale or 0, grid=grid, window=window,
                               worldlines=worldlines, title=title, text=text)

    def _default_title(self):
        return self._title()  # the CLI's title for this Sim (the library's)

    def animate(self, path, steps, *, width=960, height=540, substeps=4, fps=25,
                view="strip", gl="osmesa", title=None, hold=0.0, format=None, lines=1,
                span=None, follow=None, png_level=None):
        """Writes an animation of steps t..t+steps to `path`, advancing the
        Sim, drawn with OpenGL shaders off-screen as `jamscope animate`
        does: a looping GIF, an MP4 (H.264) or a WebM (VP9), by the name
        (or ``format``); ``substeps`` images a step eased between, ``fps``
        frames a second, ``hold`` seconds more of the last image, ``view``
        "strip" or "ring", ``gl`` "osmesa" or "egl".  A long ring in the
        strip view reads as the CLI's --lines, --span and --follow make it:
        ``lines`` strips one under the other, ``span`` sites shown, and
        ``follow`` "jam" (the longest jam, eased) or "tracer" (the first
        tracer) for the shown sites to follow.  A name with one %d
        (``"frames/%05d.png"``) gets one PNG file an image, as the CLI's,
        at zlib level ``png_level`` (1 fastest to 9 smallest; default 3).

        Returns an `Animation` of the file, which a notebook shows inline
        (the GIF as an image, the video playing)."""
        fmt = _format_of(path, format, ("gif", "mp4", "webm", "png"), "animate")
        opts = dict(width=width, height=height, substeps=substeps, fps=fps, view=view, gl=gl,
                    title=title, format=fmt, hold=hold, lines=lines)
        if span is not None:
            opts["span"] = span
        if follow is not None:
            opts["follow"] = follow
        if png_level is not None:
            opts["png_level"] = png_level
        if fmt == "png":
            self._animate(-1, steps, pattern=_os.fspath(path), **opts)
        else:
            with _output_file(path) as fd:
                self._animate(fd, steps, **opts)
        return Animation(path, fmt)


def sweep(model="slow", N=None, densities=None, seeds=1, steps=0, tracers=False,
          dual=False, K=None, lane_change=None, rows="closed", threads=0, vmax=None, p=None,
          p0=None, warmup=None, compete="occupied", lattice="ring", alpha=None, beta=None,
          executor=None, progress=None):
    """The fundamental diagram's sweep, as `jamscope sweep`: for every
    density and seed 1..seeds, a ring of N sites with round(rho N)
    particles (random:m=M,seed=S) run to its periodic regime (or `steps`
    steps), measured there.  ``model="road2d"`` sweeps roads of K rows (K
    an int or a list; ``lane_change`` a rule or a list of them).

    Returns a `SweepResult`: a dict of numpy arrays, one entry per point
    (variants, then densities, then seeds), keyed as the CLI's CSV
    columns, whose ``to_pandas()`` and ``to_xarray()`` give a DataFrame
    and a Dataset with the grid as index and coordinates.  The columns:
    density (also as rho, the same array: the CLI's CSV names the column
    rho), seed, velocity, flow, transient and period (-1 where no period
    was found), m, velocity_exact (Fractions), tracer_forward and
    tracer_backward (with tracers=True; nan where unmeasured), K and
    lane_change (roads; an array of str).  Runs on all cores (threads=0) with the GIL
    released; Ctrl-C interrupts.

    ``model="nasch"`` (with vmax, p, p0 as the CLI's) is random: each
    point (seed S places the cars and drives the dynamics) runs `steps`
    steps and is averaged over t = warmup..steps (default steps // 2):
    velocity, flow, their within-run errors velocity_se and flow_se (batch
    means), m, and with tracers the mean jumps a step tracer_forward and
    tracer_backward.  Average over the seeds for the CLI's rows.

    ``lattice="open"`` is `jamscope sweep --lattice open`: the open road's
    phase diagram over the grid of ``alpha`` x ``beta`` (array-likes of
    rates in (0, 1]), each point a road of N sites from empty with seed S
    driving its entries, exits and braking, `steps` steps averaged over
    t = warmup..steps (default steps // 2): one entry a point (alpha-major,
    then beta, then seed) of alpha, beta, seed, current (cars a step
    through the middle bond), bulk_density (sites N/4 .. 3N/4 - 1) and
    their batch-means errors current_se and bulk_density_se.

    ``seeds`` is a count S (the seeds 1..S, as the CLI's) or a sequence of
    seeds (``range(100, 110)``, ``[3, 7, 11]``): each point once for each,
    in the order given.

    ``progress``: True shows a line on stderr as the points are done, a
    callable is called as ``progress(done, total)`` about every 20 ms (the
    points done; raising in it stops the sweep).

    ``executor`` (any object with ``submit(fn, *args)`` returning a future:
    a ``concurrent.futures`` executor, a ``dask.distributed.Client``) runs
    the grid in parts there, the densities (or the alphas) split among its
    tasks, each part a sweep of its own: the same arrays, point for point
    and bit for bit, as the sweep in this process.
    """
    kw = dict(model=model, N=N, densities=densities, seeds=seeds, steps=steps,
              tracers=tracers, dual=dual, K=K, lane_change=lane_change, rows=rows,
              threads=threads, vmax=vmax, p=p, p0=p0, warmup=warmup, compete=compete,
              lattice=lattice, alpha=alpha, beta=beta)
    if executor is not None:
        return _sweep_result(_sweep_on(executor, kw), lattice)
    with _progress(progress, "sweep"):
        if not _is_count(seeds):
            return _sweep_result(_sweep_seeds(kw), lattice)
        return _sweep_result(_sweep_here(**kw), lattice)


def _is_count(seeds):
    return seeds is None or isinstance(seeds, (int, _np.integer)) or (
        isinstance(seeds, (float, str)))


def _sweep_seeds(kw):
    """A sweep over a sequence of seeds: one sweep a seed (its first seed
    that one), joined along the seeds, in the order given."""
    raw = _np.asarray(kw["seeds"], dtype=object).ravel()
    try:
        given = [int(s) for s in raw]
    except (TypeError, ValueError):
        raise ValueError("seeds: a count, or a sequence of non-negative integer seeds") from None
    # Below 2^63: the seed column is int64.
    if not given or any(s < 0 or s >= 2**63 for s in given) or any(
            not float(s).is_integer() for s in raw):
        raise ValueError("seeds: a count, or a sequence of integer seeds from 0 to 2^63 - 1")
    parts = [_sweep_here(**{**kw, "seeds": 1}, _seed_first=s) for s in given]
    joined = {}
    for key, first in parts[0].items():
        cols = [_np.asarray(r[key], dtype=object) if isinstance(r[key], list) else r[key]
                for r in parts]
        whole = _np.stack(cols, axis=-1).reshape(-1)  # each point's seeds in a row
        joined[key] = whole.tolist() if isinstance(first, list) else whole
    return joined


def _sweep_here(model="slow", N=None, densities=None, seeds=1, steps=0, tracers=False,
                dual=False, K=None, lane_change=None, rows="closed", threads=0, vmax=None,
                p=None, p0=None, warmup=None, compete="occupied", lattice="ring", alpha=None,
                beta=None, _seed_first=0):
    if lattice == "open":
        if densities is not None or tracers or dual or K is not None:
            raise ValueError("lattice: the open road's sweep takes alpha and beta, not "
                             "densities, tracers, dual or K")
        rates = [None if r is None else _np.asarray(r).ravel().tolist() for r in (alpha, beta)]
        return _jamscope.open_sweep(model=model, N=N, alpha=rates[0], beta=rates[1],
                                    seeds=seeds, steps=steps, warmup=warmup, threads=threads,
                                    vmax=vmax, p=p, p0=p0, seed_first=_seed_first)
    if lattice != "ring":
        raise ValueError(f"lattice: a sweep is of rings or of the open road, not {lattice!r}")
    if N is None:
        raise ValueError("N: give the ring's size")
    if densities is None:
        raise ValueError("densities: give the densities, e.g. numpy.linspace(0.05, 0.95, 19)")
    rhos = _np.asarray(densities)
    if rhos.dtype.kind not in "biuf":
        raise TypeError(f"densities: expected real numbers, got an array of {rhos.dtype}")
    if rhos.size > 1_000_000:
        raise ValueError("densities: more than 1000000 densities (the CLI's bound)")
    # Each number goes to C as it is, which checks it (no int() or float()
    # rounding a 2.5 or dropping an imaginary part on the way).
    r = _jamscope.sweep(model=model, N=N, densities=rhos.ravel().tolist(), seeds=seeds,
                           steps=steps, tracers=bool(tracers), dual=bool(dual), K=K,
                           lane_change=lane_change, rows=rows, threads=threads, vmax=vmax,
                           p=p, p0=p0, warmup=warmup, compete=compete,
                           seed_first=_seed_first)
    if "lane_change" in r:  # an array, as every column is
        r["lane_change"] = _np.array(r["lane_change"], dtype=str)
    return r


def _sweep_part(kw):
    """One part of a sweep on an executor's worker."""
    return sweep(**kw)


def _sweep_on(executor, kw):
    """The sweep in parts on `executor`: its outer axis (the densities, or
    the open road's alphas) in chunks, each chunk a sweep, joined in the
    grid's order: variants, then the outer axis, then the inner points
    (the seeds; the open road's betas and seeds)."""
    opened = kw["lattice"] == "open"
    outer = "alpha" if opened else "densities"
    if kw[outer] is None or kw.get("seeds") is None:
        return sweep(**kw)  # the sweep's own error names what is missing
    values = _np.asarray(kw[outer]).ravel()
    if values.size == 0:
        return sweep(**kw)
    seeds = kw["seeds"] if _is_count(kw["seeds"]) else _np.asarray(kw["seeds"]).size
    inner = int(seeds) * (_np.asarray(kw["beta"]).size if opened else 1)
    chunks = [c for c in _np.array_split(values, min(values.size, 32)) if c.size]
    futures = [executor.submit(_sweep_part, {**kw, outer: c.tolist()}) for c in chunks]
    results = [f.result() for f in futures]
    joined = {}
    for key, first in results[0].items():
        parts = []
        for c, r in zip(chunks, results):
            a = _np.asarray(r[key], dtype=object) if isinstance(r[key], list) else r[key]
            parts.append(a.reshape(-1, c.size, inner))  # variants x chunk x inner
        whole = _np.concatenate(parts, axis=1).reshape(-1)
        joined[key] = whole.tolist() if isinstance(first, list) else whole
    return joined


def check(*, max_n=16, seed=1, random=True):
    """The paper's claims checked as `jamscope check` checks them (every
    configuration of every ring up to max_n sites, roads, windows of the
    line, and with random=True random large rings from `seed`), by the
    same library code.  Returns one dict a row of the CLI's table, in its
    order: claim, source, sizes ("N=1..16 r<=4097"), tried, verdict
    ("holds", "FAILS", "confirmed", "contradicted", "differs", "not
    tried"), kind ("math", "paper", "measured"), section, statement,
    reading, example and clear (the smallest and the first clear
    counterexample, as the CLI prints them, where contradicted), note
    (what was measured, where it holds), gallery, and smallest and
    clearest as configurations ({"kind": "ring" | "road" | "line",
    "bits": ..., and the line's tagged "a", "b"}).  Releases the GIL."""
    return _jamscope.check(max_n=max_n, seed=seed, random=random)


def report(path, *, max_n=16, seed=1, random=True, format=None):
    """Writes the paper, verified, to `path`, byte for byte what `jamscope
    report -o path` writes with the same options: check()'s claims run,
    then set section by section with their statements, readings, verdicts,
    counterexamples and figures.  A .pdf is the PDF; a .html (or
    ``format="html"``) one self-contained web page with a table of
    contents, every claim an anchor (``report.html#var-pr-unb``) and the
    figures as inline SVG.  Returns check()'s rows."""
    fmt = _format_of(path, format, ("pdf", "html"), "report")
    with _output_file(path) as fd:
        return _jamscope.report(fd=fd, max_n=max_n, seed=seed, random=random,
                                html=fmt == "html")


_PLOT_KINDS = ("fundamental", "tracer", "variational", "transient", "hysteresis")


def plot_data(kind, *, model="slow", N=None, seeds=5, density=None, vmax=None, p=None,
              p0=None, steps=None, threads=0, alpha=None, beta=None, from_csv=None):
    """The data of one of `jamscope plot`'s figures, computed by the same
    library call: ``kind`` is "fundamental", "tracer", "variational",
    "transient", "hysteresis" or "profile" (the open road's density
    profiles in its three phases' cases) or "phase" (its phase diagram over
    the entry and exit rates ``alpha`` and ``beta``, array-likes of rates
    in (0, 1], default 0.05 to 1 in steps of 0.05; N default 400, steps
    100 N); ``model="nasch"`` the random model (with
    ``vmax``, ``p`` (one value or up to six, a series each), ``p0``
    (slow-to-start) and ``steps``); ``N`` the ring (default 1000;
    variational 400, transient 60), ``seeds`` the configurations a density,
    ``density`` the variational plot's (default 0.4).  ``from_csv`` (a
    path) reads a sweep's CSV instead of running, as ``jamscope plot
    --from``: `jamscope sweep`'s (or merged shards') for "fundamental" and
    "tracer", `sweep --lattice open`'s for "phase"; a file that is not
    one is a ValueError naming it and the line.

    Returns ``{"title", "xlabel", "xlim", "panels": [{"ylabel", "ylim",
    "series": [{"label", "kind", "x", "y", "lo", "hi", "colour",
    "dashed"}]}]}``: ``kind`` is "line", "points", "band" or "errorbars";
    x, y (and lo, hi for bands and error bars, else None) float64 arrays;
    colour 0 is the paper's theory (black), 1.. the measured series.  The
    phase diagram is maps instead of panels: ``{"title", "xlabel", "ylabel",
    "maps": [{"title", "x", "y", "z", "zlim", "scale", "lines"}]}`` with
    ``z[i, j]`` the value at ``y[i]`` (beta), ``x[j]`` (alpha); ``lines``
    are series (the phase boundaries)."""
    return _jamscope.figure(kind, **_plot_args(model, N, seeds, density, vmax, p, p0, steps,
                                                threads, alpha, beta, from_csv))


def plot(kind, path, *, model="slow", N=None, seeds=5, density=None, vmax=None, p=None,
         p0=None, steps=None, threads=0, format=None, size=None, title=None, no_title=False,
         xlabel=None, ylabel=None, font_size=None, palette=None, dpi=None, alpha=None,
         beta=None, from_csv=None):
    """Writes one of `jamscope plot`'s figures to `path` (.png, .pdf or
    .svg), byte for byte the CLI's: ``plot("fundamental", "fd.pdf")`` is
    ``jamscope plot fundamental -o fd.pdf``.  The data keywords are
    plot_data's; the figure's are the CLI's figure options: ``size``
    ("3.4x2.6in", "8.6cm"), ``title`` or ``no_title``, ``xlabel``,
    ``ylabel``, ``font_size`` (points), ``palette`` ("okabe-ito", "tab10",
    "grey") and ``dpi`` (a PNG's).  ``from_csv``: the figure of a sweep's
    CSV, as plot_data's and ``jamscope plot --from``."""
    fmt = _format_of(path, format, _DIAGRAM_FORMATS, "plot")
    opts = _plot_args(model, N, seeds, density, vmax, p, p0, steps, threads, alpha, beta,
                      from_csv)
    style = dict(size=size, title=title, no_title=bool(no_title), xlabel=xlabel,
                 ylabel=ylabel, font_size=font_size, palette=palette, dpi=dpi)
    opts.update({k: v for k, v in style.items() if v is not None})
    with _output_file(path) as fd:
        _jamscope.figure(kind, fd=fd, format=fmt, **opts)


def _plot_args(model, N, seeds, density, vmax, p, p0, steps, threads, alpha=None, beta=None,
               from_csv=None):
    given = dict(N=N, density=density, vmax=vmax, p=p, p0=p0, steps=steps,
                 from_csv=None if from_csv is None else _os.fspath(from_csv))
    opts = {k: v for k, v in given.items() if v is not None}
    for name, rates in (("alpha", alpha), ("beta", beta)):
        if rates is not None:
            opts[name] = _np.asarray(rates, dtype=float).ravel().tolist()
    opts.update(model=model, seeds=seeds, threads=threads)
    return opts


_ANIM_KEYS = ("width", "height", "substeps", "fps", "view", "gl", "title", "hold", "format",
              "lines", "span", "follow", "png_level")
_DIAGRAM_KEYS = ("style", "width", "height", "scale", "grid", "window", "axes", "worldlines",
                 "title", "format")


def animate(path, *, steps, **kwargs):
    """A GIF in one call: ``animate("road.gif", steps=40, model="road2d",
    N=40, K=3, init="random:rho=0.35,seed=2", fps=12)``.  The Sim's keywords
    and Sim.animate's are both accepted; returns the `Animation`."""
    anim = {k: kwargs.pop(k) for k in _ANIM_KEYS if k in kwargs}
    return Sim(**kwargs).animate(path, steps, **anim)


def save_stats(path, *, steps, **kwargs):
    """The stats table in one call: ``save_stats("s.csv", steps=20,
    init="0011011100010")``, as ``jamscope stats``.  The Sim's keywords and
    Sim.save_stats's are both accepted."""
    opts = {k: kwargs.pop(k) for k in ("warmup", "cycle", "cycle_limit", "format")
            if k in kwargs}
    Sim(**kwargs).save_stats(path, steps, **opts)


def save_diagram(path, *, steps, **kwargs):
    """A diagram or figure in one call: ``save_diagram("d.pdf", steps=7,
    init="0011011100010")``.  The Sim's keywords and Sim.save_diagram's are
    both accepted."""
    opts = {k: kwargs.pop(k) for k in _DIAGRAM_KEYS if k in kwargs}
    Sim(**kwargs).save_diagram(path, steps, **opts)
