"""What sweeps and animations hand back: a sweep's columns that also know
their grid (for pandas and xarray), and an animation's file that shows
itself in a notebook."""

import base64 as _base64
import os as _os


class SweepResult(dict):
    """A sweep's result: a dict of numpy arrays, one entry per point,
    keyed as the CLI's CSV columns (see `jamscope.sweep`), that also knows
    which of its columns are the grid's coordinates (`grid`): K and
    lane_change (roads), then density, then seed; the open road's alpha,
    beta, seed.

    ``to_pandas()`` is a DataFrame indexed by the grid, ``to_xarray()`` a
    Dataset with the grid as its dimensions and coordinates.  pandas and
    xarray are imported only when asked for (Debian's python3-pandas and
    python3-xarray)."""

    def __init__(self, columns, grid):
        super().__init__(columns)
        self.grid = tuple(g for g in grid if g in columns)

    def __reduce__(self):
        return (SweepResult, (dict(self), self.grid))

    def to_pandas(self):
        """A pandas DataFrame, a row per point in the sweep's order,
        indexed by the grid's columns (a MultiIndex); every other column
        as it is (``rho``, the same numbers as the index's ``density``, is
        left out)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("to_pandas: needs pandas (Debian: apt-get install "
                              "python3-pandas)") from None
        cols = {k: (list(v) if isinstance(v, list) else v) for k, v in self.items()
                if not (k == "rho" and "density" in self.grid)}
        return pandas.DataFrame(cols).set_index(list(self.grid))

    def to_xarray(self):
        """An xarray Dataset with one dimension per grid column (its
        coordinates the values swept, in increasing order) and every other
        column a variable over them; a point the sweep did not run (never,
        for a whole grid) would be NaN.  Repeated densities or seeds cannot
        be a grid: ValueError."""
        try:
            import xarray  # noqa: F401  (pandas' to_xarray needs it)
        except ImportError:
            raise ImportError("to_xarray: needs xarray (Debian: apt-get install "
                              "python3-xarray)") from None
        frame = self.to_pandas()
        if not frame.index.is_unique:
            raise ValueError("to_xarray: a grid coordinate repeats (the same density or seed "
                             "twice); use to_pandas()")
        return frame.to_xarray()


def sweep_result(columns, lattice):
    """The SweepResult of a sweep's columns on `lattice`."""
    grid = ("alpha", "beta", "seed") if lattice == "open" else (
        "K", "lane_change", "density", "seed")
    return SweepResult(columns, grid)


_MIME = {"gif": "image/gif", "mp4": "video/mp4", "webm": "video/webm"}
# Above this a notebook gets a link to the file rather than its bytes: an
# inline video is stored in the notebook, and tens of MB make it unusable.
_EMBED_MAX = 20 << 20


class Animation:
    """An animation written by `Sim.animate`: its ``path`` and ``format``
    (gif, mp4, webm, or png for a sequence of frames named by a %d
    pattern).  In Jupyter it shows itself: a GIF as an image, an MP4 or a
    WebM as a looping inline video (the file's bytes in the page, up to
    20 MB; larger files are linked by their path), the frames as the
    first one.  ``os.fspath(animation)`` is the path."""

    def __init__(self, path, format):
        self.path = _os.fspath(path)
        self.format = format

    def __fspath__(self):
        return self.path

    def __repr__(self):
        return f"Animation({self.path!r}, format={self.format!r})"

    def _file(self):
        return self.path % 0 if self.format == "png" else self.path

    def _repr_html_(self):
        path = self._file()
        try:
            size = _os.path.getsize(path)
        except OSError:
            return None
        if size > _EMBED_MAX:
            src = _html_attr(path)
        else:
            with open(path, "rb") as f:
                data = _base64.b64encode(f.read()).decode("ascii")
            src = f"data:{_MIME.get(self.format, 'image/png')};base64,{data}"
        alt = _html_attr(f"animation {self.path}")
        if self.format in ("mp4", "webm"):
            return (f'<video src="{src}" controls autoplay loop muted playsinline '
                    f'title="{alt}"></video>')
        return f'<img src="{src}" alt="{alt}">'


def _html_attr(text):
    return (text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")
            .replace(">", "&gt;"))

