"""The physics-engine examples (examples/mujoco, examples/pybullet) on examples 02 and 10: the box
stays on the tray, and step velocities cut its slip to at most 1/5 of what the engine's own
inference (backward differences of the poses) gives in the same run."""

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
