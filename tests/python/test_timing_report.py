"""timing.fastest from Python: load() solves it, and motion.timing_report() is info --json's
"limits" object, number for number (scriptmotion(1) INFO), checked here against the module's
own dense samples too."""

import json

import numpy as np

import scriptmotion
from conftest import ROOT, EXAMPLES, run_cli

FEEDER = ROOT / "specs" / "fastest" / "feeder_fastest.yaml"


def test_load_solves_the_fastest_timing():
    motion = scriptmotion.load(FEEDER)
    # The solved timing is plan's explicit spline: the same duration, the same states.
    planned = scriptmotion.loads(run_cli("plan", FEEDER), name="planned.yaml")
    assert motion.end_time == planned.end_time and motion.start_time == planned.start_time
    times = np.linspace(motion.start_time, motion.end_time, 1001)
    assert np.array_equal(motion.sample(times).acceleration, planned.sample(times).acceleration)
    # It binds: the parts' friction limit, 0.5 mu g with mu 0.8, in mm/s^2, and the drive's speed.
    a = np.linalg.norm(motion.sample(times).acceleration, axis=1)
    assert a.max() <= 3924 * (1 + 1e-12) and a.max() >= 3924 * (1 - 1e-6)


def test_timing_report_is_info_json_limits():
    motion = scriptmotion.load(FEEDER)
    report = motion.timing_report()
    assert report == json.loads(run_cli("info", "--json", FEEDER))["limits"]
    assert report == motion.summary()["limits"]
    assert set(report) == {"duration", "tolerance", "max_speed", "max_acceleration"}
    assert report["duration"] == motion.end_time - motion.start_time
    assert report["tolerance"] == 1e-6
    samples = motion.sample(np.linspace(motion.start_time, motion.end_time, 200001))
    for key, vectors in (("max_speed", samples.velocity), ("max_acceleration", samples.acceleration)):
        entry = report[key]
        values = np.linalg.norm(vectors, axis=1)
        assert entry["value"] >= values.max() * (1 - 1e-15)
        assert entry["value"] <= entry["limit"] * (1 + 1e-12)
        active = np.mean(values >= entry["limit"] * (1 - 1e-6))
        assert abs(entry["active_fraction"] - active) < 2e-3, (key, entry["active_fraction"], active)
        state = motion.at(entry["t"])
        assert list(state.position) == entry["position"]


def test_timing_report_is_none_for_other_timings():
    motion = scriptmotion.load(EXAMPLES[0])
    assert motion.timing_report() is None
    assert "limits" not in motion.summary()
