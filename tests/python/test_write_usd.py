"""Motion.write_usd and Scene.write_usd write the bytes `scriptmotion eval --format usda` writes
with the same options (scriptmotion(1) USD), and tell a progress callback how far they are."""

import subprocess

import pytest

import scriptmotion
from conftest import CLI, EXAMPLES, ROOT

SCENES = sorted((ROOT / "specs" / "scenes").glob("*.yaml"))

# (write_usd's keywords, eval's options): each a different path through the options.
CASES = {
    "rate": ({"rate": 50}, ["--rate", "50"]),
    "dt-step": ({"dt": 0.02, "velocity": "step"}, ["--dt", "0.02", "--velocity", "step"]),
    "tolerance": ({"tolerance": 1e-4}, ["--tolerance", "1e-4"]),
    "tolerance-z-mm": ({"tolerance": 1e-3, "up": "z", "length_unit": "mm", "mesh_size": 0.05},
                       ["--tolerance", "1e-3", "--up", "z", "--length-unit", "mm", "--mesh-size", "0.05"]),
    "samples-no-mesh": ({"samples": 101, "mesh": False}, ["--samples", "101", "--no-mesh"]),
    "samples-step": ({"samples": 33, "velocity": "step", "step": 0.01},
                     ["--samples", "33", "--velocity", "step", "--step", "0.01"]),
}


def eval_bytes(spec, options, tmp_path):
    out = tmp_path / "cli.usda"
    result = subprocess.run([CLI, "eval", str(spec), "--format", "usda", *options, "-o", str(out)],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return out.read_bytes()


def window(loaded):
    """A window inside the range, as write_usd's start/end and eval's --from/--to."""
    t0, t1 = loaded.start_time, loaded.end_time
    start, end = t0 + (t1 - t0) / 4, t1 - (t1 - t0) / 8
    return {"start": start, "end": end}, ["--from", repr(start), "--to", repr(end)]


@pytest.mark.parametrize("case", CASES)
def test_motion_write_usd_is_evals_bytes(example, case, tmp_path):
    keywords, options = CASES[case]
    motion = scriptmotion.load(example)
    path = tmp_path / "python.usda"
    motion.write_usd(path.as_posix(), **keywords)
    assert path.read_bytes() == eval_bytes(example, options, tmp_path)


def test_motion_write_usd_window_is_evals_bytes(example, tmp_path):
    motion = scriptmotion.load(example)
    keywords, options = window(motion)
    path = tmp_path / "python.usda"
    motion.write_usd(path.as_posix(), dt=0.05, **keywords)
    assert path.read_bytes() == eval_bytes(example, ["--dt", "0.05", *options], tmp_path)


@pytest.mark.parametrize("scene_spec", SCENES, ids=[p.stem for p in SCENES])
@pytest.mark.parametrize("case", [*CASES, "body-tolerance", "body-parent-rate", "window"])
def test_scene_write_usd_is_evals_bytes(scene_spec, case, tmp_path):
    scene = scriptmotion.load_scene(scene_spec)
    last = scene.bodies[-1]
    if case == "body-tolerance":
        keywords, options = {"tolerance": 1e-4, "body": last}, ["--tolerance", "1e-4", "--body", last]
    elif case == "body-parent-rate":
        keywords, options = ({"rate": 30, "body": last, "frame": "parent"},
                             ["--rate", "30", "--body", last, "--frame", "parent"])
    elif case == "window":
        keywords, options = window(scene)
        keywords, options = {"tolerance": 1e-4, **keywords}, ["--tolerance", "1e-4", *options]
    else:
        keywords, options = CASES[case]
    path = tmp_path / "python.usda"
    scene.write_usd(path.as_posix(), **keywords)
    assert path.read_bytes() == eval_bytes(scene_spec, options, tmp_path)


def test_write_usd_refuses_what_eval_refuses(tmp_path):
    motion = scriptmotion.load(EXAMPLES[0])
    path = tmp_path / "x.usda"
    with pytest.raises(ValueError, match="one of dt, rate, samples and tolerance"):
        motion.write_usd(path.as_posix(), dt=0.1, tolerance=1e-3)
    with pytest.raises(ValueError, match="one of dt, rate, samples and tolerance"):
        motion.write_usd(path.as_posix())
    with pytest.raises(ValueError, match="up must be"):
        motion.write_usd(path.as_posix(), dt=0.1, up="x")
    with pytest.raises(ValueError, match="length_unit"):
        motion.write_usd(path.as_posix(), dt=0.1, length_unit="furlong")
    with pytest.raises(ValueError, match="at most 2097152 keys"):
        motion.write_usd(path.as_posix(), dt=1e-7)
    scene = scriptmotion.load_scene(SCENES[0])
    with pytest.raises(ValueError, match="frame='parent' needs body"):
        scene.write_usd(path.as_posix(), dt=0.1, frame="parent")
    assert not path.exists()


def progress_calls(write):
    calls = []
    write(lambda done, total: calls.append((done, total)))
    return calls


@pytest.mark.parametrize("keywords", [{"tolerance": 1e-6}, {"samples": 20000}], ids=["tolerance", "samples"])
def test_write_usd_tells_progress(keywords, tmp_path):
    """Called with (done, total), done never decreasing, the last call the whole; the file is the
    same bytes as without a callback."""
    scene = scriptmotion.load_scene(SCENES[1])
    with_path, without_path = tmp_path / "with.usda", tmp_path / "without.usda"
    calls = progress_calls(lambda f: scene.write_usd(with_path.as_posix(), progress=f, **keywords))
    scene.write_usd(without_path.as_posix(), **keywords)
    assert calls and calls[-1][0] == calls[-1][1] > 0
    assert all(a[0] <= b[0] and a[1] == b[1] for a, b in zip(calls, calls[1:]))
    assert with_path.read_bytes() == without_path.read_bytes()


def test_summary_tells_progress():
    motion = scriptmotion.load(EXAMPLES[0])
    calls = []
    assert motion.summary(progress=lambda done, total: calls.append((done, total))) == motion.summary()
    assert calls and calls[-1][0] == calls[-1][1] > 0


def test_a_raising_callback_stops_the_work(tmp_path):
    scene = scriptmotion.load_scene(SCENES[1])
    path = tmp_path / "x.usda"

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        scene.write_usd(path.as_posix(), tolerance=1e-6, progress=stop)
    assert not path.exists()
