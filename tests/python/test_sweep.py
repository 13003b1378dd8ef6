"""examples/sweep: a small feeder-tray sweep on a Dask LocalCluster of 2 workers equals a serial
run bit for bit, its table and plot are written, and the shell variant's --set options give the
motion the Python overrides give."""

import csv
import os
import shlex
import subprocess
import sys

import numpy as np
import pytest

import scriptmotion
from conftest import CLI, ROOT
from test_engines import engine_available

sys.path.insert(0, str(ROOT / "examples" / "sweep"))
import sweep  # noqa: E402

SMALL = dict(frequencies=[30, 60], amplitudes=[0.75, 1.5], angles=[10, 30])


def dask_available():
    if os.environ.get("SCRIPTMOTION_REQUIRE_ENGINES") == "1":
        import dask.distributed  # noqa: F401  (scripts/test installs it: a missing one fails)
    else:
        pytest.importorskip("dask.distributed")


def test_a_small_sweep_on_two_workers_equals_a_serial_run(tmp_path):
    engine_available("mujoco")
    dask_available()
    cases = sweep.variants(**SMALL)
    assert len(cases) == 8
    serial = sweep.run_serial(cases)
    with sweep.local_client(2) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        distributed = sweep.run_dask(cases, client)
    assert [tuple(map(float.hex, r[:2])) + (r[2],) for r in distributed] == \
        [tuple(map(float.hex, r[:2])) + (r[2],) for r in serial]
    # The physics did something: the box moves on the tray, more at some designs than others.
    finals = [r[1] for r in serial]
    assert all(np.isfinite(finals)) and max(finals) > 0 and len(set(finals)) > 1
    sweep.write_csv(tmp_path / "sweep.csv", cases, serial)
    sweep.write_svg(tmp_path / "slip.svg", cases, serial)
    rows = list(csv.DictReader(open(tmp_path / "sweep.csv")))
    assert len(rows) == 8 and [float(r["final_slip_mm"]) for r in rows] == finals
    svg = (tmp_path / "slip.svg").read_text()
    assert svg.startswith("<svg") and svg.count("<rect") == 8


def test_the_shell_variant_evaluates_the_same_motions(tmp_path):
    for _, overrides in sweep.variants(**SMALL)[::3]:
        options = shlex.split(" ".join(sweep.set_options(overrides)))
        motion = scriptmotion.load(sweep.SPEC, overrides=overrides)
        times = np.linspace(motion.start_time, motion.end_time, 17)
        (tmp_path / "times.txt").write_text("".join(f"{float(t)!r}\n" for t in times))
        out = subprocess.run([CLI, "eval", str(sweep.SPEC), *options, "--times", str(tmp_path / "times.txt")],
                             capture_output=True, text=True, check=True).stdout
        motion.sample(times).to_csv(str(tmp_path / "python.csv"))
        assert out == (tmp_path / "python.csv").read_text()
