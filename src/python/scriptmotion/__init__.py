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
"""

from __future__ import annotations

import os
import warnings as _warnings
from typing import TypeVar

from ._scriptmotion import (
    SPEC_FORMAT_VERSION,
    Motion,
    Samples,
    Scene,
    State,
    __version__,
    _load,
    _load_scene,
    _loads,
    _loads_scene,
)

__all__ = [
    "Motion", "Samples", "Scene", "SpecError", "SpecWarning", "State", "SPEC_FORMAT_VERSION",
    "__version__", "load", "load_scene", "loads", "loads_scene",
]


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


def load(path: str | os.PathLike[str]) -> Motion:
    """Reads the spec file at `path` and builds its motion.

    Raises SpecError for a spec that breaks a rule (a scene, a spec with `bodies`, too:
    load it with load_scene), and OSError (FileNotFoundError, ...) for a file that cannot be
    read. Warnings go to Python's warnings (SpecWarning) and stay in motion.warnings."""
    return _warn(_load(_readable(path)))


def loads(text: str | bytes, name: str = "<string>") -> Motion:
    """Builds the motion of a spec given as YAML text; `name` stands for the file in messages."""
    return _warn(_loads(_utf8(text), name))


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Reads the spec file at `path` and builds its scene; a single-body spec gives a scene of
    one body, named as the spec. Raises as load() does; warnings as load()'s."""
    return _warn(_load_scene(_readable(path)))


def loads_scene(text: str | bytes, name: str = "<string>") -> Scene:
    """Builds the scene of a spec given as YAML text; `name` stands for the file in messages."""
    return _warn(_loads_scene(_utf8(text), name))
