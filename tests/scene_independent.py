#!/usr/bin/env python3
"""The scene examples (specs/scenes/*.yaml), checked independently of the library's composition:
for every body, its world state as `eval SCENE --body NAME` writes it is composed again here, in
numpy, from its own state (`--frame parent`) and its parent's world state, and also down the
whole chain of carriers from the own states alone; look_at bodies are checked for their aim;
02_turntable_slider's closed forms (centripetal and Coriolis, in its comments) are checked
against eval's world output. Every example must also validate against the JSON Schema (checked
first, also where the CLI cannot run the rest).

Tolerance: a composed value may differ from eval's by 1e-12 of the largest magnitude in its
column (and at least 1e-12 absolute): rounding of a handful of float64 products, ~1e-15 in
practice, while a missing or wrong term (a Coriolis factor, a transposed rotation) is of the
order of the value itself.

The golden files tests/golden/scenes/<example>.csv (every body, a leading body column, as
scripts/update-golden writes them) are checked the same way: each carried body's golden world
rows are composed again here from its parent's golden world rows and its own state
(`--frame parent` at the same times), the aims and 02's closed forms are checked on the golden
rows, and a body without a parent must equal its own motion.

Until the CLI has `eval --body` and `--frame`, the script says so and exits 77 (ctest: skipped).

Usage: scene_independent.py SCRIPTMOTION SOURCE_DIR
"""
import csv
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml
from jsonschema import Draft202012Validator

SAMPLES = 241
TOLERANCE = 1e-12
FAILURES = []


def run(cli, args):
    r = subprocess.run([cli] + args, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"scriptmotion {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def read_states(text, body=None):
    """CSV of eval -> dict of arrays: t (n), p v a w alpha (n x 3), q (n x 4, w x y z); with
    `body`, the rows of that body of a CSV with a body column."""
    rows = [r for r in csv.DictReader(io.StringIO(text)) if body is None or r["body"] == body]
    col = lambda *names: np.array([[float(r[n]) for n in names] for r in rows])
    return dict(t=col("t")[:, 0], p=col("px", "py", "pz"), v=col("vx", "vy", "vz"), a=col("ax", "ay", "az"),
                q=col("qw", "qx", "qy", "qz"), w=col("wx", "wy", "wz"), alpha=col("alphax", "alphay", "alphaz"))


# --- quaternions (w, x, y, z), row-wise over samples ------------------------------------------
def qmul(a, b):
    aw, ax, ay, az = a.T
    bw, bx, by, bz = b.T
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=1)


def rotate(q, v):
    """q v q* for each row: v + 2 w (u x v) + 2 u x (u x v), u the vector part."""
    w, u = q[:, :1], q[:, 1:]
    c = np.cross(u, v)
    return v + 2 * w * c + 2 * np.cross(u, c)


def compose(parent, own):
    """scriptmotion-spec(5) SCENES: the child's world state from its parent's world state and its own."""
    q = parent["q"]
    w = parent["w"]
    d = rotate(q, own["p"])
    carried = rotate(q, own["v"])
    spin = rotate(q, own["w"])
    return dict(t=own["t"], p=parent["p"] + d, v=parent["v"] + np.cross(w, d) + carried,
                a=parent["a"] + np.cross(parent["alpha"], d) + np.cross(w, np.cross(w, d)) + 2 * np.cross(w, carried)
                + rotate(q, own["a"]),
                q=qmul(q, own["q"]), w=w + spin, alpha=parent["alpha"] + rotate(q, own["alpha"]) + np.cross(w, spin))


def compare(label, composed, world):
    worst = 0.0
    for key in ("p", "v", "a", "q", "w", "alpha"):
        x, y = composed[key], world[key]
        if key == "q":  # q and -q are one orientation
            x = x * np.where(np.sum(x * y, axis=1) < 0, -1.0, 1.0)[:, None]
        scale = max(1.0, float(np.max(np.abs(y))))
        error = float(np.max(np.abs(x - y))) / scale
        worst = max(worst, error)
        if error > TOLERANCE:
            FAILURES.append(f"{label}: {key} differs by {error:.3g} of its column's size")
    return worst


def aim_error(world, target, forward):
    """The largest angle between the body's forward axis and the direction to the target [rad]."""
    f = rotate(world["q"], np.tile(np.asarray(forward, float), (len(world["t"]), 1)))
    d = target - world["p"]
    return float(np.max(np.arctan2(np.linalg.norm(np.cross(f, d), axis=1), np.sum(f * d, axis=1))))


def check_schema(paths, validator):
    for path in paths:
        for error in validator.iter_errors(yaml.safe_load(path.read_text())):
            FAILURES.append(f"{path.name}: rejected by the schema: {error.message}")
    print(f"schema: {len(paths)} scene examples checked")


def check_scene(cli, path):
    bodies = yaml.safe_load(path.read_text())["bodies"]
    world, own = {}, {}
    for name in bodies:
        common = ["eval", str(path), "--body", name, "--samples", str(SAMPLES), "--format", "csv"]
        world[name] = read_states(run(cli, common))
        own[name] = read_states(run(cli, common + ["--frame", "parent"]))
    for name, body in bodies.items():
        parent = body.get("parent")
        if not parent:
            compare(f"{path.name} {name} (no parent: own == world)", own[name], world[name])
            continue
        one = compare(f"{path.name} {name} from {parent}'s world state", compose(world[parent], own[name]), world[name])
        chain, state = [name], own[name]
        while bodies[chain[-1]].get("parent"):
            chain.append(bodies[chain[-1]]["parent"])
            state = compose(own[chain[-1]], state)
        whole = compare(f"{path.name} {name} down the chain {' <- '.join(reversed(chain))}", state, world[name])
        print(f"{path.name}: {name}: composed from its own state and {parent}'s world state: worst {one:.3g}; "
              f"down the chain from own states only: worst {whole:.3g} (of the column's size)")
    for name, body in bodies.items():
        look = (body.get("rotation") or {}).get("look_at")
        if not look:
            continue
        target = world[look["body"]]["p"] if "body" in look else np.asarray(look["point"], float)
        error = aim_error(world[name], target, look.get("forward", [1, 0, 0]))
        print(f"{path.name}: {name}: aim error over {SAMPLES} samples: {error:.3g} rad")
        if error > 1e-13:
            FAILURES.append(f"{path.name} {name}: aim error {error:.3g} rad")


def check_golden(cli, root, path):
    """The golden file of a scene example, its numbers checked as above."""
    golden = root / "tests" / "golden" / "scenes" / (path.stem + ".csv")
    if not golden.exists():
        FAILURES.append(f"missing {golden}: run scripts/update-golden")
        return
    text = golden.read_text()
    bodies = yaml.safe_load(path.read_text())["bodies"]
    world = {name: read_states(text, name) for name in bodies}
    times = ",".join(repr(float(t)) for t in world[next(iter(bodies))]["t"])
    worst = 0.0
    for name, body in bodies.items():
        own = read_states(run(cli, ["eval", str(path), "--body", name, "--frame", "parent", "--at", times, "--format", "csv"]))
        parent = body.get("parent")
        expected = compose(world[parent], own) if parent else own
        worst = max(worst, compare(f"golden {golden.name} {name}", expected, world[name]))
        look = (body.get("rotation") or {}).get("look_at")
        if look:
            target = world[look["body"]]["p"] if "body" in look else np.asarray(look["point"], float)
            error = aim_error(world[name], target, look.get("forward", [1, 0, 0]))
            if error > 1e-13:
                FAILURES.append(f"golden {golden.name} {name}: aim error {error:.3g} rad")
    print(f"golden {golden.name}: {len(bodies)} bodies x {len(world[next(iter(bodies))]['t'])} rows composed again: "
          f"worst {worst:.3g} (of the column's size)")
    return world


def check_turntable(cli, path):
    """02's closed forms, at the times of its comments and over the range."""
    W, c = math.pi / 2, 0.1
    z = np.array([0.0, 0.0, 1.0])
    at = ["--at", "1,2.5", "--format", "csv"]
    slider = read_states(run(cli, ["eval", str(path), "--body", "slider"] + at))
    expected = np.array([[-0.3141592653589793, -0.4934802200544679, 0], [0.8327947643763202, 0.3885064705604836, 0]])
    error = float(np.max(np.abs(slider["a"] - expected)))
    print(f"{path.name}: slider a at t = 1, 2.5 against the comments' closed forms: worst {error:.3g} m/s^2")
    if error > 1e-9:
        FAILURES.append(f"{path.name}: slider's acceleration at t = 1, 2.5 is off its closed form by {error:.3g}")
    over = ["--samples", str(SAMPLES), "--format", "csv"]
    states = {b: read_states(run(cli, ["eval", str(path), "--body", b] + over)) for b in ("table", "pin", "slider")}
    check_turntable_rows(path.name, states)


def check_turntable_rows(label, states):
    """02's closed forms over whatever rows `states` (body -> states) holds."""
    W, c = math.pi / 2, 0.1
    z = np.array([0.0, 0.0, 1.0])
    table, pin, slider = states["table"], states["pin"], states["slider"]
    d = pin["p"] - table["p"]
    radial = d - np.outer(d @ z, z)
    centripetal = float(np.max(np.abs(pin["a"] + W * W * radial)))
    ds = slider["p"] - table["p"]
    carried = rotate(table["q"], np.tile([c, 0.0, 0.0], (len(ds), 1)))
    coriolis = float(np.max(np.abs(slider["a"] - (-W * W * (ds - np.outer(ds @ z, z)) + 2 * np.cross(W * z, carried)))))
    rate = float(np.max(np.abs(table["w"] - W * z)))
    print(f"{label}: table |omega - W z| <= {rate:.3g} rad/s; pin a = -W^2 r to {centripetal:.3g}; "
          f"slider a = -W^2 r + 2 w x v to {coriolis:.3g} m/s^2 (|2 w x v| = {2 * W * c:.6g})")
    if max(centripetal, coriolis) > 1e-9 or rate > 1e-9:
        FAILURES.append(f"{label}: closed forms off by {max(centripetal, coriolis):.3g} (rate {rate:.3g})")


def main():
    cli, root = sys.argv[1], Path(sys.argv[2])
    scenes = sorted((root / "specs" / "scenes").glob("*.yaml"))
    check_schema(scenes, Draft202012Validator(json.loads((root / "specs" / "scriptmotion.schema.json").read_text())))
    help_text = subprocess.run([cli, "eval", "--help"], capture_output=True, text=True).stdout
    if "--frame" not in help_text or "--body" not in help_text:
        for f in FAILURES:
            print("FAIL", f)
        if FAILURES:
            return 1
        print("scene_independent: skipped: this scriptmotion's eval has no --body/--frame yet")
        return 77
    for path in scenes:
        check_scene(cli, path)
        golden = check_golden(cli, root, path)
        if golden and path.stem == "02_turntable_slider":
            check_turntable_rows("golden " + path.stem + ".csv", golden)
    check_turntable(cli, root / "specs" / "scenes" / "02_turntable_slider.yaml")
    for f in FAILURES:
        print("FAIL", f)
    print(f"scene_independent: {len(scenes)} scenes, {len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
