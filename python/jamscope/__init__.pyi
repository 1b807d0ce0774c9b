# Type stubs for jamscope (PEP 561): the public API as the package defines
# it; tests/test_stubs.py holds every signature here to the runtime's.
import os
from concurrent.futures import Executor
from fractions import Fraction
from typing import Any, Callable, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, os.PathLike[str]]
_Init = Union[str, npt.ArrayLike]
_Rates = Union[float, Sequence[float], npt.ArrayLike]
_Seeds = Union[int, Sequence[int], range, npt.ArrayLike]
_Progress = Union[None, bool, Callable[[int, int], Any]]

class Sim:
    t: int
    N: int
    K: int
    m: int
    model: str
    lattice: str
    window: Optional[Tuple[int, int]]
    horizon: Optional[int]
    random: Optional[dict[str, Any]]
    @property
    def state(self) -> npt.NDArray[np.uint8]: ...
    @property
    def speeds(self) -> Optional[npt.NDArray[np.uint8]]: ...
    def __init__(self, *, model: str = ..., N: Optional[int] = ..., K: Optional[int] = ...,
                 init: Optional[_Init] = ..., lattice: str = ...,
                 window: Optional[Tuple[int, int]] = ..., tracers: Optional[Sequence[str]] = ...,
                 dual: bool = ..., start: int = ..., rows: str = ..., lane_change: str = ...,
                 horizon: Optional[int] = ..., tags: Optional[Tuple[int, int]] = ...,
                 threads: int = ..., vmax: Optional[int] = ..., p: Optional[float] = ...,
                 p0: Optional[float] = ..., seed: Optional[int] = ...,
                 init_speed: Union[None, str, int, npt.ArrayLike] = ..., compete: str = ...,
                 alpha: Optional[_Rates] = ..., beta: Optional[_Rates] = ...,
                 zones: Optional[Sequence[Tuple[int, int, Optional[int], Optional[float]]]] = ...,
                 ramps: Optional[Sequence[Tuple[int, float]]] = ...) -> None: ...
    def step(self, steps: int = ..., *, progress: _Progress = ...) -> None: ...
    def observe(self) -> dict[str, Any]: ...
    def summary(self, max_steps: int = ...) -> dict[str, Any]: ...
    def diagram(self, steps: int, width: Optional[int] = ..., height: Optional[int] = ..., *,
                progress: _Progress = ...) -> npt.NDArray[Any]: ...
    def save_stats(self, path: _Path, steps: int, *, warmup: Optional[int] = ...,
                   cycle: bool = ..., cycle_limit: Optional[int] = ...,
                   format: Optional[str] = ...) -> None: ...
    def save_diagram(self, path: _Path, steps: int, *, style: str = ...,
                     width: Optional[int] = ..., height: Optional[int] = ...,
                     scale: Optional[int] = ..., grid: bool = ..., window: int = ...,
                     axes: bool = ..., worldlines: bool = ..., title: Optional[str] = ...,
                     format: Optional[str] = ...) -> None: ...
    def animate(self, path: _Path, steps: int, *, width: int = ..., height: int = ...,
                substeps: int = ..., fps: int = ..., view: str = ..., gl: str = ...,
                title: Optional[str] = ..., hold: float = ..., format: Optional[str] = ...,
                lines: int = ..., span: Optional[int] = ...,
                follow: Optional[Literal["jam", "tracer"]] = ...,
                png_level: Optional[int] = ...) -> "Animation": ...
    def __reduce__(self) -> Any: ...
    def _repr_png_(self) -> bytes: ...

class SweepResult(dict[str, Any]):
    grid: Tuple[str, ...]
    def __init__(self, columns: dict[str, Any], grid: Sequence[str]) -> None: ...
    def to_pandas(self) -> Any: ...
    def to_xarray(self) -> Any: ...

class Animation:
    path: str
    format: str
    def __init__(self, path: _Path, format: str) -> None: ...
    def __fspath__(self) -> str: ...
    def _repr_html_(self) -> Optional[str]: ...

def sweep(model: str = ..., N: Optional[int] = ..., densities: Optional[npt.ArrayLike] = ...,
          seeds: _Seeds = ..., steps: int = ..., tracers: bool = ..., dual: bool = ...,
          K: Union[None, int, Sequence[int]] = ...,
          lane_change: Union[None, str, Sequence[str]] = ..., rows: str = ...,
          threads: int = ..., vmax: Optional[int] = ..., p: Optional[float] = ...,
          p0: Optional[float] = ..., warmup: Optional[int] = ..., compete: str = ...,
          lattice: str = ..., alpha: Optional[npt.ArrayLike] = ...,
          beta: Optional[npt.ArrayLike] = ...,
          executor: Optional[Executor] = ...,
          progress: _Progress = ...) -> "SweepResult": ...
def check(*, max_n: int = ..., seed: int = ..., random: bool = ...) -> list[dict[str, Any]]: ...
def report(path: _Path, *, max_n: int = ..., seed: int = ...,
           random: bool = ..., format: Optional[str] = ...) -> list[dict[str, Any]]: ...
def plot_data(kind: str, *, model: str = ..., N: Optional[int] = ..., seeds: int = ...,
              density: Optional[float] = ..., vmax: Optional[int] = ...,
              p: Union[None, float, Sequence[float]] = ..., p0: Optional[float] = ...,
              steps: Optional[int] = ..., threads: int = ...,
              alpha: Optional[npt.ArrayLike] = ...,
              beta: Optional[npt.ArrayLike] = ...,
              from_csv: Optional[_Path] = ...) -> dict[str, Any]: ...
def plot(kind: str, path: _Path, *, model: str = ..., N: Optional[int] = ..., seeds: int = ...,
         density: Optional[float] = ..., vmax: Optional[int] = ...,
         p: Union[None, float, Sequence[float]] = ..., p0: Optional[float] = ...,
         steps: Optional[int] = ..., threads: int = ..., format: Optional[str] = ...,
         size: Optional[str] = ..., title: Optional[str] = ..., no_title: bool = ...,
         xlabel: Optional[str] = ..., ylabel: Optional[str] = ...,
         font_size: Optional[float] = ..., palette: Optional[str] = ...,
         dpi: Optional[int] = ..., alpha: Optional[npt.ArrayLike] = ...,
         beta: Optional[npt.ArrayLike] = ...,
         from_csv: Optional[_Path] = ...) -> None: ...
def animate(path: _Path, *, steps: int, **kwargs: Any) -> "Animation": ...
def save_diagram(path: _Path, *, steps: int, **kwargs: Any) -> None: ...
def save_stats(path: _Path, *, steps: int, **kwargs: Any) -> None: ...
