"""Errors, warnings, threads and memory of the Python module."""

import os
import pathlib
import subprocess
import sys
import threading
import time
import warnings

import numpy as np
import pytest

import scriptmotion
from conftest import CLI, EXAMPLES, ROOT

INVALID = sorted((ROOT / "specs" / "invalid").glob("*.yaml"))


@pytest.mark.parametrize("spec", INVALID, ids=[p.stem for p in INVALID])
def test_spec_error_is_the_cli_message(spec):
    """SpecError's text is what `validate` prints; its parts are the message's."""
    cli = subprocess.run([CLI, "validate", str(spec)], capture_output=True, text=True)
    with pytest.raises(ValueError) as caught:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", scriptmotion.SpecWarning)
            # A scene is read by load_scene (load refuses it with "read it as a scene").
            is_scene = b"bodies" in spec.read_bytes()
            (scriptmotion.load_scene if is_scene else scriptmotion.load)(spec)
    error = caught.value
    if cli.returncode == 3:  # unreadable (e.g. bad encoding is 2; 3 is a file problem)
        return
    assert cli.returncode == 2
    assert isinstance(error, scriptmotion.SpecError)
    assert "error: " + str(error).split(" error: ", 1)[1] in cli.stderr
    assert str(error) in cli.stderr
    assert error.file == str(spec)
    prefix = error.file
    if error.line is not None:
        prefix += f":{error.line}:{error.column}"
    assert str(error).startswith(prefix + ": error: ")
    if error.key_path is not None:
        assert (": error: " + error.key_path + ": ") in str(error)


def test_loads_names_the_string():
    with pytest.raises(scriptmotion.SpecError) as caught:
        scriptmotion.loads("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,0,0]]}}\ntiming: 3\n",
                           name="inline.yaml")
    e = caught.value
    assert e.file == "inline.yaml" and e.line == 3 and e.column == 9 and e.key_path == "timing"
    assert str(e).startswith("inline.yaml:3:9: error: timing: ")
    with pytest.raises(scriptmotion.SpecError) as default_name:
        scriptmotion.loads("scriptmotion: 2\n")
    assert default_name.value.file == "<string>"


def test_files_that_cannot_be_read_raise_oserror(tmp_path):
    with pytest.raises(FileNotFoundError):
        scriptmotion.load(tmp_path / "missing.yaml")
    with pytest.raises(IsADirectoryError):
        scriptmotion.load(tmp_path)


def test_warnings_are_python_warnings():
    """Example 09 warns (the body reverses): the same lines as validate prints, as SpecWarnings."""
    spec = ROOT / "specs" / "examples" / "09_out_and_back_repeat.yaml"
    cli = subprocess.run([CLI, "validate", str(spec)], capture_output=True, text=True)
    assert cli.returncode == 0
    printed = [line for line in cli.stderr.splitlines() if ": warning: " in line]
    assert printed
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        motion = scriptmotion.load(spec)
    assert motion.warnings == printed
    assert [str(w.message) for w in seen if w.category is scriptmotion.SpecWarning] == printed
    assert all(w.filename == __file__ for w in seen)  # pointed at the caller's line


def test_bad_arguments_raise_value_error():
    motion = scriptmotion.load(EXAMPLES[0])
    for call in (lambda: motion.at(motion.end_time + 1), lambda: motion.sample([0, float("nan")]),
                 lambda: motion.sample(np.zeros((2, 2))), lambda: motion.sample_dt(0),
                 lambda: motion.sample_dt(float("inf")), lambda: motion.sample_count(1),
                 lambda: motion.sample_dt(0.1, start=1, end=0.5),
                 lambda: motion.sample_count(3, end=motion.end_time + 1)):
        with pytest.raises(ValueError):
            call()
    with pytest.raises(ValueError, match=r"times\[1\] = nan is outside"):
        motion.sample([0, float("nan")])


def test_arrays_are_contiguous_float64_and_owned():
    motion = scriptmotion.load(EXAMPLES[0])
    s = motion.sample(np.linspace(motion.start_time, motion.end_time, 10))
    shapes = {"t": (10,), "position": (10, 3), "velocity": (10, 3), "acceleration": (10, 3),
              "orientation": (10, 4), "angular_velocity": (10, 3), "angular_acceleration": (10, 3),
              "distance": (10,), "path_parameter": (10,)}
    for name, shape in shapes.items():
        a = getattr(s, name)
        assert a.dtype == np.float64 and a.shape == shape and a.flags["C_CONTIGUOUS"], name
    position = s.position
    del s, motion  # the arrays own their memory
    assert position.sum() == position.sum()
    assert len(scriptmotion.load(EXAMPLES[0]).sample([])) == 0


def test_sampling_releases_the_gil():
    """While one thread samples, Python code runs in another (and two samplers run at once)."""
    motion = scriptmotion.load(EXAMPLES[0])
    times = np.linspace(motion.start_time, motion.end_time, 2_000_000)
    expected = motion.sample(times[:1000]).position
    results = {}

    def work(key):
        results[key] = motion.sample(times)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    ticks = 0
    started = time.perf_counter()
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        ticks += 1
        time.sleep(0)
    elapsed = time.perf_counter() - started
    for t in threads:
        t.join()
    assert np.array_equal(results[0].position, results[1].position)
    assert np.array_equal(results[0].position[:1000], expected)
    # With the GIL held for the whole call this loop would stall for the call's length.
    assert ticks > 1000, (ticks, elapsed)


def rss_kib():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS:"))


def test_load_sample_cycles_do_not_leak():
    spec = EXAMPLES[0]
    times = np.linspace(0, 1, 100)

    def cycles(n):
        for _ in range(n):
            motion = scriptmotion.load(spec)
            motion.sample(times * (motion.end_time - motion.start_time) + motion.start_time).position.sum()

    cycles(1000)
    before = rss_kib()
    cycles(10_000)
    grown = rss_kib() - before
    assert grown < 4096, f"RSS grew by {grown} KiB over 10^4 load-sample cycles"


def test_version_is_the_projects():
    import re
    cmake = (ROOT / "CMakeLists.txt").read_text()
    assert scriptmotion.__version__ == re.search(r"project\(scriptmotion VERSION ([0-9.]+)", cmake).group(1)
    assert scriptmotion.SPEC_FORMAT_VERSION == 1
    cli = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout
    assert scriptmotion.__version__ in cli


def test_stubs_name_what_the_module_has():
    import ast
    import scriptmotion._scriptmotion as core
    stub = ast.parse((pathlib.Path(scriptmotion.__file__).parent / "_scriptmotion.pyi").read_text())
    classes = {n.name: n for n in stub.body if isinstance(n, ast.ClassDef)}
    for name, node in classes.items():
        declared = {m.name for m in node.body if isinstance(m, ast.FunctionDef)}
        actual = {a for a in dir(getattr(core, name)) if not a.startswith("_")} | ({"__len__"} & declared)
        assert declared == actual, name


@pytest.mark.skipif("SCRIPTMOTION_WHEELS" not in os.environ, reason="scripts/test builds the wheel")
def test_pip_wheel_builds_the_projects_version():
    import zipfile
    wheels = list(pathlib.Path(os.environ["SCRIPTMOTION_WHEELS"]).glob("scriptmotion-*.whl"))
    assert len(wheels) == 1
    assert wheels[0].name.startswith(f"scriptmotion-{scriptmotion.__version__}-")
    names = zipfile.ZipFile(wheels[0]).namelist()
    assert "scriptmotion/__init__.py" in names and "scriptmotion/_scriptmotion.pyi" in names
    assert "scriptmotion/py.typed" in names
    assert any(n.startswith("scriptmotion/_scriptmotion.") and n.endswith(".so") for n in names)
    assert not any(n.endswith(".hpp") or "/bin/" in n for n in names)  # the module only
