"""The exact motion state of spline-driven scripted bodies, sampled into NumPy.

    import scriptmotion
    motion = scriptmotion.load("specs/examples/02_feeder_tray.yaml")
    samples = motion.sample_dt(0.01)          # or motion.sample(times)
    samples.position, samples.velocity        # (n, 3) float64 arrays

A spec with `bodies` is a scene: load it with load_scene() (which reads a single-body spec
too, as a scene of one body):

    scene = scriptmotion.load_scene("rig.yaml")
    scene.bodies                               # names, in the file's order
    scene.sample_dt(0.01, body="slider")       # world frame; frame="parent": its parent's

The values are those of the `scriptmotion` command's C++ library, bit for bit.

A variant of a spec without editing it: load(path, overrides={"timing.ease_in_out.duration": 3.5})
(the `--set KEY.PATH=VALUE` of the command line). Motion, Scene, Samples and State pickle (a
Motion as its spec text, rebuilt on load: the same bits in another process), and
sample_many(motions, times) samples many motions at once on every core.
"""

from __future__ import annotations

import json as _json
import os
import warnings as _warnings
from typing import Any, Iterable, Mapping, Optional, TypeVar, Union

import numpy as _np

from ._scriptmotion import (
    SPEC_FORMAT_VERSION,
    Motion,
    Samples,
    Scene,
    State,
    __version__,
    _loads,
    _loads_scene,
    _sample_many,
)

__all__ = [
    "Motion", "Samples", "Scene", "SpecError", "SpecWarning", "State", "SPEC_FORMAT_VERSION",
    "__version__", "load", "load_scene", "loads", "loads_scene", "ManySamples", "sample_many",
]

#: Overrides: {"KEY.PATH": value} or ["KEY.PATH=VALUE", ...] (scriptmotion(1), OVERRIDES).
Overrides = Union[Mapping[str, Any], Iterable[str], None]


class SpecError(ValueError):
    """A spec that cannot be loaded or built. str() is the CLI's message,
    FILE:LINE:COL: error: KEY.PATH: message."""

    def __init__(self, message: str, file: str, line: int | None, column: int | None,
                 key_path: str | None) -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column
        self.key_path = key_path


class SpecWarning(UserWarning):
    """A warning about a spec (the CLI prints it on standard error)."""


_Loaded = TypeVar("_Loaded", Motion, Scene)


def _warn(loaded: _Loaded) -> _Loaded:
    for text in loaded.warnings:
        _warnings.warn(text, SpecWarning, stacklevel=3)
    return loaded


def _readable(path: str | os.PathLike[str]) -> str:
    path = os.fsdecode(os.fspath(path))
    with open(path, "rb"):  # the OSError Python users expect (FileNotFoundError, IsADirectoryError)
        pass
    return path


def _utf8(text: str | bytes) -> bytes:
    return text.encode("utf-8") if isinstance(text, str) else text


# The most a spec may hold (the library's limit, 16 MiB), and one byte more to see it passed.
_MAX_SPEC_BYTES = 16 << 20


def _file_text(path: str | os.PathLike[str]) -> tuple[bytes, str]:
    name = _readable(path)
    with open(name, "rb") as f:  # the text is kept: a pickled Motion is its text, rebuilt on load
        return f.read(_MAX_SPEC_BYTES + 1), name


def _yaml_value(value: Any) -> str:
    """A Python value as YAML text: a str is YAML already, as on the command line."""
    if isinstance(value, str):
        return value
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(float(value)) if isinstance(value, float) else str(int(value))
    if isinstance(value, _np.generic):
        return _yaml_value(value.item())
    if isinstance(value, _np.ndarray):
        return _yaml_value(value.tolist())
    # JSON is YAML; floats as repr (shortest round trip), so the value read is the one given.
    return _json.dumps(value, allow_nan=False, default=lambda x: x.tolist() if hasattr(x, "tolist") else str(x))


def _override_texts(overrides: Overrides) -> list[str]:
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{key}={_yaml_value(value)}" for key, value in overrides.items()]
    if isinstance(overrides, (str, bytes)):
        raise TypeError("overrides must be a mapping {'KEY.PATH': value} or a list of 'KEY.PATH=VALUE' strings")
    return [str(text) for text in overrides]


def load(path: str | os.PathLike[str], overrides: Overrides = None) -> Motion:
    """Reads the spec file at `path` and builds its motion.

    overrides, {"KEY.PATH": value} or ["KEY.PATH=VALUE", ...], are put into the spec first,
    as `--set` does (scriptmotion(1), OVERRIDES): a value is YAML text when it is a str, else
    a number, bool, None, list or dict written as YAML. A bad one raises SpecError naming it
    ("--set timing.ease_in_out.duration=x: expected a number, found 'x'").

    Raises SpecError for a spec that breaks a rule (a scene, a spec with `bodies`, too:
    load it with load_scene), and OSError (FileNotFoundError, ...) for a file that cannot be
    read. Warnings go to Python's warnings (SpecWarning) and stay in motion.warnings."""
    text, name = _file_text(path)
    return _warn(_loads(text, name, _override_texts(overrides)))


def loads(text: str | bytes, name: str = "<string>", overrides: Overrides = None) -> Motion:
    """Builds the motion of a spec given as YAML text; `name` stands for the file in messages;
    overrides as load()'s."""
    return _warn(_loads(_utf8(text), name, _override_texts(overrides)))


def load_scene(path: str | os.PathLike[str], overrides: Overrides = None) -> Scene:
    """Reads the spec file at `path` and builds its scene; a single-body spec gives a scene of
    one body, named as the spec. Raises as load() does; warnings and overrides as load()'s
    (a body's key: "bodies.tray.timing.repeat.count")."""
    text, name = _file_text(path)
    return _warn(_loads_scene(text, name, _override_texts(overrides)))


def loads_scene(text: str | bytes, name: str = "<string>", overrides: Overrides = None) -> Scene:
    """Builds the scene of a spec given as YAML text; `name` stands for the file in messages."""
    return _warn(_loads_scene(_utf8(text), name, _override_texts(overrides)))


def _rebuild(text: bytes, name: str, overrides: list[str], body: Optional[str]) -> Motion:
    """An unpickled Motion: built again from its spec text (its warnings are not shown again)."""
    if body is None:
        return _loads(text, name, overrides)
    return _loads_scene(text, name, overrides).motion(body)


def _rebuild_scene(text: bytes, name: str, overrides: list[str], body: None) -> Scene:
    return _loads_scene(text, name, overrides)


Motion.__reduce__ = lambda self: (_rebuild, self._origin)  # type: ignore[method-assign]
Scene.__reduce__ = lambda self: (_rebuild_scene, self._origin)  # type: ignore[method-assign]


class ManySamples:
    """The states of many motions at the same times (sample_many): float64 arrays shaped
    (motions, times, ...), e.g. position (M, n, 3), orientation (M, n, 4), distance (M, n);
    t is the times, shape (n,). Picklable."""

    __slots__ = ("t", "position", "velocity", "acceleration", "orientation", "angular_velocity",
                 "angular_acceleration", "distance", "path_parameter", "body_frame")

    def __init__(self, arrays: Mapping[str, Any], body_frame: bool) -> None:
        for key in self.__slots__[:-1]:
            setattr(self, key, arrays[key])
        self.body_frame = body_frame

    def __len__(self) -> int:
        return int(self.position.shape[0])

    def __getstate__(self) -> dict[str, Any]:
        return {key: getattr(self, key) for key in self.__slots__}

    def __setstate__(self, state: dict[str, Any]) -> None:
        for key, value in state.items():
            setattr(self, key, value)

    def __repr__(self) -> str:
        n = self.t.shape[0]
        span = f", t=[{float(self.t[0])!r}, {float(self.t[-1])!r}]" if n else ""
        return f"ManySamples(motions={len(self)}, times={n}{span})"


def sample_many(motions: Iterable[Motion], times: Any, *, body_frame: bool = False, velocity: str = "exact",
                step: Optional[float] = None, threads: int = 0) -> ManySamples:
    """The states of each motion at the same `times`, as motion.sample(times) gives them, bit for
    bit: arrays shaped (motions, times, ...), for a batched simulator (one scripted body per
    environment). Runs on `threads` threads (0: every core) with the GIL released; each motion is
    sampled whole by one thread. Every time must be in every motion's range."""
    motions = list(motions)
    return ManySamples(_sample_many(motions, times, body_frame=body_frame, velocity=velocity, step=step,
                                    threads=threads), body_frame)
