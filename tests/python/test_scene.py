"""Scenes in Python: loading, errors, bodies and parents, at(), sample() per body in the world and
parent frames, step velocities; the values through the library's SceneSampler, bit for bit."""

import subprocess
import threading
import time
import warnings

import numpy as np
import pytest

import scriptmotion
from conftest import CLI, run_cli
from test_agreement import COLUMNS, assert_same, cli_table

# A turntable carrying a slider carrying a probe aimed at a point, and a camera aimed at the
# slider. The camera's keys run over [-1, 5]: the scene's range is the others' [0, 4].
RIG = """\
scriptmotion: 1
name: rig
bodies:
  table:
    path: {bspline: {points: [[0,0,0], [1,0.2,0], [2,-0.1,0.1], [3,0,0]]}}
    timing: {constant_speed: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [0,0,1], angle_deg: 0}, {t: 2, axis: [0,0,1], angle_deg: 120},
                {t: 4, axis: [0,0,1], angle_deg: 240}]
  slider:
    parent: table
    path: {through: [[0.5,0,0.1], [0.2,0.3,0.1], [-0.2,0.1,0.1]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [1,0,0], angle_deg: 0}, {t: 1.5, axis: [1,1,0], angle_deg: 40},
                {t: 4, axis: [0,1,0], angle_deg: 70}]
  probe:
    parent: slider
    keys: [{t: 0, p: [0.1,0,0]}, {t: 2, p: [0,0.1,0.05]}, {t: 4, p: [-0.1,0,0]}]
    rotation:
      look_at: {point: [10,3,1]}
  camera:
    keys: [{t: -1, p: [6,4,2]}, {t: 2, p: [0,6,3]}, {t: 5, p: [-6,4,2]}]
    rotation:
      look_at: {body: slider, forward: [0,0,-1], up: [0,0,1]}
"""
BODIES = ["table", "slider", "probe", "camera"]
PARENTS = {"table": None, "slider": "table", "probe": "slider", "camera": None}
ALL = ",".join(COLUMNS)


@pytest.fixture(scope="module")
def rig_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("scene") / "rig.yaml"
    path.write_text(RIG)
    return path


@pytest.fixture(scope="module")
def rig(rig_file):
    return scriptmotion.load_scene(rig_file)


def times_of(scene, n=161):
    rng = np.random.default_rng(19)
    t = np.concatenate([np.linspace(scene.start_time, scene.end_time, n),
                        rng.uniform(scene.start_time, scene.end_time, 40)])
    t[n::7] = scene.start_time  # out of order, repeated, the ends
    return t


# Quaternions (w, x, y, z), rows.
def qmul(a, b):
    aw, ax, ay, az = a.T
    bw, bx, by, bz = b.T
    return np.column_stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw])


def rotate(q, v):
    """R(q) v, row by row."""
    u = q[:, 1:]
    t = 2 * np.cross(u, v)
    return v + q[:, :1] * t + np.cross(u, t)


def compose(p, c):
    """The world state of a body whose own state (its parent's frame) is c, its parent's world
    state p: the composition of issue 19, in NumPy. Dicts of (n, k) arrays."""
    d = rotate(p["q"], c["r"])
    rv, rw = rotate(p["q"], c["v"]), rotate(p["q"], c["w"])
    wp = p["w"]
    return {"r": p["r"] + d,
            "v": p["v"] + np.cross(wp, d) + rv,
            "a": p["a"] + np.cross(p["alpha"], d) + np.cross(wp, np.cross(wp, d)) + 2 * np.cross(wp, rv)
            + rotate(p["q"], c["a"]),
            "q": qmul(p["q"], c["q"]),
            "w": wp + rw,
            "alpha": p["alpha"] + rotate(p["q"], c["alpha"]) + np.cross(wp, rw)}


def state_of(s):
    return {"r": s.position, "v": s.velocity, "a": s.acceleration, "q": s.orientation, "w": s.angular_velocity,
            "alpha": s.angular_acceleration}


def assert_close(mine, expected, what, rel=1e-12):
    scale = max(1.0, float(np.max(np.abs(expected))))
    err = float(np.max(np.abs(mine - expected)))
    assert err <= rel * scale, f"{what}: {err} > {rel} * {scale}"


def same_bits(a, b):
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def assert_samples_identical(a, b):
    for name in ("t", "position", "velocity", "acceleration", "orientation", "angular_velocity",
                 "angular_acceleration", "distance", "path_parameter"):
        assert same_bits(getattr(a, name), getattr(b, name)), name


# Loading

def test_bodies_parents_and_range(rig):
    assert rig.name == "rig" and rig.bodies == BODIES
    assert {b: rig.parent(b) for b in BODIES} == PARENTS
    assert rig.length_unit == "m"
    assert (rig.start_time, rig.end_time) == (0.0, 4.0)  # the intersection, not the camera's [-1, 5]
    assert (rig.motion("camera").start_time, rig.motion("camera").end_time) == (-1.0, 5.0)
    assert "rig" in repr(rig) and "camera" in repr(rig)
    rig.prepare()


def test_load_scene_and_loads_scene_agree(rig_file, rig):
    text = scriptmotion.loads_scene(RIG, name="inline.yaml")
    t = times_of(rig)
    for body in BODIES:
        assert_samples_identical(text.sample(t, body=body), rig.sample(t, body=body))
    assert scriptmotion.loads_scene(RIG.encode()).bodies == BODIES
    cm = scriptmotion.loads_scene(RIG.replace("name: rig\n", "name: rig\nunits: {length: cm}\n"))
    assert cm.length_unit == "cm" and cm.motion("slider").length_unit == "cm"


def test_a_single_body_spec_is_a_scene_of_one_body():
    text = ("scriptmotion: 1\nname: arm\npath: {through: [[0,0,0], [1,1,0], [2,0,1]]}\n"
            "timing: {ease_in_out: {start: 1, duration: 3}}\n"
            "rotation: {through: [{t: 1, axis: [0,0,1], angle_deg: 0}, {t: 4, axis: [1,0,0], angle_deg: 170}]}\n")
    scene, motion = scriptmotion.loads_scene(text), scriptmotion.loads(text)
    assert scene.bodies == ["arm"] and scene.name == "arm" and scene.parent("arm") is None
    assert (scene.start_time, scene.end_time) == (motion.start_time, motion.end_time)
    t = np.linspace(1, 4, 77)
    assert_samples_identical(scene.sample(t), motion.sample(t))  # body= may be left out
    assert_samples_identical(scene.sample_count(50, body="arm", velocity="step", step=0.01),
                             motion.sample_count(50, velocity="step", step=0.01))


def test_warnings_are_every_bodys():
    collinear = RIG.replace("[[0,0,0], [1,0.2,0], [2,-0.1,0.1], [3,0,0]]", "[[0,0,0], [1,0,0], [2,0,0], [3,0,0]]")
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        scene = scriptmotion.loads_scene(collinear, name="w.yaml")
    assert any("bodies.table.path" in w for w in scene.warnings)
    assert [str(w.message) for w in seen if w.category is scriptmotion.SpecWarning] == scene.warnings
    assert all(w.filename == __file__ for w in seen)
    assert set(scene.motion("table").warnings) <= set(scene.warnings)
    assert scriptmotion.loads_scene(RIG).warnings == []


# Errors

def located(text, needle, offset=0):
    """The 1-based line and column of `needle`'s character `offset` in text."""
    before = text[:text.index(needle) + offset]
    return before.count("\n") + 1, len(before) - before.rfind("\n")


@pytest.mark.parametrize("change, key_path", [
    (("parent: table", "parent: nobody"), "bodies.slider.parent"),
    (("timing: {ease_in_out: {start: 0, duration: 4}}", "timing: 3"), "bodies.slider.timing"),
])
def test_spec_errors_are_located(change, key_path):
    text = RIG.replace(*change)
    with pytest.raises(scriptmotion.SpecError) as caught:
        scriptmotion.loads_scene(text, name="bad.yaml")
    e = caught.value
    assert e.file == "bad.yaml" and e.key_path == key_path
    assert (e.line, e.column) == located(text, change[1], change[1].index(": ") + 2)  # at the value
    assert str(e).startswith(f"bad.yaml:{e.line}:{e.column}: error: {key_path}: ")


def test_cycles_and_self_aims_are_refused():
    cycle = RIG.replace("  table:\n", "  table:\n    parent: probe\n")
    with pytest.raises(scriptmotion.SpecError) as caught:
        scriptmotion.loads_scene(cycle, name="cycle.yaml")
    assert caught.value.key_path.startswith("bodies.") and caught.value.line is not None
    itself = RIG.replace("look_at: {body: slider", "look_at: {body: camera")
    with pytest.raises(scriptmotion.SpecError):
        scriptmotion.loads_scene(itself)


def test_load_of_a_scene_says_to_load_a_scene(rig_file):
    for call in (lambda: scriptmotion.load(rig_file), lambda: scriptmotion.loads(RIG, name="rig.yaml")):
        with pytest.raises(scriptmotion.SpecError) as caught:
            call()
        e = caught.value
        assert e.key_path == "bodies" and "load_scene" in str(e) and "4 bodies" in str(e)
        assert (e.line, e.column) == located(RIG, "table:")


def test_files_that_cannot_be_read_raise_oserror(tmp_path):
    with pytest.raises(FileNotFoundError):
        scriptmotion.load_scene(tmp_path / "missing.yaml")
    with pytest.raises(IsADirectoryError):
        scriptmotion.load_scene(tmp_path)


def cli_reads_scenes(rig_file):
    return subprocess.run([CLI, "validate", str(rig_file)], capture_output=True).returncode == 0


def test_spec_errors_are_the_clis(rig_file, tmp_path):
    if not cli_reads_scenes(rig_file):
        pytest.skip("this CLI's validate does not read scenes yet")
    for n, text in enumerate([RIG.replace("parent: table", "parent: nobody"),
                              RIG.replace("  table:\n", "  table:\n    parent: probe\n")]):
        path = tmp_path / f"bad{n}.yaml"
        path.write_text(text)
        cli = subprocess.run([CLI, "validate", str(path)], capture_output=True, text=True)
        with pytest.raises(scriptmotion.SpecError) as caught:
            scriptmotion.load_scene(path)
        assert cli.returncode == 2 and str(caught.value) in cli.stderr


def test_bad_arguments_raise_value_error(rig):
    for call in (lambda: rig.sample([1.0]),  # which body?
                 lambda: rig.sample([1.0], body="nobody"), lambda: rig.parent("nobody"),
                 lambda: rig.motion("nobody"), lambda: rig.breakpoints("nobody"),
                 lambda: rig.sample([1.0], body="table", frame="local"),
                 lambda: rig.sample([-0.5], body="camera"),  # in the camera's range, not the scene's
                 lambda: rig.sample([1.0, float("nan")], body="table"),
                 lambda: rig.sample(np.zeros((2, 2)), body="table"),
                 lambda: rig.sample([1.0], body="table", velocity="step"),
                 lambda: rig.sample([1.0], body="table", step=0.1),
                 lambda: rig.sample([1.0], body="table", velocity="step", step=1e-300),
                 lambda: rig.at(4.5), lambda: rig.at(1.0, frame="body"),
                 lambda: rig.sample_dt(0, body="table"), lambda: rig.sample_count(1, body="table"),
                 lambda: rig.sample_dt(0.1, body="table", start=2, end=1),
                 lambda: rig.sample_count(3, body="table", end=5)):
        with pytest.raises(ValueError):
            call()
    with pytest.raises(ValueError, match=r"no body 'nobody' in the scene \(bodies: 'table', 'slider', 'probe', 'camera'\)"):
        rig.motion("nobody")
    with pytest.raises(ValueError, match=r"times\[0\] = -0.5 is outside the scene's time range \[0, 4\]"):
        rig.sample([-0.5], body="camera")


# at()

def test_at_gives_every_body(rig):
    for t in (0.0, 0.7, 2.0, 3.3, 4.0):
        world, own = rig.at(t), rig.at(t, frame="parent")
        assert list(world) == BODIES and list(own) == BODIES
        for body in BODIES:
            assert world[body].time == t and own[body].time == t
            row = rig.sample([t], body=body)
            q = world[body].orientation
            assert np.array_equal(q if q @ row.orientation[0] >= 0 else -q, row.orientation[0])
            assert np.array_equal(world[body].position, row.position[0])
            assert np.array_equal(world[body].angular_acceleration, row.angular_acceleration[0])
        for body in ("table", "slider"):  # not aimed: their own motion's state, bit for bit
            mine, motion = own[body], rig.motion(body).at(t)
            for name in ("position", "velocity", "acceleration", "orientation", "angular_velocity",
                         "angular_acceleration"):
                assert np.array_equal(getattr(mine, name), getattr(motion, name)), (body, name)
            assert mine.distance == motion.distance and mine.path_parameter == motion.path_parameter
        for root in ("table", "camera"):
            assert np.array_equal(own[root].position, world[root].position)
            assert np.array_equal(own[root].velocity, world[root].velocity)


def test_a_look_at_bodys_own_motion_has_no_rotation(rig):
    camera = rig.motion("camera")
    t = np.linspace(rig.start_time, rig.end_time, 41)
    own, world = camera.sample(t), rig.sample(t, body="camera")
    assert np.array_equal(own.orientation, np.tile([1.0, 0, 0, 0], (len(t), 1)))
    assert np.array_equal(own.angular_velocity, np.zeros((len(t), 3)))
    assert np.array_equal(own.position, world.position)  # no parent: the same point
    assert not np.array_equal(own.orientation, world.orientation)


# sample()

def test_a_body_without_parent_or_aim_is_its_motion_bit_for_bit(rig):
    table, t = rig.motion("table"), times_of(rig)
    for frame in ("world", "parent"):
        assert_samples_identical(rig.sample(t, body="table", frame=frame), table.sample(t))
        assert_samples_identical(rig.sample(t, body="table", frame=frame, body_frame=True),
                                 table.sample(t, body_frame=True))
        assert_samples_identical(rig.sample(t, body="table", frame=frame, velocity="step", step=0.013),
                                 table.sample(t, velocity="step", step=0.013))
    assert_samples_identical(rig.sample_dt(0.03, body="table"), table.sample_dt(0.03))
    assert_samples_identical(rig.sample_dt(0.03, body="table", start=0.5, end=3, velocity="step"),
                             table.sample_dt(0.03, start=0.5, end=3, velocity="step"))
    assert_samples_identical(rig.sample_count(97, body="table", start=1), table.sample_count(97, start=1))


def test_a_child_in_its_parents_frame_is_its_motion_bit_for_bit(rig):
    slider, t = rig.motion("slider"), times_of(rig)
    assert_samples_identical(rig.sample(t, body="slider", frame="parent"), slider.sample(t))
    assert_samples_identical(rig.sample(t, body="slider", frame="parent", velocity="step", step=0.02),
                             slider.sample(t, velocity="step", step=0.02))
    assert not np.array_equal(rig.sample(t, body="slider").position, slider.sample(t).position)


@pytest.mark.parametrize("body", ["slider", "probe"])
def test_world_states_are_the_composition_of_parent_and_own(rig, body):
    t = times_of(rig)
    parent = state_of(rig.sample(t, body=PARENTS[body]))
    own = state_of(rig.sample(t, body=body, frame="parent"))
    world = state_of(rig.sample(t, body=body))
    expected = compose(parent, own)
    sign = np.sign(np.sum(expected["q"] * world["q"], axis=1))[:, None]
    expected["q"] = expected["q"] * sign
    for key in expected:
        assert_close(world[key], expected[key], f"{body} {key}")
    assert np.all(np.sum(world["q"][1:] * world["q"][:-1], axis=1) >= 0)  # sign-continuous


def test_aimed_bodies_point_their_forward_axis_at_the_target(rig):
    t = np.linspace(rig.start_time, rig.end_time, 201)
    checks = [("camera", [0.0, 0, -1], rig.sample(t, body="slider").position),
              ("probe", [1.0, 0, 0], np.tile([10.0, 3, 1], (len(t), 1)))]
    for body, forward, target in checks:
        s = rig.sample(t, body=body)
        aim = rotate(s.orientation, np.tile(forward, (len(t), 1)))
        to = target - s.position
        angle = np.arctan2(np.linalg.norm(np.cross(aim, to), axis=1), np.sum(aim * to, axis=1))
        assert np.max(angle) <= 1e-12, body


def test_body_frame_rates_are_the_world_ones_seen_from_the_body(rig):
    t = times_of(rig)
    for body in BODIES:
        for frame in ("world", "parent"):
            world = rig.sample(t, body=body, frame=frame)
            local = rig.sample(t, body=body, frame=frame, body_frame=True)
            assert local.body_frame and not world.body_frame
            conj = world.orientation * [1, -1, -1, -1]
            assert_close(local.angular_velocity, rotate(conj, world.angular_velocity), body)
            assert_close(local.angular_acceleration, rotate(conj, world.angular_acceleration), body)
            assert np.array_equal(local.position, world.position)


def log2_rate(qa, qb, dt):
    """2 log(q(b) q(a)*) / (b - a), the shorter way round."""
    r = qmul(qb, qa * [1, -1, -1, -1])
    r = r * np.where(r[:, :1] < 0, -1, 1)
    n = np.linalg.norm(r[:, 1:], axis=1)
    angle = 2 * np.arctan2(n, r[:, 0])
    axis = np.divide(r[:, 1:], n[:, None], out=np.zeros_like(r[:, 1:]), where=n[:, None] > 0)
    return axis * (angle / dt)[:, None]


@pytest.mark.parametrize("frame", ["world", "parent"])
def test_step_velocities_are_the_steps_of_the_exact_states(rig, frame):
    h = 0.05
    t = np.linspace(rig.start_time, rig.end_time, 81)
    ends = np.minimum(t + h, rig.end_time)
    begins = np.where(t < rig.end_time, t, t - h)
    ends = np.where(t < rig.end_time, ends, t)
    for body in BODIES:
        stepped = rig.sample(t, body=body, frame=frame, velocity="step", step=h)
        exact = rig.sample(t, body=body, frame=frame)
        a, b = rig.sample(begins, body=body, frame=frame), rig.sample(ends, body=body, frame=frame)
        assert same_bits(stepped.position, exact.position) and same_bits(stepped.orientation, exact.orientation)
        assert same_bits(stepped.acceleration, exact.acceleration)
        assert same_bits(stepped.angular_acceleration, exact.angular_acceleration)
        assert_close(stepped.velocity, (b.position - a.position) / (ends - begins)[:, None], body)
        assert_close(stepped.angular_velocity, log2_rate(a.orientation, b.orientation, ends - begins), body, 1e-11)
        assert not np.array_equal(stepped.velocity, exact.velocity)
    # sample_dt steps by dt unless a step is given
    assert_samples_identical(rig.sample_dt(0.1, body="probe", frame=frame, velocity="step"),
                             rig.sample_dt(0.1, body="probe", frame=frame, velocity="step", step=0.1))


def test_sample_times_are_evals(rig):
    s = rig.sample_dt(0.3, body="slider")
    assert s.t[0] == 0 and s.t[-1] <= 4 and len(s) == 14
    assert np.array_equal(s.t, rig.motion("table").sample_dt(0.3).t)
    assert np.array_equal(rig.sample_count(9, body="camera", start=1, end=3).t, np.linspace(1, 3, 9))
    assert len(rig.sample([], body="camera")) == 0


def test_breakpoints_include_the_bodies_it_depends_on(rig):
    own = set(rig.motion("slider").breakpoints(0, 4))
    table = set(rig.motion("table").breakpoints(0, 4))
    slider = rig.breakpoints("slider")
    assert np.all(np.diff(slider) > 0) and set(slider) == own | table
    assert set(rig.breakpoints("camera", 1, 3)) >= {x for x in own | table if 1 < x < 3}
    assert set(rig.breakpoints("table")) == table


def test_sampling_releases_the_gil(rig):
    times = np.linspace(rig.start_time, rig.end_time, 200_000)
    result = {}
    worker = threading.Thread(target=lambda: result.setdefault("s", rig.sample(times, body="probe")))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0)
    worker.join()
    assert len(result["s"]) == len(times)
    assert ticks > 100, ticks


# Against the CLI, once eval reads scenes (--body, --frame)

def eval_help():
    try:
        return subprocess.run([CLI, "eval", "--help"], capture_output=True, text=True).stdout
    except OSError:  # no CLI: the tests that need it fail on their own
        return ""


needs_body = pytest.mark.skipif("--body " not in eval_help(), reason="this CLI's eval has no --body yet")


@needs_body
@pytest.mark.parametrize("body", BODIES)
def test_sample_is_eval_body(rig_file, rig, body):
    assert_same(rig.sample_count(101, body=body), cli_table(run_cli(
        "eval", rig_file, "--body", body, "--samples", 101, "--columns", ALL)))
    assert_same(rig.sample_dt(0.07, body=body, start=0.5, end=3.5, body_frame=True), cli_table(run_cli(
        "eval", rig_file, "--body", body, "--dt", 0.07, "--from", 0.5, "--to", 3.5, "--body-frame",
        "--columns", ALL)))
    t = times_of(rig)
    stdin = "".join(repr(float(x)) + "\n" for x in t)
    assert_same(rig.sample(t, body=body, velocity="step", step=0.01), cli_table(run_cli(
        "eval", rig_file, "--body", body, "--times", "-", "--velocity", "step", "--step", 0.01,
        "--columns", ALL, stdin=stdin)))


@needs_body
@pytest.mark.skipif("--frame" not in eval_help(), reason="this CLI's eval has no --frame yet")
@pytest.mark.parametrize("body", BODIES)
def test_sample_in_the_parent_frame_is_eval_frame_parent(rig_file, rig, body):
    assert_same(rig.sample_count(101, body=body, frame="parent"), cli_table(run_cli(
        "eval", rig_file, "--body", body, "--frame", "parent", "--samples", 101, "--columns", ALL)))
    assert_same(rig.sample_dt(0.05, body=body, frame="parent", velocity="step"), cli_table(run_cli(
        "eval", rig_file, "--body", body, "--frame", "parent", "--dt", 0.05, "--velocity", "step",
        "--columns", ALL)))
