# Type stubs of the C++ extension (src/python/module.cpp); tests/python checks they match it.
from __future__ import annotations

import os
from typing import Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
SPEC_FORMAT_VERSION: int

Float64Array = npt.NDArray[np.float64]
TimesLike = Union[Sequence[float], npt.ArrayLike]
#: Told progress(done, total) now and then during long work, and at the end.
ProgressCallback = Callable[[float, float], object]

class State:
    """The state of the body at one time; vectors in the world frame."""
    @property
    def time(self) -> float: ...
    @property
    def position(self) -> Float64Array: ...
    @property
    def velocity(self) -> Float64Array: ...
    @property
    def acceleration(self) -> Float64Array: ...
    @property
    def orientation(self) -> Float64Array:
        """(w, x, y, z), body to world."""
    @property
    def angular_velocity(self) -> Float64Array: ...
    @property
    def angular_acceleration(self) -> Float64Array: ...
    @property
    def distance(self) -> float: ...
    @property
    def path_parameter(self) -> float: ...
    @property
    def speed(self) -> float: ...

class Samples:
    """Sampled states: contiguous float64 arrays, one row per time."""
    @property
    def t(self) -> Float64Array: ...
    @property
    def position(self) -> Float64Array: ...
    @property
    def velocity(self) -> Float64Array: ...
    @property
    def acceleration(self) -> Float64Array: ...
    @property
    def orientation(self) -> Float64Array: ...
    @property
    def angular_velocity(self) -> Float64Array: ...
    @property
    def angular_acceleration(self) -> Float64Array: ...
    @property
    def distance(self) -> Float64Array: ...
    @property
    def path_parameter(self) -> Float64Array: ...
    @property
    def body_frame(self) -> bool: ...
    def __len__(self) -> int: ...
    def to_csv(self, path: str, *, columns: Optional[str] = None, precision: int = 0) -> None: ...

class Motion:
    """An immutable, ready-to-sample motion."""
    @property
    def name(self) -> str: ...
    @property
    def start_time(self) -> float: ...
    @property
    def end_time(self) -> float: ...
    @property
    def path_length(self) -> float: ...
    @property
    def length_unit(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    def prepare(self) -> None: ...
    def summary(self, *, progress: Optional[ProgressCallback] = None) -> dict[str, object]:
        """What `scriptmotion info --json` prints, as a dict."""
    def timing_report(self) -> Optional[dict[str, object]]:
        """timing.fastest: what binds, as `info --json`'s "limits" (scriptmotion(1) INFO); None for another timing."""
    def at(self, t: float) -> State: ...
    def breakpoints(self, t0: Optional[float] = None, t1: Optional[float] = None) -> Float64Array: ...
    def sample(self, times: TimesLike, *, body_frame: bool = False, velocity: str = "exact",
               step: Optional[float] = None, out: Optional[Samples] = None) -> Samples: ...
    def sample_dt(self, dt: float, *, start: Optional[float] = None, end: Optional[float] = None,
                  body_frame: bool = False, velocity: str = "exact", step: Optional[float] = None) -> Samples: ...
    def sample_count(self, n: int, *, start: Optional[float] = None, end: Optional[float] = None,
                     body_frame: bool = False, velocity: str = "exact", step: Optional[float] = None) -> Samples: ...
    def write_gltf(self, path: str, dt: Optional[float] = None, tolerance: Optional[float] = None, *,
                   start: Optional[float] = None, end: Optional[float] = None, binary: Optional[bool] = None,
                   interpolation: str = "cubic", mesh: bool = True, mesh_size: Optional[float] = None,
                   path_line: bool = False, up: str = "y", max_keys: int = ...) -> dict[str, float]:
        """glTF 2.0 as `eval --format gltf|glb --dt DT` or `--tolerance TOL` writes it."""
    def write_usd(self, path: str, dt: Optional[float] = None, tolerance: Optional[float] = None, *,
                  rate: Optional[float] = None, samples: Optional[int] = None, start: Optional[float] = None,
                  end: Optional[float] = None, velocity: str = "exact", step: Optional[float] = None,
                  up: str = "y", mesh: bool = True, mesh_size: Optional[float] = None,
                  length_unit: Optional[str] = None, max_keys: int = ...,
                  progress: Optional[ProgressCallback] = None) -> None:
        """A USD stage, the bytes of `eval --format usda` with the same options."""

class Scene:
    """An immutable scene: several bodies, bodies carried by bodies (parent) and bodies aimed at
    points or bodies (rotation.look_at), each with its exact composed state. Bodies are named;
    an unknown name raises ValueError."""
    @property
    def name(self) -> str: ...
    @property
    def start_time(self) -> float:
        """The latest of the bodies' start times (the range is the intersection of theirs)."""
    @property
    def end_time(self) -> float: ...
    @property
    def length_unit(self) -> str: ...
    @property
    def bodies(self) -> list[str]:
        """The bodies' names, in the file's order."""
    @property
    def warnings(self) -> list[str]: ...
    def parent(self, name: str) -> Optional[str]:
        """The body that carries body `name`, or None (the world)."""
    def motion(self, name: str) -> Motion:
        """Body `name`'s own motion, in its parent's frame, over its own time range; for a
        look_at body its rotation is the identity (the scene aims it)."""
    def prepare(self) -> None: ...
    def at(self, t: float, *, frame: str = "world") -> dict[str, State]:
        """Every body's state at t by name, in the world frame or (frame="parent") its parent's."""
    def breakpoints(self, name: str, t0: Optional[float] = None, t1: Optional[float] = None) -> Float64Array: ...
    def sample(self, times: TimesLike, *, body: Optional[str] = None, frame: str = "world",
               body_frame: bool = False, velocity: str = "exact", step: Optional[float] = None) -> Samples:
        """Body `body`'s states as `eval SCENE --body NAME [--frame parent] --times` gives them."""
    def sample_dt(self, dt: float, *, body: Optional[str] = None, start: Optional[float] = None,
                  end: Optional[float] = None, frame: str = "world", body_frame: bool = False,
                  velocity: str = "exact", step: Optional[float] = None) -> Samples: ...
    def sample_count(self, n: int, *, body: Optional[str] = None, start: Optional[float] = None,
                     end: Optional[float] = None, frame: str = "world", body_frame: bool = False,
                     velocity: str = "exact", step: Optional[float] = None) -> Samples: ...
    def write_usd(self, path: str, dt: Optional[float] = None, tolerance: Optional[float] = None, *,
                  rate: Optional[float] = None, samples: Optional[int] = None, start: Optional[float] = None,
                  end: Optional[float] = None, velocity: str = "exact", step: Optional[float] = None,
                  up: str = "y", mesh: bool = True, mesh_size: Optional[float] = None,
                  length_unit: Optional[str] = None, max_keys: int = ...,
                  body: Optional[str] = None, frame: str = "world",
                  progress: Optional[ProgressCallback] = None) -> None:
        """The scene's USD stage, the bytes of `eval SCENE --format usda` with the same options."""

def _time_states(motion: Motion, times: TimesLike) -> tuple[float, float]: ...
def _loads(text: bytes, name: str, overrides: list[str] = ...) -> Motion: ...
def _loads_scene(text: bytes, name: str, overrides: list[str] = ...) -> Scene: ...
def _sample_many(motions: list[Motion], times: TimesLike, *, body_frame: bool = False, velocity: str = "exact",
                 step: Optional[float] = None, threads: int = 0) -> dict[str, Float64Array]: ...
