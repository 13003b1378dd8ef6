"""Shared by the Python tests: the repository, its examples and the CLI built beside them."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "specs" / "examples").glob("*.yaml"))
CLI = os.environ.get("SCRIPTMOTION_CLI", str(ROOT / "build" / "src" / "scriptmotion"))


def run_cli(*args, stdin=None):
    """The CLI's standard output as text (the test fails when it exits non-zero)."""
    result = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return result.stdout


@pytest.fixture(params=EXAMPLES, ids=[p.stem for p in EXAMPLES])
def example(request):
    return request.param
