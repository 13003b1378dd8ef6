"""Beyond one process: overrides (load(path, overrides=...), as --set), pickling bit for bit
(also into a process started with the spawn method), reprs, sample(out=...) and sample_many
against one motion sampled alone."""

import multiprocessing
import pickle

import numpy as np
import pytest

import scriptmotion
from conftest import EXAMPLES, ROOT, run_cli

SCENES = sorted((ROOT / "specs" / "scenes").glob("*.yaml"))
FIELDS = ["t", "position", "velocity", "acceleration", "orientation", "angular_velocity",
          "angular_acceleration", "distance", "path_parameter"]
EASE = ROOT / "specs" / "examples" / "02_simple_ease_in_out.yaml"


def times_of(motion, n=257):
    return np.linspace(motion.start_time, motion.end_time, n)


def same_bits(a, b):
    for field in FIELDS:
        x, y = np.asarray(getattr(a, field)), np.asarray(getattr(b, field))
        assert x.shape == y.shape and x.tobytes() == y.tobytes(), field


def test_overrides_equal_the_cli_and_the_edited_text():
    motion = scriptmotion.load(EASE, overrides={"timing.ease_in_out.duration": 3.5})
    assert motion.end_time == 3.5
    edited = scriptmotion.loads(EASE.read_text().replace("duration: 4", "duration: 3.5"))
    same_bits(motion.sample(times_of(motion)), edited.sample(times_of(motion)))
    csv = run_cli("eval", EASE, "--samples", 9, "--set", "timing.ease_in_out.duration=3.5")
    assert csv == run_cli("eval", "-", "--samples", 9, stdin=EASE.read_text().replace("duration: 4", "duration: 3.5"))
    # Lists, a list item, text and the "K=V" form.
    points = {"path.bspline.points[2]": [3, 2.5, 1.0]}
    a = scriptmotion.load(EASE, overrides=points)
    b = scriptmotion.load(EASE, overrides=["path.bspline.points[2]=[3, 2.5, 1.0]"])
    same_bits(a.sample(times_of(a)), b.sample(times_of(b)))
    scene = scriptmotion.load_scene(SCENES[0], overrides={"bodies.tray.timing.repeat": 7})
    assert scene.end_time == pytest.approx(0.14)


@pytest.mark.parametrize("overrides, message", [
    ({"timing.ease_in_out.duration": "x"}, "--set timing.ease_in_out.duration=x: expected a number, found 'x'"),
    ({"timing.ease_in_out.durationx": 3}, "--set timing.ease_in_out.durationx=3: unknown key 'durationx', did you mean 'duration'?"),
    ({"path.bspline.points[9]": [1, 2, 3]}, "--set path.bspline.points[9]=[1, 2, 3]: path.bspline.points has 4 items"),
    (["no-equals"], "--set no-equals: expected KEY.PATH=VALUE"),
])
def test_bad_overrides_name_the_override(overrides, message):
    with pytest.raises(scriptmotion.SpecError) as caught:
        scriptmotion.load(EASE, overrides=overrides)
    assert str(caught.value).startswith(f"{EASE}: error: {message}")
    assert caught.value.line is None


def round_trip(obj):
    return pickle.loads(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_a_motion_pickles_bit_for_bit(path):
    motion = scriptmotion.load(path)
    copy = round_trip(motion)
    assert repr(copy) == repr(motion)
    assert copy.warnings == motion.warnings  # naming the original file
    same_bits(copy.sample(times_of(motion)), motion.sample(times_of(motion)))
    samples = motion.sample(times_of(motion, 33))
    same_bits(round_trip(samples), samples)
    state = motion.at(motion.end_time)
    same_bits_state = round_trip(state)
    for field in ["position", "velocity", "acceleration", "orientation", "angular_velocity", "angular_acceleration"]:
        assert getattr(same_bits_state, field).tobytes() == getattr(state, field).tobytes()
    assert (same_bits_state.time, same_bits_state.distance, same_bits_state.path_parameter) == (
        state.time, state.distance, state.path_parameter)


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_a_scene_and_its_bodies_pickle_bit_for_bit(path):
    scene = scriptmotion.load_scene(path)
    copy = round_trip(scene)
    assert copy.bodies == scene.bodies
    times = np.linspace(scene.start_time, scene.end_time, 65)
    for body in scene.bodies:
        same_bits(copy.sample(times, body=body), scene.sample(times, body=body))
        own = scene.motion(body)
        same_bits(round_trip(own).sample(times_of(own)), own.sample(times_of(own)))


def sample_in_child(payload):
    motion, times = pickle.loads(payload)
    return pickle.dumps(motion.sample(times))


def test_a_motion_samples_the_same_bits_in_a_spawned_process():
    motions = [scriptmotion.load(p, overrides=None) for p in EXAMPLES[:4]]
    motions.append(scriptmotion.load(EASE, overrides={"timing.ease_in_out.duration": 2.75}))
    context = multiprocessing.get_context("spawn")
    with context.Pool(2) as pool:
        payloads = [pickle.dumps((m, times_of(m))) for m in motions]
        for motion, result in zip(motions, pool.map(sample_in_child, payloads)):
            same_bits(pickle.loads(result), motion.sample(times_of(motion)))
    # An error in rebuilding names the original file (here a pickle whose text was changed).
    with pytest.raises(scriptmotion.SpecError, match=str(EASE)):
        pickle.loads(pickle.dumps(scriptmotion.load(EASE)).replace(b"duration: 4", b"duration: x"))


def test_reprs():
    motion = scriptmotion.load(EASE)
    assert repr(motion) == f"Motion(name='simple_ease', time=[0, 4], file='{EASE}')"
    assert repr(motion.sample([0, 1, 4])) == "Samples(rows=3, t=[0, 4])"
    assert repr(motion.at(0)).startswith("State(time=0, position=[0, 0, 0]")
    scene = scriptmotion.load_scene(SCENES[0])
    assert repr(scene.motion("gate")).endswith(", body='gate')")
    many = scriptmotion.sample_many([motion, motion], [0, 2])
    assert repr(many) == "ManySamples(motions=2, times=2, t=[0.0, 2.0])"


def test_sample_into_a_reused_buffer():
    motion = scriptmotion.load(ROOT / "specs" / "examples" / "10_follow_path_helix.yaml")
    times = times_of(motion, 500)
    expected = motion.sample(times, velocity="step", step=1e-3)
    out = motion.sample(times[::-1].copy())  # the right shape, other values
    pointers = [getattr(out, f).ctypes.data for f in FIELDS]
    returned = motion.sample(times, velocity="step", step=1e-3, out=out)
    assert returned is out
    assert [getattr(out, f).ctypes.data for f in FIELDS] == pointers
    same_bits(out, expected)
    with pytest.raises(ValueError, match="must have 499 rows"):
        motion.sample(times[:-1], out=out)
    with pytest.raises(ValueError, match="body_frame"):
        motion.sample(times, body_frame=True, out=out)


def test_sample_many_equals_each_motion_alone():
    motions = [scriptmotion.load(EASE, overrides={"timing.ease_in_out.duration": 4 + k / 8}) for k in range(9)]
    motions.append(scriptmotion.load(ROOT / "specs" / "examples" / "11_rotation_through_keys.yaml"))
    end = min(m.end_time for m in motions)
    times = np.linspace(max(m.start_time for m in motions), end, 301)
    for threads in [0, 1, 3]:
        for velocity, step in [("exact", None), ("step", 1e-3)]:
            many = scriptmotion.sample_many(motions, times, velocity=velocity, step=step, threads=threads)
            assert many.position.shape == (len(motions), len(times), 3)
            assert many.orientation.shape == (len(motions), len(times), 4)
            assert many.distance.shape == (len(motions), len(times))
            assert many.t.tobytes() == times.tobytes()
            for k, motion in enumerate(motions):
                alone = motion.sample(times, velocity=velocity, step=step)
                for field in FIELDS[1:]:
                    assert getattr(many, field)[k].tobytes() == getattr(alone, field).tobytes(), field
    same = round_trip(many)
    assert same.position.tobytes() == many.position.tobytes()
    with pytest.raises(ValueError, match=r"times\[0\]"):
        scriptmotion.sample_many(motions, [end + 1])
