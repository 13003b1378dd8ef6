"""The module's numbers are the CLI's, bit for bit (==, never a tolerance)."""

import numpy as np
import pytest

import scriptmotion
import subprocess

from conftest import CLI, run_cli

COLUMNS = ["t", "px", "py", "pz", "vx", "vy", "vz", "ax", "ay", "az", "qw", "qx", "qy", "qz",
           "wx", "wy", "wz", "alphax", "alphay", "alphaz", "s", "u"]


def cli_table(text):
    """CSV from eval, parsed by Python's float() (exact for shortest round-trip digits)."""
    lines = text.strip().split("\n")
    header = lines[0].split(",")
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return {name: rows[:, k] for k, name in enumerate(header)}


def as_table(samples):
    cols = [samples.t, samples.position, samples.velocity, samples.acceleration, samples.orientation,
            samples.angular_velocity, samples.angular_acceleration, samples.distance, samples.path_parameter]
    flat = np.column_stack([c.reshape(len(samples), -1) for c in cols])
    return {name: flat[:, k] for k, name in enumerate(COLUMNS)}


def assert_same(samples, cli):
    table = as_table(samples)
    for name in COLUMNS:
        mine, printed = table[name], cli[name]
        assert np.array_equal(mine, printed), name  # == on every value (no NaN in these)
        # Bit for bit too, but for the sign of zero: the CLI writes -0 as 0 (scriptmotion(1)).
        differ = mine.view(np.uint64) != printed.view(np.uint64)
        assert np.all(mine[differ] == 0) and np.all(np.signbit(printed[differ]) == False), name


def test_sample_count_is_eval_samples(example):
    motion = scriptmotion.load(example)
    cli = cli_table(run_cli("eval", example, "--samples", 257, "--columns", ",".join(COLUMNS)))
    assert_same(motion.sample_count(257), cli)


def test_sample_dt_is_eval_dt(example):
    motion = scriptmotion.load(example)
    dt = (motion.end_time - motion.start_time) / 97.3
    cli = cli_table(run_cli("eval", example, "--dt", repr(dt), "--columns", ",".join(COLUMNS)))
    assert_same(motion.sample_dt(dt), cli)


def test_window_and_body_frame(example):
    motion = scriptmotion.load(example)
    t0 = motion.start_time + 0.25 * (motion.end_time - motion.start_time)
    t1 = motion.start_time + 0.75 * (motion.end_time - motion.start_time)
    cli = cli_table(run_cli("eval", example, "--samples", 41, "--from", repr(t0), "--to", repr(t1),
                            "--body-frame", "--columns", ",".join(COLUMNS)))
    assert_same(motion.sample_count(41, start=t0, end=t1, body_frame=True), cli)


def test_listed_times_are_the_coprocess(example):
    motion = scriptmotion.load(example)
    rng = np.random.default_rng(7)
    times = np.sort(rng.uniform(motion.start_time, motion.end_time, 200))
    times[::17] = motion.start_time  # repeated times and the ends
    times[-1] = motion.end_time
    stdin = "".join(repr(float(t)) + "\n" for t in times)
    cli = cli_table(run_cli("eval", example, "--times", "-", "--columns", ",".join(COLUMNS), stdin=stdin))
    assert_same(motion.sample(times), cli)
    assert_same(motion.sample(list(times)), cli)  # any array-like


def test_at_is_sample_up_to_the_sign_of_q(example):
    motion = scriptmotion.load(example)
    times = np.linspace(motion.start_time, motion.end_time, 33)
    for t in times:
        state, row = motion.at(float(t)), motion.sample([t])
        q = state.orientation if state.orientation[0] >= 0 else -state.orientation
        assert state.time == row.t[0]
        assert np.array_equal(state.position, row.position[0])
        assert np.array_equal(state.velocity, row.velocity[0])
        assert np.array_equal(state.acceleration, row.acceleration[0])
        assert np.array_equal(q, row.orientation[0])
        assert np.array_equal(state.angular_velocity, row.angular_velocity[0])
        assert np.array_equal(state.angular_acceleration, row.angular_acceleration[0])
        assert state.distance == row.distance[0] and state.path_parameter == row.path_parameter[0]
        assert state.speed == pytest.approx(np.linalg.norm(state.velocity), rel=1e-15)


def test_to_csv_is_eval_bytes(example, tmp_path):
    motion = scriptmotion.load(example)
    out = tmp_path / "x.csv"
    motion.sample_count(101).to_csv(str(out))
    assert out.read_text() == run_cli("eval", example, "--samples", 101)
    motion.sample_count(11).to_csv(str(out), columns="t,px,speed", precision=6)
    assert out.read_text() == run_cli("eval", example, "--samples", 11, "--columns", "t,px,speed",
                                      "--precision", 6)


def test_properties_and_summary_are_info(example):
    import json
    motion = scriptmotion.load(example)
    info = json.loads(run_cli("info", "--json", example))
    assert motion.summary() == info
    assert motion.name == info["name"]
    assert motion.start_time == info["t0"] and motion.end_time == info["t1"]
    assert motion.path_length == info["path_length"]
    assert motion.length_unit == info["length_unit"]


@pytest.mark.parametrize("ext", ["gltf", "glb"])
def test_write_gltf_is_eval_bytes(example, tmp_path, ext):
    motion = scriptmotion.load(example)
    mine, theirs = tmp_path / f"mine.{ext}", tmp_path / f"cli.{ext}"
    dt = (motion.end_time - motion.start_time) / 40
    report = motion.write_gltf(str(mine), dt=dt)
    run_cli("eval", example, "--dt", repr(dt), "-o", theirs)
    assert mine.read_bytes() == theirs.read_bytes()
    assert report["keys"] == 41 or report["keys"] == 42
    report = motion.write_gltf(str(mine), tolerance=1e-4, interpolation="linear", up="z", path_line=True)
    verbose = subprocess.run([CLI, "eval", str(example), "--tolerance", "1e-4", "--interpolation", "linear",
                              "--up", "z", "--path-line", "--verbose", "-o", str(theirs)],
                             capture_output=True, text=True)
    assert verbose.returncode == 0, verbose.stderr
    assert mine.read_bytes() == theirs.read_bytes()
    assert f"glTF: {int(report['keys'])} keys" in verbose.stderr


def test_npy_from_the_cli_is_sample(example, tmp_path):
    """eval --format npy holds the doubles themselves: equal to sample()'s arrays bit for bit."""
    motion = scriptmotion.load(example)
    out = tmp_path / "x.npy"
    run_cli("eval", example, "--samples", 123, "--body-frame", "--columns", ",".join(COLUMNS), "-o", out)
    table = np.load(out)
    samples = motion.sample_count(123, body_frame=True)
    mine = as_table(samples)
    assert table.dtype.names == tuple(COLUMNS)
    for name in COLUMNS:
        assert table[name].tobytes() == mine[name].tobytes(), name  # -0 included
    run_cli("eval", example, "--samples", 5, "--columns", "t,speed,qw", "-o", out)
    small = np.load(out)
    assert small.dtype.names == ("t", "speed", "qw") and small.shape == (5,)
    v = motion.sample_count(5).velocity
    assert np.array_equal(small["speed"], np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2]))


def test_step_velocities_are_eval_velocity_step(example):
    motion = scriptmotion.load(example)
    dt = (motion.end_time - motion.start_time) / 61
    cli = cli_table(run_cli("eval", example, "--dt", repr(dt), "--velocity", "step", "--body-frame",
                            "--columns", ",".join(COLUMNS)))
    assert_same(motion.sample_dt(dt, velocity="step", body_frame=True), cli)
    h = dt / 3
    times = np.linspace(motion.start_time, motion.end_time, 50)
    stdin = "".join(repr(float(t)) + "\n" for t in times)
    cli = cli_table(run_cli("eval", example, "--times", "-", "--velocity", "step", "--step", repr(h),
                            "--columns", ",".join(COLUMNS), stdin=stdin))
    assert_same(motion.sample(times, velocity="step", step=h), cli)
    exact = motion.sample(times)
    stepped = motion.sample(times, velocity="step", step=h)
    assert np.array_equal(exact.position, stepped.position)  # only the velocities differ
    assert np.array_equal(exact.acceleration, stepped.acceleration)
    with pytest.raises(ValueError):
        motion.sample(times, velocity="step")  # no step to take
    with pytest.raises(ValueError):
        motion.sample(times, step=h)  # a step without velocity='step'
