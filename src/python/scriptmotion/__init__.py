"""The exact motion state of spline-driven scripted bodies, sampled into NumPy.

    import scriptmotion
    motion = scriptmotion.load("specs/examples/02_feeder_tray.yaml")
    samples = motion.sample_dt(0.01)          # or motion.sample(times)
    samples.position, samples.velocity        # (n, 3) float64 arrays

The values are those of the `scriptmotion` command's C++ library, bit for bit.
"""

from __future__ import annotations

import os
import warnings as _warnings

from ._scriptmotion import (
    SPEC_FORMAT_VERSION,
    Motion,
    Samples,
    State,
    __version__,
    _load,
    _loads,
)

__all__ = [
    "Motion", "Samples", "SpecError", "SpecWarning", "State", "SPEC_FORMAT_VERSION",
    "__version__", "load", "loads",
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


def _warn(motion: Motion) -> Motion:
    for text in motion.warnings:
        _warnings.warn(text, SpecWarning, stacklevel=3)
    return motion


def load(path: str | os.PathLike[str]) -> Motion:
    """Reads the spec file at `path` and builds its motion.

    Raises SpecError for a spec that breaks a rule, and OSError (FileNotFoundError, ...)
    for a file that cannot be read. Warnings go to Python's warnings (SpecWarning) and stay
    in motion.warnings."""
    path = os.fsdecode(os.fspath(path))
    with open(path, "rb"):  # the OSError Python users expect (FileNotFoundError, IsADirectoryError)
        pass
    return _warn(_load(path))


def loads(text: str | bytes, name: str = "<string>") -> Motion:
    """Builds the motion of a spec given as YAML text; `name` stands for the file in messages."""
    if isinstance(text, str):
        text = text.encode("utf-8")
    return _warn(_loads(text, name))
