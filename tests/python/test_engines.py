"""The physics-engine examples (examples/mujoco, examples/pybullet) on examples 02 and 10: the box
stays on the tray, and step velocities cut its slip to at most 1/5 of what the engine's own
inference (backward differences of the poses) gives in the same run; and in MuJoCo, the box rides
the fastest feeder tray (within 0.5 mu g) and slips on one solved for 2 mu g."""

import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT

SPECS = ["02_simple_ease_in_out", "10_follow_path_helix"]
ENGINES = {"mujoco": "mujoco", "pybullet": "pybullet"}  # example folder: module it needs


def engine_available(module):
    # scripts/test installs the engines (scripts/requirements-engines.txt) and sets
    # SCRIPTMOTION_REQUIRE_ENGINES, so there a missing engine fails instead of skipping.
    if os.environ.get("SCRIPTMOTION_REQUIRE_ENGINES") == "1":
        __import__(module)
    else:
        pytest.importorskip(module)


@pytest.mark.parametrize("spec", SPECS)
@pytest.mark.parametrize("engine", sorted(ENGINES))
def test_step_velocities_keep_the_box_in_place(engine, spec):
    engine_available(ENGINES[engine])
    run = subprocess.run([sys.executable, str(ROOT / "examples" / engine / "tray_box.py"),
                          str(ROOT / "specs" / "examples" / f"{spec}.yaml")],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    lines = [line for line in run.stdout.splitlines() if line.startswith("{")]  # pybullet prints a banner
    assert len(lines) == 1, run.stdout
    result = json.loads(lines[0])
    print(lines[0])  # the figures, for pytest -s
    assert result["on_tray"] == {"inferred": True, "exact": True, "step": True}
    slip = result["max_slip_mm"]
    assert slip["inferred"] > 0
    assert slip["step"] <= slip["inferred"] / 5, slip
    assert slip["exact"] < slip["inferred"], slip


# The feeder tray of specs/fastest/feeder_fastest.yaml in metres (the engine's unit): its parts
# (mu 0.8, as the example's box) ride the fastest timing within 0.5 mu g, and slip on one
# solved for 2 mu g, which passes mu g.
FEEDER_M = """scriptmotion: 1
name: feeder_tray_fastest_m
path:
  through: [[0, 0, 0], [0.12, 0.01, 0], [0.2, 0.08, 0], [0.26, 0.18, 0], [0.36, 0.22, 0], [0.48, 0.2, 0]]
timing:
  fastest: {{max_acceleration: {a}, max_speed: 0.4}}
"""
MU_G = 0.8 * 9.81
# The bound on the box's slip riding the fastest tray with step velocities (measured with
# mujoco 4.1.0: 0.004 mm; exact velocities 0.4 mm, the engine's inferred 0.8 mm), and the
# least it slips on the timing for 2 mu g (measured: 4.0 mm).
FEEDER_SLIP_MM = 0.05
FEEDER_BEYOND_SLIP_MM = 1.0


def tray_box(spec):
    run = subprocess.run([sys.executable, str(ROOT / "examples" / "mujoco" / "tray_box.py"), str(spec)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    print(run.stdout)  # the figures, for pytest -s
    return json.loads(run.stdout)


def test_mujoco_box_rides_the_fastest_tray_without_slipping(tmp_path):
    engine_available("mujoco")
    within, beyond = tmp_path / "within.yaml", tmp_path / "beyond.yaml"
    within.write_text(FEEDER_M.format(a=repr(0.5 * MU_G)))
    beyond.write_text(FEEDER_M.format(a=repr(2 * MU_G)))
    riding, slipping = tray_box(within), tray_box(beyond)
    assert riding["on_tray"]["step"]
    assert riding["max_slip_mm"]["step"] <= FEEDER_SLIP_MM, riding
    assert slipping["max_slip_mm"]["step"] >= FEEDER_BEYOND_SLIP_MM, slipping
